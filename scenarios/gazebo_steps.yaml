# The authors' released Gazebo simulator's parameter set (models/morus_gazebo.xml: 30 kg base, rotors
# at 0.895 m, masses resting 0.5 m out with +-0.3 m travel, joint damping 10; its attitude, height and
# yaw gains) flown through the same roll and pitch steps as flight_steps.yaml (Table 1), for the
# report.  The released attitude gains (the model's numerics: Kp_out 3, Ki_out 1, Kp_in 2.5) are
# unstable on the released PID servo (`mmcsim analyze --gazebo`, block G1: rate-loop phase margin 7.4 deg,
# the angle loop unstable; flown, the masses swing between their stops), so this file flies the Gazebo
# vehicle, servo, height and yaw loops with Table 1's attitude gains; `--set Kp_in=2.5 --set Kp_out=3
# --set Ki_out=1` flies the released ones.
kind: flight
model: ../models/morus_gazebo.xml
duration_s: 68
timestep_s: 0.001
controller: mmc
params: {Kp_in: 0.7, Kp_out: 1.4, Ki_out: 0}   # Table 1's attitude cascade (see above)
seed: 1
initial:
  height_m: 5
schedule:
  - {t_s: 2,  roll_deg: 5}
  - {t_s: 8,  roll_deg: -5}
  - {t_s: 14, roll_deg: 0}
  - {t_s: 20, pitch_deg: 10}
  - {t_s: 26, pitch_deg: 0}
  - {t_s: 32, pitch_deg: -10}
  - {t_s: 38, pitch_deg: 0}
  - {t_s: 44, roll_deg: 10}
  - {t_s: 50, pitch_deg: -5}
  - {t_s: 56, roll_deg: 0}
  - {t_s: 62, pitch_deg: 0}
