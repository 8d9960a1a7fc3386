# One 1 degree pitch step in free flight with the authors' released Gazebo simulator's set
# (models/morus_gazebo.xml: Kp_out 3, Ki_out 1, Kp_in 2.5, the PID servo on effort), for the side by side of
# `mmcsim analyze --gazebo` (block G1, exp/exp_presets.h) and the report.  1 degree keeps every set
# linear: the released set's mass reference peaks at 0.171 m, inside its +-0.3 m clamp (Table 1:
# 0.017 m of 0.25 m), so the flown step compares with the linear analysis of the same set.  At 2 deg
# the released set's reference reaches the clamp (0.3 m): overshoot 15.6 % flown against 17.4 % at
# 1, 0.5 and 0.2 deg, which scale exactly.
# The released gains are stable on the released PID servo, whose D acts on the error (G1: rate loop
# phase margin 41.6 deg, angle loop 61.1 deg; docs/MODEL.md 7.1); pitch_step_gazebo_t1gains.yaml flies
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
  - {t_s: 2, pitch_deg: 1}
