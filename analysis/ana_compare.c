#include "ana_compare.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "ana_vehicle.h"
#include "mmc_units.h"

/* ---- the fair comparison ---- */

/* The margins of the inner loop k G (outer: 0) or of the outer loop k with the inner Kp_in closed. */
typedef struct tune_ctx {
  const ana_tf* plant;
  double T_s, tau_s, Kp_in;
  int outer;
} tune_ctx;

static int tune_margins(const tune_ctx* c, double k, ana_margins* m) {
  ana_cascade_margins cm;
  if (ana_cascade_margins_compute(c->plant, c->T_s, c->tau_s, c->outer ? c->Kp_in : k, 0.0, c->outer ? k : 1.0, &cm))
    return -1;
  *m = c->outer ? cm.outer : cm.inner;
  return 0;
}

static int feasible(const ana_margins* m) {
  return m->pm_deg >= ANA_TUNE_PM_DEG && m->gm >= ANA_TUNE_GM;
}

/* The largest gain with both margins met: the critical gain k_c from the margins at k = 1
 * (gm there), GM >= 2 caps k at k_c / 2; the phase margin falls with k on these loops, so a scan
 * down from the cap (10 a decade) finds the first feasible gain and bisection (1e-9) its edge.
 * No feasible gain down to 1e-4 k_c: the gain of the largest phase margin on the scan, GM held. */
static int tune_one(const tune_ctx* c, double* k_out, int* pm_bound) {
  ana_margins m;
  if (tune_margins(c, 1.0, &m) || !(m.gm > 0.0) || !isfinite(m.gm)) return -1;
  double k_cap = m.gm / ANA_TUNE_GM; /* gm at k = 1 is the critical gain */
  double step = pow(10.0, 1.0 / 10.0), hi = k_cap, lo = NAN, best_pm = -INFINITY, best_k = NAN;
  for (double k = k_cap; k > 1e-4 * k_cap; k /= step) {
    if (tune_margins(c, k, &m)) return -1;
    if (m.pm_deg > best_pm) best_pm = m.pm_deg, best_k = k;
    if (feasible(&m)) {
      lo = k;
      break;
    }
    hi = k;
  }
  if (isnan(lo)) {
    *k_out = best_k;
    *pm_bound = 1;
    return 0;
  }
  if (lo == k_cap) {
    *k_out = k_cap;
    *pm_bound = 0;
    return 0;
  }
  while ((hi - lo) > 1e-9 * lo) {
    double mid = 0.5 * (lo + hi);
    if (tune_margins(c, mid, &m)) return -1;
    if (feasible(&m))
      lo = mid;
    else
      hi = mid;
  }
  *k_out = lo;
  *pm_bound = 1;
  return 0;
}

/* The first frequency where |T(e^{jwT_s})| of the closed angle loop falls to 1/sqrt 2 (log scan up
 * to Nyquist, 200 a decade, then Brent). */
typedef struct bw_ctx {
  const ana_tf* L;
} bw_ctx;

static double bw_f(double w, void* vc) {
  const bw_ctx* c = vc;
  double complex l = ana_tf_freq(c->L, w);
  return cabs(l / (1.0 + l)) - 1.0 / sqrt(2.0);
}

static int bandwidth(const ana_tf* plant_c, double T_s, double tau_s, double Kp_in, double Kp_out, double* bw) {
  ana_tf delay, g, g_int, integ, G, G_int, C, L;
  double one = 1.0, s_den[2] = {1.0, 0.0};
  if (ana_pade_delay(tau_s, &delay) || ana_tf_mul(plant_c, &delay, &g) || ana_tf_set(&integ, 1, &one, 2, s_den, 0.0) ||
      ana_tf_mul(&g, &integ, &g_int) || ana_tf_c2d_zoh(&g, T_s, &G) || ana_tf_c2d_zoh(&g_int, T_s, &G_int) ||
      ana_tf_set(&C, 1, &Kp_in, 1, &one, T_s) || ana_outer_loop(&C, &G, &G_int, Kp_out, &L))
    return -1;
  bw_ctx c = {&L};
  double w_ny = MMC_PI / T_s, step = pow(10.0, 1.0 / 200.0), prev = 1e-3;
  for (double w = 1e-3 * step; w < w_ny; prev = w, w *= step) {
    if (bw_f(w, &c) < 0.0) return ana_brent(bw_f, &c, prev, w, 1e-12, 200, bw);
  }
  *bw = NAN;
  return 0;
}

