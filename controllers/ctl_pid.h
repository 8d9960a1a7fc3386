/* ctl_pid: discrete PID with output limits, anti-windup and derivative on
 * measurement (optionally low-pass filtered).
 *
 *   e_k = ref_k - meas_k
 *   u_k = sat( Kp e_k + I_k + D_k )
 *   I_{k+1} = I_k + Ki T_s e_k         (I(z)/E(z) = Ki T_s / (z - 1), the forward-
 *                                       Euler integrator that MODEL.md's (61) uses)
 *   D_k = PT1_{T_d}( -Kd (meas_k - meas_{k-1}) / T_s )   (0 on the first tick)
 *
 * Anti-windup (when cfg.anti_windup is set): conditional integration.  The
 * integrator does not move while the output, or a downstream actuator that the
 * output drives with positive gain, is saturated in the direction the error
 * would push it; it is also clamped to [out_min, out_max].  So after a long
 * saturation the output leaves it as soon as the error changes sign.
 * With anti_windup = 0 the integrator is the naive one (for comparison).
 *
 * Two ways to run a tick:
 *   ctl_pid_step(c, ref, meas)                      output and integrate in one call
 *   ctl_pid_output(c, ref, meas); ... ctl_pid_integrate(c, downstream_sat)
 * the second when a later stage (a cascade's inner loop) saturates.
 */
#ifndef CTL_PID_H
#define CTL_PID_H

#include <math.h>

#include "ctl_pt1.h"
#include "mmc_units.h" /* mmc_clamp */

typedef struct ctl_pid_cfg {
  double Kp;        /* proportional gain, output units per error unit */
  double Ki;        /* integral gain, output units per (error unit s) */
  double Kd;        /* derivative gain, output units per (error unit / s) */
  double T_d_s;     /* derivative low-pass time constant, s (0 = no filter) */
  double T_s;       /* sample time, s */
  double out_min;   /* output lower bound (may be -INFINITY) */
  double out_max;   /* output upper bound (may be +INFINITY) */
  int anti_windup;  /* 1: conditional integration + integrator clamp; 0: naive */
} ctl_pid_cfg;

typedef struct ctl_pid {
  ctl_pid_cfg cfg;
  ctl_pt1 d_filter;  /* derivative filter (T_d_s) */
  double integ;      /* integral term I_k, output units */
  double prev_meas;  /* measurement of the previous tick */
  double e;          /* error of the current tick */
  int sat;           /* output saturation of the current tick: -1 low, 0 none, +1 high */
  int started;       /* 0 until the first tick (no derivative kick) */
  double p, d;       /* last P and D terms, output units (for logs) */
} ctl_pid;

void ctl_pid_init(ctl_pid* c, const ctl_pid_cfg* cfg); /* reset included */
void ctl_pid_reset(ctl_pid* c);                        /* state cleared, cfg kept */

/* Full tick: output, then integrate (own saturation only). */
double ctl_pid_step(ctl_pid* c, double ref, double meas);

/* Phase 1: output of this tick, no integration. */
double ctl_pid_output(ctl_pid* c, double ref, double meas);
/* Phase 2: integrate this tick's error.  downstream_sat: -1 / +1 when a stage
 * after the PID (driven with positive gain) sits at its lower / upper bound. */
void ctl_pid_integrate(ctl_pid* c, int downstream_sat);

/* Gain setters.  Each writes the one field that the tick reads (cfg.Kp, cfg.Ki,
 * cfg.Kd: the PID is the owner of its gains) and keeps the state: the integral
 * term integ is stored in output units (the sum of Ki T_s e), so a new Ki changes
 * only future increments and the output does not jump; the D filter and the
 * previous measurement are kept.  A gain must be finite and >= 0 (the
 * anti-windup assumes Ki >= 0): otherwise nothing changes and -1 is returned;
 * 0 on success.  No allocation. */
int ctl_pid_set_Kp(ctl_pid* c, double Kp);
int ctl_pid_set_Ki(ctl_pid* c, double Ki);
int ctl_pid_set_Kd(ctl_pid* c, double Kd);

/* 1 when g is a usable gain (finite, >= 0), else 0; shared by the setters. */
static inline int ctl_gain_ok(double g) { return g >= 0.0 && isfinite(g); }

/* A setter's body: *gain = g and 0 when g is usable (ctl_gain_ok), else -1 and *gain unchanged. */
static inline int ctl_gain_set(double* gain, double g) {
  if (!ctl_gain_ok(g)) return -1;
  *gain = g;
  return 0;
}


#endif
