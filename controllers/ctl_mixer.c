#include "ctl_mixer.h"

void ctl_mixer_init(ctl_mixer* x, const ctl_mixer_cfg* cfg) { x->cfg = *cfg; }

void ctl_mixer_reset(ctl_mixer* x) { (void)x; }

void ctl_mixer_step(const ctl_mixer* x, const ctl_mixer_input* in, ctl_mixer_output* out) {
  const double w = in->collective_rad_s, y = in->domega_yaw_rad_s;
  double om[4];
  if (x->cfg.rotor_attitude) {
    for (int i = 0; i < 4; i++) out->mass_ref_m[i] = 0.0;
    om[0] = w - in->u_theta + y;
    om[1] = w + in->u_phi - y;
    om[2] = w + in->u_theta + y;
    om[3] = w - in->u_phi - y;
  } else {
    out->mass_ref_m[0] = in->u_theta;
    out->mass_ref_m[1] = -in->u_phi;
    out->mass_ref_m[2] = in->u_theta;
    out->mass_ref_m[3] = -in->u_phi;
    const double dp = in->domega_phi_rad_s, dt = in->domega_theta_rad_s;
    om[0] = w - dt + y;
    om[1] = w + dp - y;
    om[2] = w + dt + y;
    om[3] = w - dp - y;
  }
  out->n_clamped = 0;
  for (int i = 0; i < 4; i++) {
    double v = om[i];
    if (v < 0.0) {
      v = 0.0;
      out->n_clamped++;
    } else if (v > x->cfg.omega_max_rad_s) {
      v = x->cfg.omega_max_rad_s;
      out->n_clamped++;
    }
    out->omega_ref_rad_s[i] = v;
  }
}
