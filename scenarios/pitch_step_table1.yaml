# One 2 degree pitch step in free flight with Table 1 (models/mmc_quad.xml: Kp_in 0.7, Kp_out 1.4,
# the PT2S servo), for the side by side of
# `mmcsim analyze --gazebo` (block G1, exp/exp_presets.h) and the report.  2 degrees keep both sets
# linear: the first command Kp_in Kp_out 2 deg is 0.034 m (Table 1) and 0.26 m (Gazebo), inside the
# travel (0.25, 0.3 m), so the flown step compares with the linear analysis of the same set.
kind: flight
model: ../models/mmc_quad.xml
duration_s: 22
timestep_s: 0.001
controller: mmc
seed: 1
initial:
  height_m: 5
schedule:
  - {t_s: 2, pitch_deg: 2}
