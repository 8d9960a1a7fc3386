# The authors' released Gazebo simulator's parameter set (models/morus_gazebo.xml: 30 kg base, rotors
# at 0.895 m, masses resting 0.5 m out with +-0.3 m travel, joint damping 10; its attitude, height and
# yaw gains) flown through the same roll and pitch steps as flight_steps.yaml (Table 1), for the
# report, with the released attitude gains (the model's numerics: Kp_out 3, Ki_out 1, Kp_in 2.5), stable
# on the released PID servo whose D acts on the error (`mmcsim analyze --gazebo`, block G1: rate-loop
# phase margin 41.6 deg, angle loop 61.1 deg): rise 0.32 s on the 5 deg steps (14 % overshoot), 0.42 s on
# the 10 deg ones, where the first command 2.5 * 3 * 10 deg = 1.3 m is far past the +-0.3 m travel and the
# masses reach their stops (22 %).  `--set Kp_in=0.7 --set Kp_out=1.4 --set Ki_out=0` flies Table 1's.
kind: flight
model: ../models/morus_gazebo.xml
duration_s: 68
timestep_s: 0.001
controller: mmc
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
