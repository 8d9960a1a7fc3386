/* Tests of analysis/ana_vehicle and ana_design: the paper's printed (39) and (61)
 * from Table 1, and physics checks of the models, the cascade and the studies. */
#include <math.h>

#include "ana_design.h"
#include "ana_fixture.h"
#include "ana_vehicle.h"
#include "mmc_paper.h"
#include "test_util.h"

static void test_39_61(const mmc_params* p) {
  ana_tf g, gd, o;
  CHECK(ana_g_mm(p, 0, &g) == 0);
  CHECK(ana_tf_c2d_zoh(&g, p->T_s, &gd) == 0);
  /* (39) as printed (params/mmc_paper.h): a quadratic over a monic cubic */
  double n39[MMC_PAPER_POLY_MAX], d39[MMC_PAPER_POLY_MAX], n61[MMC_PAPER_POLY_MAX], d61[MMC_PAPER_POLY_MAX];
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ39_NUM, n39, MMC_PAPER_POLY_MAX) == 3);
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ39_DEN, d39, MMC_PAPER_POLY_MAX) == 4);
  CHECK(gd.num.n == 3 && gd.den.n == 4);
  for (int i = 0; i < 3; i++) CHECK_NEAR(gd.num.c[i], n39[i], sig4_tol(n39[i]));
  for (int i = 1; i < 4; i++) CHECK_NEAR(gd.den.c[i], d39[i], sig4_tol(d39[i]));
  /* (61) as printed: a quadratic over a monic quartic */
  CHECK(ana_outer_plant(&gd, p->Kp_in, &o) == 0);
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ61_NUM, n61, MMC_PAPER_POLY_MAX) == 3);
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ61_DEN, d61, MMC_PAPER_POLY_MAX) == 5);
  CHECK(o.num.n == 3 && o.den.n == 5);
  for (int i = 0; i < 3; i++) CHECK_NEAR(o.num.c[i], n61[i], sig4_tol(n61[i]));
  for (int i = 1; i < 5; i++) CHECK_NEAR(o.den.c[i], d61[i], sig4_tol(d61[i]));
  /* the paper's integrator is forward Euler: num(61) = Kp_in T_s num(39) exactly */
  for (int i = 0; i < 3; i++) CHECK_NEAR(o.num.c[i], p->Kp_in * p->T_s * gd.num.c[i], 1e-16);
}

static void test_models(const mmc_params* p) {
  ana_tf g, gb, gr, s;
  ana_g_mm(p, 0, &g);
  ana_g_mm(p, 1, &gb);
  /* low frequency: an integrator of gain 2 m g / I_yy (PT2S -> 1, s^2 term -> 0) */
  double w = 1e-4;
  CHECK_REL(cabs(ana_tf_freq(&g, w)) * w, 2 * p->m * p->g / p->I_yy, 1e-6); /* O((w/w_mm)^2) */
  /* zeros at s^2 = g / ((1 - 4 mu) z_m): one in the right half plane for z_m > 0 */
  double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  CHECK(ana_tf_zeros(&g, re, im) == 2);
  double zr = sqrt(p->g / ((1 - 4 * p->m / p->M) * p->z_m));
  CHECK_REL(fmax(re[0], re[1]), zr, 1e-12);
  CHECK(ana_tf_zeros(&gb, re, im) == 2);
  CHECK_REL(fmax(re[0], re[1]), sqrt(p->g / p->z_m), 1e-12); /* gimbal: mu = 0, (47) */
  /* (48): integrator gain 4 b_f omega_0 L / (nu I_yy), pole at -1/T_r */
  ana_g_r(p, &gr);
  CHECK_REL(cabs(ana_tf_freq(&gr, w)) * w, 4 * p->b_f * p->omega_0 * p->L / (p->nu * p->I_yy), 1e-6);
  /* (60) is the sensitivity d ln G / d ln z_m: compare with a central difference */
  ana_s_z(p, 0, &s);
  mmc_params q1 = *p, q2 = *p;
  double h = 1e-6 * p->z_m;
  q1.z_m += h;
  q2.z_m -= h;
  ana_tf g1, g2;
  ana_g_mm(&q1, 0, &g1);
  ana_g_mm(&q2, 0, &g2);
  for (double wk = 0.5; wk < 100; wk *= 3) {
    double complex d = (ana_tf_freq(&g1, wk) - ana_tf_freq(&g2, wk)) / (2 * h);
    double complex fd = d * p->z_m / ana_tf_freq(&g, wk);
    /* central difference, step 1e-6 relative: truncation ~1e-12, round-off ~1e-10 */
    CHECK_NEAR(cabs(fd - ana_tf_freq(&s, wk)), 0.0, 1e-7);
  }
}

