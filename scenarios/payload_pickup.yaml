# A 5 kg payload 0.1 m below the vehicle's CoG, picked up at 10 s in a hover at 5 m and released at
# 40 s, holding its position, noisy sensors.  The summary gives the plant of each phase (39 kg, CoG 6.9 mm below the origin,
# I_yy 6.5636, z_m 0.0634 m while carrying) and its linear analysis: the pitch rate loop tolerates
# Kp_in < 3.50 instead of 4.03, the fixed Table 1 gains hold both.  The height loop's hover feed-forward
# is the nominal M's, so the vehicle sags at the pickup until the climb-rate integrator carries the
# new weight, and rises at the release (docs/MODEL.md 2.2, bench/RESULTS.md).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 60
timestep_s: 0.001
controller: mmc
seed: 1
initial: {height_m: 5, x_m: 0, y_m: 0}   # position hold
sensors:
  att_noise_rad: 0.0005          # 0.03 deg white noise on the attitude
  gyro_noise_rad_s: 0.005        # gyro white noise
payload:
  mass_kg: 5
  cog_m: [0, 0, -0.1]            # 0.1 m below the vehicle's CoG
  inertia_kgm2: [0.02, 0.02, 0.02]   # a 5 kg block of about 0.15 m: m a^2 / 6
  pickup_s: 10
  release_s: 40
