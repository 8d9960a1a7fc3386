#include "ctl_position.h"

#include <math.h>
#include <string.h>

void ctl_position_init(ctl_position* c, const ctl_position_cfg* cfg) {
  c->cfg = *cfg;
  ctl_position_reset(c);
}

void ctl_position_reset(ctl_position* c) {
  ctl_position_cfg cfg = c->cfg;
  memset(c, 0, sizeof *c);
  c->cfg = cfg;
}

/* v scaled down to norm at most lim (direction kept); returns 1 when it was scaled. */
static int limit_norm(double v[2], double lim) {
  double n = hypot(v[0], v[1]);
  if (!(n > lim)) return 0;
  double k = lim / n;
  v[0] *= k;
  v[1] *= k;
  return 1;
}

void ctl_position_step(ctl_position* c, const double pos_m[2], const double vel_m_s[2], const double ref_pos_m[2],
                       const double vel_ff_m_s[2], const double acc_ff_m_s2[2], double yaw_rad,
                       double euler_ref_rad[2]) {
  const ctl_position_cfg* k = &c->cfg;
  double vr[2], e[2], a[2];
  for (int i = 0; i < 2; i++) vr[i] = k->Kp_xy * (ref_pos_m[i] - pos_m[i]) + (vel_ff_m_s ? vel_ff_m_s[i] : 0.0);
  limit_norm(vr, k->v_max_m_s);
  for (int i = 0; i < 2; i++) {
    e[i] = vr[i] - vel_m_s[i];
    a[i] = (acc_ff_m_s2 ? acc_ff_m_s2[i] : 0.0) + k->Kp_vxy * e[i] + c->integ_m_s2[i];
  }
  double a_max = k->g * tan(k->tilt_max_rad);
  int sat = limit_norm(a, a_max);
  /* conditional integration: while at the bound, only an increment pointing back inside (against
   * the acceleration asked for) is taken */
  double push = e[0] * a[0] + e[1] * a[1];
  if (!sat || push < 0.0)
    for (int i = 0; i < 2; i++) c->integ_m_s2[i] += k->Ki_vxy * k->T_s * e[i];
  limit_norm(c->integ_m_s2, a_max); /* the integrator alone never asks for more than the bound */
  double cy = cos(yaw_rad), sy = sin(yaw_rad);
  double a_f = cy * a[0] + sy * a[1];
  double a_l = -sy * a[0] + cy * a[1];
  double pitch = atan(a_f / k->g);
  double roll = atan(-a_l * cos(pitch) / k->g);
  euler_ref_rad[0] = roll;
  euler_ref_rad[1] = pitch;
  for (int i = 0; i < 2; i++) {
    c->vel_ref_m_s[i] = vr[i];
    c->acc_ref_m_s2[i] = a[i];
    c->euler_ref_rad[i] = euler_ref_rad[i];
  }
  c->saturated = sat;
}
