# Test fixture: a short roll step (fast), for the CLI, JSON and divergence tests.
name: short_step
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 5
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
schedule:
  - {t_s: 1, roll_deg: 5}
