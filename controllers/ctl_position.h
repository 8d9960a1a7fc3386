/* ctl_position: horizontal position and velocity over the attitude cascade.
 *
 *   v_ref = Kp_xy (p_ref - p) + v_ff,   |v_ref| <= v_max   (a 2-vector, its norm limited:
 *                                                           the direction is kept)
 *   a     = a_ff + Kp_vxy (v_ref - v) + I,     I_{k+1} = I_k + Ki_vxy T_s (v_ref - v)
 *           |a| <= g tan(tilt_max)     (norm limited; anti-windup: the integrator does not
 *                                       move while a is at the bound, unless the error pulls
 *                                       it back inside)
 *   in the heading frame (rotated by the yaw psi):  a_f =  cos(psi) a_x + sin(psi) a_y
 *                                                   a_l = -sin(psi) a_x + cos(psi) a_y
 *   pitch_ref = atan(a_f / g),  roll_ref = atan(-a_l cos(pitch_ref) / g)
 * The last line inverts the thrust direction R e3 = (c(psi) c(phi) s(theta) + s(psi) s(phi),
 * s(psi) c(phi) s(theta) - c(psi) s(phi), c(phi) c(theta)) of the ZYX Euler angles (MODEL.md
 * section 8) with the vertical thrust held at M g by the height loop: a positive pitch
 * accelerates along the heading, a positive roll to its right (-y at psi = 0).  The height
 * loop's tilt compensation keeps the vertical thrust; the tilt bound keeps the roll and pitch
 * references within tilt_max each.
 *
 * Gains (design check: docs/MODEL.md section 5, tests/controllers/ctl_position_design_test.c):
 * with the nominal cascade (attitude loop crossover 1.28 rad/s, PM 57 deg) the velocity loop
 * (Kp_vxy 0.7, Ki_vxy 0.05) crosses over at 0.73 rad/s (PM 52 deg, GM 2.5) and the position loop
 * (Kp_xy 0.2) at 0.22 rad/s (PM 73 deg, GM 4.2).  Pure C, no MuJoCo, no allocation.
 */
#ifndef CTL_POSITION_H
#define CTL_POSITION_H

typedef struct ctl_position_cfg {
  double Kp_xy;      /* position P gain: velocity reference per position error, 1/s */
  double Kp_vxy;     /* velocity P gain: acceleration per velocity error, 1/s */
  double Ki_vxy;     /* velocity I gain, 1/s^2 */
  double v_max_m_s;  /* horizontal speed bound of the velocity reference, m/s */
  double tilt_max_rad; /* bound of the tilt the acceleration may ask for, rad (< pi/2) */
  double g;          /* gravity, m/s^2 */
  double T_s;        /* sample time, s */
} ctl_position_cfg;

typedef struct ctl_position {
  ctl_position_cfg cfg;
  double integ_m_s2[2];   /* the velocity integrators, world x, y, m/s^2 */
  /* last outputs (for logs) */
  double vel_ref_m_s[2];  /* velocity reference, world x, y */
  double acc_ref_m_s2[2]; /* acceleration asked for, world x, y (after the tilt bound) */
  double euler_ref_rad[2];/* roll, pitch references */
  int saturated;          /* 1: the acceleration was at the tilt bound this tick */
} ctl_position;

void ctl_position_init(ctl_position* c, const ctl_position_cfg* cfg); /* reset included */
void ctl_position_reset(ctl_position* c);                             /* state cleared, cfg kept */

/* One tick: position and velocity (world x, y), their references (vel_ff_m_s, acc_ff_m_s2: the
 * reference's own velocity and acceleration, feed-forwards of a moving reference; NULL = 0), the
 * yaw; writes the roll and pitch references. */
void ctl_position_step(ctl_position* c, const double pos_m[2], const double vel_m_s[2], const double ref_pos_m[2],
                       const double vel_ff_m_s[2], const double acc_ff_m_s2[2], double yaw_rad,
                       double euler_ref_rad[2]);

#endif
