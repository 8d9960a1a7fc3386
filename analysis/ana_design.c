#include "ana_design.h"

#include <gsl/gsl_poly.h>
#include <math.h>

#include "ana_vehicle.h"
#include "mmc_paper.h"

double ana_rigid_inertia_yy(const mmc_params* p) { return p->nu * p->I_yy; }

double ana_rigid_inertia_yy_points(const mmc_params* p) {
  double rest = mmc_params_mass_rest(p);
  return p->I_yy - 2.0 * p->m * rest * rest - 4.0 * p->m * p->z_m * p->z_m;
}

double ana_a3_inertia_yy(const mmc_params* p, double I_b_yy, double m_kg, double L_m, double x_m) {
  double mu = m_kg / p->M, xc = (1.0 - 2.0 * mu) * x_m;
  double arm13 = mmc_paper(MMC_PAPER_LAMBDA_3) * L_m * L_m * L_m + mmc_paper(MMC_PAPER_LAMBDA_1) * L_m; /* (54) */
  double arm24 = mmc_paper(MMC_PAPER_KAPPA_1) * L_m;                                                     /* (53) */
  double masses = m_kg * (pow(0.5 * L_m + xc, 2) + pow(-0.5 * L_m + xc, 2));                            /* (55) */
  return I_b_yy + 2.0 * arm13 + 2.0 * arm24 + masses;                                                  /* (52) */
}

double ana_a3_ang_acc(const mmc_params* p, double I_b_yy, double m_kg, double L_m, double x_m) {
  return 2.0 * m_kg * p->g * x_m / ana_a3_inertia_yy(p, I_b_yy, m_kg, L_m, x_m);
}

double ana_a3_max_ang_acc(const mmc_params* p, double I_b_yy, double m_kg, double L_m) {
  return ana_a3_ang_acc(p, I_b_yy, m_kg, L_m, 0.5 * L_m);
}

double ana_a3_body_inertia_yy(const mmc_params* p) {
  double m = mmc_paper(MMC_PAPER_A3_M_KG), L = mmc_paper(MMC_PAPER_A3_L_M);
  /* (56) = m g L / (I_b + rest) = a  ->  I_b = m g L / a - rest */
  return m * p->g * L / mmc_paper(MMC_PAPER_MAX_ANG_ACC_RAD_S2) - ana_a3_inertia_yy(p, 0.0, m, L, 0.5 * L);
}

int ana_a3_optimal_arm_length(const mmc_params* p, double I_b_yy, double m_kg, double* L_m) {
  double mu = m_kg / p->M, c3 = 4.0 * mmc_paper(MMC_PAPER_LAMBDA_3);
  double c2 = m_kg * ((1.0 - mu) * (1.0 - mu) + mu * mu);
  double r[3];
  int n = gsl_poly_solve_cubic(c2 / c3, 0.0, -I_b_yy / c3, &r[0], &r[1], &r[2]); /* monic */
  *L_m = NAN;
  for (int i = 0; i < n; i++)
    if (r[i] > 0) *L_m = r[i];
  return isnan(*L_m) ? -1 : 0;
}

int ana_omega_mm_point(const mmc_params* p0, double I_yy, double omega_mm, double zeta_mm,
                       ana_sweep_point* out) {
  mmc_params p = *p0;
  p.I_yy = I_yy;
  p.omega_mm = omega_mm;
  p.zeta_mm = zeta_mm;
  ana_tf g;
  ana_margins m;
  if (ana_g_mm(&p, 0, &g) || ana_margins_compute(&g, &m)) return -1;
  out->omega_mm_rad_s = omega_mm;
  out->I_yy = I_yy;
  out->gm = m.gm;
  out->pm_deg = m.pm_deg;
  out->gc_rad_s = m.gc_rad_s;
  return 0;
}

typedef struct crit_ctx {
  const mmc_params* p;
  double I_yy, zeta, gm_min, pm_min;
} crit_ctx;

static double criterion(double w, void* v) {
  const crit_ctx* c = v;
  ana_sweep_point s;
  if (ana_omega_mm_point(c->p, c->I_yy, w, c->zeta, &s)) return NAN;
  double a = isinf(s.gm) ? 1e3 : log(s.gm / c->gm_min);
  double b = isnan(s.pm_deg) ? 1e3 : (s.pm_deg - c->pm_min) / c->pm_min;
  return fmin(a, b);
}

int ana_omega_mm_min(const mmc_params* p, double I_yy, double zeta_mm, double gm_min,
                     double pm_min_deg, double w_lo, double w_hi, double* omega_mm_min) {
  crit_ctx c = {p, I_yy, zeta_mm, gm_min, pm_min_deg};
  const double step = 0.05;
  int n = (int)ceil((w_hi - w_lo) / step);
  /* the last grid point where the criteria fail; they must hold everywhere above it */
  int last_fail = -1;
  for (int i = 0; i <= n; i++) {
    double w = fmin(w_lo + i * step, w_hi);
    double f = criterion(w, &c);
    if (isnan(f)) return -1;
    if (f < 0) last_fail = i;
  }
  *omega_mm_min = NAN;
  if (last_fail == n) return 0; /* never met */
  if (last_fail < 0) {
    *omega_mm_min = w_lo;
    return 0;
  }
  double a = w_lo + last_fail * step, b = fmin(a + step, w_hi);
  return ana_brent(criterion, &c, a, b, 1e-10, 100, omega_mm_min);
}

int ana_servo_demand_compute(const mmc_params* p, double step_m, int n, double dt_s, double* t_s,
                             double* speed_rad_s, double* torque_nm, ana_servo_demand* out) {
  /* PT2S as x'' = w^2 (u - x) - 2 zeta w x'; state (x, v), exact ZOH of the step input */
  double w = p->omega_mm, z = p->zeta_mm;
  ana_ss c = {0}, d;
  c.n = 2;
  c.A[0][1] = 1.0;
  c.A[1][0] = -w * w;
  c.A[1][1] = -2.0 * z * w;
  c.B[1] = w * w;
  if (ana_ss_c2d_zoh(&c, dt_s, &d)) return -1;
  double x = 0.0, v = 0.0;
  out->peak_torque_nm = out->peak_speed_rad_s = 0.0;
  out->inside = 1;
  for (int k = 0; k < n; k++) {
    double acc = w * w * (step_m - x) - 2.0 * z * w * v; /* at t = k dt (0+ for k = 0) */
    double tq = fabs(p->m * acc * p->r), sp = fabs(v) / p->r;
    if (t_s) t_s[k] = k * dt_s;
    if (speed_rad_s) speed_rad_s[k] = sp;
    if (torque_nm) torque_nm[k] = tq;
    if (tq > out->peak_torque_nm) out->peak_torque_nm = tq;
    if (sp > out->peak_speed_rad_s) out->peak_speed_rad_s = sp;
    if (tq > p->servo_torque_max * (1.0 - sp / p->servo_speed_max)) out->inside = 0;
    double xn = d.A[0][0] * x + d.A[0][1] * v + d.B[0] * step_m;
    double vn = d.A[1][0] * x + d.A[1][1] * v + d.B[1] * step_m;
    x = xn;
    v = vn;
  }
  return 0;
}
