# Base of sweep_critical_gain_zm.yaml: scenarios/critical_gain.yaml at the cheapest accurate step, RK4
# at timestep_s = T_s = 10 ms (one physics step per controller tick).  Measured (kind convergence,
# scenarios/convergence.yaml): RK4's crossover and critical gain are the same to 1e-5 from 0.25 ms to
# 10 ms, within 0.2 % of the free-flight plant; MuJoCo's Euler step stays within 0.5 % only up to
# 0.5 ms (+0.61 % at 1 ms).  The bisection's runs stay in the linear regime (the masses far from their
# stops, no ground contact), where the step only sets the integration error.
kind: critical_gain
model: ../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.01
integrator: rk4
controller: mmc
initial: {height_m: 5}
critical_gain:
  axis: pitch
  k_lo: 4
  k_hi: 16
  rel_tol: 0.002
  ref_deg: 0.2
  window_s: 30
