kind: convergence
model: ../../../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
controller: mmc
convergence: {steps_s: [0.001, 0.002], integrators: [euler, leapfrog]}
