/* ctl_yaw, directly: the error wrapped to [-pi, pi] (the short way round), the P-P
 * cascade, the bound of the differential, the setters; and closed loop around the
 * yaw dynamics of the vehicle (rotor lag, drag moments b_m b_f W^2). */
#include <math.h>
#include <string.h>

#include "mmc_units.h"
#include "ctl_flight.h"
#include "ctl_test_params.h"
#include "ctl_yaw.h"
#include "test_util.h"

static const double DEG = MMC_PI / 180.0;

static ctl_yaw_cfg nominal(const mmc_params* p) {
  ctl_flight_cfg f;
  ctl_flight_cfg_from_params(p, CTL_ATT_MMC, &f);
  ctl_yaw_cfg c = {.Kp_yaw = f.Kp_yaw, .Kp_yaw_rate = f.Kp_yaw_rate, .domega_max_rad_s = f.domega_yaw_max_rad_s};
  return c;
}

/* Yaw dynamics around hover (MODEL.md (17), (27)): the four rotors with lag T_r,
 * commanded w_h + dO (rotors 1, 3) and w_h - dO (2, 4) by the mixer, and
 *   I_zz r' = b_m b_f (W1^2 - W2^2 + W3^2 - W4^2) + tau_d,   psi' = r.
 * Rotors 1, 3 and 2, 4 start alike and get the same commands, so W1 = W3 = w_h + d,
 * W2 = W4 = w_h - d with d the lagged dO, and the moment is 8 b_m b_f w_h d exactly
 * (the squares cancel).  psi is kept unwrapped here.  Semi-implicit Euler, 10
 * substeps per tick, the commands held (ZOH). */
typedef struct yawsim {
  double W[4], psi, r, acc_max;
} yawsim;

static void yaw_run(yawsim* s, const mmc_params* p, double w_h, double dO, double tau_d) {
  const int n = 10;
  const double dt = p->T_s / n;
  const double ref[4] = {w_h + dO, w_h - dO, w_h + dO, w_h - dO};
  for (int k = 0; k < n; k++) {
    double m = 0.0;
    for (int i = 0; i < 4; i++) m += (i % 2 ? -1.0 : 1.0) * p->b_m * p->b_f * s->W[i] * s->W[i];
    double acc = (m + tau_d) / p->I_zz;
    if (fabs(acc) > s->acc_max) s->acc_max = fabs(acc);
    for (int i = 0; i < 4; i++) s->W[i] += (ref[i] - s->W[i]) / p->T_r * dt;
    s->r += acc * dt;
    s->psi += s->r * dt;
  }
}

