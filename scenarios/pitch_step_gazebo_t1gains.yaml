# One 1 degree pitch step in free flight: the Gazebo vehicle and its PID servo (models/morus_gazebo.xml)
# under Table 1's cascade (Kp_in 0.7, Kp_out 1.4, no angle integral) in place of the released gains,
# the servo's and the vehicle's effect alone (docs/MODEL.md 7.1): the third column of `mmcsim analyze --gazebo`
# (block G1).  The first command Kp_in Kp_out 1 deg = 0.017 m, far inside the +-0.3 m travel.
kind: flight
model: ../models/morus_gazebo.xml
duration_s: 22
timestep_s: 0.001
controller: mmc
params: {Kp_in: 0.7, Kp_out: 1.4, Ki_out: 0}
seed: 1
initial:
  height_m: 5
schedule:
  - {t_s: 2, pitch_deg: 1}
