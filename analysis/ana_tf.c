#include "mmc_units.h"
#include "ana_tf.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <string.h>

int ana_tf_normalize(ana_tf* g) {
  ana_poly_trim(&g->num);
  ana_poly_trim(&g->den);
  if (g->den.n == 0) return -1;
  double lead = g->den.c[0];
  for (int i = 0; i < g->den.n; i++) g->den.c[i] /= lead;
  for (int i = 0; i < g->num.n; i++) g->num.c[i] /= lead;
  g->den.c[0] = 1.0;
  return 0;
}

int ana_tf_set(ana_tf* g, int nn, const double* num, int nd, const double* den, double T_s) {
  if (ana_poly_set(&g->num, nn, num) || ana_poly_set(&g->den, nd, den)) return -1;
  g->T_s = T_s;
  return ana_tf_normalize(g);
}

double complex ana_tf_eval(const ana_tf* g, double complex x) {
  return ana_poly_eval(&g->num, x) / ana_poly_eval(&g->den, x);
}

double complex ana_tf_freq(const ana_tf* g, double w) {
  double complex x = g->T_s > 0.0 ? cexp(I * w * g->T_s) : I * w;
  return ana_tf_eval(g, x);
}

int ana_tf_mul(const ana_tf* a, const ana_tf* b, ana_tf* out) {
  ana_tf r;
  if (ana_poly_mul(&a->num, &b->num, &r.num) || ana_poly_mul(&a->den, &b->den, &r.den)) return -1;
  r.T_s = a->T_s;
  *out = r;
  return ana_tf_normalize(out);
}

int ana_tf_add(const ana_tf* a, const ana_tf* b, ana_tf* out) {
  ana_tf r;
  ana_poly t1, t2;
  if (ana_poly_mul(&a->num, &b->den, &t1) || ana_poly_mul(&b->num, &a->den, &t2) ||
      ana_poly_add(&t1, &t2, &r.num) || ana_poly_mul(&a->den, &b->den, &r.den))
    return -1;
  r.T_s = a->T_s;
  *out = r;
  return ana_tf_normalize(out);
}

int ana_tf_feedback(const ana_tf* a, const ana_tf* h, ana_tf* out) {
  /* a / (1 + a h) = na dh / (da dh + na nh) */
  ana_tf r;
  ana_poly t1, t2;
  if (ana_poly_mul(&a->num, &h->den, &r.num) || ana_poly_mul(&a->den, &h->den, &t1) ||
      ana_poly_mul(&a->num, &h->num, &t2) || ana_poly_add(&t1, &t2, &r.den))
    return -1;
  r.T_s = a->T_s;
  *out = r;
  return ana_tf_normalize(out);
}

int ana_tf_scale(const ana_tf* g, double k, ana_tf* out) {
  *out = *g;
  ana_poly_scale(&out->num, k);
  return 0;
}

int ana_tf_poles(const ana_tf* g, double* re, double* im) { return ana_poly_roots(&g->den, re, im); }

int ana_tf_zeros(const ana_tf* g, double* re, double* im) {
  if (g->num.n <= 1) return 0;
  return ana_poly_roots(&g->num, re, im);
}

double ana_tf_dc_gain(const ana_tf* g) {
  double x = g->T_s > 0.0 ? 1.0 : 0.0;
  double n = creal(ana_poly_eval(&g->num, x)), d = creal(ana_poly_eval(&g->den, x));
  if (d == 0.0) return n == 0.0 ? NAN : (n > 0 ? INFINITY : -INFINITY);
  return n / d;
}

/* ---------------- state space ---------------- */

int ana_tf_to_ss(const ana_tf* g0, ana_ss* s) {
  ana_tf g = *g0;
  if (ana_tf_normalize(&g)) return -1;
  int n = g.den.n - 1;
  if (g.num.n > g.den.n || n > ANA_SS_CAP) return -1;
  memset(s, 0, sizeof(*s));
  s->n = n;
  s->T_s = g.T_s;
  double b[ANA_POLY_CAP] = {0}; /* num padded to n + 1 */
  for (int i = 0; i < g.num.n; i++) b[n + 1 - g.num.n + i] = g.num.c[i];
  s->D = b[0];
  /* strictly proper part: beta_i = b_i - D a_i, i = 1..n */
  for (int i = 0; i < n - 1; i++) s->A[i][i + 1] = 1.0;
  for (int j = 0; j < n; j++) s->A[n - 1][j] = -g.den.c[n - j];
  if (n > 0) s->B[n - 1] = 1.0;
  for (int j = 0; j < n; j++) s->C[j] = b[n - j] - s->D * g.den.c[n - j];
  return 0;
}

