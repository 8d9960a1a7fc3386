# The cheap convergence run of the tests: the crossover only, two grid frequencies around it (2, 4 rad/s
# bracket 3.1) and two secant runs, at four steps under Euler and RK4 (RK4 at 1 ms the reference).
kind: convergence
model: ../../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
convergence:
  steps_s: [0.001, 0.002, 0.005, 0.01]
  integrators: [euler, rk4]
  quantities: [crossover]
frequency_response:
  axis: pitch
  amplitude: 0.005
  w_rad_s: [2, 4]
  settle_s: 6
  periods: 3
  refine: 2
