# Test fixture (threads): 4 s on the gimbal testbed with seeded sensor noise, a roll step.
name: threads_gimbal
kind: gimbal_steps
model: ../../models/mmc_gimbal.xml
duration_s: 4
timestep_s: 0.001
controller: mmc
seed: 3
params:
  Ki_out: 1.0
  T_f: 0.02
sensors:
  att_noise_rad: 0.0005
  gyro_noise_rad_s: 0.005
schedule:
  - {t_s: 0.5, roll_deg: 5}
