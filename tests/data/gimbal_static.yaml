# tests/exp/exp_gimbal_test.c: one pitch step of 5 deg and one roll step on the ideal testbed,
# no sensors (the truth is measured); each test sets friction, offsets and Ki_out with --set.
kind: gimbal_steps
model: ../../models/mmc_gimbal.xml
duration_s: 80
timestep_s: 0.001
controller: mmc
seed: 1
schedule:
  - {t_s: 1, pitch_deg: 5}
  - {t_s: 41, roll_deg: 5}
