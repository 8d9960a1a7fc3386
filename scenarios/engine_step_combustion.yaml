# scenarios/engine_step_lag.yaml's combustion engine (T_r = 0.2 s up, T_r_down 0.4 s down, T_r_exp 1,
# dead time 0.05 s) with the speed ripple and quantisation of the authors' released simulator
# (7.4 rad/s std at 18 Hz, seeded, independent per rotor; 1.78 rad/s steps; docs/MODEL.md section 2):
# the ripple is a torque disturbance that both attitude paths must reject.  Flown with the masses (mmc)
# and, by the compare: block, with the classic rotor-speed cascade (rotor, its log in OUT/compare/log.csv).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 14
timestep_s: 0.001
controller: mmc
compare: {controller: rotor}
seed: 1
params: {T_r_down: 0.4, T_r_exp: 1, T_dead: 0.05, omega_ripple_std: 7.4, omega_ripple_bw: 18, omega_quant: 1.78}
initial: {height_m: 5}
schedule:
  - {t_s: 2, pitch_deg: 10}
  - {t_s: 8, pitch_deg: 0}
