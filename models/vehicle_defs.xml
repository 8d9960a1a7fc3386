<!-- The MMC vehicle's definitions, shared by every model that flies it (included at the top level of
     <mujoco>, after a parameter set: vehicle_params.xml for Table 1, or a preset's own numerics as in
     morus_gazebo.xml): defaults, materials and the eight actuators.  The body itself is vehicle_body.xml.
     The literal values below are what mmc_model_apply derives from Table 1's numerics. -->
<mujoco>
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
