# Base of sweep_engine_lag_report.yaml: scenarios/critical_gain_rotor.yaml at the cheapest accurate step,
# RK4 at timestep_s = T_s = 10 ms (as sweep_base_critical_gain.yaml for the masses), the bracket [1, 25]
# (the critical gains: rotors 18.0 .. 1.96 over T_r = 0.05 .. 0.5 s, masses 8.76; k_hi 30 brackets them
# too: at T_r = 0.05 s the run at 30 swings about +-75 deg at a bounded amplitude, unstable by
# exp/exp_gain.h's linear-regime bound, tests/exp/exp_gain_test.c; 25 keeps the report's numbers).  The bisection's runs stay in the
# linear regime: the 0.2 deg step keeps the rotor differential and the masses far from their limits.
kind: critical_gain
model: ../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.01
integrator: rk4
controller: rotor
initial: {height_m: 5}
critical_gain:
  axis: pitch
  k_lo: 1
  k_hi: 25
  rel_tol: 0.01
  ref_deg: 0.2
  window_s: 30
