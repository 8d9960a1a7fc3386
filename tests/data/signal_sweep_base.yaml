# base of signal_sweep.yaml (run_signal_test): 10 s hover with a small roll step
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 10
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
schedule:
  - {t_s: 0.1, roll_deg: 2}
