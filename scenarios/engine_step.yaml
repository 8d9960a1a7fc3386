# A 10 deg pitch step and back in a hover at 5 m with the paper's engine (the first-order lag T_r = 0.2 s
# (17)), flown with the masses (controller mmc) and, by the compare: block, with the classic rotor-speed
# cascade (controller rotor, its log in OUT/compare/log.csv).  scenarios/engine_step_lag.yaml and
# engine_step_combustion.yaml fly the same steps with a combustion engine's lags, then with its ripple
# too; the report's section "Engine dynamics" draws the six runs and tabulates their step metrics.
kind: flight
model: ../models/mmc_quad.xml
duration_s: 14
timestep_s: 0.001
controller: mmc
compare: {controller: rotor}
seed: 1
initial: {height_m: 5}
schedule:
  - {t_s: 2, pitch_deg: 10}
  - {t_s: 8, pitch_deg: 0}
