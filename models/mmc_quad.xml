<!-- MORUS-type moving-mass-controlled quadrotor in free flight: body "vehicle" on a free joint above a
     ground plane.  The vehicle is described once, in vehicle_defs.xml (parameters, actuators, materials)
     and vehicle_body.xml (geometry, masses, rotor sites).  Load it, then mmc_params_from_model,
     mmc_model_apply and mmc_plugin_attach (plugin/mmc_plugin.h). -->
<mujoco model="mmc_quad">
  <compiler angle="radian" inertiafromgeom="auto" autolimits="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size nconmax="100" njmax="300" nuserdata="12"/>  <!-- userdata: the PID servo's integrals, D kicks, previous references (servo_law 1) -->

  <include file="vehicle_params.xml"/>
  <include file="vehicle_defs.xml"/>

  <!-- Free flight: the paper's P-P attitude cascade (no angle integral, no rate filter; the testbed
       values Ki_out = 1, T_f = 0.02 belong to the gimbal model), no gimbal offsets. -->
  <custom>
    <numeric name="Ki_out" data="0"/>
    <numeric name="T_f" data="0"/>
    <numeric name="x_b" data="0"/>
    <numeric name="y_b" data="0"/>
    <numeric name="z_b" data="0"/>
    <!-- gimbal testbed only: no gimbal joints here, rotors produce their thrust -->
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
