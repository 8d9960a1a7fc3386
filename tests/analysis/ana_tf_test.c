/* Tests of analysis/ana_poly + ana_tf against textbook results derived by hand
 * (closed forms, Routh and Jury tests). */
#include <gsl/gsl_poly.h>
#include <math.h>

#include "mmc_units.h"
#include "ana_tf.h"
#include "test_util.h"

/* Coefficients agree with an exact closed form to double-precision round-off of
 * a 4x4 matrix exponential and an eigenvalue-based characteristic polynomial:
 * 1e-12 absolute on O(1) coefficients leaves three orders of margin over the
 * ~1e-15 * cond errors of those routines. */
#define EXACT_TOL 1e-12

static void test_poly(void) {
  ana_poly a, b, c;
  double ca[3] = {1, -3, 2}; /* (x-1)(x-2) */
  double cb[2] = {1, 1};
  ana_poly_set(&a, 3, ca);
  ana_poly_set(&b, 2, cb);
  CHECK(ana_poly_mul(&a, &b, &c) == 0);
  CHECK(c.n == 4); /* x^3 - 2x^2 - x + 2 */
  CHECK_NEAR(c.c[1], -2.0, 0.0);
  CHECK_NEAR(c.c[2], -1.0, 0.0);
  CHECK_NEAR(c.c[3], 2.0, 0.0);
  double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  CHECK(ana_poly_roots(&c, re, im) == 3);
  double prod = re[0] * re[1] * re[2]; /* roots 1, 2, -1: product -2 */
  CHECK_NEAR(prod, -2.0, EXACT_TOL);
  /* trailing zeros are exact roots at 0 (GSL refuses them) */
  double cz[4] = {1, 1, 0, 0};
  ana_poly_set(&a, 4, cz);
  CHECK(ana_poly_roots(&a, re, im) == 3);
  CHECK(re[0] == 0.0 && re[1] == 0.0);
  CHECK_NEAR(re[2], -1.0, EXACT_TOL);
  /* leading zeros are dropped, addition aligns the constant terms */
  double cl[3] = {0, 0, 5};
  ana_poly_set(&a, 3, cl);
  CHECK(a.n == 1 && a.c[0] == 5.0);
  ana_poly_add(&a, &b, &c); /* x + 6 */
  CHECK(c.n == 2 && c.c[1] == 6.0);
}

