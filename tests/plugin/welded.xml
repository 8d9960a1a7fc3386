<!-- Test model: the vehicle welded to the world (body "vehicle" without any joint), level, for the
     servo step test: relative to a body held still each mass servo must be exactly PT2S. -->
<mujoco model="mmc_welded">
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
    <body name="vehicle" pos="0 0 1">
      <include file="../../models/vehicle_body.xml"/>
    </body>
  </worldbody>
</mujoco>