static void test_margins_vehicle(const mmc_params* p) {
  /* Continuous (38): the numerator 2mg + c w^2 (c = 2 m (1-4mu) z_m) is real positive
   * on s = jw, so the phase is -180 where the PT2S phase is -90, at w = omega_mm,
   * where |PT2S| = 2 zeta: gain margin 2 zeta I_yy w_mm / (2 m g + c w_mm^2). */
  ana_tf g, gp;
  ana_margins m;
  ana_g_mm(p, 0, &g);
  ana_margins_compute(&g, &m);
  double c = 2 * p->m * (1 - 4 * p->m / p->M) * p->z_m;
  double wmm = p->omega_mm;
  CHECK_REL(m.pc_rad_s, wmm, 1e-9);
  CHECK_REL(m.gm, 2 * p->zeta_mm * p->I_yy * wmm / (2 * p->m * p->g + c * wmm * wmm), 1e-9);
  /* PT1 servo: the phase only tends to -180 (paper A2: infinite gain margin) */
  ana_g_mm_pt1(p, 0, &gp);
  ana_margins_compute(&gp, &m);
  CHECK(isinf(m.gm));
  /* The gain margin of the discrete loop equals its critical P gain (one crossover,
   * stable at small gain): two different algorithms, same number. */
  ana_tf gd;
  ana_tf_c2d_zoh(&g, p->T_s, &gd);
  ana_margins_compute(&gd, &m);
  double kc;
  ana_critical_gain(&gd, &kc);
  CHECK_REL(m.gm, kc, 1e-6);
}

static void test_routh(const mmc_params* p0) {
  /* Continuous rate loop k G_mm, G_mm = (n2 s^2 + n0) / (s (s^2 + 2 zeta w s + w^2)):
   * char. polynomial s^3 + (2 zeta w + k n2) s^2 + w^2 s + k n0.  Routh: stable iff
   * k (n0 - n2 w^2) < 2 zeta w^3 (and 2 zeta w + k n2 > 0, implied), so the critical gain
   * is 2 zeta w^3 / (n0 - n2 w^2), infinite when n0 <= n2 w^2 (z_m sufficiently below 0). */
  const double zs[6] = {0.2, 0.05, 0.0, -0.01, -0.05, -0.2};
  for (int i = 0; i < 6; i++) {
    mmc_params p = *p0;
    p.z_m = zs[i];
    ana_tf g;
    ana_g_mm(&p, 0, &g);
    double w = p.omega_mm, z = p.zeta_mm, mu = p.m / p.M;
    double n2 = -2 * p.m * (1 - 4 * mu) * p.z_m * w * w / p.I_yy, n0 = 2 * p.m * p.g * w * w / p.I_yy;
    double kc;
    CHECK(ana_critical_gain(&g, &kc) == 0);
    if (n0 - n2 * w * w <= 0)
      CHECK(isinf(kc));
    else
      CHECK_REL(kc, 2 * z * w * w * w / (n0 - n2 * w * w), 1e-8); /* bisection to 1e-10 */
  }
}

