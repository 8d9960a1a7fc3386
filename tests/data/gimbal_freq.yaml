# tests/exp/exp_gimbal_freq_test.c: the frequency_response kind on the testbed (pitch), the
# same excitation as scenarios/crossover_mmc.yaml; the test runs it on models/mmc_quad.xml too.
kind: frequency_response
model: ../../models/mmc_gimbal.xml
duration_s: 60
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
frequency_response:
  axis: pitch
  amplitude: 0.005
  w_rad_s: [1, 2, 4, 8]
  settle_s: 6
  periods: 3
  refine: 0
