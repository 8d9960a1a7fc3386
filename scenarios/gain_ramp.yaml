# The paper's Fig. 17 experiment (A10): the pitch angle loop's Kp_out starts at 1.4 and rises by 1
# every 10 s, hover at 5 m; each level starts with a 1 deg pitch reference step (alternating sign)
# that excites the loop.  A level oscillates "sustainedly" when its oscillation does not halve
# within 5 s (exp_gain.c); the run goes on to Kp_out = 10.4, where the masses hit their stops
# (Fig. 18).  gain_ramp.csv: t, Kp_out, pitch, reference, mass positions x1, x3.
kind: gain_ramp
model: ../models/mmc_quad.xml
duration_s: 100
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
gain_ramp:
  axis: pitch
  k_start: 1.4
  k_step: 1
  period_s: 10
  ref_deg: 1