static void test_cascade(const mmc_params* p) {
  /* The exact cascade by a second route: ZOH(G/s) and ZOH(G) share the states, so
   * the closed loop's characteristic polynomial is (z-1) den_d + Kp_in ((z-1) N_w + Kp_out N_th)
   * with ZOH(G) = N_w / den_d, ZOH(G/s) = N_th / ((z-1) den_d).  Its critical Kp_out is
   * that of the loop Kp_in N_th / ((z-1) (den_d + Kp_in N_w)). */
  ana_tf g, gi, gd, gid, L;
  ana_g_mm(p, 0, &g);
  double one = 1, s1[2] = {1, 0};
  ana_tf_set(&gi, 1, &one, 2, s1, 0.0);
  ana_tf_mul(&g, &gi, &gi); /* G / s */
  ana_tf_c2d_zoh(&g, p->T_s, &gd);
  ana_tf_c2d_zoh(&gi, p->T_s, &gid);
  ana_poly kn = gd.num, t, zm1;
  double c_zm1[2] = {1, -1};
  ana_poly_set(&zm1, 2, c_zm1);
  ana_poly_scale(&kn, p->Kp_in);
  ana_poly_add(&gd.den, &kn, &t);
  ana_poly_mul(&t, &zm1, &L.den);
  L.num = gid.num;
  ana_poly_scale(&L.num, p->Kp_in);
  L.T_s = p->T_s;
  ana_tf_normalize(&L);
  double k_tf, k_ss, k_paper;
  CHECK(ana_critical_gain(&L, &k_tf) == 0);
  CHECK(ana_cascade_exact_critical_gain(&g, p->T_s, p->Kp_in, &k_ss) == 0);
  /* both bisect to 1e-10; the two discretisations agree to round-off */
  CHECK_REL(k_ss, k_tf, 1e-8);
  /* the issue: the exact cascade differs from the paper's convention by several percent */
  ana_tf o;
  ana_outer_plant(&gd, p->Kp_in, &o);
  ana_critical_gain(&o, &k_paper);
  CHECK(fabs(k_ss / k_paper - 1) > 0.01);
  /* the angle follows a constant reference: DC gain 1 (integrator in the loop) */
  ana_ss cl;
  ana_cascade_exact(&g, p->T_s, p->Kp_in, p->Kp_out, &cl);
  static double y[3000];
  ana_ss_step(&cl, 3000, y);
  CHECK_NEAR(y[2999], 1.0, 1e-6); /* 30 s, slowest pole ~e^{-1.4 t}: settled far below 1e-6 */
  CHECK(y[0] == 0.0);
}

