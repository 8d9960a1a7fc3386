# Frequency response of the pitch plant (38) on the nonlinear simulation, moving-mass control.
# In hover at 5 m the nominal cascade keeps the vehicle in place; a sinusoid of 5 mm on the mass
# reference u excites it, and G = omega_y / u is taken by DFT over whole periods.
# Four grid frequencies an octave apart bracket the crossover of (38) (2.7 rad/s at Table 1,
# 2.1-3.5 rad/s for z_m = -0.1 or I_yy = 4); two secant runs at the interpolated |G| = 1
# then put the last measurement within ~1 % of the crossover.  Settling: the cascade's slowest
# closed-loop mode (outer loop, ~1 rad/s) has decayed by e^-6 after 6 s.
kind: frequency_response
model: ../models/mmc_quad.xml
duration_s: 60          # not used: each run lasts settle_s + periods whole periods
timestep_s: 0.001
# RK4: MuJoCo's Euler step is first order (its semi-implicit position update and the explicit servo
# damping put the crossover 0.10-0.30 % low at 1 ms); RK4 is within 0.14 % of the free-flight plant
# at Table 1, z_m = -0.1, I_yy = 4 and m = 2, and the same to 1e-5 up to timestep_s = T_s
integrator: rk4
controller: mmc
initial: {height_m: 5}
frequency_response:
  axis: pitch
  amplitude: 0.005      # m: |u| <= ~1 cm, far below dl = 0.25 m (linear regime)
  w_rad_s: [1, 2, 4, 8]
  settle_s: 6
  periods: 3
  refine: 2
