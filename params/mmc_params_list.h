/* The canonical parameter list of mmcsim (docs/MODEL.md section 7: Table 1 and our own values).
 *
 * One list generates the struct, the name table, the range checks, the YAML
 * schema of a scenario's `params:` block and the JSON output, so they cannot
 * drift.  It holds names, units, allowed ranges and meanings only: the values
 * live in the MJCF model (<custom><numeric name="..."/>), nowhere else.
 *
 * MMC_PARAM(name, unit, lo, hi, flags, description)
 *   lo, hi  allowed range; flags MMC_LO_OPEN / MMC_HI_OPEN make a bound strict.
 */
/* --- vehicle (Table 1) --- */
MMC_PARAM(I_xx,      "kg m^2", 0.0, 1.0e4, MMC_LO_OPEN, "overall moment of inertia about x at the CoG, masses at mid-arm")
MMC_PARAM(I_yy,      "kg m^2", 0.0, 1.0e4, MMC_LO_OPEN, "overall moment of inertia about y at the CoG, masses at mid-arm")
MMC_PARAM(I_zz,      "kg m^2", 0.0, 1.0e4, MMC_LO_OPEN, "overall moment of inertia about z at the CoG (our estimate; not in Table 1)")
MMC_PARAM(m,         "kg",     0.0, 1.0e3, MMC_LO_OPEN, "each moving mass")
MMC_PARAM(M,         "kg",     0.0, 1.0e5, MMC_LO_OPEN, "whole vehicle, moving masses included")
MMC_PARAM(b_f,       "kg m",   0.0, 1.0,   MMC_LO_OPEN, "thrust constant, F = b_f Omega^2")
MMC_PARAM(b_m,       "m",      0.0, 1.0,   0,           "drag-moment constant, M_d = b_m F")
MMC_PARAM(omega_0,   "rad/s",  0.0, 1.0e4, MMC_LO_OPEN, "rotor speed in hover as the paper states it (used by the linear rotor model (48))")
MMC_PARAM(omega_max, "rad/s",  0.0, 1.0e4, MMC_LO_OPEN, "largest rotor speed (about 20 kg thrust per rotor)")
MMC_PARAM(L,         "m",      0.0, 100.0, MMC_LO_OPEN, "motor arm length (rotor at L, mass rest position at L/2)")
MMC_PARAM(z_r,       "m",     -10.0, 10.0, 0,           "height of the rotor plane above the rigid body's CoG")
MMC_PARAM(nu,        "1",      0.0, 1.0,   MMC_LO_OPEN, "ratio of the MoI without masses to the MoI with masses, as the paper states it")
MMC_PARAM(omega_mm,  "rad/s",  0.0, 1.0e4, MMC_LO_OPEN, "natural frequency of the mass servo (PT2S)")
MMC_PARAM(zeta_mm,   "1",      0.0, 100.0, 0,           "damping ratio of the mass servo (PT2S)")
MMC_PARAM(T_r,       "s",      0.0, 100.0, MMC_LO_OPEN, "rotor (engine) time constant")
MMC_PARAM(dl,        "m",      0.0, 100.0, MMC_LO_OPEN, "mass travel, +-dl about the rest position (must stay below it)")
MMC_PARAM(l_m,       "m",      0.0, 100.0, 0,           "rest position of the masses from the centre along their arms (0 = L/2, the paper's mid-arm)")
MMC_PARAM(z_m,       "m",     -10.0, 10.0, 0,           "height of the mass plane above the rigid body's CoG (positive = above)")
MMC_PARAM(r,         "m",      0.0, 1.0,   MMC_LO_OPEN, "servo pinion radius")
MMC_PARAM(servo_torque_max, "N m", 0.0, 1.0e4, MMC_LO_OPEN, "servo stall torque (stepper speed-torque curve, force = torque / r)")
MMC_PARAM(servo_speed_max,  "rad/s", 0.0, 1.0e5, MMC_LO_OPEN, "servo no-load speed: the torque falls linearly to zero there")
MMC_PARAM(c_d,       "N s/m",  0.0, 1.0e4, 0,           "viscous drag of a mass on its rail (the servo loop compensates it)")
MMC_PARAM(g,         "m/s^2",  0.0, 100.0, 0,           "gravity")
/* --- engine dynamics beyond the paper (ours; every one off by default: the paper's first-order lag T_r) --- */
MMC_PARAM(T_r_down,  "s",      0.0, 100.0, 0,           "engine: time constant while slowing down (0 = T_r, the paper's symmetric lag)")
MMC_PARAM(T_r_exp,   "1",      0.0, 4.0,   0,           "engine: speed exponent n of the lag, T(Omega) = T_dir (omega_0 / Omega)^n (0 = constant)")
MMC_PARAM(T_dead,    "s",      0.0, 1.0,   0,           "engine: dead time of the speed command, whole physics steps (0 = none)")
MMC_PARAM(omega_ripple_std, "rad/s", 0.0, 1.0e3, 0,     "engine: standard deviation of the seeded speed ripple (0 = none)")
MMC_PARAM(omega_ripple_bw,  "Hz",    0.0, 1.0e3, MMC_LO_OPEN, "engine: corner frequency of the ripple (first-order filtered white noise)")
MMC_PARAM(omega_quant, "rad/s", 0.0, 1.0e3, 0,          "engine: speed quantisation step (0 = continuous)")
/* --- controller (Table 1 and our choices for height, yaw, classic attitude) --- */
MMC_PARAM(T_s,       "s",      0.0, 10.0,  MMC_LO_OPEN, "controller sample time")
MMC_PARAM(Kp_in,     "m/(rad/s)", 0.0, 1.0e3, 0,        "MMC rate loop P gain: mass position per rate error")
MMC_PARAM(Kp_out,    "1/s",    0.0, 1.0e3, 0,           "MMC angle loop P gain: rate reference per angle error")
MMC_PARAM(Ki_out,    "1/s^2",  0.0, 1.0e3, 0,           "angle loop integral gain (testbed; 0 in free flight)")
MMC_PARAM(T_f,       "s",      0.0, 10.0,  0,           "rate low-pass time constant (testbed; 0 = no filter)")
MMC_PARAM(Kp_in_rotor,  "(rad/s)/(rad/s)", 0.0, 1.0e5, 0, "classic attitude: rate loop P gain, differential rotor speed per rate error")
MMC_PARAM(Kp_out_rotor, "1/s",  0.0, 1.0e3, 0,          "classic attitude: angle loop P gain")
MMC_PARAM(omega_h,   "rad/s",  0.0, 1.0e3, 0,           "hybrid attitude: bandwidth of the slow rotor path that takes the masses' steady torque over (controller: hybrid)")
MMC_PARAM(Kp_z,      "1/s",    0.0, 1.0e3, 0,           "height loop P gain: climb-rate reference per height error")
MMC_PARAM(Kp_vz,     "(rad/s)/(m/s)", 0.0, 1.0e5, 0,    "climb-rate loop P gain: collective rotor speed per climb-rate error")
MMC_PARAM(Ki_vz,     "(rad/s)/m", 0.0, 1.0e5, 0,        "climb-rate loop integral gain")
MMC_PARAM(Kd_vz,     "(rad/s)/(m/s^2)", 0.0, 1.0e5, 0,  "climb-rate loop derivative gain")
MMC_PARAM(Kp_yaw,    "1/s",    0.0, 1.0e3, 0,           "yaw angle loop P gain: yaw-rate reference per yaw error")
MMC_PARAM(Kp_yaw_rate, "(rad/s)/(rad/s)", 0.0, 1.0e5, 0, "yaw rate loop P gain: differential rotor speed per yaw-rate error")
MMC_PARAM(Kp_xy,     "1/s",    0.0, 1.0e3, 0,           "horizontal position loop P gain: velocity reference per position error (on with x_m, y_m or waypoints)")
MMC_PARAM(Kp_vxy,    "1/s",    0.0, 1.0e3, 0,           "horizontal velocity loop P gain: acceleration per velocity error")
MMC_PARAM(Ki_vxy,    "1/s^2",  0.0, 1.0e3, 0,           "horizontal velocity loop I gain")
MMC_PARAM(v_xy_max,  "m/s",    0.0, 100.0, MMC_LO_OPEN, "bound of the horizontal velocity reference (a waypoint's speed limit may be lower)")
MMC_PARAM(tilt_max,  "rad",    0.0, 1.2,   MMC_LO_OPEN, "largest tilt the position loop asks for (roll and pitch references)")
/* --- gimbal testbed (section 4) --- */
MMC_PARAM(x_b,       "m",     -10.0, 10.0, 0,           "gimbal: rigid body's CoG relative to the rotation point, x")
MMC_PARAM(y_b,       "m",     -10.0, 10.0, 0,           "gimbal: rigid body's CoG relative to the rotation point, y")
MMC_PARAM(z_b,       "m",     -10.0, 10.0, 0,           "gimbal: rigid body's CoG relative to the rotation point, z")
/* --- gimbal testbed (top-level numerics: 0 / 0 / 1 in free flight) --- */
MMC_PARAM(gimbal_damping,  "N m s/rad", 0.0, 1.0e4, 0,  "gimbal: viscous damping of each gimbal hinge (no effect without gimbal joints)")
MMC_PARAM(gimbal_friction, "N m",  0.0, 1.0e4, 0,       "gimbal: dry friction (MuJoCo frictionloss) of each gimbal hinge")
MMC_PARAM(thrust_scale,    "1",    0.0, 1.0,   0,       "fraction of the rotor thrust (and drag moment) applied: 1 in flight, 0 on the testbed")
