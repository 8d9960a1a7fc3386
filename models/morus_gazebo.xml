<!-- MORUS as the authors' released Gazebo/ROS simulator describes it (larics/morus_uav_gazebo, 2018 state;
     docs/MODEL.md section 10): the same vehicle files as mmc_quad.xml (vehicle_defs.xml, vehicle_body.xml)
     with that simulator's parameter set in place of Table 1, in free flight.

     What the Gazebo model states, and how it becomes our parameters (our body frame: origin at the CoG
     of the rigid body without the masses; that rigid body is the base link and the four rotor links,
     which are fixed to it here):
       base link 30 kg, inertia diag(5.5, 5.5, 6.5) kg m^2 about its own origin
       rotor links 4 x 0.2 kg at 0.895 m from the centre, 0.15 m above the base origin
         -> rigid body 30.8 kg, its CoG 0.12 / 30.8 = 0.0038961 m above the base origin
         -> L = 0.895, z_r = 0.15 - 0.0038961 = 0.1461039 m
       moving masses 1 kg cubes of 0.08 m, resting 0.5 m from the centre, 0.05 m above the base origin,
         travel +-0.3 m, joint damping 10 N s/m
         -> m = 1, M = 34.8, l_m = 0.5, z_m = 0.05 - 0.0038961 = 0.0461039 m, dl = 0.3, c_d = 10
       overall inertia about the system CoG with the masses at rest (what I_xx, I_yy, I_zz mean here),
         by the parallel-axis theorem over the base, the rotor links (points) and the masses (cubes):
         I_xx = I_yy = 6.3497341, I_zz = 8.1450867 kg m^2; nu = 5.8379425 / 6.3497341 = 0.9194 (the rigid
         body's own pitch inertia over the overall one)
       thrust constant 4.56874e-4, moment constant 0.025, time constant 0.2 s (up and down), max 838 rad/s
         -> b_f, b_m, T_r, omega_max; omega_0 = sqrt(M g / (4 b_f)) = 432.2111 rad/s (hover)
       controller at 100 Hz: angle PID Kp 3, Ki 1 -> rate Kp 2.5 -> mass position (+-0.3 m)
         -> T_s 0.01, Kp_out 3, Ki_out 1, Kp_in 2.5, T_f 0; height z PID 0.5 -> vz PID 20/0.1/10;
         yaw angle Kp 1 -> rate Kp 75
     mass joints: effort limit 10000 N, velocity 20 m/s (gazebo_ros_control saturates the effort there)
         -> servo_torque_max 450 N m, servo_speed_max 444.444 rad/s at r 0.045 (10000 N, 20 m/s): the
         PID's D on the error kicks Kd (x_ref,k - x_ref,k-1) / h after each 100 Hz reference change (2 kN
         for a 0.26 m change at h 1 ms), which a stepper's 88.9 N would clip
     Not from Gazebo (ours, as in vehicle_params.xml): the horizontal position loop's gains, the hybrid and classic-rotor gains, the engine extras (off). tests/sim/
     sim_check_model_test.c derives the overall mass properties again from the Gazebo numbers above and
     checks them against what check-model measures on this model. -->
