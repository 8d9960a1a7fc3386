/* analysis/ana_engine: the loops through the rotors against the engine lag.
 *  - the Pade approximant of order 3 is all-pass and its phase is -w tau to its known error;
 *  - the outer loop's transfer function (common factors removed) gives the same critical Kp_out as
 *    the exact sampled cascade in state space (ana_cascade_exact_critical_gain), a second route;
 *  - the inner P loop K Kp / (s (T s + 1)), sampled: its crossover is the continuous closed form
 *    w^2 (1 + T^2 w^2) = (K Kp)^2 to the ZOH's magnitude error (w T_s)^2 / 24, its phase margin the
 *    continuous one less the hold's half sample w T_s / 2;
 *  - a dead time tau leaves the crossover and takes w_c tau from the phase margin;
 *  - the rotor loops lose margin monotonically as T_r grows; the mass loop is analyze's. */
#include <math.h>
#include <stdio.h>

#include "ana_engine.h"
#include "ana_fixture.h"
#include "ana_report.h"
#include "ana_vehicle.h"
#include "mmc_units.h"
#include "test_util.h"

static void gains(mmc_params* p) {
  ana_fixture_table1(p);
  p->Ki_out = 0.0; /* free flight */
  p->T_f = 0.0;
  p->Kp_in_rotor = 20.0; /* the model's (models/vehicle_defs.xml), as test input */
  p->Kp_out_rotor = 0.8;
  p->Kp_z = 1.0;
  p->Kp_vz = 40.0;
  p->Ki_vz = 10.0;
  p->Kp_yaw = 0.2;
  p->Kp_yaw_rate = 400.0;
}

static double deg(double rad) { return rad * 180.0 / MMC_PI; }

static void pade(void) {
  ana_tf d;
  CHECK(ana_pade_delay(0.1, &d) == 0);
  for (double w = 1.0; w <= 20.0; w *= 2.0) {
    double complex v = ana_tf_freq(&d, w);
    CHECK_NEAR(cabs(v), 1.0, 1e-12); /* all-pass: rounding only */
    /* (3,3) Pade of e^-x: phase error x^7 / 1.4e5 roughly at x = w tau <= 2 (1e-3 rad at x = 2) */
    CHECK_NEAR(carg(v), -w * 0.1, 2e-3);
  }
  CHECK(ana_pade_delay(0.0, &d) == 0 && d.num.n == 1 && d.den.n == 1 && d.num.c[0] == 1.0);
}

static void two_routes(void) {
  mmc_params p;
  gains(&p);
  for (int i = 0; i < 3; i++) {
    p.T_r = 0.05 + 0.2 * i;
    ana_tf g;
    ana_cascade_margins m;
    double k;
    CHECK(ana_plant_rotor_pitch(&p, &g) == 0);
    CHECK(ana_cascade_margins_compute(&g, p.T_s, 0.0, p.Kp_in_rotor, 0.0, p.Kp_out_rotor, &m) == 0);
    CHECK(ana_cascade_exact_critical_gain(&g, p.T_s, p.Kp_in_rotor, &k) == 0);
    /* bisection to 1e-10, Brent to 1e-13: the two routes agree to 1e-8 */
    CHECK_REL(m.outer_crit_gain, k, 1e-8);
  }
}

static void inner_loop_closed_form(void) {
  mmc_params p;
  gains(&p);
  ana_tf g;
  ana_cascade_margins m, md;
  CHECK(ana_plant_rotor_pitch(&p, &g) == 0);
  CHECK(ana_cascade_margins_compute(&g, p.T_s, 0.0, p.Kp_in_rotor, 0.0, p.Kp_out_rotor, &m) == 0);
  double K = g.num.c[g.num.n - 1] * p.T_r * p.Kp_in_rotor; /* K Kp: g = (K / T) / (s (s + 1/T)) */
  double T = p.T_r;
  double wc = sqrt((sqrt(1.0 + 4.0 * T * T * K * K) - 1.0) / (2.0 * T * T));
  CHECK_REL(m.inner.gc_rad_s, wc, 1e-3); /* (w T_s)^2 / 24 = 2e-5, and the hold's magnitude sinc */
  double pm = 90.0 - deg(atan(wc * T)) - deg(wc * p.T_s / 2.0);
  CHECK_NEAR(m.inner.pm_deg, pm, 0.05); /* the hold as a half-sample delay: second order in w T_s */
  /* a 20 ms dead time: crossover kept (all-pass), phase margin less w_c tau */
  CHECK(ana_cascade_margins_compute(&g, p.T_s, 0.02, p.Kp_in_rotor, 0.0, p.Kp_out_rotor, &md) == 0);
  CHECK_REL(md.inner.gc_rad_s, m.inner.gc_rad_s, 1e-5); /* the hold acts on the product: all-pass to (w T_s)^2 */
  CHECK_NEAR(md.inner.pm_deg, m.inner.pm_deg - deg(m.inner.gc_rad_s * 0.02), 0.01); /* Pade at x = 0.04 */
}

static void study(void) {
  mmc_params p;
  gains(&p);
  ana_engine_study st;
  CHECK(ana_engine_study_compute(&p, &st) == 0);
  CHECK(st.n == ANA_ENGINE_NT);
  CHECK_NEAR(st.pt[0].T_r_s, 0.05, 1e-15);
  CHECK_NEAR(st.pt[st.n - 1].T_r_s, 0.5, 1e-15);
  int falling = 1;
  for (int i = 1; i < st.n; i++)
    falling &= st.pt[i].rotor.outer_crit_gain < st.pt[i - 1].rotor.outer_crit_gain &&
               st.pt[i].rotor.inner.pm_deg < st.pt[i - 1].rotor.inner.pm_deg &&
               st.pt[i].height.outer.gm < st.pt[i - 1].height.outer.gm &&
               st.pt[i].yaw.outer.gm < st.pt[i - 1].yaw.outer.gm;
  CHECK(falling);
  /* the mass loop is analyze's free-flight cascade (ana_report) */
  static ana_results r;
  char err[256];
  CHECK(ana_results_compute(&p, 0, &r, err, sizeof err) == 0);
  CHECK_REL(st.mmc.outer_crit_gain, r.ff_outer_critical_gain_exact, 1e-8); /* the two routes, as above */
  CHECK(r.engine.n == ANA_ENGINE_NT);
  CHECK(ana_results_compute(&p, 1, &r, err, sizeof err) == 0 && r.engine.n == 0); /* not on the gimbal */
  printf("rotor critical Kp_out: T_r 0.05 %.4g, 0.5 %.4g; mass loop %.4g\n", st.pt[0].rotor.outer_crit_gain,
         st.pt[st.n - 1].rotor.outer_crit_gain, st.mmc.outer_crit_gain);
}

int main(void) {
  (void)sig4_tol;
  pade();
  two_routes();
  inner_loop_closed_form();
  study();
  return TEST_SUMMARY();
}
