kind: convergence
model: ../../../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
controller: mmc
convergence: {steps_s: [0.001, 0.003], integrators: [euler], quantities: [crossover]}
frequency_response: {w_rad_s: [2, 4]}
