# The report's points of scenarios/sweep_engine_lag.yaml (section "Engine dynamics"): the simulated
# critical outer gain of the classic rotor cascade and of the mass cascade at three engine lags,
# T_r = 0.05, 0.2, 0.5 s (the full sweep has five, at a 1 ms Euler step), on RK4 at 10 ms
# (sweep_base_critical_gain_rotor.yaml): six bisections, about 8 s of CPU.
#   mmcsim sweep scenarios/sweep_engine_lag_report.yaml --jobs 2
name: engine_lag_report
base: sweep_base_critical_gain_rotor.yaml
vary:
  - {field: controller, values: [rotor, mmc]}
  - {param: T_r, values: [0.05, 0.2, 0.5]}
metrics:
  - {column: kp_crit_sim, path: critical_gain}
  - {column: kp_crit_analytical, path: analytical_critical_gain}
  - {column: rel_diff, path: rel_diff}
