# Test fixture (the viewer's outputs): a short flight with the adaptive controller and a compare:
# run with the fixed gains (mmc): what `mmcsim run --out DIR` writes for it, the adaptive table and
# DIR/compare/log.csv, `mmcsim view --out DIR` writes too (tests/view/view_window_test.c).
name: adaptive_compare
kind: flight
model: ../../models/mmc_quad.xml
duration_s: 3
timestep_s: 0.001
controller: adaptive
compare: {controller: mmc}
initial: {height_m: 5}
schedule:
  - {t_s: 0.5, pitch_deg: 3}
