#include "mmc_rotor.h"

#include <math.h>
#include <stdlib.h>

#include "mmc_units.h"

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

int mmc_engine_on(const mmc_params* p) {
  return p->T_r_down > 0.0 || p->T_r_exp > 0.0 || p->T_dead > 0.0 || p->omega_ripple_std > 0.0 || p->omega_quant > 0.0;
}

void mmc_engine_cfg_from_params(const mmc_params* p, double dt_s, mmc_engine_cfg* cfg) {
  cfg->T_up_s = p->T_r;
  cfg->T_down_s = p->T_r_down > 0.0 ? p->T_r_down : p->T_r;
  cfg->T_exp = p->T_r_exp;
  cfg->omega_0_rad_s = p->omega_0;
  cfg->omega_max_rad_s = p->omega_max;
  cfg->n_dead = (int)floor(p->T_dead / dt_s + 0.5);
  cfg->ripple_std_rad_s = p->omega_ripple_std;
  cfg->ripple_bw_hz = p->omega_ripple_bw;
  cfg->quant_rad_s = p->omega_quant;
  cfg->dt_s = dt_s;
}

double mmc_engine_time_const(const mmc_engine_cfg* cfg, double r_rad_s, double omega_rad_s) {
  double t = r_rad_s >= omega_rad_s ? cfg->T_up_s : cfg->T_down_s;
  if (cfg->T_exp > 0.0) {
    double floor_rad_s = 0.1 * cfg->omega_0_rad_s; /* the law's floor: T stays finite at standstill */
    t *= pow(cfg->omega_0_rad_s / fmax(omega_rad_s, floor_rad_s), cfg->T_exp);
  }
  return t;
}

int mmc_engine_init(mmc_engine* en, const mmc_engine_cfg* cfg) {
  en->cfg = *cfg;
  en->cmd = NULL;
  if (cfg->n_dead > 0 && !(en->cmd = malloc(sizeof(double) * (size_t)cfg->n_dead))) return -1;
  en->a_ripple = exp(-2.0 * MMC_PI * cfg->ripple_bw_hz * cfg->dt_s);
  en->s_ripple = cfg->ripple_std_rad_s * sqrt(1.0 - en->a_ripple * en->a_ripple);
  mmc_engine_reset(en, 0.0, 0);
  return 0;
}

void mmc_engine_reset(mmc_engine* en, double omega_rad_s, uint64_t seed) {
  for (int i = 0; i < en->cfg.n_dead; i++) en->cmd[i] = omega_rad_s;
  en->head = 0;
  en->omega_rad_s = omega_rad_s;
  en->ripple_rad_s = 0.0;
  mmc_rng_seed(&en->rng, seed);
}

double mmc_engine_step(mmc_engine* en, double u_rad_s) {
  const mmc_engine_cfg* c = &en->cfg;
  double u = u_rad_s;
  if (c->n_dead > 0) { /* the command of N steps ago out, this one in */
    u = en->cmd[en->head];
    en->cmd[en->head] = u_rad_s;
    en->head = (en->head + 1) % c->n_dead;
  }
  mmc_rotor_cfg clamp_cfg = {.omega_max_rad_s = c->omega_max_rad_s};
  double r = mmc_rotor_clamp(&clamp_cfg, u);
  double tau = mmc_engine_time_const(c, r, en->omega_rad_s);
  en->omega_rad_s = r + (en->omega_rad_s - r) * exp(-c->dt_s / tau);
  double out = en->omega_rad_s;
  if (c->ripple_std_rad_s > 0.0) {
    en->ripple_rad_s = en->a_ripple * en->ripple_rad_s + en->s_ripple * mmc_rng_gauss(&en->rng);
    out += en->ripple_rad_s;
  }
  if (c->quant_rad_s > 0.0) out = c->quant_rad_s * floor(out / c->quant_rad_s + 0.5);
  return mmc_rotor_clamp(&clamp_cfg, out);
}

void mmc_engine_free(mmc_engine* en) {
  free(en->cmd);
  en->cmd = NULL;
}
