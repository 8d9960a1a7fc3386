# Test fixture (determinism and threads): 6 s, a roll and a pitch step, both axes and the
# masses move; seed fixed.
name: determinism
kind: flight
model: ../../../models/mmc_quad.xml
duration_s: 6
timestep_s: 0.001
controller: mmc
seed: 7
initial: {height_m: 5}
schedule:
  - {t_s: 0.5, roll_deg: 5}
  - {t_s: 3, pitch_deg: -4, height_m: 5.5}
