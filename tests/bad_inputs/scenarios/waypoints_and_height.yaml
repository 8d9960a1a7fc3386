kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 5
initial: {height_m: 5}
waypoints:
  - {x_m: 1, y_m: 0, height_m: 5}
schedule:
  - {t_s: 1, height_m: 6}
