# Critical outer gain by bisection on the authors' released Gazebo simulator's set (models/morus_gazebo.xml:
# the PID servo on effort with its D on the error, Kp_in 2.5) without the angle integral (Ki_out 0), as
# critical_gain.yaml does for Table 1: fixed-gain runs of 30 s with a 0.2 deg pitch reference step, each
# classified stable or unstable from the angle's envelope, bisected to 0.2 %.  The analytical column is
# ana_loops' critical Kp_out of the same sampled loops (docs/MODEL.md 7.1): 6.7006, simulated 6.7012,
# tested by tests/exp/exp_presets_test.c.  With the released Ki_out 1 (--set Ki_out=1) the bisection
# gives 6.291 against G1's 6.607 (-4.8 %), its trials' envelope ratios not monotonic in the gain: an open
# point (the slow integral mode in the 30 s classification, or the integral's discretisation).  u ~ Kp_in Kp_out 0.2 deg = 2.5 * 6.6 * 0.0035 = 0.058 m,
# inside the +-0.3 m travel: an unstable run grows for its 30 s without reaching the stops.
kind: critical_gain
model: ../models/morus_gazebo.xml
duration_s: 30
timestep_s: 0.001
integrator: rk4
controller: mmc
params: {Ki_out: 0}
initial: {height_m: 5}
critical_gain:
  axis: pitch
  k_lo: 4
  k_hi: 10
  rel_tol: 0.002
  ref_deg: 0.2
  window_s: 30
