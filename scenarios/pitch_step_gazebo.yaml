# One 2 degree pitch step in free flight with the authors' released Gazebo simulator's set
# (models/morus_gazebo.xml: Kp_out 3, Ki_out 1, Kp_in 2.5, the PID servo on effort), for the side by side of
# `mmcsim analyze --gazebo` (block G1, exp/exp_presets.h) and the report.  2 degrees keep both sets
# linear: the first command Kp_in Kp_out 2 deg is 0.034 m (Table 1) and 0.26 m (Gazebo), inside the
# travel (0.25, 0.3 m), so the flown step compares with the linear analysis of the same set.
# The released gains are stable on the released PID servo, whose D acts on the error (G1: rate loop
# phase margin 42.1 deg, angle loop 61.2 deg; docs/MODEL.md 7.1); pitch_step_gazebo_t1gains.yaml flies
# the same vehicle with Table 1's gains.
kind: flight
model: ../models/morus_gazebo.xml
duration_s: 22
timestep_s: 0.001
controller: mmc
seed: 1
initial:
  height_m: 5
schedule:
  - {t_s: 2, pitch_deg: 2}
