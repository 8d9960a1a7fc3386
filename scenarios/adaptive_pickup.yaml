# A rate loop designed for gain margin 2 on the nominal plant (Kp_in 2.0: the free-flight critical
# gain is 4.03) picks up a 10 kg payload hanging 0.6 m below the CoG at 5 s: z_m grows from 0.05 to
# 0.20 m and I_yy by 2.8 kg m^2, the rate loop's critical gain falls below 2.0.  Flown with controller
# adaptive (an RLS estimate of I and z_m from the rate and the masses' positions, Kp_in scheduled to
# keep the gain margin) and, by the compare: block, again with the fixed gains (mmc).  Pitch steps of
# 3 deg after the pickup; noisy sensors.  The summary's phases give the carrying plant's analysis; the
# adaptive block its estimates, the gain and the margin it keeps (docs/MODEL.md section 5).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 50
timestep_s: 0.001
controller: adaptive
compare: {controller: mmc}
seed: 1
params: {Kp_in: 2.3}
initial: {height_m: 5}
sensors:
  att_noise_rad: 0.0005
  gyro_noise_rad_s: 0.005
payload:
  mass_kg: 10
  cog_m: [0, 0, -0.6]
  inertia_kgm2: [0.05, 0.05, 0.05]
  pickup_s: 5
schedule:
  - {t_s: 20, roll_deg: 3}
  - {t_s: 25, roll_deg: 0, pitch_deg: 3}
  - {t_s: 38, pitch_deg: 0}
