# Base of the payload studies (sweep_payload_grid.yaml, sweep_payload_mc.yaml): hover at 5 m, then a
# 10 deg pitch step at t = 1 s with the paper's cascade (Kp_in 0.7, Kp_out 1.4), held 8 s: the
# nominal response settles (2 % band) in ~3.1 s (sim/README.md), so the window holds the rise,
# the overshoot and the settling of every case of the study.
kind: flight
model: ../models/mmc_quad.xml
duration_s: 9
timestep_s: 0.001
controller: mmc
# I_zz 10 (12 in the model): the studies take I_yy down to 4 kg m^2, and a real body has
# I_zz <= I_xx + I_yy = 10.8 (mmcsim refuses less); I_zz plays no part in a pitch step.
params:
  Kp_in: 0.7
  Kp_out: 1.4
  I_zz: 10
initial:
  height_m: 5
schedule:
  - {t_s: 1, pitch_deg: 10}
