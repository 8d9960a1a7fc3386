# Position hold at (0, 0, 5 m) in a steady 5 m/s wind along x, with a 3 m/s 1-cosine gust across it
# (along y, 2 s long) at 20 s and light turbulence (Dryden, MIL-F-8785C light at 5 m: sigma_u,v
# 1.5 m/s, sigma_w 0.77 m/s, L_u,v 36.5 m, L_w 5 m), noisy sensors.  The wind is on from t = 0: the
# position loop's integrator takes the steady drag, tilting into the wind.  The target, the position
# within 1 m of the point throughout, is NOT met with the stable default gains: `mmcsim analyze` (P1)
# gives 4.73 m of displacement per 1 m/s^2 of held push (7.2 N kept within 1 m), and the 5 m/s wind
# pushes with 17.9 N (9.4 N the rotors' H-force, 8.5 N the body) and pitches with the H-force 0.156 m
# above the CoG (1.46 N m, which the P-P attitude loop holds with a 4.3 deg error).  Measured: peak
# 5.28 m, RMS 2.83 m (bench/RESULTS.md; docs/MODEL.md section 5, what the position loop holds).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 60
timestep_s: 0.001
controller: mmc
seed: 1
initial: {height_m: 5, x_m: 0, y_m: 0}
sensors:
  att_noise_rad: 0.0005          # 0.03 deg white noise on the attitude
  gyro_noise_rad_s: 0.005        # gyro white noise
  pos_noise_m: 0.02              # navigation solution: 2 cm, 2 cm/s white noise per axis
  vel_noise_m_s: 0.02
wind:
  velocity_m_s: [5, 0, 0]        # steady, world frame
  rotor_drag: 1.1e-3             # the rotors' H-force in the relative wind
  gusts:
    - {t_s: 20, amplitude_m_s: 3, duration_s: 2, direction: [0, 1, 0]}
  turbulence: {sigma_m_s: [1.5, 1.5, 0.77], length_m: [36.5, 36.5, 5], airspeed_m_s: 5}
