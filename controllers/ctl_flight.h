/* ctl_flight: the complete flight controller of the MMC vehicle, one tick every T_s.
 *
 * CONTRACT (written before the implementation; the runner codes against these
 * declarations; the fields marked "added" are extensions, all filled by
 * ctl_flight_cfg_from_params).  Pure C, no MuJoCo.  Built from ctl_attitude (x2),
 * ctl_height, ctl_yaw and ctl_mixer, each a config + state with _init/_reset/_step.
 *
 * Roll and pitch: cascade P (angle, Kp_out) -> P (rate, Kp_in) -> mass position
 * reference u, saturated to +-dl, optional angle integral (Ki_out, anti-windup)
 * and rate low-pass (T_f), for the testbed.  Mixer (MODEL.md sections 1, 5):
 *   pitch: x1_ref = x3_ref = u_theta   (positive u_theta -> positive pitch moment)
 *   roll:  y2_ref = y4_ref = -u_phi    (positive roll moment needs the CoG at -y)
 * Height: cascade PID (height: Kp_z, and Ki_z, Kd_z, 0 in our design) -> PID (climb rate: Kp_vz, Ki_vz, Kd_vz)
 *   -> collective rotor speed around hover sqrt(M g / (4 b_f)), tilt-compensated
 *   (speed times 1/sqrt(cos(phi) cos(theta)), so the vertical thrust is kept).
 * Yaw: PD (angle, Kp_yaw, error wrapped to [-pi, pi]; Kd_yaw, 0 in our design) -> P (rate, Kp_yaw_rate)
 *   -> +dOmega on rotors 1, 3, -dOmega on rotors 2, 4 (rotors 1, 3 have drag sign +1).
 * Classic attitude (mode CTL_ATT_ROTOR): the same cascade with Kp_out_rotor,
 *   Kp_in_rotor commanding differential rotor speeds:
 *   pitch Omega_1 = w - dO_theta, Omega_3 = w + dO_theta;
 *   roll  Omega_2 = w + dO_phi,   Omega_4 = w - dO_phi; masses held at mid-arm.
 * Hybrid attitude (mode CTL_ATT_HYBRID): the MMC cascade and mixer, plus per axis
 *   a rotor differential dO = K_h T_s / (z - 1) u + K_o (u_c - u) (ctl_hybrid.h; u_c the
 *   command before the masses' saturation) mixed as in rotor mode,
 *   bounded to +-domega_att_max; the collective bound as in rotor mode.
 * Adaptive (mode CTL_ATT_ADAPTIVE): the MMC cascade whose Kp_in of each axis follows
 *   ctl_adapt (an RLS estimate of I and z_m from the rate and the masses' positions, and
 *   the schedule that keeps the rate loop's gain margin), through the Kp_in setter each tick.
 * Each loop can be opened for experiments: the angle loop of roll or pitch
 * (ctl_flight_set_angle_loop_open), the height and yaw loops
 * (ctl_flight_set_height_enabled / _yaw_enabled, or cfg.height_enabled /
 * cfg.yaw_enabled before ctl_flight_init).  Gains change at run time only through
 * the setters (GAINS AT RUN TIME, below the struct).
 *
 * Bounds chosen here (ctl_flight_cfg_from_params), hover w_h = 427.62 rad/s,
 * omega_max = 655.9 rad/s (20 kg per rotor):
 *   vz_max = 1 m/s (parameter vz_max); yaw differential +-60 rad/s; classic attitude differential
 *   +-100 rad/s; collective correction (parameter domega_z_max; 0, the default: derived)
 *   +-(omega_max - w_h - 60 - [100 in rotor mode]),
 *   i.e. +-168.3 rad/s (MMC) or +-68.3 rad/s (rotor mode): near level, every rotor
 *   reference then stays inside [0, omega_max] before the mixer's clamp
 *   (rotor mode: 427.6 +- (68.3 + 100 + 60) = [199.3, 655.9]).
 *
 * DESIGN CHECK of the nominal gains (continuous loops, rotor lag 1/(T_r s + 1),
 * T_r = 0.2 s, Table 1 values, I_zz = 12; margins from the exact frequency
 * response; a 1.5 T_s delay for ZOH plus computation changes them by < 3 deg):
 *   height, inner (climb rate): plant 8 b_f w_h / M = 0.04588 (m/s^2)/(rad/s)
 *     over s (T_r s + 1); PI Kp_vz = 40, Ki_vz = 10: crossover 1.75 rad/s, PM 62.6 deg.
 *   height, outer: Kp_z = 1.0 on the closed inner loop: crossover 1.09 rad/s, PM 54.5
 *     deg.  Sensible, though the loops are only a factor 1.6 apart; Kp_z = 0.5
 *     (0.56 rad/s, PM 74 deg) or Kp_vz = 80 (inner 3.1 rad/s, PM 56; outer PM 73)
 *     would separate them better.
 *   yaw, inner (rate): plant 8 b_m b_f w_h / I_zz = 0.0013 (rad/s^2)/(rad/s) over
 *     s (T_r s + 1); Kp_yaw_rate = 400: crossover 0.52 rad/s, PM 84 deg.
 *   yaw, outer: Kp_yaw = 0.2: crossover 0.19 rad/s, PM 70 deg.  Stable and well
 *     damped but slow (yaw time constant about 5 s); the rotor lag allows
 *     Kp_yaw_rate = 1000, Kp_yaw = 0.5 (1.26 rad/s PM 76 deg; 0.48 rad/s PM 69 deg).
 *     The +-60 rad/s differential bounds yaw acceleration to 0.078 rad/s^2 anyway.
 *   classic attitude, pitch (48): 4 b_f w_0 L / (nu I_yy) = 0.1095 (rad/s^2)/(rad/s);
 *     Kp_in_rotor = 20: crossover 2.03 rad/s, PM 67.9 deg; Kp_out_rotor = 0.8:
 *     crossover 0.79 rad/s, PM 69.0 deg (roll with I_xx: 1.95 rad/s 68.7 deg;
 *     0.79 rad/s 68.2 deg).  Sensible.
 * tests/controllers/ctl_design_test.c recomputes these margins.
 */
