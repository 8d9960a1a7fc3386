kind: flight
model: ../../../models/mmc_quad.xml
duration_s: 0.5
timestep_s: 0.001
integrator: verlet
controller: mmc
