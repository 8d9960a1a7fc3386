# A 5 kg payload picked up at 10 s in a hover at 5 m, its CoG 0.12 m forward of the vehicle's and 0.1 m
# below it: a pitch moment m_p g 0.12 = 5.9 N m, more than the pitch masses give at their stops
# (2 m g dl = 4.9 N m).  Flown with controller hybrid (masses for the fast part, rotor differential
# for the steady part) and, by the compare: block, again with mmc.  Still air (the wind: block adds
# the body's and the rotors' drag).  The summary's compare table: the masses alone end at their stop,
# tilted and flying off, held by the rotors' drag in the air they move through; the hybrid ends level,
# masses near mid-rail, the moment carried by a rotor differential m_p g x_p / (4 b_f w L)
# (docs/MODEL.md section 5).
kind: flight
model: ../models/mmc_quad.xml
duration_s: 60
timestep_s: 0.001
controller: hybrid
compare: {controller: mmc}
seed: 1
initial: {height_m: 5, x_m: 0, y_m: 0}
wind: {velocity_m_s: [0, 0, 0]}
payload:
  mass_kg: 5
  cog_m: [0.12, 0, -0.1]
  inertia_kgm2: [0.02, 0.02, 0.02]
  pickup_s: 10
