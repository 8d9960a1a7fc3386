#include "ana_vehicle.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double ana_mu(const mmc_params* p, int gimbal) { return gimbal ? 0.0 : p->m / p->M; }

/* 1 / PT2S denominator as polynomial in s: s^2/w^2 + 2 zeta s / w + 1 */
static void pt2s_den(const mmc_params* p, ana_poly* d) {
  double w = p->omega_mm;
  double c[3] = {1.0 / (w * w), 2.0 * p->zeta_mm / w, 1.0};
  ana_poly_set(d, 3, c);
}

static void mm_num(const mmc_params* p, int gimbal, ana_poly* n) {
  double mu = ana_mu(p, gimbal);
  double c[3] = {-2.0 * p->m * (1.0 - 4.0 * mu) * p->z_m, 0.0, 2.0 * p->m * p->g};
  ana_poly_set(n, 3, c);
}

int ana_g_mm(const mmc_params* p, int gimbal, ana_tf* g) {
  ana_poly is, d;
  double c[2] = {p->I_yy, 0.0};
  ana_poly_set(&is, 2, c);
  pt2s_den(p, &d);
  mm_num(p, gimbal, &g->num);
  g->T_s = 0.0;
  if (ana_poly_mul(&is, &d, &g->den)) return -1;
  return ana_tf_normalize(g);
}

void ana_free_flight_servo(const mmc_params* p, mmc_params* q) {
  *q = *p;
  double k = 1.0 / sqrt(1.0 - 2.0 * ana_mu(p, 0));
  q->omega_mm = p->omega_mm * k;
  q->zeta_mm = p->zeta_mm * k;
}

int ana_g_mm_pt1(const mmc_params* p, int gimbal, ana_tf* g) {
  double c[3] = {p->I_yy * p->T_r, p->I_yy, 0.0};
  mm_num(p, gimbal, &g->num);
  ana_poly_set(&g->den, 3, c);
  g->T_s = 0.0;
  return ana_tf_normalize(g);
}

int ana_g_r(const mmc_params* p, ana_tf* g) {
  double n[1] = {4.0 * p->b_f * p->omega_0 * p->L};
  double d[3] = {p->nu * p->I_yy * p->T_r, p->nu * p->I_yy, 0.0};
  return ana_tf_set(g, 1, n, 3, d, 0.0);
}

int ana_s_z(const mmc_params* p, int gimbal, ana_tf* s) {
  double k = (1.0 - 4.0 * ana_mu(p, gimbal)) * p->z_m;
  double n[3] = {-k, 0.0, 0.0};
  double d[3] = {-k, 0.0, p->g};
  return ana_tf_set(s, 3, n, 3, d, 0.0);
}

void ana_testbed_from_params(const mmc_params* p, double I_ring_kgm2, ana_testbed* tb) {
  double zc = 4.0 * p->m * p->z_m / p->M; /* CoG of the whole vehicle above the rigid body's */
  double zp = zc + p->z_b;                /* ... and above the rotation point */
  tb->I_p_kgm2 = p->I_yy + p->M * zp * zp + I_ring_kgm2;
  tb->k_nm_rad = p->g * (4.0 * p->m * p->z_m + p->M * p->z_b) +
                 2.0 * p->m * p->g * p->g / (p->omega_mm * p->omega_mm);
  tb->z_arm_m = p->z_m + p->z_b;
  tb->k_printed_nm_rad = -p->g * (2.0 * p->m * p->z_m + (p->M - 4.0 * p->m) * p->z_b);
}

int ana_g_testbed(const mmc_params* p, const ana_testbed* tb, ana_tf* g) {
  ana_poly pend, d;
  double n[4] = {-2.0 * p->m * tb->z_arm_m, 0.0, 2.0 * p->m * p->g, 0.0};
  double pc[3] = {tb->I_p_kgm2, 0.0, -tb->k_nm_rad};
  ana_poly_set(&g->num, 4, n);
  ana_poly_set(&pend, 3, pc);
  pt2s_den(p, &d);
  g->T_s = 0.0;
  if (ana_poly_mul(&pend, &d, &g->den)) return -1;
  return ana_tf_normalize(g);
}

