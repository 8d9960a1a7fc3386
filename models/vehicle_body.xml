<!-- The contents of body "vehicle" (included INSIDE it: <body name="vehicle"><include .../></body>), so
     free flight (mmc_quad.xml) and a gimbal model share one description.  Needs vehicle_defs.xml.

     Body frame: origin at the CoG of the rigid body without the masses, z up, arms +x (1), +y (2),
     -x (3), -y (4) (MODEL.md section 1).  Rotor j at L along its arm, z_r up; mass j rests at L/2, z_m
     up, sliding along its arm (masses 1, 3 along body x, 2, 4 along body y) within +-dl.

     Every number here is what mmc_model_apply derives from the numerics in vehicle_defs.xml, written out
     for the nominal values (L 0.84, z_m 0.05, z_r 0.15, dl 0.25, M 34, m 1, I_xx 6.8, I_yy 6.5, I_zz 12,
     c_d 2):
       rigid-body inertia about its own CoG = overall inertia about the system CoG (which is 4 m z_m / M
       = 0.00588 m above the body origin) minus the parallel-axis terms of the 30 kg body and of the four
       1 kg masses (own inertia m 0.08^2/6 each):
         I_rb,xx = 6.8 - 30 zc^2 - 4 (m a^2/6) - 4 m (z_m - zc)^2 - 2 m (L/2)^2 = 6.4341098
         I_rb,yy = 6.5 - (same terms)                                          = 6.1341098
         I_rb,zz = 12 - 4 (m a^2/6) - 4 m (L/2)^2                               = 11.2901333
     Geometry of the visual geoms (arms, rails, engines, discs) also follows L, z_m, z_r in
     mmc_model_apply (by name). -->
