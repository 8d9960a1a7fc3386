<!-- The MORUS-type MMC vehicle on the paper's 2-DOF gimbal testbed (MODEL.md section 4): the SAME vehicle
     as free flight (vehicle_defs.xml, vehicle_body.xml, included), held at a fixed rotation point by two
     hinges; yaw and translation locked; the rotors produce no thrust (numeric thrust_scale = 0).

     Joint chain (world -> stand -> ring -> vehicle):
       body "gimbal_ring"  at the rotation point, hinge "gimbal_pitch" about world y (the outer axis)
       body "vehicle"      hinge "gimbal_roll" about the ring's x (the inner axis), through the point
     so the vehicle's attitude is R = R_y(theta) R_x(phi): the hinge angles ARE the ZYX Euler pitch and roll
     (yaw 0) that mmc_state_read reports.  The roll axis turns with the pitch ring, as in a real gimbal.

     x_b, y_b, z_b (numerics below, --set-able) place the rigid body's CoG (the body origin) relative to
     the rotation point: mmc_model_apply (mmc_gimbal.c) sets body "vehicle" at (x_b, y_b, z_b) in the ring
     and the roll hinge at -(x_b, y_b, z_b) in the vehicle, so the axes always pass through the point.
     gimbal_damping (viscous, N m s/rad) and gimbal_friction (dry, MuJoCo frictionloss, N m) act on
     both hinges.  The literal numbers here are the nominal ones (all 0).

     The ring is light (0.2 kg, own inertia 0.002 kg m^2 about each axis, 0.03 % of I_yy); it turns with
     the pitch hinge only, so it adds to the pitch axis' inertia, not to roll's. -->
<mujoco model="mmc_gimbal">
  <compiler angle="radian" inertiafromgeom="auto" autolimits="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size nconmax="100" njmax="300" nuserdata="12"/>  <!-- userdata: the PID servo's integrals, D kicks, previous references (servo_law 1) -->

  <include file="vehicle_params.xml"/>
  <include file="vehicle_defs.xml"/>

  <!-- The testbed: the paper's PI-P cascade with the rate low-pass (Ki_out = 1, T_f = 0.02 s), an ideal
       gimbal (no offset, no friction) by default, rotors without thrust. -->
  <custom>
    <numeric name="Ki_out" data="1"/>
    <numeric name="T_f" data="0.02"/>
    <numeric name="x_b" data="0"/>
    <numeric name="y_b" data="0"/>
    <numeric name="z_b" data="0"/>
    <numeric name="gimbal_damping" data="0"/>
    <numeric name="gimbal_friction" data="0"/>
    <numeric name="thrust_scale" data="0"/>
  </custom>

  <default>
    <!-- The testbed's convex parts for mmcsim check-model (libccd); never in MuJoCo's collisions. -->
    <default class="mmc_stand">
      <geom contype="0" conaffinity="0" group="1" density="0" material="mmc_stand"/>
    </default>
  </default>

  <!-- The scene of mmc_quad.xml (sky, grid floor, sun) so frames of the testbed are not on black;
       the stand is drawn in a light metal so it reads against the dark vehicle frame. -->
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
    <!-- 2 m squares, as in free flight, on a 200 m floor (to the horizon of the cameras) -->
    <material name="ground" texture="grid" texrepeat="50 50" reflectance="0.05"/>
    <material name="mmc_stand" rgba="0.70 0.72 0.75 1" specular="0.5" shininess="0.5"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 20" dir="-0.3 -0.2 -1" diffuse="0.8 0.8 0.8"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <geom name="ground" type="plane" size="100 100 0.1" material="ground" contype="1" conaffinity="1"/>
    <camera name="overview" pos="-3.5 -3.5 3.0" xyaxes="0.7071 -0.7071 0 0.35 0.35 0.868"/>
    <!-- the stand: a post from the ground to just below the yoke (the rotation point is 1.5 m up) -->
    <geom name="gimbal_post" class="mmc_stand" type="cylinder" size="0.05 0.64" pos="0 0 0.64"/>
    <geom name="gimbal_base" class="mmc_stand" type="box" size="0.4 0.4 0.02" pos="0 0 0.02"/>
    <body name="gimbal_ring" pos="0 0 1.5">
      <joint name="gimbal_pitch" type="hinge" axis="0 1 0" pos="0 0 0" damping="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="0.2" diaginertia="0.002 0.002 0.002"/>
      <!-- the yoke under the hub (hub bottom at z = -0.07): clear of the masses' travel (z 0.01..0.09) -->
      <geom name="gimbal_yoke" class="mmc_stand" type="box" size="0.12 0.12 0.015" pos="0 0 -0.105"/>
      <body name="vehicle" pos="0 0 0">
        <joint name="gimbal_roll" type="hinge" axis="1 0 0" pos="0 0 0" damping="0" frictionloss="0"/>
        <include file="vehicle_body.xml"/>
      </body>
    </body>
  </worldbody>
</mujoco>
