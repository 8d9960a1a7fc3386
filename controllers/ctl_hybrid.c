#include "ctl_hybrid.h"

#include <math.h>

void ctl_hybrid_init(ctl_hybrid* h, const ctl_hybrid_cfg* cfg) {
  h->cfg = *cfg;
  ctl_hybrid_reset(h);
}

void ctl_hybrid_reset(ctl_hybrid* h) { h->integral_rad_s = h->domega_rad_s = 0.0; }

double ctl_hybrid_step(ctl_hybrid* h, double u_m, double u_c_m) {
  const double max = h->cfg.domega_max_rad_s;
  h->domega_rad_s = fmin(fmax(h->integral_rad_s + h->cfg.K_o * (u_c_m - u_m), -max), max);
  h->integral_rad_s = fmin(fmax(h->integral_rad_s + h->cfg.T_s * h->cfg.K_h * u_m, -max), max);
  return h->domega_rad_s;
}
