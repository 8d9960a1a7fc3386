<!-- The MMC vehicle's definitions, shared by every model that flies it (included at the top level of
     <mujoco>): the canonical physical parameters and controller gains as custom numerics, defaults,
     materials and actuators.  The body itself is vehicle_body.xml.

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
    <numeric name="z_m" data="0.05"/>
    <numeric name="r" data="0.045"/>
    <numeric name="servo_torque_max" data="4.0"/>
    <numeric name="servo_speed_max" data="300"/>
    <numeric name="c_d" data="2.0"/>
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
    <numeric name="Kp_vz" data="40"/>
    <numeric name="Ki_vz" data="10"/>
    <numeric name="Kd_vz" data="0"/>
    <numeric name="Kp_yaw" data="0.2"/>
    <numeric name="Kp_yaw_rate" data="400"/>
    <numeric name="Kp_xy" data="0.2"/>
    <numeric name="Kp_vxy" data="0.7"/>
    <numeric name="Ki_vxy" data="0.05"/>
    <numeric name="v_xy_max" data="2.0"/>
    <numeric name="tilt_max" data="0.2618"/>
  </custom>

  <default>
    <!-- Visual geoms: no collision at all, no mass (the bodies carry explicit <inertial>). -->
    <default class="mmc_visual">
      <geom contype="0" conaffinity="0" group="1" density="0"/>
    </default>
    <!-- Landing gear: collides with the ground (conaffinity 1) but never with the vehicle itself
         (its own conaffinity is 0, and every other vehicle geom has contype 0). -->
    <default class="mmc_gear">
      <geom contype="1" conaffinity="0" group="2" density="0" condim="3" friction="1 0.005 0.0001"/>
    </default>
    <!-- Rotor j: first-order speed filter (act = Omega, tau = T_r), thrust b_f act^2 from the user gain
         (mjcb_act_gain returns b_f act), 6-D site gear: force along site z, drag moment zeta_j b_m F
         about site z. -->
    <default class="mmc_rotor">
      <general dyntype="filter" dynprm="0.2" gaintype="user" biastype="none"
               ctrllimited="true" ctrlrange="0 656"/>
    </default>
    <!-- Mass servo: the PT2S law with a speed-torque bound is the user bias (mjcb_act_bias); the user gain
         is 0.  Stateless (dyntype none): its state is the slide joint's qpos and qvel. -->
    <default class="mmc_servo">
      <general dyntype="none" gaintype="user" biastype="user"
               ctrllimited="true" ctrlrange="-0.25 0.25"/>
    </default>
  </default>

  <asset>
    <material name="mmc_frame" rgba="0.25 0.27 0.30 1" specular="0.4" shininess="0.4"/>
    <material name="mmc_arm" rgba="0.55 0.57 0.60 1" specular="0.5" shininess="0.5"/>
    <material name="mmc_rail" rgba="0.85 0.75 0.20 1" specular="0.3"/>
    <material name="mmc_mass" rgba="0.85 0.15 0.10 1" specular="0.6" shininess="0.6"/>
    <material name="mmc_engine" rgba="0.10 0.10 0.12 1" specular="0.6" shininess="0.8"/>
    <material name="mmc_disc_cw" rgba="0.20 0.45 0.95 0.35"/>
    <material name="mmc_disc_ccw" rgba="0.20 0.85 0.35 0.35"/>
    <material name="mmc_front" rgba="0.95 0.45 0.05 1"/>
    <material name="mmc_gear" rgba="0.15 0.15 0.15 1"/>
  </asset>

  <!-- Servos 1-4 (stateless), then rotors 1-4 (state: the rotor speed): MuJoCo 2.2.2 wants stateless
       actuators first, and this way d->act holds exactly the four rotor speeds (na = 4), so that a
       linearisation (mjd_transitionFD) has no constant dummy states.  The code finds every actuator by
       name.  gear[5] = zeta_j b_m with zeta = +1 for rotors 1, 3 and -1 for rotors 2, 4. -->
  <actuator>
    <general name="servo1" class="mmc_servo" joint="mass1"/>
    <general name="servo2" class="mmc_servo" joint="mass2"/>
    <general name="servo3" class="mmc_servo" joint="mass3"/>
    <general name="servo4" class="mmc_servo" joint="mass4"/>
    <general name="rotor1" class="mmc_rotor" site="rotor1" gear="0 0 1 0 0 0.01"/>
    <general name="rotor2" class="mmc_rotor" site="rotor2" gear="0 0 1 0 0 -0.01"/>
    <general name="rotor3" class="mmc_rotor" site="rotor3" gear="0 0 1 0 0 0.01"/>
    <general name="rotor4" class="mmc_rotor" site="rotor4" gear="0 0 1 0 0 -0.01"/>
  </actuator>
</mujoco>