<mujoco>
  <inertial pos="0 0 0" mass="30" diaginertia="6.4341098 6.1341098 11.2901333"/>

  <!-- hub and a forward marker (arm 1, +x), so the heading reads in a frame -->
  <!-- hub radius 0.125: the masses' inner face at their inner limit is at L/2 - dl - 0.04 = 0.13, 5 mm clear,
       so the whole +-dl = 0.25 m is usable (`mmcsim check-model` verifies it) -->
  <geom name="hub" class="mmc_visual" type="cylinder" size="0.125 0.05" pos="0 0 -0.02" material="mmc_frame"/>
  <geom name="hub_top" class="mmc_visual" type="box" size="0.11 0.11 0.015" pos="0 0 0.04" material="mmc_frame"/>
  <geom name="nose" class="mmc_visual" type="box" size="0.06 0.03 0.02" pos="0.19 0 -0.02" material="mmc_front"/>

  <!-- arms: capsules from the hub to the engines (size[1] = L/2, centred at L/2) -->
  <geom name="arm1" class="mmc_visual" type="capsule" size="0.022 0.42" pos="0.42 0 0" euler="0 1.5707963 0" material="mmc_arm"/>
  <geom name="arm2" class="mmc_visual" type="capsule" size="0.022 0.42" pos="0 0.42 0" euler="1.5707963 0 0" material="mmc_arm"/>
  <geom name="arm3" class="mmc_visual" type="capsule" size="0.022 0.42" pos="-0.42 0 0" euler="0 1.5707963 0" material="mmc_arm"/>
  <geom name="arm4" class="mmc_visual" type="capsule" size="0.022 0.42" pos="0 -0.42 0" euler="1.5707963 0 0" material="mmc_arm"/>

  <!-- rails under the masses: centred at L/2, half-length dl + 0.04 (the mass cube), at z_m - 0.046 -->
  <geom name="rail1" class="mmc_visual" type="box" size="0.29 0.016 0.008" pos="0.42 0 0.004" material="mmc_rail"/>
  <geom name="rail2" class="mmc_visual" type="box" size="0.016 0.29 0.008" pos="0 0.42 0.004" material="mmc_rail"/>
  <geom name="rail3" class="mmc_visual" type="box" size="0.29 0.016 0.008" pos="-0.42 0 0.004" material="mmc_rail"/>
  <geom name="rail4" class="mmc_visual" type="box" size="0.016 0.29 0.008" pos="0 -0.42 0.004" material="mmc_rail"/>
  <!-- the rails' end stops (mmcsim check-model's obstacles): thin plates 5 mm beyond the mass cube at +-dl
       (the joint limit is soft: about 4 mm at 2 m/s), at L/2 -+ (dl + 0.05), z_m; placed by mmc_model_apply -->
  <geom name="stop1_in" class="mmc_visual" type="box" size="0.005 0.02 0.02" pos="0.12 0 0.05" material="mmc_frame"/>
  <geom name="stop1_out" class="mmc_visual" type="box" size="0.005 0.02 0.02" pos="0.72 0 0.05" material="mmc_frame"/>
  <geom name="stop2_in" class="mmc_visual" type="box" size="0.02 0.005 0.02" pos="0 0.12 0.05" material="mmc_frame"/>
  <geom name="stop2_out" class="mmc_visual" type="box" size="0.02 0.005 0.02" pos="0 0.72 0.05" material="mmc_frame"/>
  <geom name="stop3_in" class="mmc_visual" type="box" size="0.005 0.02 0.02" pos="-0.12 0 0.05" material="mmc_frame"/>
  <geom name="stop3_out" class="mmc_visual" type="box" size="0.005 0.02 0.02" pos="-0.72 0 0.05" material="mmc_frame"/>
  <geom name="stop4_in" class="mmc_visual" type="box" size="0.02 0.005 0.02" pos="0 -0.12 0.05" material="mmc_frame"/>
  <geom name="stop4_out" class="mmc_visual" type="box" size="0.02 0.005 0.02" pos="0 -0.72 0.05" material="mmc_frame"/>

  <!-- engines below each rotor (z_r - 0.09) and the rotor discs at z_r (blue: drag sign +1, green: -1) -->
  <geom name="engine1" class="mmc_visual" type="cylinder" size="0.06 0.07" pos="0.84 0 0.06" material="mmc_engine"/>
  <geom name="engine2" class="mmc_visual" type="cylinder" size="0.06 0.07" pos="0 0.84 0.06" material="mmc_engine"/>
  <geom name="engine3" class="mmc_visual" type="cylinder" size="0.06 0.07" pos="-0.84 0 0.06" material="mmc_engine"/>
  <geom name="engine4" class="mmc_visual" type="cylinder" size="0.06 0.07" pos="0 -0.84 0.06" material="mmc_engine"/>
  <geom name="disc1" class="mmc_visual" type="cylinder" size="0.40 0.004" pos="0.84 0 0.15" material="mmc_disc_cw"/>
  <geom name="disc2" class="mmc_visual" type="cylinder" size="0.40 0.004" pos="0 0.84 0.15" material="mmc_disc_ccw"/>
  <geom name="disc3" class="mmc_visual" type="cylinder" size="0.40 0.004" pos="-0.84 0 0.15" material="mmc_disc_cw"/>
  <geom name="disc4" class="mmc_visual" type="cylinder" size="0.40 0.004" pos="0 -0.84 0.15" material="mmc_disc_ccw"/>

  <!-- the body's drag in MuJoCo's fluid model (MODEL.md section 2): an ellipsoid of the frame's size,
       semi-axes 0.45, 0.45, 0.3 m (projected area 0.424 m^2 sideways, 0.636 m^2 from above), blunt drag
       0.5 (MuJoCo's f = C rho A |v| v: a drag coefficient of 1 in 0.5 rho C_d A v^2), slender 0.25,
       angular 1.5 (MuJoCo's defaults), no Kutta or Magnus lift (open arms are not a wing).  No mass, no
       collisions, hidden (group 3); it acts only when a scenario's wind: block gives the air a density. -->
  <geom name="drag" type="ellipsoid" size="0.45 0.45 0.3" group="3" contype="0" conaffinity="0" density="0"
        fluidshape="ellipsoid" fluidcoef="0.5 0.25 1.5 0 0" rgba="0.6 0.8 1 0.15"/>

  <!-- rotor sites: thrust along site z = body z, applied at (L,0,z_r), (0,L,z_r), (-L,0,z_r), (0,-L,z_r) -->
  <site name="rotor1" pos="0.84 0 0.15" size="0.02" rgba="1 1 1 0.6"/>
  <site name="rotor2" pos="0 0.84 0.15" size="0.02" rgba="1 1 1 0.6"/>
  <site name="rotor3" pos="-0.84 0 0.15" size="0.02" rgba="1 1 1 0.6"/>
  <site name="rotor4" pos="0 -0.84 0.15" size="0.02" rgba="1 1 1 0.6"/>

  <!-- landing gear: four legs on the diagonals with feet; the only geoms that collide (with the ground) -->
  <geom name="leg1" class="mmc_gear" type="capsule" size="0.018" fromto="0.12 0.12 -0.05 0.30 0.30 -0.50" material="mmc_gear"/>
  <geom name="leg2" class="mmc_gear" type="capsule" size="0.018" fromto="-0.12 0.12 -0.05 -0.30 0.30 -0.50" material="mmc_gear"/>
  <geom name="leg3" class="mmc_gear" type="capsule" size="0.018" fromto="-0.12 -0.12 -0.05 -0.30 -0.30 -0.50" material="mmc_gear"/>
  <geom name="leg4" class="mmc_gear" type="capsule" size="0.018" fromto="0.12 -0.12 -0.05 0.30 -0.30 -0.50" material="mmc_gear"/>
  <geom name="foot1" class="mmc_gear" type="sphere" size="0.035" pos="0.30 0.30 -0.50" material="mmc_gear"/>
  <geom name="foot2" class="mmc_gear" type="sphere" size="0.035" pos="-0.30 0.30 -0.50" material="mmc_gear"/>
  <geom name="foot3" class="mmc_gear" type="sphere" size="0.035" pos="-0.30 -0.30 -0.50" material="mmc_gear"/>
  <geom name="foot4" class="mmc_gear" type="sphere" size="0.035" pos="0.30 -0.30 -0.50" material="mmc_gear"/>

  <!-- moving masses: 1 kg, 0.08 m cubes, limited slide joints (+-dl), rail drag c_d as joint damping;
       a stiff end stop (limit time constant 5 ms = 5 physics steps instead of the default 20 ms): an
       impact at v penetrates about v 0.005 / e, 4 mm at 2 m/s -->
  <body name="mass1" pos="0.42 0 0.05">
    <joint name="mass1" type="slide" axis="1 0 0" limited="true" range="-0.25 0.25" damping="2.0" solreflimit="0.005 1"/>
    <inertial pos="0 0 0" mass="1" diaginertia="0.00106667 0.00106667 0.00106667"/>
    <geom name="mass1" class="mmc_visual" type="box" size="0.04 0.04 0.04" material="mmc_mass"/>
  </body>
  <body name="mass2" pos="0 0.42 0.05">
    <joint name="mass2" type="slide" axis="0 1 0" limited="true" range="-0.25 0.25" damping="2.0" solreflimit="0.005 1"/>
    <inertial pos="0 0 0" mass="1" diaginertia="0.00106667 0.00106667 0.00106667"/>
    <geom name="mass2" class="mmc_visual" type="box" size="0.04 0.04 0.04" material="mmc_mass"/>
  </body>
  <body name="mass3" pos="-0.42 0 0.05">
    <joint name="mass3" type="slide" axis="1 0 0" limited="true" range="-0.25 0.25" damping="2.0" solreflimit="0.005 1"/>
    <inertial pos="0 0 0" mass="1" diaginertia="0.00106667 0.00106667 0.00106667"/>
    <geom name="mass3" class="mmc_visual" type="box" size="0.04 0.04 0.04" material="mmc_mass"/>
  </body>
  <body name="mass4" pos="0 -0.42 0.05">
    <joint name="mass4" type="slide" axis="0 1 0" limited="true" range="-0.25 0.25" damping="2.0" solreflimit="0.005 1"/>
    <inertial pos="0 0 0" mass="1" diaginertia="0.00106667 0.00106667 0.00106667"/>
    <geom name="mass4" class="mmc_visual" type="box" size="0.04 0.04 0.04" material="mmc_mass"/>
  </body>
</mujoco>