static void test_design(const mmc_params* p) {
  /* A4, the paper's conditions (params/mmc_paper.h): servo damping zeta, inertia I = I_yy, gain-margin
   * limit GM, phase-margin limit PM, omega_mm in [w_lo, w_hi]. */
  const double zeta = mmc_paper(MMC_PAPER_A4_ZETA_MM), I_yy = mmc_paper(MMC_PAPER_A4_I_YY_KGM2);
  const double gm = mmc_paper(MMC_PAPER_A4_GAIN_MARGIN_MIN), pm = mmc_paper(MMC_PAPER_A4_PHASE_MARGIN_MIN_DEG);
  const double w_lo = mmc_paper(MMC_PAPER_A4_OMEGA_MM_LO_RAD_S), w_hi = mmc_paper(MMC_PAPER_A4_OMEGA_MM_HI_RAD_S);
  /* With z_m = 0 the gain margin is 2 zeta I w_mm / (2 m g) (see above), so the gain-margin
   * limit GM is met from w_mm = GM m g / (zeta I) on; the phase margin there is above PM, so the
   * gain margin binds. */
  mmc_params q = *p;
  q.z_m = 0.0;
  double w;
  CHECK(ana_omega_mm_min(&q, I_yy, zeta, gm, pm, w_lo, w_hi, &w) == 0);
  CHECK_REL(w, gm * 2 * q.m * q.g / (2 * zeta * I_yy), 1e-8); /* Brent to 1e-10 */
  /* with z_m = 0.05 the gain margin peaks at w_mm = sqrt(2 m g / c) at a value below GM */
  CHECK(ana_omega_mm_min(p, I_yy, zeta, gm, pm, w_lo, w_hi, &w) == 0);
  CHECK(isnan(w));
  /* A5: the PT2S acceleration jumps to w_mm^2 step at t = 0+; the speed peaks where
   * w_d t = acos(zeta), at step w_mm e^{-zeta w_mm t}: closed forms of (29). */
  ana_servo_demand sd; /* 0.2 s: the speed peak is at ~0.062 s */
  CHECK(ana_servo_demand_compute(p, p->dl, 20000, 1e-5, NULL, NULL, NULL, &sd) == 0);
  CHECK_REL(sd.peak_torque_nm, p->m * p->omega_mm * p->omega_mm * p->dl * p->r, 1e-12);
  double wd = p->omega_mm * sqrt(1 - p->zeta_mm * p->zeta_mm), tp = acos(p->zeta_mm) / wd;
  double vp = p->dl * p->omega_mm * exp(-p->zeta_mm * p->omega_mm * tp);
  CHECK_REL(sd.peak_speed_rad_s, vp / p->r, 1e-6); /* sampled 1e-5 s apart: error ~(dt w)^2 */
  /* A3, the paper's (50)-(57): I_b,yy solved from (57) makes (56) = 0.93 rad/s^2 at (1 kg, 0.84 m)
   * (to rounding); the cubic's root for m = 1 must then come out at the paper's L_e = 0.84 m, which it
   * reads off Fig. 5 to two decimals (+-0.005): the check that (50)-(57) are coded as printed. */
  double Ib = ana_a3_body_inertia_yy(p);
  CHECK_REL(ana_a3_max_ang_acc(p, Ib, 1.0, 0.84), 0.93, 1e-12);
  double L;
  CHECK(ana_a3_optimal_arm_length(p, Ib, 1.0, &L) == 0);
  CHECK_NEAR(L, 0.84, 0.005);
  /* for any m, L_e is where (56) peaks (the cubic is the numerator of its derivative) */
  double h = 1e-4;
  for (double m = 0.5; m <= 3.01; m += 0.5) {
    CHECK(ana_a3_optimal_arm_length(p, Ib, m, &L) == 0);
    CHECK(ana_a3_max_ang_acc(p, Ib, m, L) > ana_a3_max_ang_acc(p, Ib, m, L - h));
    CHECK(ana_a3_max_ang_acc(p, Ib, m, L) > ana_a3_max_ang_acc(p, Ib, m, L + h));
  }
  /* (55): the two pitch masses as points about the CoG, which their own displacement x moves by
   * 2 m x / M; the arms' and the body's terms do not depend on x */
  double m = 1.5, La = 0.9, x = 0.3, cog = 2 * m * x / p->M;
  double pts = m * (pow(La / 2 + x - cog, 2) + pow(-La / 2 + x - cog, 2));
  CHECK_REL(ana_a3_inertia_yy(p, Ib, m, La, x) - ana_a3_inertia_yy(p, Ib, m, La, 0), pts - m * La * La / 2, 1e-12);
  /* (50): the torque of both masses at x is 2 m g x */
  CHECK_REL(ana_a3_ang_acc(p, Ib, m, La, x) * ana_a3_inertia_yy(p, Ib, m, La, x), 2 * m * p->g * x, 1e-14);
}

