# Test fixture (determinism and threads): 6 s, a roll and a pitch step, both axes and the
# masses move; seeded sensor noise, so that the seed matters (determinism_seed8.yaml: the same but the seed).
name: determinism_seed8
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 6
timestep_s: 0.001
controller: mmc
seed: 8
initial: {height_m: 5}
sensors:
  att_noise_rad: 0.0005
  gyro_noise_rad_s: 0.005
schedule:
  - {t_s: 0.5, roll_deg: 5}
  - {t_s: 3, pitch_deg: -4, height_m: 5.5}
