/* Experiment 4: the MuJoCo model linearised about hover
 * (mjd_transitionFD), reduced to the pitch channel mass input -> body rate,
 * against (38) and against physics derived here.  Kind `linearize` through the
 * scenario loader, at Table 1 and at z_m = -0.1, I_yy = 4. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exp.h"
#include "exp_lin.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

int main(void) {
  char path[512];
  snprintf(path, sizeof path, "%s/tests/data/exp_linearize.yaml", MMC_SOURCE_DIR);
  if (test_scenario(path, &sc) != 0) return 1;
  CHECK(!strcmp(sc.kind_name, "linearize") && exp_kind_of(&sc) == exp_kind_find("linearize"));
  static exp_lin_result r;
  /* I_yy = 4 with I_zz = 10: a real body (I_zz <= I_xx + I_yy = 10.8); I_zz plays no part in pitch */
  const char* sets[3][2] = {{NULL}, {"z_m=-0.1"}, {"I_yy=4", "I_zz=10"}};
  for (int k = 0; k < 3; k++) {
    test_ctx t;
    int rc = test_ctx_open(&t, &sc, k ? sets[k] : NULL, k, NULL);
    if (rc == 0) rc = exp_lin(&t.c, &r, &t.e);
    test_ctx_close(&t);
    CHECK(rc == 0);
    if (rc != 0) {
      fprintf(stderr, "%s\n", t.e.msg);
      continue;
    }
    exp_lin_print(stdout, &r);
    const mmc_params* p = &r.p;
    /* structure of (38): an integrator, a servo pair, two zeros (z_m != 0) */
    CHECK(r.n_poles == 3 && r.n_zeros == 2);
    if (r.n_poles != 3 || r.n_zeros != 2) continue;
    CHECK_NEAR(r.pole_re[0], 0.0, 1e-3); /* pole at s = 0 (FD noise ~1e-6) */
    CHECK_NEAR(r.pole_im[0], 0.0, 1e-3);
    /* DC slope 2 m g / I_yy: the moment 2 m g x of both pitch masses at x over
     * the overall inertia; 0.5 %: A_c = (A - I)/h is first order in h (1e-4 s),
     * the FD step 1e-6, and the CoG moves by mu x, a 1/M effect (3 %) on the lever
     * that (38) also neglects only at second order (measured 0.05 %). */
    CHECK_REL(r.dc_slope_lin, 2.0 * p->m * p->g / p->I_yy, 0.005);
    /* zeros: 2 m g - 2 m (1 - 4 mu) z_m s^2 = 0, s = +-sqrt(g / ((1 - 4 mu) z_m));
     * 1 %, the same error budget (measured 0.1 %) */
    double mu = p->m / p->M, zabs = sqrt(p->g / ((1.0 - 4.0 * mu) * fabs(p->z_m)));
    if (p->z_m > 0) { /* real pair +-zabs, sorted by modulus: compare |re| */
      CHECK_REL(fabs(r.zero_re[0]), zabs, 0.01);
      CHECK_REL(fabs(r.zero_re[1]), zabs, 0.01);
      CHECK(r.zero_re[0] * r.zero_re[1] < 0); /* one of them in the right half-plane */
    } else { /* imaginary pair +-j zabs */
      CHECK_REL(hypot(r.zero_re[0], r.zero_im[0]), zabs, 0.01);
      CHECK_NEAR(r.zero_re[0], 0.0, 0.01 * zabs);
    }
    /* servo poles: not the welded-body PT2S (29).  The servo force k (x_ref - x)
     * - c x' (k = m omega_mm^2, c = 2 zeta_mm omega_mm m, plugin/mmc_servo.h) acts
     * between the two pitch masses (2 m) and the rest of the vehicle (M - 2 m),
     * which recoils: the reduced mass 2 m (M - 2 m) / M gives
     *   omega' = omega_mm sqrt(M / (M - 2 m)),  zeta' = zeta_mm sqrt(M / (M - 2 m)).
     * 0.5 %: the rotational recoil through the lever z_m adds ~2 m z_m^2 / I_yy
     * (7.7e-4 at Table 1, 3.1e-3 at z_m = -0.1, 1.3e-3 at I_yy = 4), and A_c's
     * first-order error h |s| / 2 ~ 1e-3. */
    double f = sqrt(p->M / (p->M - 2.0 * p->m));
    double wn = hypot(r.pole_re[1], r.pole_im[1]);
    CHECK_REL(wn, p->omega_mm * f, 0.005);
    CHECK_REL(-r.pole_re[1] / wn, p->zeta_mm * f, 0.005);
    CHECK(wn > 1.02 * p->omega_mm); /* the recoil is measurable: 3 % above the PT2S */
    /* crossover of the linearised plant within 5 % of (38)'s (the bound) */
    CHECK_REL(r.crossover_lin_rad_s, r.crossover_ana_rad_s, 0.05);
  }
  return TEST_SUMMARY();
}
