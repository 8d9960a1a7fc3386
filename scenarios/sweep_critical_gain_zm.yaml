# The simulated critical outer gain (kind critical_gain: fixed-gain runs bisected to 0.2 %, RK4 at 10 ms)
# over the mass-plane height z_m, against the exact sampled cascade's for the same parameters
# (analysis), and the MuJoCo linearisation's.  Each case is a whole bisection (~12 runs of 30 s).
#   mmcsim sweep scenarios/sweep_critical_gain_zm.yaml --jobs 2
name: critical_gain_zm
base: sweep_base_critical_gain.yaml
vary:
  - {param: z_m, values: [-0.1, -0.05, 0, 0.05, 0.1]}
metrics:
  - {column: kp_crit_sim, path: critical_gain}
  - {column: kp_crit_analytical, path: analytical_critical_gain}
  - {column: kp_crit_linearised, path: linearised_critical_gain}
  - {column: rel_diff, path: rel_diff}
  - {column: trials, path: trials.-1.Kp_out}
