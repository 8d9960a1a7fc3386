# Test fixture (the viewer's mouse): hover holding its point (0, 0, 5 m) with the position loop on, no
# noise, no schedule: a pull with the mouse is the only disturbance.
name: hover_position
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 14
timestep_s: 0.001
controller: mmc
initial: {height_m: 5, x_m: 0, y_m: 0}