int ana_ss_c2d_zoh(const ana_ss* c, double T_s, ana_ss* d) {
  int n = c->n;
  if (!(T_s > 0.0) || c->T_s != 0.0) return -1;
  *d = *c;
  d->T_s = T_s;
  if (n == 0) return 0;
  gsl_matrix* M = gsl_matrix_calloc((size_t)n + 1, (size_t)n + 1);
  gsl_matrix* E = gsl_matrix_alloc((size_t)n + 1, (size_t)n + 1);
  if (!M || !E) {
    gsl_matrix_free(M);
    gsl_matrix_free(E);
    return -1;
  }
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) gsl_matrix_set(M, (size_t)i, (size_t)j, c->A[i][j] * T_s);
    gsl_matrix_set(M, (size_t)i, (size_t)n, c->B[i] * T_s);
  }
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int st = gsl_linalg_exponential_ss(M, E, GSL_PREC_DOUBLE);
  gsl_set_error_handler(old);
  if (st == GSL_SUCCESS) {
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) d->A[i][j] = gsl_matrix_get(E, (size_t)i, (size_t)j);
      d->B[i] = gsl_matrix_get(E, (size_t)i, (size_t)n);
    }
  }
  gsl_matrix_free(M);
  gsl_matrix_free(E);
  return st == GSL_SUCCESS ? 0 : -1;
}

int ana_eigs(int n, const double A[][ANA_SS_CAP], double* re, double* im) {
  if (n <= 0 || n > ANA_SS_CAP) return n == 0 ? 0 : -1;
  gsl_matrix* M = gsl_matrix_alloc((size_t)n, (size_t)n);
  gsl_vector_complex* ev = gsl_vector_complex_alloc((size_t)n);
  gsl_eigen_nonsymm_workspace* w = gsl_eigen_nonsymm_alloc((size_t)n);
  int st = -1;
  if (M && ev && w) {
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) gsl_matrix_set(M, (size_t)i, (size_t)j, A[i][j]);
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    st = gsl_eigen_nonsymm(M, ev, w) == GSL_SUCCESS ? 0 : -1;
    gsl_set_error_handler(old);
    for (int i = 0; st == 0 && i < n; i++) {
      gsl_complex z = gsl_vector_complex_get(ev, (size_t)i);
      re[i] = GSL_REAL(z);
      im[i] = GSL_IMAG(z);
    }
  }
  if (w) gsl_eigen_nonsymm_free(w);
  if (ev) gsl_vector_complex_free(ev);
  if (M) gsl_matrix_free(M);
  return st;
}

double ana_spectral_radius(int n, const double A[][ANA_SS_CAP]) {
  double re[ANA_SS_CAP], im[ANA_SS_CAP], r = 0.0;
  if (ana_eigs(n, A, re, im)) return NAN;
  for (int i = 0; i < n; i++) r = fmax(r, hypot(re[i], im[i]));
  return r;
}

int ana_charpoly(int n, const double A[][ANA_SS_CAP], ana_poly* p) {
  if (n == 0) {
    ana_poly_const(p, 1.0);
    return 0;
  }
  double re[ANA_SS_CAP], im[ANA_SS_CAP];
  if (ana_eigs(n, A, re, im)) return -1;
  return ana_poly_from_roots(p, n, re, im);
}

int ana_ss_to_tf(const ana_ss* s, ana_tf* g) {
  int n = s->n;
  double ABC[ANA_SS_CAP][ANA_SS_CAP];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) ABC[i][j] = s->A[i][j] - s->B[i] * s->C[j];
  ana_poly pa, pb;
  if (ana_charpoly(n, s->A, &pa) || ana_charpoly(n, (const double(*)[ANA_SS_CAP])ABC, &pb)) return -1;
  /* Both monic of degree n: the x^n terms cancel exactly. */
  double num[ANA_POLY_CAP];
  num[0] = s->D;
  for (int i = 1; i <= n; i++) num[i] = pb.c[i] - pa.c[i] + s->D * pa.c[i];
  if (ana_poly_set(&g->num, n + 1, num)) return -1;
  g->den = pa;
  g->T_s = s->T_s;
  return ana_tf_normalize(g);
}

