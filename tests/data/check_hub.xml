<!-- tests/sim/sim_check_model_test.c: the shared vehicle with a collar around its hub (a payload ring,
     radius 0.2 m, in the mass plane) that the masses run into: their inner face L/2 + x - 0.04 meets it at
     0.2, so the usable inward travel is 0.2 + 0.04 - 0.42 = -0.18 m of -0.25 (masses 1, 2: x = -0.18;
     masses 3, 4, whose slide axes point the other way: +0.18). -->
<mujoco model="check_hub">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <include file="../../models/vehicle_params.xml"/>
  <include file="../../models/vehicle_defs.xml"/>
  <custom>
    <numeric name="Ki_out" data="0"/>
    <numeric name="T_f" data="0"/>
    <numeric name="x_b" data="0"/>
    <numeric name="y_b" data="0"/>
    <numeric name="z_b" data="0"/>
    <numeric name="gimbal_damping" data="0"/>
    <numeric name="gimbal_friction" data="0"/>
    <numeric name="thrust_scale" data="1"/>
  </custom>
  <worldbody>
    <body name="vehicle" pos="0 0 2">
      <freejoint name="vehicle"/>
      <include file="../../models/vehicle_body.xml"/>
      <geom name="hub_collar" class="mmc_visual" type="cylinder" size="0.2 0.03" pos="0 0 0.05"/>
    </body>
  </worldbody>
</mujoco>
