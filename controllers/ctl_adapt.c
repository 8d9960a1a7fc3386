#include "ctl_adapt.h"

#include <math.h>

void ctl_adapt_init(ctl_adapt* a, const ctl_adapt_cfg* cfg) {
  a->cfg = *cfg;
  ctl_adapt_reset(a);
}

void ctl_adapt_reset(ctl_adapt* a) {
  const ctl_adapt_cfg* k = &a->cfg;
  a->fw[0] = a->fw[1] = a->fx[0] = a->fx[1] = 0.0;
  a->last_rate = a->last_mass = 0.0;
  a->started = 0;
  a->theta[0] = 2.0 * k->m * k->g / k->I0_kgm2;
  a->theta[1] = -2.0 * k->m * k->z0_m * k->w_s_rad_s * k->w_s_rad_s / k->I0_kgm2;
  a->P[0][0] = a->P[1][1] = k->p0;
  a->P[0][1] = a->P[1][0] = 0.0;
  a->I_kgm2 = k->I0_kgm2;
  a->z_m = k->z0_m;
  a->Kp_in = k->Kp_in0;
  a->n_updates = 0;
}

double ctl_adapt_gain(const ctl_adapt_cfg* k, double I_kgm2, double z_m) {
  double w2 = k->w_s_rad_s * k->w_s_rad_s;
  return k->Kp_in0 * (I_kgm2 / k->I0_kgm2) * (k->g + k->z0_m * w2) / (k->g + z_m * w2);
}

/* x+ = Phi x + Gamma u for F(s) = w^2 / (s + w)^2 in the states (F u, s F u), ZOH of u over h:
 * Phi = e^{-wh} [[1 + wh, h], [-w^2 h, 1 - wh]], Gamma = (1 - e^{-wh} (1 + wh), w^2 h e^{-wh}). */
static void svf_step(double x[2], double u, double w, double h) {
  double e = exp(-w * h), p = x[0], v = x[1];
  x[0] = e * ((1.0 + w * h) * p + h * v) + (1.0 - e * (1.0 + w * h)) * u;
  x[1] = e * (-w * w * h * p + (1.0 - w * h) * v) + w * w * h * e * u;
}

/* From the last sample u0 to this one u1 over h: the input taken as the straight line between them
 * (first-order hold), in CTL_ADAPT_SUB held pieces at their midpoints.  A held input would lag the
 * samples by h / 2 and bend the second derivative of a servo-fast signal by some 10 %. */
enum { CTL_ADAPT_SUB = 10 };
static void svf_advance(double x[2], double u0, double u1, double w, double h) {
  for (int i = 0; i < CTL_ADAPT_SUB; i++)
    svf_step(x, u0 + (u1 - u0) * (i + 0.5) / CTL_ADAPT_SUB, w, h / CTL_ADAPT_SUB);
}

double ctl_adapt_step(ctl_adapt* a, double rate_rad_s, double mass_m) {
  const ctl_adapt_cfg* k = &a->cfg;
  const double w = k->w_f_rad_s, ws2 = k->w_s_rad_s * k->w_s_rad_s;
  if (a->started) {
    svf_advance(a->fw, a->last_rate, rate_rad_s, w, k->T_s);
    svf_advance(a->fx, a->last_mass, mass_m, w, k->T_s);
  }
  a->started = 1;
  a->last_rate = rate_rad_s;
  a->last_mass = mass_m;
  /* the regression at the filters' present states: y = s F rate, phi = (F x, s^2 F x / w_s^2) with
   * s^2 F x = w^2 (x - F x) - 2 w s F x (the filter's own equation) */
  double y = a->fw[1];
  double phi[2] = {a->fx[0], (w * w * (mass_m - a->fx[0]) - 2.0 * w * a->fx[1]) / ws2};
  if (hypot(phi[0], phi[1]) >= k->phi_min) {
    double Pp[2] = {a->P[0][0] * phi[0] + a->P[0][1] * phi[1], a->P[1][0] * phi[0] + a->P[1][1] * phi[1]};
    double den = k->lambda + phi[0] * Pp[0] + phi[1] * Pp[1];
    double K[2] = {Pp[0] / den, Pp[1] / den};
    double err = y - (phi[0] * a->theta[0] + phi[1] * a->theta[1]);
    a->theta[0] += K[0] * err;
    a->theta[1] += K[1] * err;
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) a->P[i][j] = (a->P[i][j] - K[i] * Pp[j]) / k->lambda;
    double tr = a->P[0][0] + a->P[1][1];
    if (tr > k->p_max)
      for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) a->P[i][j] *= k->p_max / tr;
    a->n_updates++;
    if (a->theta[0] > 0.0) { /* a physical estimate (a = 2 m g / I > 0); else keep the last */
      a->I_kgm2 = 2.0 * k->m * k->g / a->theta[0];
      a->z_m = -a->theta[1] * k->g / (a->theta[0] * ws2);
    }
  }
  double target = ctl_adapt_gain(k, a->I_kgm2, a->z_m);
  if (!(target == target)) target = a->Kp_in; /* NaN (z at the singular g + z w_s^2 = 0): hold */
  target = fmin(fmax(target, k->kp_lo * k->Kp_in0), k->kp_hi * k->Kp_in0);
  double alpha = k->T_k_s > 0.0 ? 1.0 - exp(-k->T_s / k->T_k_s) : 1.0;
  a->Kp_in += alpha * (target - a->Kp_in);
  return a->Kp_in;
}
