<!-- The MMC vehicle's parameters, Table 1 and ours: every canonical physical parameter and controller
     gain as a custom numeric, included at the top level of <mujoco> by mmc_quad.xml and mmc_gimbal.xml
     (morus_gazebo.xml holds the authors' Gazebo set instead).  The definitions the models share are
     vehicle_defs.xml, the body vehicle_body.xml.

     The numerics are the single home of the values (params/mmc_params_list.h holds only names, units and
     ranges).  Table 1 of Haus, Orsag, Bogdan (2017) unless marked "ours".  mmc_model_apply derives every
     geometric and inertial number of the compiled model from them; the literal values written in
     vehicle_body.xml and in the actuators below are those derivations for the values here, so that the
     XML alone also simulates the nominal vehicle.

     Our own values (the paper does not state them):
       I_zz = 12.0 kg m^2     estimate for a flat vehicle (about I_xx + I_yy minus a little)
       omega_max = 656 rad/s  20 kg thrust per rotor: sqrt(20 g / b_f) = 655.9
       z_r = 0.15 m           rotor plane above the rigid body's CoG
       servo_torque_max = 4.0 N m, servo_speed_max = 300 rad/s
                              an estimate of a stepper of the JVL MIS231 class, chosen so that a 0.25 m
                              PT2S step (omega_mm 17, zeta_mm 0.85) is NOT force-limited: its peak demand
                              is m omega_mm^2 0.25 = 72 N at rest, below tau/r = 88.9 N; the speed bound
                              r speed_max = 13.5 m/s is far above the step's peak speed (1.74 m/s)
       c_d = 2.0 N s/m        viscous drag of a mass on its rail (the servo law compensates it)
       Kp_in_rotor = 20, Kp_out_rotor = 0.8   classic rotor-speed attitude cascade
       omega_h = 0.2 rad/s    hybrid attitude: the rotor path's handover bandwidth, a sixth of the
                              attitude loop's crossover (docs/MODEL.md section 5)
       Kp_z = 1.0, Kp_vz = 40, Ki_vz = 10, Kd_vz = 0   height cascade
       Kp_yaw = 0.2, Kp_yaw_rate = 400        yaw cascade
       Kp_xy = 0.2, Kp_vxy = 0.7, Ki_vxy = 0.05   horizontal position cascade (on with x_m, y_m or
                                              waypoints): crossovers 0.22 (position) and 0.73 rad/s
                                              (velocity), below the attitude loop's 1.28 (docs/MODEL.md
                                              section 5)
       v_xy_max = 2 m/s, tilt_max = 0.2618 rad (15 deg)   its bounds
     The testbed-only values (Ki_out, T_f, x_b, y_b, z_b, gimbal_damping, gimbal_friction, thrust_scale)
     belong to each top-level model (mmc_quad.xml holds the free-flight ones, mmc_gimbal.xml the
     testbed's), not here. -->
<mujoco>
  <custom>
    <!-- vehicle (Table 1) -->
    <numeric name="I_xx" data="6.8"/>
    <numeric name="I_yy" data="6.5"/>
    <numeric name="I_zz" data="12.0"/>
    <numeric name="m" data="1.0"/>
    <numeric name="M" data="34.0"/>
    <numeric name="b_f" data="4.56e-4"/>
    <numeric name="b_m" data="0.01"/>
    <numeric name="omega_0" data="427.4311"/>
    <numeric name="omega_max" data="656"/>
    <numeric name="L" data="0.84"/>
    <numeric name="z_r" data="0.15"/>
    <numeric name="nu" data="0.92"/>
    <numeric name="omega_mm" data="17"/>
    <numeric name="zeta_mm" data="0.85"/>
    <numeric name="T_r" data="0.2"/>
    <numeric name="dl" data="0.25"/>
    <!-- the masses' rest position from the centre (0 = L/2, the paper's mid-arm) -->
    <numeric name="l_m" data="0"/>
    <numeric name="z_m" data="0.05"/>
    <numeric name="r" data="0.045"/>
    <numeric name="servo_torque_max" data="4.0"/>
    <numeric name="servo_speed_max" data="300"/>
    <numeric name="c_d" data="2.0"/>
    <!-- the mass servo's law: 0 the paper's PT2S; 1 the PID on effort of the authors' Gazebo simulator,
         whose gains these are (models/morus_gazebo.xml; docs/MODEL.md section 7.1) -->
    <numeric name="servo_law" data="0"/>
    <numeric name="servo_Kp" data="80"/>
    <numeric name="servo_Ki" data="100"/>
    <numeric name="servo_Kd" data="8"/>
    <numeric name="servo_i_max" data="100"/>
    <numeric name="g" data="9.81"/>
    <!-- engine dynamics beyond the paper (ours, docs/MODEL.md section 2): all off; the ripple's corner
         frequency is that of the authors' released simulator (about 18 Hz), used only with a std -->
    <numeric name="T_r_down" data="0"/>
    <numeric name="T_r_exp" data="0"/>
    <numeric name="T_dead" data="0"/>
    <numeric name="omega_ripple_std" data="0"/>
    <numeric name="omega_ripple_bw" data="18"/>
    <numeric name="omega_quant" data="0"/>
    <!-- controller (Table 1 and ours) -->
    <numeric name="T_s" data="0.01"/>
    <numeric name="Kp_in" data="0.7"/>
    <numeric name="Kp_out" data="1.4"/>
    <numeric name="Kp_in_rotor" data="20"/>
    <numeric name="Kp_out_rotor" data="0.8"/>
    <numeric name="omega_h" data="0.2"/>
    <numeric name="Kp_z" data="1.0"/>
    <numeric name="Ki_z" data="0"/>
    <numeric name="Kd_z" data="0"/>
    <numeric name="vz_max" data="1.0"/>
    <!-- the collective correction's bound: 0 = what the rotor speed range leaves around hover -->
    <numeric name="domega_z_max" data="0"/>
    <numeric name="Kp_vz" data="40"/>
    <numeric name="Ki_vz" data="10"/>
    <numeric name="Kd_vz" data="0"/>
    <numeric name="Kp_yaw" data="0.2"/>
    <numeric name="Kd_yaw" data="0"/>
    <numeric name="Kp_yaw_rate" data="400"/>
    <numeric name="Kp_xy" data="0.2"/>
    <numeric name="Kp_vxy" data="0.7"/>
    <numeric name="Ki_vxy" data="0.05"/>
    <numeric name="v_xy_max" data="2.0"/>
    <numeric name="tilt_max" data="0.2618"/>
  </custom>
</mujoco>