<mujoco model="morus_gazebo">
  <compiler angle="radian" inertiafromgeom="auto" autolimits="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size nconmax="100" njmax="300" nuserdata="12"/>  <!-- userdata: the PID servo's integrals, D kicks, previous references -->

  <!-- the Gazebo set: every canonical parameter (in place of vehicle_params.xml) -->
  <custom>
    <numeric name="I_xx" data="6.34973413793"/>
    <numeric name="I_yy" data="6.34973413793"/>
    <numeric name="I_zz" data="8.14508666667"/>
    <numeric name="m" data="1.0"/>
    <numeric name="M" data="34.8"/>
    <numeric name="b_f" data="4.56874e-4"/>
    <numeric name="b_m" data="0.025"/>
    <numeric name="omega_0" data="432.211092"/>
    <numeric name="omega_max" data="838"/>
    <numeric name="L" data="0.895"/>
    <numeric name="z_r" data="0.146103896104"/>
    <numeric name="nu" data="0.9194"/>
    <numeric name="omega_mm" data="17"/>
    <numeric name="zeta_mm" data="0.85"/>
    <numeric name="T_r" data="0.2"/>
    <numeric name="dl" data="0.3"/>
    <numeric name="l_m" data="0.5"/>
    <numeric name="z_m" data="0.0461038961039"/>
    <numeric name="r" data="0.045"/>
    <numeric name="servo_torque_max" data="450"/>
    <numeric name="servo_speed_max" data="444.444444444"/>
    <numeric name="c_d" data="10"/>
    <numeric name="servo_law" data="1"/>
    <numeric name="servo_Kp" data="80"/>
    <numeric name="servo_Ki" data="100"/>
    <numeric name="servo_Kd" data="8"/>
    <numeric name="servo_i_max" data="100"/>
    <numeric name="g" data="9.81"/>
    <numeric name="T_r_down" data="0"/>
    <numeric name="T_r_exp" data="0"/>
    <numeric name="T_dead" data="0"/>
    <numeric name="omega_ripple_std" data="0"/>
    <numeric name="omega_ripple_bw" data="18"/>
    <numeric name="omega_quant" data="0"/>
    <numeric name="T_s" data="0.01"/>
    <numeric name="Kp_in" data="2.5"/>
    <numeric name="Kp_out" data="3"/>
    <numeric name="Kp_in_rotor" data="20"/>
    <numeric name="Kp_out_rotor" data="0.8"/>
    <numeric name="omega_h" data="0.2"/>
    <numeric name="Kp_z" data="0.5"/>
    <numeric name="Ki_z" data="0.01"/>
    <numeric name="Kd_z" data="0.75"/>
    <numeric name="vz_max" data="5"/>
    <numeric name="domega_z_max" data="350"/>
    <numeric name="Kp_vz" data="20"/>
    <numeric name="Ki_vz" data="0.1"/>
    <numeric name="Kd_vz" data="10"/>
    <numeric name="Kp_yaw" data="1"/>
    <numeric name="Kd_yaw" data="0.1"/>
    <numeric name="Kp_yaw_rate" data="75"/>
    <numeric name="Kp_xy" data="0.2"/>
    <numeric name="Kp_vxy" data="0.7"/>
    <numeric name="Ki_vxy" data="0.05"/>
    <numeric name="v_xy_max" data="2.0"/>
    <numeric name="tilt_max" data="0.2618"/>
  </custom>

  <include file="vehicle_defs.xml"/>

  <!-- free flight, the Gazebo attitude controller's angle integral, no rate filter, no gimbal -->
  <custom>
    <numeric name="Ki_out" data="1"/>
    <numeric name="T_f" data="0"/>
    <numeric name="x_b" data="0"/>
    <numeric name="y_b" data="0"/>
    <numeric name="z_b" data="0"/>
    <numeric name="gimbal_damping" data="0"/>
    <numeric name="gimbal_friction" data="0"/>
    <numeric name="thrust_scale" data="1"/>
  </custom>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <map znear="0.01" zfar="200"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.72 0.90" rgb2="0.95 0.97 1.0"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.24 0.30 0.24" rgb2="0.42 0.48 0.42"
             mark="edge" markrgb="0.6 0.65 0.6" width="512" height="512"/>
    <material name="ground" texture="grid" texrepeat="500 500" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 20" dir="-0.3 -0.2 -1" diffuse="0.8 0.8 0.8"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <!-- 2 km of ground (2 m squares): an uncontrolled horizontal drift of a few hundred metres in a long
         step sequence stays above the grid in the frames -->
    <geom name="ground" type="plane" size="1000 1000 0.1" material="ground" contype="1" conaffinity="1"/>
    <camera name="overview" pos="-6 -6 5" xyaxes="0.7071 -0.7071 0 0.4 0.4 0.825"/>
    <body name="vehicle" pos="0 0 2">
      <freejoint name="vehicle"/>
      <include file="vehicle_body.xml"/>
      <camera name="follow" mode="trackcom" pos="-2.3 -2.3 1.3" xyaxes="0.7071 -0.7071 0 0.25 0.25 0.935"/>
    </body>
  </worldbody>
</mujoco>
