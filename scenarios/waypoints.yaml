# Take-off from the ground, a square of 10 m sides at 5 m height, back to the start, landing.
# The vehicle stands on its gear at the start (origin 0.535 m above the ground: the feet, 0.035 m
# spheres, 0.5 m below the origin); the position loop (Kp_xy, Kp_vxy, Ki_vxy) flies the waypoints.
kind: flight
model: ../models/mmc_quad.xml
duration_s: 120
timestep_s: 0.001
controller: mmc
seed: 1
initial: {height_m: 0.535, x_m: 0, y_m: 0}
waypoints:
  - {x_m: 0,  y_m: 0,  height_m: 5, radius_m: 0.1, hold_s: 3}    # take-off: climb at 1 m/s
  - {x_m: 10, y_m: 0,  height_m: 5, speed_m_s: 1.5, radius_m: 0.1, hold_s: 2}
  - {x_m: 10, y_m: 10, height_m: 5, speed_m_s: 1.5, radius_m: 0.1, hold_s: 2}
  - {x_m: 0,  y_m: 10, height_m: 5, speed_m_s: 1.5, radius_m: 0.1, hold_s: 2}
  - {x_m: 0,  y_m: 0,  height_m: 5, speed_m_s: 1.5, radius_m: 0.1, hold_s: 5}
  - {x_m: 0,  y_m: 0,  height_m: 0.535, land: true, speed_m_s: 0.5}   # touchdown below 1 m/s