#ifndef CTL_FLIGHT_H
#define CTL_FLIGHT_H

#include "ctl_adapt.h"
#include "ctl_attitude.h"
#include "ctl_height.h"
#include "ctl_hybrid.h"
#include "ctl_mixer.h"
#include "ctl_position.h"
#include "ctl_yaw.h"
#include "mmc_params.h"

typedef enum ctl_att_mode {
  CTL_ATT_MMC = 0,   /* roll/pitch by moving masses */
  CTL_ATT_ROTOR = 1, /* roll/pitch by differential rotor speed (classic) */
  CTL_ATT_HYBRID = 2, /* masses for the fast part, a slow rotor differential for the steady part (ctl_hybrid.h) */
  CTL_ATT_ADAPTIVE = 3, /* masses, Kp_in scheduled on an online estimate of the rate plant (ctl_adapt.h) */
} ctl_att_mode;

/* The configuration, read once by ctl_flight_init; the controller keeps no copy
 * of it.  One set of attitude gains for both axes: per-axis gains are set after
 * init with the setters. */
typedef struct ctl_flight_cfg {
  ctl_att_mode mode;
  double T_s;                  /* controller sample time, s */
  double Kp_out, Kp_in;        /* attitude cascade gains of the active mode */
  double Ki_out;               /* angle integral gain, 1/s^2 (0 = off) */
  double T_f;                  /* rate low-pass time constant, s (0 = off) */
  double u_max_m;              /* mass reference saturation (dl), m */
  double domega_att_max_rad_s; /* differential rotor speed bound, classic mode */
  double Kp_z, Ki_z, Kd_z, Kp_vz, Ki_vz, Kd_vz;
  double vz_max_m_s;           /* climb-rate reference bound */
  double Kp_yaw, Kd_yaw, Kp_yaw_rate;
  double domega_yaw_max_rad_s; /* yaw differential bound */
  double omega_hover_rad_s;    /* sqrt(M g / (4 b_f)) */
  double omega_max_rad_s;      /* rotor speed references clamped to [0, this] */
  int height_enabled;          /* 0: collective held at hover */
  int yaw_enabled;             /* 0: no yaw differential */
  /* added */
  double domega_z_max_rad_s;   /* collective correction bound of the climb-rate PID, rad/s */
  double T_d_vz_s;             /* low-pass time constant of the climb-rate D term, s */
  double tilt_cos_min;         /* lower bound of cos(phi) cos(theta) in tilt compensation */
  /* the horizontal position loop (ctl_position.h), off unless position_enabled */
  int position_enabled;        /* 1: roll and pitch references from the position loop */
  ctl_position_cfg position;   /* its gains and bounds */
  /* hybrid mode: the slow rotor path (ctl_hybrid.h), bounded by domega_att_max_rad_s */
  double K_h;                  /* (rad/s) per (m s): omega_h mmc_params_mass_rotor_ratio */
  double K_o;                  /* (rad/s) per m: mmc_params_mass_rotor_ratio (the overflow) */
  /* adaptive mode: the estimator and schedule of each axis (ctl_adapt.h), roll then pitch */
  ctl_adapt_cfg adapt[2];
} ctl_flight_cfg;

