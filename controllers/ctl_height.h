/* ctl_height: height by collective rotor speed.
 *
 *   vz_ref = PID_z(h_ref, h)         (Kp_z, Ki_z, Kd_z on measurement; +-vz_max; Ki_z = Kd_z = 0:
 *                                     sat( Kp_z (h_ref - h), +-vz_max ), the P of our design)
 *   dO_z   = PID_vz(vz_ref, vz)      (Kp_vz, Ki_vz, Kd_vz on measurement; +-domega_max)
 *   w      = (omega_hover + dO_z) / sqrt( max(cos(phi) cos(theta), c_min) )
 *
 * omega_hover = sqrt(M g / (4 b_f)) carries the weight; the tilt compensation
 * divides the collective thrust (prop. to w^2) by cos(phi) cos(theta), so that its
 * vertical part stays the same when the vehicle tilts.  c_min bounds the
 * compensation (c_min = 0.5: at most a factor sqrt(2) on the speed).
 *
 * Who owns which gain (the field the tick reads):
 *   Kp_z, Ki_z, Kd_z  z_pid.cfg.Kp, .Ki, .Kd     Kp_vz, Ki_vz, Kd_vz  vz_pid.cfg.Kp, .Ki, .Kd
 * cfg's copies of them are mirrors, kept equal by the setters below.
 * Change gains only through the setters.
 */
#ifndef CTL_HEIGHT_H
#define CTL_HEIGHT_H

#include "ctl_pid.h"

typedef struct ctl_height_cfg {
  double Kp_z;               /* height P gain, 1/s */
  double Ki_z;               /* height I gain, 1/s^2 (0 = off) */
  double Kd_z;               /* height D gain (on measurement, filtered by T_d_s), 1 (0 = off) */
  double Kp_vz;              /* climb-rate P gain, (rad/s)/(m/s) */
  double Ki_vz;              /* climb-rate I gain, (rad/s)/m */
  double Kd_vz;              /* climb-rate D gain (on measurement), (rad/s)/(m/s^2) */
  double T_d_s;              /* low-pass time constant of the D term, s (0 = off) */
  double vz_max_m_s;         /* climb-rate reference bound */
  double domega_max_rad_s;   /* collective correction bound, +-, rad/s */
  double omega_hover_rad_s;  /* hover speed sqrt(M g / (4 b_f)) */
  double tilt_cos_min;       /* lower bound of cos(phi) cos(theta) in the compensation */
  double T_s;                /* sample time, s */
} ctl_height_cfg;

typedef struct ctl_height {
  ctl_height_cfg cfg;
  ctl_pid z_pid;          /* height PID (its output: the climb-rate reference) */
  ctl_pid vz_pid;         /* climb-rate PID */
  double vz_ref_m_s;      /* last climb-rate reference */
  double domega_rad_s;    /* last PID correction dO_z */
  double tilt_factor;     /* last 1 / sqrt(cos(phi) cos(theta)) (bounded) */
} ctl_height;

void ctl_height_init(ctl_height* h, const ctl_height_cfg* cfg); /* reset included */
void ctl_height_reset(ctl_height* h);                           /* state cleared, cfg kept */

/* One tick: returns the collective rotor speed w, rad/s. */
double ctl_height_step(ctl_height* h, double ref_height_m, double height_m, double vz_m_s,
                       double roll_rad, double pitch_rad);

/* Gain setters: each writes the owner of its gain (and its mirror in cfg) and
 * keeps the state (the climb-rate integrator, in rad/s, so a new Ki_vz does not
 * make the collective jump; the D filter and the previous climb rate; the last
 * outputs).  Effective from the next tick.  A gain must be finite and >= 0:
 * otherwise nothing changes and -1 is returned; 0 on success.  No allocation. */
int ctl_height_set_Kp_z(ctl_height* h, double Kp_z);   /* height P, 1/s */
int ctl_height_set_Kp_vz(ctl_height* h, double Kp_vz); /* climb-rate P, (rad/s)/(m/s) */
int ctl_height_set_Ki_vz(ctl_height* h, double Ki_vz); /* climb-rate I, (rad/s)/m */
int ctl_height_set_Kd_vz(ctl_height* h, double Kd_vz); /* climb-rate D, (rad/s)/(m/s^2) */

/* 1 / sqrt(max(cos(roll) cos(pitch), c_min)): the speed factor of tilt compensation. */
double ctl_tilt_factor(double roll_rad, double pitch_rad, double c_min);

#endif
