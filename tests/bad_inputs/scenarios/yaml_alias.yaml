kind: flight
model: ../../../models/mmc_quad.xml
duration_s: &d 0.5
timestep_s: *d
controller: mmc