int ana_tune_cascade(const ana_tf* plant_c, double T_s, double tau_s, ana_tuned* t) {
  tune_ctx c = {plant_c, T_s, tau_s, 0.0, 0};
  if (tune_one(&c, &t->Kp_in, &t->inner_pm_bound)) return -1;
  c.Kp_in = t->Kp_in;
  c.outer = 1;
  if (tune_one(&c, &t->Kp_out, &t->outer_pm_bound)) return -1;
  if (ana_cascade_margins_compute(plant_c, T_s, tau_s, t->Kp_in, 0.0, t->Kp_out, &t->m)) return -1;
  if (bandwidth(plant_c, T_s, tau_s, t->Kp_in, t->Kp_out, &t->bandwidth_rad_s)) return -1;
  /* the exact cascade's step (the dead time's Pade in the plant), 20 s */
  ana_tf delay, g;
  ana_ss cs;
  int n = (int)floor(20.0 / T_s + 0.5) + 1;
  double* y = malloc(sizeof(double) * (size_t)n);
  int rc = !y || ana_pade_delay(tau_s, &delay) || ana_tf_mul(plant_c, &delay, &g) ||
           ana_cascade_exact(&g, T_s, t->Kp_in, t->Kp_out, &cs) || ana_ss_step(&cs, n, y) ||
           ana_step_metrics(y, n, T_s, 1.0, &t->step);
  free(y);
  return rc ? -1 : 0;
}

typedef struct cross_ctx {
  const mmc_params* p;
  double target;
  int rise; /* 1: rise time, 0: bandwidth */
  int failed;
} cross_ctx;

static double rotor_minus_mmc(double T_r, void* vc) {
  cross_ctx* c = vc;
  mmc_params q = *c->p;
  q.T_r = T_r;
  ana_tf g;
  ana_tuned t;
  if (ana_plant_rotor_pitch(&q, &g) || ana_tune_cascade(&g, q.T_s, q.T_dead, &t)) {
    c->failed = 1;
    return NAN;
  }
  return (c->rise ? t.step.rise_s : t.bandwidth_rad_s) - c->target;
}

/* T_r where the rotor path's bandwidth (or rise time) equals the mass path's, f = rotor - mmc at the
 * study's T_r given (f[0..n)): the first sign change there, else between ANA_COMPARE_T_LO_S and the
 * first T_r or the last and ANA_COMPARE_T_HI_S; Brent to 1e-6 s.  NAN: none in that range. */
static double crossing(const mmc_params* p, double target, int rise, const double* T, const double* f, int n) {
  cross_ctx c = {p, target, rise, 0};
  double a = ANA_COMPARE_T_LO_S, fa = rotor_minus_mmc(a, &c), root;
  double xs[ANA_ENGINE_NT + 2], fs[ANA_ENGINE_NT + 2];
  int m = 0;
  xs[m] = a, fs[m++] = fa;
  for (int i = 0; i < n; i++) xs[m] = T[i], fs[m++] = f[i];
  xs[m] = ANA_COMPARE_T_HI_S, fs[m] = rotor_minus_mmc(ANA_COMPARE_T_HI_S, &c), m++;
  for (int i = 1; i < m && !c.failed; i++) {
    if (isfinite(fs[i - 1]) && isfinite(fs[i]) && (fs[i - 1] > 0.0) != (fs[i] > 0.0))
      return ana_brent(rotor_minus_mmc, &c, xs[i - 1], xs[i], 1e-6, 200, &root) == 0 && !c.failed ? root : NAN;
  }
  return NAN;
}

int ana_compare_compute(const mmc_params* p, ana_compare* c) {
  mmc_params ff;
  ana_tf g;
  ana_free_flight_servo(p, &ff);
  if (ana_g_mm(&ff, 0, &g) || ana_tune_cascade(&g, p->T_s, 0.0, &c->mmc)) return -1;
  c->n = ANA_ENGINE_NT;
  for (int i = 0; i < c->n; i++) {
    mmc_params q = *p;
    q.T_r = c->T_r_s[i] = ANA_ENGINE_T_R_LO_S + i * ANA_ENGINE_T_R_STEP_S;
    if (ana_plant_rotor_pitch(&q, &g) || ana_tune_cascade(&g, q.T_s, q.T_dead, &c->rotor[i])) return -1;
  }
  double f_bw[ANA_ENGINE_NT], f_rise[ANA_ENGINE_NT];
  for (int i = 0; i < c->n; i++) {
    f_bw[i] = c->rotor[i].bandwidth_rad_s - c->mmc.bandwidth_rad_s;
    f_rise[i] = c->rotor[i].step.rise_s - c->mmc.step.rise_s;
  }
  c->cross_bandwidth_T_r_s = crossing(p, c->mmc.bandwidth_rad_s, 0, c->T_r_s, f_bw, c->n);
  c->cross_rise_T_r_s = crossing(p, c->mmc.step.rise_s, 1, c->T_r_s, f_rise, c->n);
  return 0;
}
