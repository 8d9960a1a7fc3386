# Convergence of the simulation on the analysis: the MMC crossover (the frequency_response block, as
# scenarios/crossover_mmc.yaml) and the critical outer gain (the critical_gain block, as
# scenarios/critical_gain.yaml) at six physics steps under MuJoCo's Euler and RK4 integrators, with the
# observed order of convergence (log-log slope of the error against the step; expected 1 and 4).
# The reference is RK4 at 0.25 ms; the critical gain of each run is interpolated in its final bisection
# bracket (exp/exp_conv.h), so errors far below the bracket's 0.2 % are resolved.
#   mmcsim run scenarios/convergence.yaml        # ~4 min on one core
kind: convergence
model: ../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001       # replaced by each run's step
controller: mmc
initial: {height_m: 5}
convergence:
  steps_s: [0.00025, 0.0005, 0.001, 0.002, 0.005, 0.01]
  integrators: [euler, rk4]
  quantities: [crossover, critical_gain]
frequency_response:
  axis: pitch
  amplitude: 0.005
  w_rad_s: [1, 2, 4, 8]
  settle_s: 6
  periods: 3
  refine: 2
critical_gain:
  axis: pitch
  k_lo: 4
  k_hi: 16
  rel_tol: 0.002
  ref_deg: 0.2
  window_s: 30
