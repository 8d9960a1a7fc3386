kind: flight
model: ../../../models/mmc_quad.xml
timestep_s: 0.001
controller: mmc
duration_s: 5
initial: {height_m: 5, x_m: 0, y_m: 0}
schedule:
  - {t_s: 1, x_m: 2}
  - {t_s: 2, roll_deg: 5}