int ana_tf_c2d_zoh(const ana_tf* g, double T_s, ana_tf* out) {
  ana_ss c, d;
  if (g->T_s != 0.0 || ana_tf_to_ss(g, &c) || ana_ss_c2d_zoh(&c, T_s, &d)) return -1;
  double D = d.D;
  if (D == 0.0) return ana_ss_to_tf(&d, out);
  /* the output sampled at k T_s before the input of k T_s acts: the feedthrough's jump arrives at the
   * next sample, C (zI - Ad)^-1 Bd + D z^-1 = (z N + D P) / (z P) with N / P the strictly proper part */
  d.D = 0.0;
  ana_tf sp;
  ana_poly z, zn, dp;
  double zc[2] = {1.0, 0.0};
  if (ana_ss_to_tf(&d, &sp) || ana_poly_set(&z, 2, zc) || ana_poly_mul(&z, &sp.num, &zn)) return -1;
  dp = sp.den;
  ana_poly_scale(&dp, D);
  if (ana_poly_add(&zn, &dp, &out->num) || ana_poly_mul(&z, &sp.den, &out->den)) return -1;
  out->T_s = T_s;
  return ana_tf_normalize(out);
}

/* ---------------- stability ---------------- */

double ana_poly_stability_abscissa(const ana_poly* p, int discrete) {
  double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  int n = ana_poly_roots(p, re, im);
  if (n < 0) return NAN;
  double worst = -INFINITY;
  for (int i = 0; i < n; i++) {
    double v = discrete ? hypot(re[i], im[i]) : re[i];
    if (v > worst) worst = v;
  }
  return worst;
}

int ana_poly_is_stable(const ana_poly* p, int discrete) {
  if (p->n == 0) return -1;
  if (p->n == 1) return 1;
  double a = ana_poly_stability_abscissa(p, discrete);
  if (isnan(a)) return -1;
  return discrete ? (a < 1.0) : (a < 0.0);
}

int ana_tf_is_stable(const ana_tf* g) { return ana_poly_is_stable(&g->den, g->T_s > 0.0); }

/* ---------------- margins ---------------- */

typedef struct margin_ctx {
  const ana_tf* L;
} margin_ctx;

static double f_logmag(double w, void* v) {
  const margin_ctx* c = v;
  return log(cabs(ana_tf_freq(c->L, w)));
}

static double f_sinphase(double w, void* v) {
  const margin_ctx* c = v;
  double complex z = ana_tf_freq(c->L, w);
  return cimag(z) / cabs(z);
}

int ana_brent(double (*f)(double, void*), void* ctx, double lo, double hi, double abs_tol, int max_iter,
              double* root) {
  gsl_function F = {f, ctx};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return -1;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int st = gsl_root_fsolver_set(s, &F, lo, hi);
  for (int it = 0; st == GSL_SUCCESS && it < max_iter; it++) {
    st = gsl_root_fsolver_iterate(s);
    if (st != GSL_SUCCESS) break;
    double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, 0.0, abs_tol) == GSL_SUCCESS) break;
  }
  gsl_set_error_handler(old);
  *root = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return st == GSL_SUCCESS ? 0 : -1;
}

/* Frequency range that holds every crossover of L worth reporting. */
static void freq_range(const ana_tf* L, double* lo, double* hi) {
  if (L->T_s > 0.0) {
    *lo = 1e-6 / L->T_s;
    *hi = MMC_PI / L->T_s;
    return;
  }
  double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  double mn = INFINITY, mx = 0.0;
  int np = ana_poly_roots(&L->den, re, im);
  for (int i = 0; i < np; i++) {
    double a = hypot(re[i], im[i]);
    if (a > 0) {
      if (a < mn) mn = a;
      if (a > mx) mx = a;
    }
  }
  int nz = L->num.n > 1 ? ana_poly_roots(&L->num, re, im) : 0;
  for (int i = 0; i < nz; i++) {
    double a = hypot(re[i], im[i]);
    if (a > 0) {
      if (a < mn) mn = a;
      if (a > mx) mx = a;
    }
  }
  /* also the scale of the gain itself (k/s crosses at w = k) */
  double k = L->num.n ? fabs(L->num.c[L->num.n - 1]) : 1.0;
  if (k > 0) {
    if (k < mn) mn = k;
    if (k > mx) mx = k;
  }
  if (!isfinite(mn)) mn = 1.0;
  if (mx == 0.0) mx = 1.0;
  *lo = 1e-4 * fmin(mn, 1.0);
  *hi = 1e4 * fmax(mx, 1.0);
}

