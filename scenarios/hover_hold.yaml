# 60 s of position hold at (0, 0, 5 m) with noisy, biased sensors: the horizontal position loop
# (x_m, y_m) removes the drift an attitude bias gives (0.002 rad of roll bias, 39 m in 60 s without it).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 60
timestep_s: 0.001
controller: mmc
seed: 1
initial: {height_m: 5, x_m: 0, y_m: 0}
sensors:
  att_noise_rad: 0.0005          # 0.03 deg white noise on the attitude
  att_bias_rad: [0.002, -0.001, 0]
  gyro_noise_rad_s: 0.005        # gyro white noise
  gyro_bias_rad_s: [0.002, -0.002, 0]
  pos_noise_m: 0.02              # navigation solution: 2 cm white noise per axis (RTK GNSS class)
  vel_noise_m_s: 0.02            # and 2 cm/s on the velocity
