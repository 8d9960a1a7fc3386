# scenarios/engine_step.yaml's steps with the combustion engine's lags alone (docs/MODEL.md section 2,
# engine dynamics): speeding up with T_r = 0.2 s, slowing down twice as slow (T_r_down 0.4 s: only the
# propeller's drag brakes it), the lag inversely proportional to the speed (T_r_exp 1, the aerodynamic
# load's law) and a dead time of 0.05 s (throttle and intake); no ripple, no quantisation
# (scenarios/engine_step_combustion.yaml adds them).  Flown with the masses (mmc) and, by the compare:
# block, with the classic rotor-speed cascade (rotor, its log in OUT/compare/log.csv).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 14
timestep_s: 0.001
controller: mmc
compare: {controller: rotor}
seed: 1
params: {T_r_down: 0.4, T_r_exp: 1, T_dead: 0.05}
initial: {height_m: 5}
schedule:
  - {t_s: 2, pitch_deg: 10}
  - {t_s: 8, pitch_deg: 0}
