kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 1000000.0000001
initial: {height_m: 5}