static void test_zoh(void) {
  const double T = 0.01;
  ana_tf g, d;
  /* 1/s -> T/(z-1) */
  double n1[1] = {1}, d1[2] = {1, 0};
  ana_tf_set(&g, 1, n1, 2, d1, 0.0);
  CHECK(ana_tf_c2d_zoh(&g, T, &d) == 0);
  CHECK(d.num.n == 1 && d.den.n == 2);
  CHECK_NEAR(d.num.c[0], T, EXACT_TOL);
  CHECK_NEAR(d.den.c[1], -1.0, EXACT_TOL);
  /* a/(s+a) -> (1-e^{-aT})/(z-e^{-aT}) */
  const double a = 3.0;
  double n2[1] = {a}, d2[2] = {1, a};
  ana_tf_set(&g, 1, n2, 2, d2, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  CHECK(d.num.n == 1 && d.den.n == 2);
  CHECK_NEAR(d.num.c[0], 1.0 - exp(-a * T), EXACT_TOL);
  CHECK_NEAR(d.den.c[1], -exp(-a * T), EXACT_TOL);
  /* 1/s^2 (repeated pole at 0) -> T^2 (z + 1) / (2 (z - 1)^2) */
  double n3[1] = {1}, d3[3] = {1, 0, 0};
  ana_tf_set(&g, 1, n3, 3, d3, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  CHECK(d.num.n == 2 && d.den.n == 3);
  CHECK_NEAR(d.num.c[0], T * T / 2, EXACT_TOL);
  CHECK_NEAR(d.num.c[1], T * T / 2, EXACT_TOL);
  CHECK_NEAR(d.den.c[1], -2.0, 1e-7); /* double root at 1: eigenvalues split by ~sqrt(eps) */
  CHECK_NEAR(d.den.c[2], 1.0, 1e-7);  /* but their symmetric functions stay near eps */
  /* PT2S w^2/(s^2 + 2 zeta w s + w^2): step-invariant closed form
   *   a1 = -2 e^{-sT} cos(wd T), a2 = e^{-2 sT}, b1 = y_step(T), b2 = 1 + a1 + a2 - b1. */
  const double w = 17.0, z = 0.85, s = z * w, wd = w * sqrt(1 - z * z);
  double n4[1] = {w * w}, d4[3] = {1, 2 * z * w, w * w};
  ana_tf_set(&g, 1, n4, 3, d4, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  double a1 = -2 * exp(-s * T) * cos(wd * T), a2 = exp(-2 * s * T);
  double b1 = 1 - exp(-s * T) * (cos(wd * T) + s / wd * sin(wd * T));
  double b2 = 1 + a1 + a2 - b1;
  CHECK(d.num.n == 2 && d.den.n == 3);
  CHECK_NEAR(d.den.c[1], a1, EXACT_TOL);
  CHECK_NEAR(d.den.c[2], a2, EXACT_TOL);
  CHECK_NEAR(d.num.c[0], b1, EXACT_TOL);
  CHECK_NEAR(d.num.c[1], b2, EXACT_TOL);
  /* biproper: (s + 2)/(s + 1) = 1 + 1/(s+1), its output sampled before the input of the same instant
   * acts (the direct term seen one sample later) -> z^-1 + (1-e^{-T})/(z - e^{-T})
   * = ((2 - e^{-T}) z - e^{-T}) / (z^2 - e^{-T} z): strictly proper */
  double n5[2] = {1, 2}, d5[2] = {1, 1};
  const double e1 = exp(-T);
  ana_tf_set(&g, 2, n5, 2, d5, 0.0);
  CHECK(ana_tf_c2d_zoh(&g, T, &d) == 0);
  CHECK(d.num.n == 2 && d.den.n == 3 && d.T_s == T);
  CHECK_NEAR(d.num.c[0], 2.0 - e1, EXACT_TOL);
  CHECK_NEAR(d.num.c[1], -e1, EXACT_TOL);
  CHECK_NEAR(d.den.c[0], 1.0, EXACT_TOL);
  CHECK_NEAR(d.den.c[1], -e1, EXACT_TOL);
  CHECK_NEAR(d.den.c[2], 0.0, EXACT_TOL);
}

static void test_feedback(void) {
  /* 1/s with unit feedback -> 1/(s+1) */
  ana_tf g, h, cl;
  double n[1] = {1}, d[2] = {1, 0}, one[1] = {1};
  ana_tf_set(&g, 1, n, 2, d, 0.0);
  ana_tf_set(&h, 1, one, 1, one, 0.0);
  CHECK(ana_tf_feedback(&g, &h, &cl) == 0);
  CHECK(cl.den.n == 2 && cl.den.c[1] == 1.0 && cl.num.c[0] == 1.0);
  CHECK(ana_tf_is_stable(&cl) == 1);
  CHECK(ana_tf_is_stable(&g) == 0); /* pole at 0 is not in the open left half plane */
  CHECK_NEAR(ana_tf_dc_gain(&cl), 1.0, 0.0);
}

static void test_margins_continuous(void) {
  /* L = K / (s (s+1) (s+2)), K = 2.  Im L(jw) = 0 at w^2 = 2, |L| = K/6 there:
   * gain margin 6/K = 3 (Routh: critical K = 6).  |L| = 1 where
   * x (x+1) (x+4) = K^2, x = w^2; phase margin 90 - atan(w) - atan(w/2). */
  const double K = 2.0;
  ana_tf L;
  double n[1] = {K}, d[4] = {1, 3, 2, 0};
  ana_tf_set(&L, 1, n, 4, d, 0.0);
  ana_margins m;
  CHECK(ana_margins_compute(&L, &m) == 0);
  CHECK(m.n_pc == 1 && m.n_gc == 1);
  /* Brent to 1e-13 relative on a smooth function: 1e-9 is generous */
  CHECK_REL(m.pc_rad_s, sqrt(2.0), 1e-9);
  CHECK_REL(m.gm, 6.0 / K, 1e-9);
  CHECK_REL(m.gm_db, 20 * log10(6.0 / K), 1e-9);
  double x0, x1, x2;
  int nr = gsl_poly_solve_cubic(5.0, 4.0, -K * K, &x0, &x1, &x2);
  double x = nr == 1 ? x0 : x2; /* the one positive root */
  double wc = sqrt(x);
  CHECK_REL(m.gc_rad_s, wc, 1e-9);
  CHECK_NEAR(m.pm_deg, 90 - (atan(wc) + atan(wc / 2)) * 180 / MMC_PI, 1e-7);
  double kc;
  CHECK(ana_critical_gain(&L, &kc) == 0);
  CHECK_REL(kc * K, 6.0, 1e-6); /* the requirement: 1e-6 relative */

  /* phase -> -180 only as w -> inf: no crossover, infinite gain margin */
  double n2[1] = {2}, d2[3] = {1, 1, 0};
  ana_tf_set(&L, 1, n2, 3, d2, 0.0);
  ana_margins_compute(&L, &m);
  CHECK(isinf(m.gm) && m.n_pc == 0);
  CHECK(isinf(m.gm_db));
  CHECK(ana_critical_gain(&L, &kc) == 0 && isinf(kc)); /* 2nd order: stable for all K */
}

static void test_margins_discrete(void) {
  /* L = K / ((z-1)(z-0.5)): char. polynomial z^2 - 1.5 z + 0.5 + K.  Jury:
   * |a0| < 1 -> K < 0.5; 1 + a1 + a0 = K > 0; 1 - a1 + a0 > 0.  Critical K = 0.5
   * (a complex pair on the unit circle), so with K = 0.25 the gain margin is 2. */
  const double T = 0.1;
  ana_tf L;
  double n[1] = {1}, d[3] = {1, -1.5, 0.5};
  ana_tf_set(&L, 1, n, 3, d, T);
  double kc;
  CHECK(ana_critical_gain(&L, &kc) == 0);
  CHECK_REL(kc, 0.5, 1e-6);
  ana_tf_scale(&L, 0.25, &L);
  ana_margins m;
  ana_margins_compute(&L, &m);
  CHECK_REL(m.gm, 2.0, 1e-9);
  /* the pair on the circle: z^2 - 1.5 z + 1 = 0, cos(w T) = 0.75 */
  CHECK_REL(m.pc_rad_s, acos(0.75) / T, 1e-9);
  /* discrete integrator K T/(z-1): pole 1 - K T, stable for K < 2/T; the phase
   * reaches -180 exactly at the Nyquist frequency pi/T, where |L| = K T / 2. */
  double ni[1] = {T}, di[2] = {1, -1};
  ana_tf_set(&L, 1, ni, 2, di, T);
  ana_critical_gain(&L, &kc);
  CHECK_REL(kc, 2.0 / T, 1e-6);
  ana_margins_compute(&L, &m);
  CHECK_REL(m.pc_rad_s, MMC_PI / T, 1e-12);
  CHECK_REL(m.gm, 2.0 / T, 1e-9);
  /* zero gain: no crossover at all */
  ana_tf_scale(&L, 0.0, &L);
  ana_margins_compute(&L, &m);
  CHECK(isinf(m.gm) && isnan(m.gc_rad_s));
}

static void test_step(void) {
  const double T = 0.001;
  ana_tf g, d;
  static double y[20000];
  /* first order 1/(tau s + 1): exact samples 1 - e^{-t/tau}; 10-90 % rise tau ln 9.
   * Linear interpolation between samples T = tau/500 apart: error ~T^2/tau, far below 1e-5 s. */
  const double tau = 0.5;
  double n1[1] = {1}, d1[2] = {tau, 1};
  ana_tf_set(&g, 1, n1, 2, d1, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  int n = 10000;
  CHECK(ana_step_response(&d, n, y) == 0);
  CHECK_NEAR(y[1000], 1 - exp(-1000 * T / tau), 1e-12);
  ana_step_info si;
  ana_step_metrics(y, n, T, ana_tf_dc_gain(&d), &si);
  CHECK_NEAR(si.rise_s, tau * log(9.0), 1e-5);
  CHECK_NEAR(si.overshoot_pct, 0.0, 0.0);
  /* 2 % settling: the first sample after t = tau ln 50 */
  CHECK_NEAR(si.settling_s, tau * log(50.0), T);
  /* PT2S overshoot exp(-pi zeta / sqrt(1 - zeta^2)); the peak at pi/wd is sampled within
   * T/2, where the response is flat to second order: |y''| = w^2 OS / (1 - zeta^2) ~ 63 at
   * the peak, so the sampled peak is low by at most 0.5 * 63 * (T/2)^2 = 7.9e-6 (7.9e-4 pp). */
  const double w = 17.0, z = 0.5;
  double n2[1] = {w * w}, d2[3] = {1, 2 * z * w, w * w};
  ana_tf_set(&g, 1, n2, 3, d2, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  ana_step_response(&d, 5000, y);
  ana_step_metrics(y, 5000, T, ana_tf_dc_gain(&d), &si);
  CHECK_NEAR(si.overshoot_pct, 100 * exp(-MMC_PI * z / sqrt(1 - z * z)), 1e-3);
  CHECK_NEAR(si.undershoot, 0.0, 0.0);
  /* non-minimum phase (1 - s)/(s + 1)^2: y = 1 - e^{-t}(1 + 2t), minimum at t = 0.5
   * of 1 - 2 e^{-0.5}; t = 0.5 is a sample, so only round-off remains. */
  double n3[2] = {-1, 1}, d3[3] = {1, 2, 1};
  ana_tf_set(&g, 2, n3, 3, d3, 0.0);
  ana_tf_c2d_zoh(&g, T, &d);
  ana_step_response(&d, 15000, y);
  ana_step_metrics(y, 15000, T, ana_tf_dc_gain(&d), &si);
  CHECK_NEAR(si.undershoot, 2 * exp(-0.5) - 1, 1e-9);
}

static void test_root_locus(void) {
  /* K/(s (s+2)): poles -1 +- sqrt(1 - K) */
  ana_tf L;
  double n[1] = {1}, d[3] = {1, 2, 0};
  ana_tf_set(&L, 1, n, 3, d, 0.0);
  double k[3] = {0.0, 0.75, 5.0};
  double re[3][ANA_POLY_CAP], im[3][ANA_POLY_CAP];
  CHECK(ana_root_locus(&L, 3, k, re, im) == 2);
  CHECK_NEAR(re[1][0] + re[1][1], -2.0, 1e-12);
  CHECK_NEAR(re[1][0] * re[1][1], 0.75, 1e-12); /* -0.5, -1.5: product K */
  CHECK_NEAR(fabs(re[1][0] - re[1][1]), 1.0, 1e-12);
  CHECK_NEAR(fabs(im[2][0]), 2.0, 1e-12);       /* -1 +- 2j */
}

int main(void) {
  test_poly();
  test_zoh();
  test_feedback();
  test_margins_continuous();
  test_margins_discrete();
  test_step();
  test_root_locus();
  return TEST_SUMMARY();
}
