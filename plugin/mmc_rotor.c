#include "mmc_rotor.h"

#include <math.h>

void mmc_rotor_cfg_from_params(const mmc_params* p, mmc_rotor_cfg* cfg) {
  cfg->T_r_s = p->T_r;
  cfg->omega_max_rad_s = p->omega_max;
  cfg->b_f_kg_m = p->b_f;
  cfg->b_m_m = p->b_m;
}

double mmc_rotor_zeta(int j) { return (j % 2 == 0) ? 1.0 : -1.0; }

double mmc_rotor_clamp(const mmc_rotor_cfg* cfg, double omega_rad_s) {
  if (!(omega_rad_s > 0.0)) return 0.0; /* NaN lands here too: a bad reference stops the rotor */
  if (omega_rad_s > cfg->omega_max_rad_s) return cfg->omega_max_rad_s;
  return omega_rad_s;
}

double mmc_rotor_speed_dot(const mmc_rotor_cfg* cfg, double omega_ref_rad_s, double omega_rad_s) {
  return (mmc_rotor_clamp(cfg, omega_ref_rad_s) - omega_rad_s) / cfg->T_r_s;
}

double mmc_rotor_thrust_n(const mmc_rotor_cfg* cfg, double omega_rad_s) {
  return cfg->b_f_kg_m * omega_rad_s * omega_rad_s;
}

double mmc_rotor_drag_moment_nm(const mmc_rotor_cfg* cfg, int j, double omega_rad_s) {
  return mmc_rotor_zeta(j) * cfg->b_m_m * mmc_rotor_thrust_n(cfg, omega_rad_s);
}

void mmc_rotor_h_force(double k_H, double omega_rad_s, const double v_perp_b_m_s[2], double h_b_n[2]) {
  double g = -k_H * fabs(omega_rad_s);
  h_b_n[0] = g * v_perp_b_m_s[0];
  h_b_n[1] = g * v_perp_b_m_s[1];
}