int ana_margins_compute(const ana_tf* L, ana_margins* m) {
  m->gc_rad_s = m->pm_deg = m->pc_rad_s = NAN;
  m->gm = m->gm_db = INFINITY;
  m->n_gc = m->n_pc = 0;
  if (L->num.n == 0) return 0;
  double lo, hi;
  freq_range(L, &lo, &hi);
  const int per_decade = 100;
  int npts = (int)ceil(log10(hi / lo) * per_decade) + 1;
  if (npts < 2) npts = 2;
  margin_ctx ctx = {L};
  int discrete = L->T_s > 0.0;
  double best_pm = INFINITY, best_gm_log = INFINITY;
  double w_prev = lo, f_prev = f_logmag(lo, &ctx), g_prev = f_sinphase(lo, &ctx);
  for (int i = 1; i < npts; i++) {
    double w = (i == npts - 1) ? hi : lo * pow(hi / lo, (double)i / (npts - 1));
    double f = f_logmag(w, &ctx);
    double g = f_sinphase(w, &ctx);
    int at_nyquist = discrete && i == npts - 1;
    if (at_nyquist) g = 0.0; /* L(-1) is real */
    /* gain crossover */
    if (isfinite(f) && isfinite(f_prev) && ((f_prev < 0) != (f < 0) || f == 0.0)) {
      double wc = w;
      if (f != 0.0) ana_brent(f_logmag, &ctx, w_prev, w, 1e-13, 200, &wc);
      double complex z = ana_tf_freq(L, wc);
      double pm = 180.0 + carg(z) * 180.0 / MMC_PI;
      while (pm > 180.0) pm -= 360.0;
      while (pm <= -180.0) pm += 360.0;
      m->n_gc++;
      if (pm < best_pm) {
        best_pm = pm;
        m->gc_rad_s = wc;
        m->pm_deg = pm;
      }
    }
    /* phase crossover: Im L changes sign (or is zero) with Re L < 0 */
    if (isfinite(g) && isfinite(g_prev) && ((g_prev < 0) != (g < 0) || g == 0.0)) {
      double wp = w;
      if (g != 0.0) ana_brent(f_sinphase, &ctx, w_prev, w, 1e-13, 200, &wp);
      double complex z = at_nyquist && g == 0.0 && wp == w ? ana_tf_eval(L, -1.0) : ana_tf_freq(L, wp);
      double a = cabs(z);
      if (creal(z) < 0.0 && isfinite(a) && a > 0.0 && a < 1e12) {
        double gm = 1.0 / a;
        m->n_pc++;
        if (fabs(log(gm)) < best_gm_log) {
          best_gm_log = fabs(log(gm));
          m->pc_rad_s = wp;
          m->gm = gm;
          m->gm_db = 20.0 * log10(gm);
        }
      }
    }
    w_prev = w;
    f_prev = f;
    g_prev = g;
  }
  return 0;
}

/* ---------------- critical gain ---------------- */

static int cl_stable(const void* ctx, double k) {
  const ana_tf* L = ctx;
  ana_poly kn = L->num, cp;
  ana_poly_scale(&kn, k);
  if (ana_poly_add(&L->den, &kn, &cp)) return -1;
  return ana_poly_is_stable(&cp, L->T_s > 0.0);
}

int ana_stability_limit(ana_stable_fn stable, const void* ctx, double k_lo, double k_hi, double* k_crit) {
  const int per_decade = 50;
  int s = stable(ctx, k_lo);
  if (s < 0) return -1;
  if (!s) {
    *k_crit = 0.0;
    return 0;
  }
  int nsteps = (int)(log10(k_hi / k_lo) * per_decade);
  double a = k_lo;
  for (int i = 1; i <= nsteps; i++) {
    double b = k_lo * pow(10.0, (double)i / per_decade);
    int sb = stable(ctx, b);
    if (sb < 0) return -1;
    if (!sb) {
      /* bisect: stable at a, unstable at b */
      while ((b - a) > 1e-10 * b) {
        double c = 0.5 * (a + b);
        int sc = stable(ctx, c);
        if (sc < 0) return -1;
        if (sc)
          a = c;
        else
          b = c;
      }
      *k_crit = 0.5 * (a + b);
      return 0;
    }
    a = b;
  }
  *k_crit = INFINITY;
  return 0;
}