int ana_outer_plant(const ana_tf* gd, double Kp_in, ana_tf* out) {
  ana_tf kg, one, cl, integ;
  double u = 1.0;
  double in[1] = {gd->T_s}, id[2] = {1.0, -1.0};
  if (!(gd->T_s > 0.0)) return -1;
  ana_tf_scale(gd, Kp_in, &kg);
  ana_tf_set(&one, 1, &u, 1, &u, gd->T_s);
  if (ana_tf_feedback(&kg, &one, &cl)) return -1;
  ana_tf_set(&integ, 1, in, 2, id, gd->T_s);
  return ana_tf_mul(&cl, &integ, out);
}

/* ZOH of the plant augmented with theta' = omega = C x + D u (exact integral).  A biproper g (D != 0:
 * the PID servo's kick) gets one more state before theta, the previous input u_prev, so that the
 * sampled omega = C x + D u_prev is measured before the input of its instant acts (ana_tf_c2d_zoh). */
static int cascade_open(const ana_tf* g, double T_s, ana_ss* d) {
  ana_ss c, z;
  if (g->T_s != 0.0 || g->num.n > g->den.n) return -1; /* proper */
  if (ana_tf_to_ss(g, &c) || c.n + 2 > ANA_SS_CAP) return -1;
  int n = c.n;
  double D = c.D;
  for (int j = 0; j < n; j++) c.A[n][j] = c.C[j]; /* theta' = C x + D u */
  for (int i = 0; i <= n; i++) c.A[i][n] = 0.0;
  c.B[n] = D;
  c.C[n] = 0.0;
  c.D = 0.0;
  c.n = n + 1;
  if (ana_ss_c2d_zoh(&c, T_s, d)) return -1;
  if (D == 0.0) return 0;
  z = *d; /* states x (0 .. n-1), u_prev (n), theta (n + 1) */
  for (int i = 0; i <= n + 1; i++) {
    int oi = i < n ? i : i == n ? -1 : n;
    for (int j = 0; j <= n + 1; j++) {
      int oj = j < n ? j : j == n ? -1 : n;
      z.A[i][j] = oi >= 0 && oj >= 0 ? d->A[oi][oj] : 0.0;
    }
    z.B[i] = oi >= 0 ? d->B[oi] : 1.0;
    z.C[i] = i < n ? d->C[i] : i == n ? D : 0.0;
  }
  z.D = 0.0;
  z.n = n + 2;
  *d = z;
  return 0;
}

static void cascade_close(const ana_ss* d, double Kp_in, double Kp_out, ana_ss* cl) {
  int n = d->n; /* theta is the last state; omega = C x (C[n-1] = 0) */
  *cl = *d;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      double k = d->C[j] + (j == n - 1 ? Kp_out : 0.0);
      cl->A[i][j] = d->A[i][j] - d->B[i] * Kp_in * k;
    }
    cl->B[i] = d->B[i] * Kp_in * Kp_out;
    cl->C[i] = (i == n - 1) ? 1.0 : 0.0;
  }
  cl->D = 0.0;
}

int ana_cascade_exact(const ana_tf* g, double T_s, double Kp_in, double Kp_out, ana_ss* cl) {
  ana_ss d;
  if (cascade_open(g, T_s, &d)) return -1;
  cascade_close(&d, Kp_in, Kp_out, cl);
  return 0;
}

typedef struct exact_ctx {
  ana_ss d;     /* the open sampled plant from u to (omega, theta) */
  double Kp_in; /* inner gain, held */
} exact_ctx;

static int exact_stable(const void* ctx, double k) {
  const exact_ctx* e = ctx;
  ana_ss cl;
  cascade_close(&e->d, e->Kp_in, k, &cl);
  double r = ana_spectral_radius(cl.n, (const double(*)[ANA_SS_CAP])cl.A);
  if (isnan(r)) return -1;
  return r < 1.0;
}

