kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 0.5
initial: {height_m: 0.3}