/* Fill cfg from the canonical parameters for a mode. */
void ctl_flight_cfg_from_params(const mmc_params* p, ctl_att_mode mode, ctl_flight_cfg* cfg);

typedef struct ctl_flight_input {
  double euler_rad[3];     /* measured roll, pitch, yaw */
  double rate_b_rad_s[3];  /* measured body rates */
  double height_m;         /* measured height (world z) */
  double vz_m_s;           /* measured climb rate */
  double ref_euler_rad[3]; /* roll, pitch, yaw references */
  double ref_height_m;
  double u_att_add[2];     /* added to the roll, pitch commands before saturation
                              (excitation for frequency-response experiments; 0 normally) */
  /* added, for user controllers (ctl_plugin.h) and the position loop (pos_w_m, vel_w_m_s x and y,
     read only when it is enabled); the built-in attitude, height and yaw loops do not read them */
  double t_s;              /* time of the tick */
  double pos_w_m[3];       /* vehicle origin, world (z: the measured height_m) */
  double vel_w_m_s[3];     /* its velocity (z: the measured vz_m_s) */
  double mass_pos_m[4];    /* mass displacements x1, y2, x3, y4 */
  double omega_rad_s[4];   /* rotor speeds */
  /* the position loop's references (read only when it is enabled) */
  double ref_xy_m[2];      /* horizontal position reference, world x, y */
  double ref_vel_xy_m_s[2];/* the reference's own velocity (feed-forward; 0 for a fixed point) */
  double ref_acc_xy_m_s2[2];/* the reference's own acceleration (feed-forward) */
} ctl_flight_input;

typedef struct ctl_flight_output {
  double mass_ref_m[4];       /* x1, y2, x3, y4 references, m */
  double omega_ref_rad_s[4];  /* rotor speed references, rad/s */
  double u_att[2];            /* roll, pitch commands (m in MMC mode, rad/s in rotor mode) */
  double rate_ref_rad_s[2];   /* roll, pitch rate references */
  /* added, for logs */
  double collective_rad_s;    /* collective speed w (tilt-compensated), rad/s */
  double domega_yaw_rad_s;    /* yaw differential, rad/s */
  double vz_ref_m_s;          /* climb-rate reference, m/s */
  double yaw_rate_ref_rad_s;  /* yaw-rate reference, rad/s */
  int n_rotor_clamped;        /* rotor references clamped by the mixer this tick */
  /* the position loop's, when it is enabled (else 0) */
  double euler_ref_rad[2];    /* the roll, pitch references it gave the attitude loops */
  double vel_ref_xy_m_s[2];   /* its horizontal velocity reference, world x, y */
  double domega_att_rad_s[2]; /* hybrid mode: the roll, pitch rotor differentials (else 0) */
} ctl_flight_output;

