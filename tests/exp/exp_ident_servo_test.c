/* identify_servo (A13) on the gimbal testbed: a step on each mass' reference with the vehicle held, the
 * PT2S (29) fitted by Nelder-Mead, recovers the configured omega_mm and zeta_mm within 3 %.
 * The servo law is PT2S by construction relative to a body held still (plugin/mmc_servo.h); what the
 * fit sees beyond that is the 1 ms semi-implicit Euler step (omega dt = 0.017: well under 1 %), and a
 * 0.1 m step is far from the force bound (peak m omega^2 0.1 = 29 N of 89 N).
 * Also with omega_mm = 25, zeta_mm = 0.6 set on the command line: the fit follows the parameters.
 * The A4 minimum (analyze's criteria) at z_m = 0 is 5 m g / (zeta I) (analysis/README: the exact gain
 * margin limit): with I = 6, zeta = 0.7: 11.68 rad/s; 17 clears it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exp_ident.h"
#include "test_exp.h"
#include "test_util.h"

static const char* k_model = MMC_SOURCE_DIR "/models/mmc_gimbal.xml";
static sim_model g_mdl; /* k_model, loaded once */

static void run(const char* const* sets, int n, exp_ident_servo_result* r, mmc_params* p) {
  mmc_err err;
  CHECK(test_model_params(&g_mdl, sets, n, p, &err) == 0);
  exp_ident_servo_cfg cfg = {.step_m = 0.1, .hold_s = 0.2, .window_s = 1.0, .timestep_s = 0.001};
  int rc = exp_ident_servo(&g_mdl, p, &cfg, r, &err);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0);
  printf("omega %.4f +- %.4f (%+.3f %%), zeta %.4f +- %.4f (%+.3f %%), min A4 %.3f / zm0 %.3f / vehicle %.3f\n",
         r->omega_mean, r->omega_std, 100 * r->err_omega_rel, r->zeta_mean, r->zeta_std, 100 * r->err_zeta_rel,
         r->omega_min_a4, r->omega_min_a4_zm0, r->omega_min_vehicle);
}

/* The series CSV (Fig. 21) is the data the reported fits were made on: per mass, the RMS of measured
 * minus fitted step is the fit's own reported rms (to the CSV's 9 digits); the measured step starts at 0
 * and has settled at step_m by 1 s (PT2S envelope exp(-zeta omega t) = 5e-7 there; 1 % for the stiff
 * stop-free rail's integrator bias); the fitted curve stays within 3 % of step_m of the configured PT2S
 * (the fit recovers omega, zeta within 3 %). */
static void test_series(void) {
  mmc_params p;
  mmc_err err;
  CHECK(test_model_params(&g_mdl, NULL, 0, &p, &err) == 0);
  FILE* f = tmpfile();
  CHECK(f != NULL);
  if (!f) return;
  exp_ident_servo_cfg cfg = {.step_m = 0.1, .hold_s = 0.2, .window_s = 1.0, .timestep_s = 0.001, .series = f};
  exp_ident_servo_result r;
  CHECK(exp_ident_servo(&g_mdl, &p, &cfg, &r, &err) == 0);
  rewind(f);
  char line[512];
  CHECK(fgets(line, sizeof line, f) && !strcmp(line, EXP_IDENT_SERVO_CSV_HEADER));
  double ss[4] = {0}, first[4] = {1, 1, 1, 1}, last[4] = {0}, dev = 0.0;
  int cnt[4] = {0}, rows = 0, j;
  double ts, xm, xf, xc;
  while (fscanf(f, "%d,%lf,%lf,%lf,%lf", &j, &ts, &xm, &xf, &xc) == 5) {
    rows++;
    if (j < 1 || j > 4) continue;
    if (cnt[j - 1] == 0) first[j - 1] = xm;
    ss[j - 1] += (xm - xf) * (xm - xf);
    cnt[j - 1]++;
    last[j - 1] = xm;
    dev = fmax(dev, fabs(xf - xc));
  }
  fclose(f);
  CHECK(rows == 4 * 1001); /* window_s / timestep_s + 1 samples per mass */
  for (int k = 0; k < 4; k++) {
    CHECK(cnt[k] == 1001);
    CHECK_REL(sqrt(ss[k] / (cnt[k] ? cnt[k] : 1)), r.rms_m[k], 1e-4);
    CHECK_NEAR(first[k], 0.0, 1e-12);
    CHECK_REL(last[k], 0.1, 0.01);
  }
  CHECK(dev < 0.03 * 0.1);
}

int main(void) {
  exp_ident_servo_result r;
  mmc_params p;
  if (test_model_load(&g_mdl, k_model) != 0) return TEST_SUMMARY();
  run(NULL, 0, &r, &p);
  CHECK(fabs(r.err_omega_rel) < 0.03); /* required: within 3 % */
  CHECK(fabs(r.err_zeta_rel) < 0.03);
  for (int j = 0; j < 4; j++) CHECK_REL(r.omega_fit[j], p.omega_mm, 0.03);
  CHECK_REL(r.omega_min_a4_zm0, 5 * p.m * p.g / (0.7 * 6.0), 0.01); /* grid + Brent of analyze: 1 % */
  CHECK(r.clears_a4_zm0 == 1);
  CHECK(r.clears_vehicle == (r.omega_mean >= r.omega_min_vehicle));
  CHECK(r.clears_vehicle == 1);
  /* the remaining bias is the integrator's: halving the physics step halves it (first order in dt,
   * semi-implicit Euler); 30 % band for the higher-order rest */
  double e1 = r.err_omega_rel;
  mmc_err err;
  exp_ident_servo_cfg half = {.step_m = 0.1, .hold_s = 0.2, .window_s = 1.0, .timestep_s = 0.0005};
  exp_ident_servo_result rh;
  CHECK(exp_ident_servo(&g_mdl, &p, &half, &rh, &err) == 0);
  printf("omega error at dt 1 ms %+.3f %%, 0.5 ms %+.3f %%\n", 100 * e1, 100 * rh.err_omega_rel);
  CHECK_REL(rh.err_omega_rel, 0.5 * e1, 0.3);

  const char* sets[] = {"omega_mm=25", "zeta_mm=0.6"};
  run(sets, 2, &r, &p);
  CHECK_REL(r.omega_mean, 25.0, 0.03);
  CHECK_REL(r.zeta_mean, 0.6, 0.03);

  const char* slow[] = {"omega_mm=6"};
  run(slow, 1, &r, &p);
  CHECK_REL(r.omega_mean, 6.0, 0.03);
  CHECK(r.clears_a4_zm0 == 0); /* 6 < 11.7 rad/s */
  test_series();
  sim_model_free(&g_mdl);
  return TEST_SUMMARY();
}
