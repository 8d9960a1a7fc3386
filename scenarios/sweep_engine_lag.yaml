# How the loops through the rotors lose margin as the engine lag T_r grows, against the mass loop
# (38), which does not contain T_r: the simulated critical outer gain (kind critical_gain, bisected
# to 1 %) of the classic rotor cascade (controller rotor) and of the mass cascade (controller mmc),
# T_r in [0.05, 0.5] s, against the analysis (`mmcsim analyze`, block E1; analytical column).
# Each case is a whole bisection (about 13 runs of 30 s).
#   mmcsim sweep scenarios/sweep_engine_lag.yaml --jobs 2
name: engine_lag
base: critical_gain_rotor.yaml
vary:
  - {field: controller, values: [rotor, mmc]}
  - {param: T_r, values: [0.05, 0.1, 0.2, 0.3, 0.5]}
metrics:
  - {column: kp_crit_sim, path: critical_gain}
  - {column: kp_crit_analytical, path: analytical_critical_gain}
  - {column: rel_diff, path: rel_diff}
  - {column: trials, path: trials.-1.Kp_out}