/* Attitude axes of ctl_flight (the index of att[], u_att[], euler_rad[]). */
enum { CTL_AXIS_ROLL = 0, CTL_AXIS_PITCH = 1 };

/* The controller: the sub-controllers, which own the gains and the state of every
 * loop, and the loop switches (caller-owned, no allocation).  Read the fields
 * freely (logs); write them only through the functions below. */
typedef struct ctl_flight {
  ctl_att_mode mode;   /* from cfg at init */
  int height_enabled;  /* 0: collective held at hover, no tilt compensation */
  int yaw_enabled;     /* 0: no yaw differential */
  int position_enabled; /* 1: roll and pitch references from the position loop (fixed at init) */
  ctl_attitude att[2]; /* roll, pitch */
  ctl_position position;
  ctl_height height;
  ctl_yaw yaw;
  ctl_mixer mixer;
  ctl_hybrid hybrid[2]; /* roll, pitch: the slow rotor path (hybrid mode only) */
  ctl_adapt adapt[2];   /* roll, pitch: the estimator and schedule of Kp_in (adaptive mode only) */
} ctl_flight;

/* Copies cfg into the sub-controllers (both attitude axes get cfg's gains), takes
 * the loop switches and the mode from it, closes both angle loops, and resets. */
void ctl_flight_init(ctl_flight* c, const ctl_flight_cfg* cfg);
/* State cleared (integrators, filters, last outputs); gains, the angle-loop
 * open/closed modes and the height/yaw switches kept. */
void ctl_flight_reset(ctl_flight* c);
void ctl_flight_step(ctl_flight* c, const ctl_flight_input* in, ctl_flight_output* out);

/* ---- GAINS AT RUN TIME ----
 * Each gain has one owner, the field that ctl_flight_step reads; a setter writes
 * the owner and the owner's mirror if it has one, so after any setter no copy of a
 * gain disagrees with it.  The owners (axis = CTL_AXIS_ROLL or CTL_AXIS_PITCH):
 *   Kp_out              att[axis].outer.cfg.Kp   (mirror att[axis].cfg.Kp_out)
 *   Ki_out              att[axis].outer.cfg.Ki   (mirror att[axis].cfg.Ki_out)
 *   Kp_in               att[axis].cfg.Kp_in
 *   Kp_z, Ki_z, Kd_z    height.z_pid.cfg.Kp, .Ki, .Kd  (mirrors height.cfg.*_z; Ki_z, Kd_z fixed at init)
 *   Kp_vz, Ki_vz, Kd_vz height.vz_pid.cfg.Kp, .Ki, .Kd  (mirrors height.cfg.*_vz)
 *   Kp_yaw, Kd_yaw, Kp_yaw_rate yaw.cfg.Kp_yaw, .Kd_yaw, .Kp_yaw_rate (Kd_yaw fixed at init)
 *   angle loop open     att[axis].outer_open
 *   height / yaw loop   height_enabled / yaw_enabled
 * The height and yaw gains are set with ctl_height_set_* (&c->height, ...) and
 * ctl_yaw_set_* (&c->yaw, ...) (ctl_height.h, ctl_yaw.h).  A ctl_flight_cfg given
 * to ctl_flight_init (also the runner's own copy) is the initial configuration, not
 * a live value.
 *
 * Common rules: no allocation; a setter takes effect from the next ctl_flight_step;
 * a gain must be finite and >= 0 and axis 0 or 1, otherwise nothing changes and the
 * setter returns -1 (0 on success); getters return NAN for a bad axis.  Setting a
 * gain to the value it has changes no number: ctl_flight_step gives bit-identical
 * outputs for gains set by the setters and for the same gains given in cfg.
 */

