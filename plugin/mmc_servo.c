#include "mmc_servo.h"

#include <math.h>

void mmc_servo_cfg_init(mmc_servo_cfg* cfg, double omega_mm_rad_s, double zeta_mm, double m_kg,
                        double c_d_n_s_m, double r_m, double torque_max_nm, double speed_max_rad_s,
                        double dl_m) {
  cfg->kp_n_m = m_kg * omega_mm_rad_s * omega_mm_rad_s;
  cfg->kd_n_s_m = 2.0 * zeta_mm * omega_mm_rad_s * m_kg - c_d_n_s_m;
  cfg->f_stall_n = torque_max_nm / r_m;
  cfg->v_max_m_s = r_m * speed_max_rad_s;
  cfg->x_max_m = dl_m;
  cfg->pid = 0; /* the PT2S; mmc_servo_cfg_from_params sets the PID law's fields */
  cfg->pid_kp_n_m = cfg->pid_ki_n_m_s = cfg->pid_kd_n_s_m = cfg->pid_i_max_n = 0.0;
}

void mmc_servo_cfg_from_params(const mmc_params* p, mmc_servo_cfg* cfg) {
  mmc_servo_cfg_init(cfg, p->omega_mm, p->zeta_mm, p->m, p->c_d, p->r, p->servo_torque_max,
                     p->servo_speed_max, p->dl);
  cfg->pid = p->servo_law == 1.0;
  cfg->pid_kp_n_m = p->servo_Kp;
  cfg->pid_ki_n_m_s = p->servo_Ki;
  cfg->pid_kd_n_s_m = p->servo_Kd;
  cfg->pid_i_max_n = p->servo_i_max;
}

void mmc_servo_equivalent(const mmc_params* p, double* omega_rad_s, double* zeta) {
  if (p->servo_law == 1.0 && p->servo_Kp > 0.0) {
    *omega_rad_s = sqrt(p->servo_Kp / p->m);
    *zeta = (p->servo_Kd + p->c_d) / (2.0 * sqrt(p->servo_Kp * p->m));
  } else {
    *omega_rad_s = p->omega_mm;
    *zeta = p->zeta_mm;
  }
}

double mmc_servo_force_max(const mmc_servo_cfg* cfg, double v_m_s) {
  double k = 1.0 - fabs(v_m_s) / cfg->v_max_m_s;
  return k > 0.0 ? cfg->f_stall_n * k : 0.0;
}

/* The reference clamped to +-dl; a NaN reference holds still rather than poison the simulation. */
static double ref_clamped(const mmc_servo_cfg* cfg, double x_ref_m, double x_m) {
  double xr = x_ref_m;
  if (xr > cfg->x_max_m) xr = cfg->x_max_m;
  if (xr < -cfg->x_max_m) xr = -cfg->x_max_m;
  if (isnan(xr)) xr = x_m;
  return xr;
}

static double bounded(const mmc_servo_cfg* cfg, double f, double v_m_s) {
  double fmax = mmc_servo_force_max(cfg, v_m_s);
  if (f > fmax) f = fmax;
  if (f < -fmax) f = -fmax;
  return f;
}

double mmc_servo_force_law(const mmc_servo_cfg* cfg, double x_ref_m, double x_m, double v_m_s, double i_n) {
  if (!cfg->pid) return mmc_servo_force(cfg, x_ref_m, x_m, v_m_s);
  double e = ref_clamped(cfg, x_ref_m, x_m) - x_m;
  return bounded(cfg, cfg->pid_kp_n_m * e + i_n - cfg->pid_kd_n_s_m * v_m_s, v_m_s);
}

double mmc_servo_integrate(const mmc_servo_cfg* cfg, double i_n, double x_ref_m, double x_m, double h_s) {
  double i = i_n + cfg->pid_ki_n_m_s * h_s * (ref_clamped(cfg, x_ref_m, x_m) - x_m);
  if (i > cfg->pid_i_max_n) i = cfg->pid_i_max_n;
  if (i < -cfg->pid_i_max_n) i = -cfg->pid_i_max_n;
  return i;
}

double mmc_servo_d_kick(const mmc_servo_cfg* cfg, double x_ref_m, double x_ref_prev_m, double h_s) {
  if (isnan(x_ref_m) || isnan(x_ref_prev_m)) return 0.0;
  return cfg->pid_kd_n_s_m * (ref_clamped(cfg, x_ref_m, 0.0) - ref_clamped(cfg, x_ref_prev_m, 0.0)) / h_s;
}

double mmc_servo_force(const mmc_servo_cfg* cfg, double x_ref_m, double x_m, double v_m_s) {
  double xr = ref_clamped(cfg, x_ref_m, x_m);
  return bounded(cfg, cfg->kp_n_m * (xr - x_m) - cfg->kd_n_s_m * v_m_s, v_m_s);
}
