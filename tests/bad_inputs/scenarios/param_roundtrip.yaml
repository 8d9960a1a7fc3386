kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 0.5
initial: {height_m: 5}
params:
  b_m: 4.9e-324
  Kp_in: 1000.0000000001
