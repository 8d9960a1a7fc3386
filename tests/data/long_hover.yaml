# Test fixture (interruption): a long hover (about 3 s of wall time), stopped by a signal early.
name: long_hover
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 600
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
schedule:
  - {t_s: 0.2, roll_deg: 2}