/* Angle-loop P gain Kp_out (1/s) of one axis.  State kept: the angle integrator,
 * the rate filter.  Also accepted while the loop is open (acts when it closes). */
int ctl_flight_set_Kp_out(ctl_flight* c, int axis, double Kp_out);
/* Angle-loop I gain Ki_out (1/s^2) of one axis.  State kept: the integrator is in
 * rad/s, so the rate reference does not jump; only later increments change. */
int ctl_flight_set_Ki_out(ctl_flight* c, int axis, double Ki_out);
/* Rate-loop P gain Kp_in of one axis (m per rad/s in MMC mode, rad/s per rad/s in
 * rotor mode).  State kept: the rate filter, the angle integrator. */
int ctl_flight_set_Kp_in(ctl_flight* c, int axis, double Kp_in);
double ctl_flight_Kp_out(const ctl_flight* c, int axis);
double ctl_flight_Ki_out(const ctl_flight* c, int axis);
double ctl_flight_Kp_in(const ctl_flight* c, int axis);

/* Open (open != 0) or close (open == 0) the angle loop of one axis.  Open: the
 * angle PI is not run and contributes nothing: the rate reference is 0
 * (out->rate_ref_rad_s[axis] = 0) and u = sat( Kp_in (0 - PT1(rate)) + u_att_add ),
 * so the rate follows what the caller adds; for a rate reference r add
 * u_att_add[axis] = ctl_flight_u_add_for_rate(c, axis, r) = Kp_in r.  With Ki_out = 0
 * these are bit-identically the numbers of the old "Kp_out = 0" way of opening the
 * loop; with Ki_out > 0 the old way still integrated the angle error, the open mode
 * does not.  Kp_out and Ki_out are kept (not zeroed) and act again on closing.
 * State kept: while open the angle integrator is frozen (not run, not cleared) and
 * the rate filter runs; closing resumes from the frozen integrator (the trim against
 * a constant disturbance torque); ctl_flight_reset clears it.  After init both
 * angle loops are closed; reset keeps the mode. */
int ctl_flight_set_angle_loop_open(ctl_flight* c, int axis, int open);
int ctl_flight_angle_loop_open(const ctl_flight* c, int axis); /* 1 open, 0 closed, -1 bad axis */
/* The u_att_add that asks an open axis for the rate reference rate_ref_rad_s:
 * Kp_in rate_ref_rad_s with the Kp_in of the moment (so set Kp_in first; NAN for a
 * bad axis).  Changes nothing. */
double ctl_flight_u_add_for_rate(const ctl_flight* c, int axis, double rate_ref_rad_s);

/* Switch the height / yaw loop on (enabled != 0) or off.  Off: the height loop is
 * not run, the collective is the hover speed (no tilt compensation) and
 * out->vz_ref_m_s = 0; the yaw loop is not run, the differential is 0 and
 * out->yaw_rate_ref_rad_s = 0.  Gains kept.  State: switching off keeps the loop's
 * state (unused while off); switching an off loop on clears it (ctl_height_reset /
 * ctl_yaw_reset: no integrator from an earlier phase, no derivative kick from an
 * old climb rate), so the loop starts as after init.  Switching to the current
 * setting changes nothing.  Same as cfg.height_enabled / cfg.yaw_enabled at init. */
void ctl_flight_set_height_enabled(ctl_flight* c, int enabled);
void ctl_flight_set_yaw_enabled(ctl_flight* c, int enabled);
int ctl_flight_height_enabled(const ctl_flight* c); /* 1 on, 0 off */
int ctl_flight_yaw_enabled(const ctl_flight* c);

#endif
