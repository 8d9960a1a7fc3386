# Critical outer gain by bisection on the authors' released Gazebo simulator's set (models/morus_gazebo.xml:
# the PID servo on effort with its D on the error, Kp_in 2.5) without the angle integral (Ki_out 0), as
# critical_gain.yaml does for Table 1: fixed-gain runs of 30 s with a 0.2 deg pitch reference step, each
# classified stable or unstable from the angle's envelope, bisected to 0.2 %.  The analytical column is
# ana_loops' critical Kp_out of the same sampled loops (docs/MODEL.md 7.1): 6.3711, simulated 6.3731,
# tested by tests/exp/exp_presets_test.c.  With the released Ki_out 1 (--set Ki_out=1) the bisection
# gives 6.2910 against G1's 6.2838 (+0.11 %).  Above the critical gain a trial grows until the masses'
# reference meets its +-0.3 m clamp and then swings at about 3 deg: unstable (exp/exp_gain.h).  The
# first command Kp_in Kp_out 0.2 deg = 2.5 * 6.4 * 0.0035 = 0.056 m is well inside the travel.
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