/* The testbed plant G_tb with its gravity stiffness, against (47) and against physics. */
static void test_testbed(const mmc_params* p0) {
  mmc_params p = *p0;
  ana_testbed tb;
  ana_tf g47, gtb, g0;
  ana_testbed_from_params(&p, ANA_GIMBAL_RING_I_KGM2, &tb);
  CHECK(ana_g_mm(&p, 1, &g47) == 0);
  CHECK(ana_g_testbed(&p, &tb, &gtb) == 0);
  /* k: the weight M g acting at the vehicle's CoG height above the point (4 m z_m / M + z_b, z_b = 0 here)
   * plus the two pitch masses sliding down their tilted rails against the servo spring m omega_mm^2:
   * displacement g theta / omega_mm^2 each, moment 2 m g (g / omega_mm^2) per radian */
  double k_weight = p.M * p.g * (4 * p.m * p.z_m / p.M);
  double k_servo = 2 * (p.m * p.g) * (p.g / (p.omega_mm * p.omega_mm));
  CHECK_REL(tb.k_nm_rad, k_weight + k_servo, 1e-12); /* rounding only */
  /* (44) as printed: two masses' weight at z_m, restoring, no servo term (z_b = 0): minus half the
   * weight term of the four masses */
  CHECK_REL(tb.k_printed_nm_rad, -0.5 * k_weight, 1e-12);
  CHECK(tb.I_p_kgm2 > p.I_yy && tb.I_p_kgm2 < 1.001 * p.I_yy); /* parallel axis + ring: 0.05 % with Table 1 */
  /* (47) in the limit k -> 0: with k = 0, I_p = I_yy, z_arm = z_m it IS (47) (rounding only) */
  ana_testbed t0 = {p.I_yy, 0.0, p.z_m, 0.0};
  CHECK(ana_g_testbed(&p, &t0, &g0) == 0);
  for (double w = 0.1; w < 200; w *= 1.7) {
    CHECK_REL(cabs(ana_tf_freq(&g0, w)), cabs(ana_tf_freq(&g47, w)), 1e-12);
    CHECK_NEAR(carg(ana_tf_freq(&g0, w) / ana_tf_freq(&g47, w)), 0.0, 1e-12);
  }
  /* ... and approaching it as k -> 0: at s = jw, G_tb / (47) = I_yy w^2 / (I_p w^2 + k) exactly (z_b = 0) */
  for (double kf = 1.0; kf > 1e-7; kf *= 0.01) {
    ana_testbed tk = tb;
    tk.k_nm_rad = kf * tb.k_nm_rad;
    CHECK(ana_g_testbed(&p, &tk, &gtb) == 0);
    for (double w = 0.5; w < 50; w *= 2) {
      double complex ratio = ana_tf_freq(&gtb, w) / ana_tf_freq(&g47, w);
      double expect = p.I_yy * w * w / (tk.I_p_kgm2 * w * w + tk.k_nm_rad);
      CHECK_REL(creal(ratio), expect, 1e-10); /* rounding of the 5th-order polynomials */
      CHECK_NEAR(cimag(ratio), 0.0, 1e-10);
    }
  }
  /* Table 1: 29 % below (47) at 1 rad/s (measured), < 5 % at 4 rad/s */
  ana_g_testbed(&p, &tb, &gtb);
  CHECK(cabs(ana_tf_freq(&gtb, 1.0)) < 0.75 * cabs(ana_tf_freq(&g47, 1.0)));
  CHECK(cabs(ana_tf_freq(&gtb, 4.0)) > 0.95 * cabs(ana_tf_freq(&g47, 4.0)));
  /* the inverted pendulum: a real pole at +sqrt(k / I_p) */
  double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  int np = ana_tf_poles(&gtb, re, im);
  double pmax = -1e9;
  for (int i = 0; i < np; i++)
    if (fabs(im[i]) < 1e-9) pmax = fmax(pmax, re[i]);
  CHECK_REL(pmax, sqrt(tb.k_nm_rad / tb.I_p_kgm2), 1e-9);
  /* static tilt per mass offset: theta / u = G / s -> 2 m g / (-k) (moment balance 2 m g u = -k theta) */
  double w = 1e-4;
  CHECK_REL(cabs(ana_tf_freq(&gtb, w)) / w, 2 * p.m * p.g / tb.k_nm_rad, 1e-6); /* O(w^2) */
  /* z_b = 0.05 m: the body's weight joins in, k = 19.3 N m/rad (tests/exp/exp_gimbal_freq_test.c) */
  p.z_b = 0.05;
  ana_testbed_from_params(&p, ANA_GIMBAL_RING_I_KGM2, &tb);
  CHECK_REL(tb.k_nm_rad, p.M * p.g * (4 * p.m * p.z_m / p.M + p.z_b) + k_servo, 1e-12);
  CHECK_REL(tb.z_arm_m, p.z_m + p.z_b, 1e-12);
}

int main(void) {
  mmc_params p;
  ana_fixture_table1(&p);
  test_39_61(&p);
  test_models(&p);
  test_margins_vehicle(&p);
  test_routh(&p);
  test_cascade(&p);
  test_design(&p);
  test_testbed(&p);
  return TEST_SUMMARY();
}
