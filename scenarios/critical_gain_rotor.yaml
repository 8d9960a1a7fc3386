# Critical outer gain of the classic rotor-speed attitude cascade (controller rotor: Kp_in_rotor 20
# held, Kp_out_rotor bisected), as scenarios/critical_gain.yaml does for the masses: fixed-gain runs
# of 30 s with a 0.2 deg pitch step, each classified stable or unstable from the angle's envelope,
# bisected to 1 %.  The analytical column is the sampled cascade on the near-hover rotor plant
# 4 b_f w_h L / (I_yy s (T_r s + 1)) with the dead time T_dead (analysis/ana_engine.h).
# The step keeps the differential small (Kp_in_rotor 30 0.2 deg = 2.1 rad/s << 100 rad/s, the
# classic attitude bound).  The bracket [1, 30] holds the critical gains of T_r = 0.05 .. 0.5 s
# (analysis: 18.0 .. 1.96) and the mass loop's (8.8) for scenarios/sweep_engine_lag.yaml.
kind: critical_gain
model: ../models/mmc_quad.xml
duration_s: 30
timestep_s: 0.001
controller: rotor
initial: {height_m: 5}
critical_gain:
  axis: pitch
  k_lo: 1
  k_hi: 30
  rel_tol: 0.01
  ref_deg: 0.2
  window_s: 30