int ana_critical_gain(const ana_tf* L, double* k_crit) {
  /* Gains relative to the loop's own scale s = max|den| / max|num|: beyond ~1e6 s one
   * closed-loop root runs off to ~1e6 and the roots near the stability boundary can no
   * longer be told from it in double precision (their real parts shrink like 1/k). */
  double nmax = 0.0, dmax = 0.0;
  for (int i = 0; i < L->num.n; i++) nmax = fmax(nmax, fabs(L->num.c[i]));
  for (int i = 0; i < L->den.n; i++) dmax = fmax(dmax, fabs(L->den.c[i]));
  if (nmax == 0.0) {
    *k_crit = INFINITY;
    return 0;
  }
  const double scale = dmax / nmax;
  return ana_stability_limit(cl_stable, L, 1e-6 * scale, 1e6 * scale, k_crit);
}

/* ---------------- time domain ---------------- */

int ana_step_response(const ana_tf* g, int n, double* y) {
  if (!(g->T_s > 0.0) || g->den.n == 0 || g->num.n > g->den.n) return -1;
  int nd = g->den.n - 1;
  double b[ANA_POLY_CAP] = {0};
  for (int i = 0; i < g->num.n; i++) b[nd + 1 - g->num.n + i] = g->num.c[i];
  const double* a = g->den.c;
  for (int k = 0; k < n; k++) {
    double v = 0.0;
    for (int i = 0; i <= nd; i++)
      if (k - i >= 0) v += b[i]; /* u = 1 for every index >= 0 */
    for (int i = 1; i <= nd; i++)
      if (k - i >= 0) v -= a[i] * y[k - i];
    y[k] = v / a[0];
  }
  return 0;
}

int ana_step_metrics(const double* y, int n, double T_s, double final, ana_step_info* info) {
  info->final = final;
  info->rise_s = info->settling_s = NAN;
  info->overshoot_pct = info->undershoot = NAN;
  if (n < 2 || !isfinite(final) || final == 0.0) return -1;
  double sgn = final > 0 ? 1.0 : -1.0, af = fabs(final);
  double t10 = NAN, t90 = NAN, ymax = -INFINITY, ymin = INFINITY;
  for (int k = 0; k < n; k++) {
    double v = y[k] * sgn;
    if (v > ymax) ymax = v;
    if (v < ymin) ymin = v;
    if (k > 0) {
      double u = y[k - 1] * sgn;
      if (isnan(t10) && u < 0.1 * af && v >= 0.1 * af) t10 = T_s * (k - 1 + (0.1 * af - u) / (v - u));
      if (isnan(t90) && u < 0.9 * af && v >= 0.9 * af) t90 = T_s * (k - 1 + (0.9 * af - u) / (v - u));
    }
  }
  info->rise_s = t90 - t10;
  info->overshoot_pct = fmax(0.0, (ymax - af) / af * 100.0);
  info->undershoot = fmax(0.0, -ymin) / af;
  int last_out = -1;
  for (int k = 0; k < n; k++)
    if (fabs(y[k] - final) > 0.02 * af) last_out = k;
  if (last_out == n - 1)
    info->settling_s = NAN; /* not settled within the horizon */
  else
    info->settling_s = T_s * (last_out + 1);
  return 0;
}

int ana_root_locus(const ana_tf* L, int nk, const double* k, double (*re)[ANA_POLY_CAP],
                   double (*im)[ANA_POLY_CAP]) {
  int deg = L->den.n - 1;
  for (int i = 0; i < nk; i++) {
    ana_poly kn = L->num, cp;
    ana_poly_scale(&kn, k[i]);
    if (ana_poly_add(&L->den, &kn, &cp)) return -1;
    if (ana_poly_roots(&cp, re[i], im[i]) != deg) return -1;
  }
  return deg;
}
