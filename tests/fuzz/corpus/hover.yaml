# 60 s hover at 5 m: altitude and attitude must hold (drift < 1 cm, < 0.1 deg).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 60
timestep_s: 0.001
controller: mmc
seed: 1
initial:
  height_m: 5
