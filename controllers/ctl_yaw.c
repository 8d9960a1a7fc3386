#include "ctl_yaw.h"

#include <math.h>

#include "ctl_pid.h"
#include "mmc_units.h"

void ctl_yaw_init(ctl_yaw* y, const ctl_yaw_cfg* cfg) {
  y->cfg = *cfg;
  ctl_yaw_reset(y);
}

void ctl_yaw_reset(ctl_yaw* y) {
  y->err_rad = 0.0;
  y->rate_ref_rad_s = 0.0;
  y->domega_rad_s = 0.0;
}

double ctl_wrap_pi(double a_rad) {
  /* remainder() rounds to nearest, so the result is in [-pi, pi] */
  return remainder(a_rad, MMC_TWO_PI);
}

double ctl_yaw_step(ctl_yaw* y, double ref_rad, double yaw_rad, double yaw_rate_rad_s) {
  const ctl_yaw_cfg* k = &y->cfg;
  y->err_rad = ctl_wrap_pi(ref_rad - yaw_rad);
  y->rate_ref_rad_s = k->Kp_yaw * y->err_rad - k->Kd_yaw * yaw_rate_rad_s;
  y->domega_rad_s = mmc_clamp(k->Kp_yaw_rate * (y->rate_ref_rad_s - yaw_rate_rad_s),
                              -k->domega_max_rad_s, k->domega_max_rad_s);
  return y->domega_rad_s;
}

int ctl_yaw_set_Kp_yaw(ctl_yaw* y, double Kp_yaw) { return ctl_gain_set(&y->cfg.Kp_yaw, Kp_yaw); }

int ctl_yaw_set_Kp_yaw_rate(ctl_yaw* y, double Kp_yaw_rate) { return ctl_gain_set(&y->cfg.Kp_yaw_rate, Kp_yaw_rate); }