int ana_cascade_exact_critical_gain(const ana_tf* g, double T_s, double Kp_in, double* k_crit) {
  exact_ctx e = {.Kp_in = Kp_in};
  if (cascade_open(g, T_s, &e.d)) return -1;
  /* beyond [1e-6, 1e6] the closed-loop matrix is too ill-conditioned */
  return ana_stability_limit(exact_stable, &e, 1e-6, 1e6, k_crit);
}

int ana_ss_step(const ana_ss* d, int n, double* y) {
  double x[ANA_SS_CAP] = {0}, xn[ANA_SS_CAP];
  if (!(d->T_s > 0.0)) return -1;
  for (int k = 0; k < n; k++) {
    double v = d->D;
    for (int i = 0; i < d->n; i++) v += d->C[i] * x[i];
    y[k] = v;
    for (int i = 0; i < d->n; i++) {
      xn[i] = d->B[i];
      for (int j = 0; j < d->n; j++) xn[i] += d->A[i][j] * x[j];
    }
    memcpy(x, xn, sizeof(double) * (size_t)d->n);
  }
  return 0;
}

int ana_position_loops_build(const mmc_params* p, ana_position_loops* out) {
  ana_tf G, one, integ, t1, t2, rate_cl, T_att, C_v, acc;
  const double k1[1] = {1.0}, s1[2] = {1.0, 0.0}, s2[3] = {1.0, 0.0, 0.0};
  const double cv[2] = {p->Kp_vxy, p->Ki_vxy}, sp[2] = {1.0, p->Kp_xy};
  if (ana_g_mm(p, 0, &G) || ana_tf_set(&one, 1, k1, 1, k1, 0.0) || ana_tf_set(&integ, 1, k1, 2, s1, 0.0) ||
      ana_tf_scale(&G, p->Kp_in, &t1) || ana_tf_feedback(&t1, &one, &rate_cl) || ana_tf_mul(&rate_cl, &integ, &t2) ||
      ana_tf_scale(&t2, p->Kp_out, &out->L_att) || ana_tf_feedback(&out->L_att, &one, &T_att) ||
      ana_tf_set(&C_v, 2, cv, 2, s1, 0.0) || ana_tf_mul(&C_v, &T_att, &t1) || ana_tf_mul(&t1, &integ, &out->L_v) ||
      ana_tf_feedback(&out->L_v, &one, &t2) || ana_tf_mul(&t2, &integ, &t1) || ana_tf_scale(&t1, p->Kp_xy, &out->L_p))
    return -1;
  /* X_d = (1 / s^2) / (1 + (1 / s^2) C_v T_att (s + Kp_xy)) */
  ana_tf dbl, sk;
  if (ana_tf_set(&dbl, 1, k1, 3, s2, 0.0) || ana_tf_set(&sk, 2, sp, 1, k1, 0.0) || ana_tf_mul(&C_v, &T_att, &t1) ||
      ana_tf_mul(&t1, &sk, &acc) || ana_tf_feedback(&dbl, &acc, &out->X_d))
    return -1;
  return 0;
}

int ana_position_disturbance_peak(const ana_position_loops* pl, double dt_s, double t_end_s, double* peak_m,
                                  double* t_peak_s) {
  ana_tf d;
  int n = (int)(t_end_s / dt_s) + 1;
  if (n < 2 || ana_tf_c2d_zoh(&pl->X_d, dt_s, &d)) return -1;
  double* y = malloc(sizeof *y * (size_t)n);
  if (!y) return -1;
  int rc = ana_step_response(&d, n, y);
  *peak_m = 0.0;
  *t_peak_s = 0.0;
  for (int k = 0; rc == 0 && k < n; k++)
    if (fabs(y[k]) > *peak_m) {
      *peak_m = fabs(y[k]);
      *t_peak_s = k * dt_s;
    }
  free(y);
  return rc;
}
