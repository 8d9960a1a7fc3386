# kind linearize: mjd_transitionFD about hover at 5 m (tests/exp/exp_lin_test.c)
kind: linearize
model: ../../models/mmc_quad.xml
duration_s: 1
timestep_s: 0.001
controller: mmc
initial: {height_m: 5}
