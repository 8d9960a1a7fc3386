# Critical outer gain by bisection (A10, the accurate version): fixed-gain runs of 30 s with a
# 0.2 deg pitch reference step, each classified stable or unstable from the envelope of the angle
# (peak-to-peak over the last third against the middle third), bisected to 0.2 % of the gain.
# RK4 at 1 ms: within 0.2 % of the free-flight plant's exact sampled value (Table 1 +0.08 %,
# z_m = -0.1 -0.02 %, I_yy = 4 +0.17 %, m = 2 +0.12 %); MuJoCo's Euler step at 1 ms gave +0.61,
# +0.38, +0.60, +0.71 % (first order in the step: +1.0 % at 2 ms, +2.6 % at 5 ms).
# The step is small so that an unstable run grows for 30 s without reaching the mass stops
# (u ~ Kp_in Kp_out 0.2 deg = 0.7 * 8 * 0.0035 = 0.02 m << dl = 0.25 m): growth stays growth.
# Bracket [4, 16] holds the exact sampled-data value (8.6 at Table 1) for the parameter sets tested.
kind: critical_gain
model: ../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
integrator: rk4
controller: mmc
initial: {height_m: 5}
critical_gain:
  axis: pitch
  k_lo: 4
  k_hi: 16
  rel_tol: 0.002
  ref_deg: 0.2
  window_s: 30
