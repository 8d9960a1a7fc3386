# Test fixture: gains far above the critical outer gain (~8, MODEL.md A10) so the attitude loop
# goes unstable and the run must stop at |roll| > 80 deg, keeping its log.
name: diverge
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
controller: mmc
params: {Kp_in: 3, Kp_out: 40}
initial: {height_m: 5}
schedule:
  - {t_s: 1, roll_deg: 5}
