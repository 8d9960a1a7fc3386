/* ctl_attitude: one attitude axis (roll or pitch), a cascade
 *
 *   angle error e = ref - angle
 *   -> outer PI:  rate_ref = Kp_out e + Ki_out sum(T_s e)      (Ki_out = 0: plain P)
 *   -> inner P:   u = sat( Kp_in (rate_ref - PT1_{T_f}(rate)) + u_add,  +-u_max )
 *
 * u is a mass position reference (m, u_max = dl) in MMC mode, a differential rotor
 * speed (rad/s) in classic rotor mode.  Positive u gives a positive moment on the
 * axis (the mixer sees to that), so every gain is positive.  The outer integrator
 * uses conditional integration against the saturation of u itself (anti-windup
 * across the cascade, see ctl_pid.h).
 *
 * Angle loop open (ctl_attitude_set_outer_open): the angle PI is not run, the rate
 * reference is 0 and u = sat( Kp_in (0 - PT1(rate)) + u_add ): the command comes
 * only from the rate feedback and what the caller adds.  A rate reference r is
 * then u_add = Kp_in r (the same numbers as the old "Kp_out = 0" way of opening the
 * loop when Ki_out = 0; with Ki_out > 0 the old way kept integrating the angle,
 * the open mode does not).
 *
 * Who owns which gain (the field the tick reads):
 *   Kp_out  outer.cfg.Kp     Ki_out  outer.cfg.Ki     Kp_in  cfg.Kp_in
 * cfg.Kp_out and cfg.Ki_out are mirrors of outer.cfg.Kp / outer.cfg.Ki, kept equal
 * by the setters below.  Change gains only through the setters.
 */
#ifndef CTL_ATTITUDE_H
#define CTL_ATTITUDE_H

#include "ctl_pid.h"
#include "ctl_pt1.h"

typedef struct ctl_attitude_cfg {
  double Kp_out;      /* angle loop P gain, (rad/s)/rad = 1/s */
  double Ki_out;      /* angle loop I gain, 1/s^2 (0 = off) */
  double Kp_in;       /* rate loop P gain, command units per rad/s */
  double T_f_s;       /* low-pass time constant on the measured rate, s (0 = off) */
  double u_max;       /* command bound, +-u_max (m or rad/s) */
  double T_s;         /* sample time, s */
} ctl_attitude_cfg;

typedef struct ctl_attitude {
  ctl_attitude_cfg cfg;
  ctl_pid outer;        /* angle PI (no own limits; held by the saturation of u) */
  ctl_pt1 rate_filter;  /* PT1 on the measured rate */
  double rate_ref_rad_s;  /* last rate reference */
  double rate_f_rad_s;    /* last filtered rate */
  double u;               /* last command (saturated) */
  double u_unsat;         /* last command before the saturation */
  int sat;                /* last saturation of u: -1, 0, +1 */
  int outer_open;         /* 1: angle loop open (a mode, kept by reset; 0 after init) */
} ctl_attitude;

void ctl_attitude_init(ctl_attitude* a, const ctl_attitude_cfg* cfg); /* reset included */
void ctl_attitude_reset(ctl_attitude* a);                             /* state cleared, cfg kept */

/* One tick: returns the saturated command u; u_add is added before saturation. */
double ctl_attitude_step(ctl_attitude* a, double ref_rad, double angle_rad, double rate_rad_s,
                         double u_add);

/* Gain setters: each writes the owner of its gain (and its mirror in cfg), and
 * keeps the state (the angle integrator, which is in rad/s, so a new Ki_out does
 * not make the rate reference jump; the rate filter; the last outputs).  They take
 * effect from the next tick, also while the angle loop is open (the stored Kp_out
 * and Ki_out act again when it closes).  A gain must be finite and >= 0:
 * otherwise nothing changes and -1 is returned; 0 on success.  No allocation. */
int ctl_attitude_set_Kp_out(ctl_attitude* a, double Kp_out); /* angle P, 1/s */
int ctl_attitude_set_Ki_out(ctl_attitude* a, double Ki_out); /* angle I, 1/s^2 */
int ctl_attitude_set_Kp_in(ctl_attitude* a, double Kp_in);   /* rate P, command per rad/s */

/* Open (open != 0) or close (open == 0) the angle loop; see the top of the file.
 * The state is kept: while open, the angle integrator is frozen (neither run nor
 * cleared) and the rate filter keeps running; on closing, the angle PI resumes
 * from the frozen integrator (it holds the trim against a constant disturbance
 * torque).  Call ctl_attitude_reset to start from zero instead.  Gains untouched. */
void ctl_attitude_set_outer_open(ctl_attitude* a, int open);

#endif
