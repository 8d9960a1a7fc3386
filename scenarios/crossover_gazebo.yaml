# Frequency response of the pitch plant of the authors' released Gazebo simulator's set
# (models/morus_gazebo.xml: the PID servo on effort, joint damping 10, 34.8 kg) on the nonlinear
# simulation, as crossover_mmc.yaml does for Table 1: in hover a cascade keeps the vehicle in place (Table
# 1's gains, the slower loop; the plant G does not depend on them), a 5 mm sinusoid on the mass reference excites it, G = omega_y / u by DFT.  The analytical column is the set's free-flight plant with the PID servo
# (analysis/ana_loops.h: G = S_pid (2 m g - 2 m (1 - 4 mu) z_m s^2) / (I_yy s), docs/MODEL.md 7.1),
# which tests/exp/exp_presets_test.c checks the simulated crossover against.
kind: frequency_response
model: ../models/morus_gazebo.xml
duration_s: 60          # not used: each run lasts settle_s + periods whole periods
timestep_s: 0.001
# RK4, as crossover_mmc.yaml (the servo's integral is held through each physics step, as Gazebo's
# controller does at its physics rate)
integrator: rk4
controller: mmc
params: {Kp_in: 0.7, Kp_out: 1.4, Ki_out: 0}
initial: {height_m: 5}
frequency_response:
  axis: pitch
  amplitude: 0.005      # m: |u| <= ~1 cm, far below dl = 0.3 m (linear regime)
  w_rad_s: [1, 2, 4, 8]
  settle_s: 6
  periods: 3
  refine: 2
