<!-- Broken on purpose: the vehicle without the model-level numerics Ki_out, T_f, x_b, y_b, z_b
     (mmc_params_from_model must name each). -->
<mujoco model="mmc_broken_numerics">
  <include file="../../models/vehicle_params.xml"/>
  <include file="../../models/vehicle_defs.xml"/>
  <worldbody>
    <body name="vehicle" pos="0 0 1">
      <freejoint/>
      <include file="../../models/vehicle_body.xml"/>
    </body>
  </worldbody>
</mujoco>
