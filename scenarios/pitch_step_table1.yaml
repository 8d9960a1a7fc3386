# One 1 degree pitch step in free flight with Table 1 (models/mmc_quad.xml: Kp_in 0.7, Kp_out 1.4,
# the PT2S servo), for the side by side of
# `mmcsim analyze --gazebo` (block G1, exp/exp_presets.h) and the report.  1 degree keeps every set
# linear: the released set's mass reference peaks at 0.171 m, inside its +-0.3 m clamp (Table 1:
# 0.017 m of 0.25 m), so the flown step compares with the linear analysis of the same set.  At 2 deg
# the released set's reference reaches the clamp (0.3 m): overshoot 15.6 % flown against 17.4 % at
# 1, 0.5 and 0.2 deg, which scale exactly.
kind: flight
model: ../models/mmc_quad.xml
duration_s: 22
timestep_s: 0.001
controller: mmc
seed: 1
initial:
  height_m: 5
schedule:
  - {t_s: 2, pitch_deg: 1}