/* Closed loop from psi0 at rest to ref for t_end_s; psi_max gets the largest psi. */
static yawsim fly(const mmc_params* p, const ctl_yaw_cfg* cfg, double psi0, double ref, double tau_d,
                  double t_end_s, double* psi_max) {
  const double w_h = mmc_params_hover_omega(p);
  ctl_yaw y;
  ctl_yaw_init(&y, cfg);
  yawsim s = {.W = {w_h, w_h, w_h, w_h}, .psi = psi0, .r = 0.0, .acc_max = 0.0};
  *psi_max = psi0;
  long n = lround(t_end_s / p->T_s);
  for (long k = 0; k < n; k++) {
    double dO = ctl_yaw_step(&y, ref, ctl_wrap_pi(s.psi), s.r);
    yaw_run(&s, p, w_h, dO, tau_d);
    if (s.psi > *psi_max) *psi_max = s.psi;
  }
  return s;
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  const ctl_yaw_cfg nom = nominal(&p);
  ctl_yaw y;
  ctl_yaw_init(&y, &nom);

  /* ---- wrap to [-pi, pi]: remainder() is exact, so inside (-pi, pi) the angle comes
   * back unchanged (==); a turn more or less is taken off to the rounding of
   * a +- 2 pi k (|a + 2 pi k| < 70: ulp 1.4e-14; tolerance 3e-14) ---- */
  CHECK(ctl_wrap_pi(0.0) == 0.0);
  CHECK(ctl_wrap_pi(-0.3) == -0.3);
  CHECK(ctl_wrap_pi(3.1) == 3.1);
  for (int k = -10; k <= 10; k++) {
    for (int j = 0; j <= 20; j++) {
      double a = -3.1 + 0.31 * j;
      double w = ctl_wrap_pi(a + 2.0 * MMC_PI * k);
      CHECK(w >= -MMC_PI && w <= MMC_PI);
      CHECK_NEAR(w, a, 3e-14);
    }
  }
  /* just past +-pi the wrapped angle jumps to the other end */
  CHECK_NEAR(ctl_wrap_pi(MMC_PI + 0.01), -MMC_PI + 0.01, 1e-15); /* rounding of pi + 0.01: 4.4e-16 */
  CHECK_NEAR(ctl_wrap_pi(-MMC_PI - 0.01), MMC_PI - 0.01, 1e-15);

  /* ---- the yaw error is taken the short way round.  ref 179 deg, yaw -179 deg: the
   * raw difference is +358 deg, the short way -2 deg (through 180 deg); ref -179,
   * yaw 179: +2 deg.  Tolerance: rounding of the degree conversion and of the
   * difference (numbers ~6.3), 1e-14 rad. ---- */
  ctl_yaw_step(&y, 179.0 * DEG, -179.0 * DEG, 0.0);
  CHECK_NEAR(y.err_rad, -2.0 * DEG, 1e-14);
  CHECK_NEAR(y.rate_ref_rad_s, nom.Kp_yaw * -2.0 * DEG, 1e-14);
  CHECK(y.domega_rad_s < 0.0); /* turn the negative way */
  ctl_yaw_step(&y, -179.0 * DEG, 179.0 * DEG, 0.0);
  CHECK_NEAR(y.err_rad, 2.0 * DEG, 1e-14);
  CHECK(y.domega_rad_s > 0.0);
  /* across 0 nothing is wrapped: ref 10, yaw -20 deg: +30 deg */
  ctl_yaw_step(&y, 10.0 * DEG, -20.0 * DEG, 0.0);
  CHECK_NEAR(y.err_rad, 30.0 * DEG, 1e-15);
  /* a reference given as 3 pi / 2 (= -pi / 2) is the same heading */
  ctl_yaw_step(&y, 1.5 * MMC_PI, 0.0, 0.0);
  CHECK_NEAR(y.err_rad, -0.5 * MMC_PI, 1e-15);

  /* ---- P-P cascade: r_ref = Kp_yaw e, dO = Kp_yaw_rate (r_ref - r).
   * e = 0.05 rad, r = 0.004 rad/s: r_ref = 0.2 * 0.05 = 0.01 rad/s,
   * dO = 400 (0.01 - 0.004) = 2.4 rad/s.  The controller forms the same products in
   * the same order, so == against the formula; the value 2.4 to rounding, 1e-13. */
  {
    double dO = ctl_yaw_step(&y, 0.05, 0.0, 0.004);
    CHECK(y.err_rad == 0.05);
    CHECK(y.rate_ref_rad_s == nom.Kp_yaw * 0.05);
    CHECK(dO == nom.Kp_yaw_rate * (nom.Kp_yaw * 0.05 - 0.004));
    CHECK_NEAR(dO, 2.4, 1e-13);
    CHECK(y.domega_rad_s == dO);
    /* a positive yaw rate damps: at zero error, r = 0.01 rad/s -> -4 rad/s */
    CHECK_NEAR(ctl_yaw_step(&y, 0.3, 0.3, 0.01), -nom.Kp_yaw_rate * 0.01, 1e-13);
    /* P-P: no memory, the output depends on this tick's inputs only */
    double a1 = ctl_yaw_step(&y, 0.1, 0.02, -0.003);
    ctl_yaw_step(&y, -2.0, 1.0, 0.5);
    CHECK(ctl_yaw_step(&y, 0.1, 0.02, -0.003) == a1);
  }

  /* ---- differential bound +-domega_max (60 rad/s): an error of 1 rad asks for
   * 400 * 0.2 = 80 rad/s; symmetric; just inside the bound the law holds. ---- */
  CHECK(nom.domega_max_rad_s == 60.0);
  CHECK(ctl_yaw_step(&y, 1.0, 0.0, 0.0) == 60.0);
  CHECK(ctl_yaw_step(&y, -1.0, 0.0, 0.0) == -60.0);
  CHECK(ctl_yaw_step(&y, 0.0, 0.0, -1.0) == 60.0); /* rate alone: 400 rad/s asked */
  CHECK(ctl_yaw_step(&y, 0.0, 0.0, 1.0) == -60.0);
  CHECK(y.rate_ref_rad_s == 0.0);
  /* 0.7 rad -> 56 rad/s: inside; tolerance rounding, 1e-13 */
  CHECK_NEAR(ctl_yaw_step(&y, 0.7, 0.0, 0.0), 0.7 * nom.Kp_yaw * nom.Kp_yaw_rate, 1e-13);
  /* the rate reference itself is not bounded (only the differential is) */
  CHECK_NEAR(y.rate_ref_rad_s, 0.14, 1e-15);

  /* ---- reset: outputs cleared, cfg kept ---- */
  ctl_yaw_cfg before = y.cfg;
  ctl_yaw_reset(&y);
  CHECK(memcmp(&before, &y.cfg, sizeof before) == 0);
  CHECK(y.err_rad == 0.0 && y.rate_ref_rad_s == 0.0 && y.domega_rad_s == 0.0);

  /* ---- setters: the same numbers, bit for bit, as a controller initialised with the
   * gains; invalid gains refused, nothing changed ---- */
  {
    ctl_yaw_cfg g = nom;
    g.Kp_yaw = 0.5;
    g.Kp_yaw_rate = 1000.0;
    ctl_yaw a, b;
    ctl_yaw_init(&a, &g);
    ctl_yaw_init(&b, &nom);
    CHECK(ctl_yaw_set_Kp_yaw(&b, g.Kp_yaw) == 0);
    CHECK(ctl_yaw_set_Kp_yaw_rate(&b, g.Kp_yaw_rate) == 0);
    CHECK(memcmp(&a.cfg, &b.cfg, sizeof a.cfg) == 0);
    int same = 1;
    for (int k = 0; k < 2000; k++) {
      double t = k * p.T_s;
      double ref = 4.0 * sin(0.3 * t), psi = ctl_wrap_pi(5.0 * cos(0.21 * t)), r = 0.3 * sin(1.3 * t);
      if (ctl_yaw_step(&a, ref, psi, r) != ctl_yaw_step(&b, ref, psi, r)) same = 0;
    }
    CHECK(same);
    ctl_yaw snap;
    memcpy(&snap, &b, sizeof b);
    CHECK(ctl_yaw_set_Kp_yaw(&b, -0.1) == -1);
    CHECK(ctl_yaw_set_Kp_yaw_rate(&b, NAN) == -1);
    CHECK(ctl_yaw_set_Kp_yaw_rate(&b, -INFINITY) == -1);
    CHECK(memcmp(&snap, &b, sizeof b) == 0);
  }

  /* ---- closed loop around the yaw dynamics.  Linearised, r / dO = Ky / (s (T_r s + 1)),
   * Ky = 8 b_m b_f w_h / I_zz = 0.0013 (rad/s^2)/(rad/s); with the P-P cascade
   *   T_r s^3 + s^2 + Ky Kp_yaw_rate s + Ky Kp_yaw_rate Kp_yaw = 0
   * has roots -4.44, -0.28 +- 0.20 j: after 80 s the slowest is down by e^-22 = 3e-10.
   * The moment is linear in dO here (see yaw_run), so the equilibria are exact. */
  {
    const double w_h = mmc_params_hover_omega(&p), k_m = 8.0 * p.b_m * p.b_f * w_h; /* N m per rad/s */
    double psi_max;
    /* (a) a 0.3 rad step: the plant integrates, so no steady-state error.
     * Tolerance 1e-9 rad: 3e-10 of 0.3 rad is 1e-10, a factor 10 for sampling. */
    yawsim s = fly(&p, &nom, 0.0, 0.3, 0.0, 80.0, &psi_max);
    CHECK_NEAR(s.psi, 0.3, 1e-9);
    CHECK_NEAR(s.r, 0.0, 1e-9);
    /* damping ratio 0.82 of the slow pair: overshoot exp(-pi 0.82 / sqrt(1 - 0.82^2))
     * = 1.1 %; the fast pole adds lag, not overshoot: below 2 % of the step */
    CHECK(psi_max < 0.3 * 1.02);
    /* (b) a constant disturbance moment tau_d = -0.2 N m: P-P holds it with a
     * differential dO = -tau_d / k_m = 12.8 rad/s, so the heading settles at the
     * error e = -tau_d / (k_m Kp_yaw_rate Kp_yaw) = 0.160 rad.  Tolerance as in (a). */
    const double tau_d = -0.2;
    s = fly(&p, &nom, 0.0, 0.3, tau_d, 80.0, &psi_max);
    CHECK_NEAR(0.3 - s.psi, -tau_d / (k_m * nom.Kp_yaw_rate * nom.Kp_yaw), 1e-9);
    CHECK_NEAR(s.W[0] - w_h, -tau_d / k_m, 1e-7); /* 3e-10 of 12.8 rad/s, a factor 25 */
    /* (c) the short way round in closed loop: from -179 deg to a reference of +179 deg
     * the vehicle turns by -2 deg (to -181 deg unwrapped), never up towards +179 the
     * long way (358 deg).  Tolerance as in (a).  The heading never rises above its
     * start: the P-P loop has no zero, so no wrong-way start. */
    s = fly(&p, &nom, -179.0 * DEG, 179.0 * DEG, 0.0, 80.0, &psi_max);
    CHECK_NEAR(s.psi, -181.0 * DEG, 1e-9);
    CHECK(psi_max <= -179.0 * DEG);
    /* (d) a large step (3 rad, 400 * 0.2 * 3 = 240 rad/s asked) saturates the
     * differential at 60 rad/s: the yaw acceleration stays at or below
     * k_m 60 / I_zz = 0.078 rad/s^2 (the lagged differential cannot exceed its bounded
     * command, ctl_flight.h), and reaches it (to 1 %, after 5 s = 25 T_r at the bound).
     * Tolerance of the upper bound: rounding of the squares in the moment, 1e-9
     * relative (the squares are 1.8e5, their difference 2e4). */
    const double acc_lim = k_m * nom.domega_max_rad_s / p.I_zz;
    s = fly(&p, &nom, 0.0, 3.0, 0.0, 5.0, &psi_max);
    CHECK(s.acc_max <= acc_lim * (1.0 + 1e-9));
    CHECK(s.acc_max >= 0.99 * acc_lim);
    CHECK_NEAR(acc_lim, 0.078, 0.0005); /* the number in ctl_flight.h, to its 2 digits */
  }
  /* Kd_yaw (the Gazebo set's 0.1): r_ref = Kp_yaw e - Kd_yaw r, D on the measured rate */
  {
    ctl_yaw_cfg yc = {.Kp_yaw = 1.0, .Kd_yaw = 0.1, .Kp_yaw_rate = 75.0, .domega_max_rad_s = 1e3};
    ctl_yaw yy;
    ctl_yaw_init(&yy, &yc);
    ctl_yaw_step(&yy, 0.2, 0.0, 0.5);
    CHECK_NEAR(yy.rate_ref_rad_s, 1.0 * 0.2 - 0.1 * 0.5, 1e-15);
    CHECK_NEAR(yy.domega_rad_s, 75.0 * (0.15 - 0.5), 1e-12);
  }
  return TEST_SUMMARY();
}
