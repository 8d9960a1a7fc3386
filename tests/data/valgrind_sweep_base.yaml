# base of valgrind_sweep.yaml: 0.5 s with a roll step
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 0.5
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
schedule:
  - {t_s: 0.1, roll_deg: 2}
