/* gimbal_steps on the testbed (models/mmc_gimbal.xml): the integrator removes the static error.
 *
 * Statics of the testbed with the P-P cascade (Ki_out = 0), angle theta, reference r (MODEL.md (44)):
 * the masses' moment K (r - theta), K = 2 m g Kp_in Kp_out, balances the offset's moment tau_off and the
 * pendulum stiffness k theta, so the error is
 *     e = r - theta = -(k r + tau_off) / (K - k),
 *     k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2,    tau_off = M g x_b (pitch), -M g y_b (roll)
 * (the last term of k: gravity pushes each displaced-axis mass down its tilted rail by g theta / omega_mm^2
 * against its servo, moving the CoG further the wrong way).  sin(theta) vs theta at 5 deg: 0.13 %, cos
 * 0.4 %: a 2 % tolerance.  With the integrator (Ki_out = 1) the static error is gone: below 2 % of the
 * P-only error after 39 s (the slow closed-loop pole of the PI zero has decayed by then).
 * Dry friction f: the P-only error lies in the band e +- f / (K - k); PI still removes it (MuJoCo's
 * frictionloss is a soft constraint: the integrator pushes through it).
 * Same seed, same log: the scenario with sensors, twice, byte-identical logs; another seed differs.
 * The rate low-pass has something to do: with vibrating sensors, the mass reference moves less with
 * T_f = 0.02 s than with T_f = 0 (the PT1 attenuates the 25 Hz vibration by 3.3). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmc_units.h"
#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_util.h"

static const char* k_scn = MMC_SOURCE_DIR "/tests/data/gimbal_static.yaml";

/* final errors (deg) of the pitch and roll steps */
static void fly(const char* scn, const char* const* sets, int n, double err_deg[2], mmc_params* p) {
  static sim_scenario sc;
  static sim_summary sum;
  mmc_err err;
  CHECK(test_scenario(scn, &sc) == 0);
  int rc = exp_fly(&sc, sets, n, NULL, &sum, &err);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0 && !sum.diverged);
  CHECK(sum.n_steps == 2);
  err_deg[0] = sum.steps[0].resp.ss_error;
  err_deg[1] = sum.steps[1].resp.ss_error;
  *p = sum.params;
}

static double predicted(const mmc_params* p, int pitch, double r_deg) {
  double K = 2 * p->m * p->g * p->Kp_in * p->Kp_out;
  double k = p->g * (4 * p->m * p->z_m + p->M * p->z_b) + 2 * p->m * p->g * p->g / (p->omega_mm * p->omega_mm);
  double tau_off = pitch ? p->M * p->g * p->x_b : -p->M * p->g * p->y_b;
  double r = r_deg * MMC_PI / 180.0;
  return -(k * r + tau_off) / (K - k) * 180.0 / MMC_PI;
}

static long file_size_cmp(const char* a, const char* b) {
  FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
  if (!fa || !fb) {
    if (fa) fclose(fa);
    if (fb) fclose(fb);
    return -1;
  }
  long same = 1;
  int ca, cb;
  do {
    ca = fgetc(fa);
    cb = fgetc(fb);
    if (ca != cb) same = 0;
  } while (ca != EOF && cb != EOF);
  fclose(fa);
  fclose(fb);
  return same;
}

