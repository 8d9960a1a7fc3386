kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 5
initial: {height_m: 5}
waypoints:
  - {x_m: 0, y_m: 0, height_m: 0.535, land: yes please}
