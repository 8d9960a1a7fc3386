/* ctl_yaw: yaw by rotor-speed differential (drag moments).
 *
 *   e        = wrap_pi(psi_ref - psi)            (shortest way round, [-pi, pi])
 *   r_ref    = Kp_yaw e - Kd_yaw r               (Kd_yaw: D on the measured rate, the error's
 *                                                derivative for a held reference; 0 = P)
 *   dO_psi   = sat( Kp_yaw_rate (r_ref - r), +-domega_max )
 *
 * dO_psi > 0 speeds rotors 1, 3 (drag sign +1) and slows 2, 4: positive yaw moment.
 * The controller has no state beyond its last outputs.
 * Gains: cfg.Kp_yaw, cfg.Kd_yaw and cfg.Kp_yaw_rate are the only copies (the tick reads them);
 * change them only through the setters below.
 */
#ifndef CTL_YAW_H
#define CTL_YAW_H

typedef struct ctl_yaw_cfg {
  double Kp_yaw;            /* yaw angle P gain, 1/s */
  double Kd_yaw;            /* yaw angle D gain (on the measured rate), 1 */
  double Kp_yaw_rate;       /* yaw rate P gain, (rad/s)/(rad/s) */
  double domega_max_rad_s;  /* differential bound, +-, rad/s */
} ctl_yaw_cfg;

typedef struct ctl_yaw {
  ctl_yaw_cfg cfg;
  double err_rad;          /* last wrapped yaw error */
  double rate_ref_rad_s;   /* last yaw-rate reference */
  double domega_rad_s;     /* last differential */
} ctl_yaw;

void ctl_yaw_init(ctl_yaw* y, const ctl_yaw_cfg* cfg); /* reset included */
void ctl_yaw_reset(ctl_yaw* y);                        /* state cleared, cfg kept */

/* One tick: returns the differential dO_psi, rad/s. */
double ctl_yaw_step(ctl_yaw* y, double ref_rad, double yaw_rad, double yaw_rate_rad_s);

/* Gain setters: write cfg.Kp_yaw / cfg.Kp_yaw_rate, effective from the next tick;
 * the last outputs are kept (there is no other state).  A gain must be finite and
 * >= 0: otherwise nothing changes and -1 is returned; 0 on success.  No allocation. */
int ctl_yaw_set_Kp_yaw(ctl_yaw* y, double Kp_yaw);           /* yaw angle P, 1/s */
int ctl_yaw_set_Kp_yaw_rate(ctl_yaw* y, double Kp_yaw_rate); /* yaw rate P, (rad/s)/(rad/s) */

/* An angle wrapped to [-pi, pi]. */
double ctl_wrap_pi(double a_rad);

#endif
