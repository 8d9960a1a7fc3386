# The authors' released Gazebo simulator's parameter set (models/morus_gazebo.xml: 30 kg base, rotors
# at 0.895 m, masses resting 0.5 m out with +-0.3 m travel, joint damping 10; its attitude, height and
# yaw gains) flown through the same roll and pitch steps as flight_steps.yaml (Table 1), for the
# side-by-side of `mmcsim analyze` (block G1) and the report.  Its gains are the model's numerics, so
# this file sets none.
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