int main(void) {
  double e[2], ei[2];
  mmc_params p;
  /* ideal gimbal, offsets x_b (pitch) and y_b (roll), z_b, P only */
  const char* p_only[] = {"Ki_out=0", "x_b=0.002", "y_b=-0.002", "z_b=0.005"};
  fly(k_scn, p_only, 4, e, &p);
  double pe = predicted(&p, 1, 5.0), re = predicted(&p, 0, 5.0);
  printf("P only: pitch error %.4f deg (statics %.4f), roll %.4f (%.4f)\n", e[0], pe, e[1], re);
  CHECK_REL(e[0], pe, 0.02);
  CHECK_REL(e[1], re, 0.02);
  CHECK(fabs(pe) > 1.0); /* the case is meaningful: a static error of more than a degree */

  const char* pi[] = {"Ki_out=1", "x_b=0.002", "y_b=-0.002", "z_b=0.005"};
  fly(k_scn, pi, 4, ei, &p);
  printf("PI: pitch error %.5f deg, roll %.5f\n", ei[0], ei[1]);
  CHECK(fabs(ei[0]) < 0.02 * fabs(pe));
  CHECK(fabs(ei[1]) < 0.02 * fabs(re));

  /* dry friction 0.3 N m on both hinges */
  const char* pf[] = {"Ki_out=0", "x_b=0.002", "y_b=-0.002", "z_b=0.005", "gimbal_friction=0.3"};
  fly(k_scn, pf, 5, e, &p);
  double K = 2 * p.m * p.g * p.Kp_in * p.Kp_out;
  double k = p.g * (4 * p.m * p.z_m + p.M * p.z_b) + 2 * p.m * p.g * p.g / (p.omega_mm * p.omega_mm);
  double band = 0.3 / (K - k) * 180.0 / MMC_PI;
  printf("P only, friction: pitch %.4f roll %.4f (band %.4f +- %.4f, %.4f +- %.4f)\n", e[0], e[1], pe, band, re, band);
  CHECK(fabs(e[0] - pe) <= 1.02 * band);
  CHECK(fabs(e[1] - re) <= 1.02 * band);
  const char* pif[] = {"Ki_out=1", "x_b=0.002", "y_b=-0.002", "z_b=0.005", "gimbal_friction=0.3"};
  fly(k_scn, pif, 5, ei, &p);
  printf("PI, friction: pitch %.5f roll %.5f\n", ei[0], ei[1]);
  CHECK(fabs(ei[0]) < 0.05 * fabs(pe));
  CHECK(fabs(ei[1]) < 0.05 * fabs(re));

  /* same seed, same log (scenarios/gimbal_steps.yaml has sensors: noise, bias, vibration) */
  static sim_scenario sc;
  static sim_summary sum;
  mmc_err err;
  CHECK(test_scenario(MMC_SOURCE_DIR "/scenarios/gimbal_steps.yaml", &sc) == 0);
  int sensors_on = 0;
  sim_scenario_block(&sc, &sim_sensors_block, &sensors_on);
  CHECK(sensors_on == 1 && !strcmp(sc.kind_name, "gimbal_steps") && exp_kind_of(&sc) == exp_kind_find("gimbal_steps"));
  sc.duration_s = 10.0;
  char d1[] = "/tmp/mmc_gim_a_XXXXXX", d2[] = "/tmp/mmc_gim_b_XXXXXX", d3[] = "/tmp/mmc_gim_c_XXXXXX";
  CHECK(mkdtemp(d1) && mkdtemp(d2) && mkdtemp(d3));
  CHECK(exp_fly(&sc, NULL, 0, d1, &sum, &err) == 0);
  CHECK(exp_fly(&sc, NULL, 0, d2, &sum, &err) == 0);
  sc.seed += 1;
  CHECK(exp_fly(&sc, NULL, 0, d3, &sum, &err) == 0);
  char f1[64], f2[64], f3[64];
  snprintf(f1, sizeof f1, "%s/log.csv", d1);
  snprintf(f2, sizeof f2, "%s/log.csv", d2);
  snprintf(f3, sizeof f3, "%s/log.csv", d3);
  CHECK(file_size_cmp(f1, f2) == 1);
  CHECK(file_size_cmp(f1, f3) == 0);
  sc.seed -= 1;

  /* the low-pass has something to do: mass reference activity with and without T_f */
  double act[2];
  for (int i = 0; i < 2; i++) {
    sim sim;
    test_ctx t;
    const char* set[] = {i == 0 ? "T_f=0" : "T_f=0.02"};
    int rc = test_sim_open(&sim, &sc, set, 1, &t);
    if (rc) fprintf(stderr, "%s\n", t.e.msg);
    CHECK(rc == 0);
    if (rc) {
      act[i] = NAN;
      continue;
    }
    sim_result res;
    rc = sim_run_for(&sim, 0, 1, &res, &err); /* rows kept */
    CHECK(rc == 0);
    if (rc) {
      sim_close(&sim);
      test_ctx_close(&t);
      act[i] = NAN;
      continue;
    }
    double s2 = 0.0;
    for (size_t r = 1; r < res.n_rows; r++) {
      double dref = res.rows[r].mass1_ref_m - res.rows[r - 1].mass1_ref_m;
      s2 += dref * dref;
    }
    act[i] = sqrt(s2 / (double)(res.n_rows - 1));
    sim_result_free(&res);
    sim_close(&sim);
    test_ctx_close(&t);
  }
  printf("mass-reference activity (RMS change per tick): T_f = 0: %.3g m, T_f = 0.02: %.3g m\n", act[0], act[1]);
  CHECK(act[1] < act[0] / 1.5);
  for (int i = 0; i < 3; i++) {
    const char* f = i == 0 ? f1 : i == 1 ? f2 : f3;
    const char* d = i == 0 ? d1 : i == 1 ? d2 : d3;
    remove(f);
    rmdir(d);
  }
  return TEST_SUMMARY();
}
