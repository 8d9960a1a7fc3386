/* identify_inertia (A12) on the gimbal testbed recovers the model's own inertia, and explains its bias.
 *
 * Truths (physics, not previous output):
 *  - x_b = z_b = 0, no friction, noiseless: the double-integrator fit (62) of the free rotation must match
 *    the inertia about the hinge axis (mj_fullM) within 2 %.  The only systematic error is
 *    the mass plane's pendulum term 4 m g z_m theta, which the bias model predicts; the fit must agree
 *    with that prediction within 0.3 % (what is left: the slides' coupling and the servo holding the
 *    masses against the stops, a few 0.1 % of the moment).
 *  - Referred back to the paper's definition (about the CoG, masses at mid-arm), within 2 % of I_xx, I_yy.
 *  - The axis inertia exceeds I_yy by 2 m dl^2 + M zc^2 (+ the ring's 0.002 for pitch): by hand.
 *  - z_b = 0.05 m: the CoG 0.05 m above the point adds a destabilising stiffness M g z_b = 16.7 N m/rad:
 *    the fit reads I too small by more than 5 % (the linear response grows like cosh), and the bias model
 *    predicts the measured value within 1 %.
 *  - Dry friction 0.5 N m: reads I too large (about +11 %), predicted by the bias model within 1 %.
 *  - Attitude noise 0.002 rad: runs spread (std > 0) but the mean stays within 2 %. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exp_ident.h"
#include "test_exp.h"
#include "test_util.h"

static const char* k_model = MMC_SOURCE_DIR "/models/mmc_gimbal.xml";
static sim_model g_mdl; /* k_model, loaded once */

static void run_series(const char* const* sets, int n_sets, double noise, int runs, exp_ident_inertia_result* r,
                       FILE* series) {
  mmc_params p;
  mmc_err err;
  if (test_model_params(&g_mdl, sets, n_sets, &p, &err) != 0) {
    fprintf(stderr, "%s\n", err.msg);
    CHECK(0);
    return;
  }
  exp_ident_inertia_cfg cfg;
  memset(&cfg, 0, sizeof cfg);
  cfg.n_runs = runs;
  cfg.hold_s = 1.0;
  cfg.window_s = 0.8;
  cfg.timestep_s = 0.001;
  cfg.sensors.att_noise_rad = noise;
  cfg.sensors.seed = 7;
  cfg.series = series;
  int rc = exp_ident_inertia(&g_mdl, &p, &cfg, r, &err);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0);
  for (int a = 0; a < 2; a++)
    printf("axis %d: I_fit %.5f +- %.5f, axis %.5f (%+.3f %%), param %.4g -> cog est %.5f (%+.3f %%), pred %.5f\n  %s\n",
           a, r->axis[a].I_mean, r->axis[a].I_std, r->axis[a].I_axis, 100 * r->axis[a].err_axis_rel,
           r->axis[a].I_param, r->axis[a].I_cog_est, 100 * r->axis[a].err_param_rel, r->axis[a].I_pred,
           r->axis[a].why);
}

static void run(const char* const* sets, int n_sets, double noise, int runs, exp_ident_inertia_result* r) {
  run_series(sets, n_sets, noise, runs, r, NULL);
}

/* The series CSV (Fig. 20) is the data the reported fits were made on: per run, the RMS of measured minus
 * fitted angle is the fit's own reported rms (to the CSV's 9 digits); the measured angle follows the bias
 * model's exact linear response within 1 % at the window's end (noiseless; what is left is the few 0.1 %
 * of moment named at the top); one row per sample. */
static void test_series(void) {
  static exp_ident_inertia_result r;
  FILE* f = tmpfile();
  CHECK(f != NULL);
  if (!f) return;
  run_series(NULL, 0, 0.0, 2, &r, f);
  rewind(f);
  char line[512];
  CHECK(fgets(line, sizeof line, f) && !strcmp(line, EXP_IDENT_INERTIA_CSV_HEADER));
  double ss[2][2] = {{0}}, last_meas[2][2] = {{0}}, last_bias[2][2] = {{0}};
  int cnt[2][2] = {{0}}, rows = 0;
  int ax, run, sign;
  double ts, meas, fit, bias;
  while (fscanf(f, "%d,%d,%d,%lf,%lf,%lf,%lf", &ax, &run, &sign, &ts, &meas, &fit, &bias) == 7) {
    rows++;
    if (ax < 0 || ax > 1 || run < 1 || run > 2) continue;
    ss[ax][run - 1] += (meas - fit) * (meas - fit);
    cnt[ax][run - 1]++;
    last_meas[ax][run - 1] = meas;
    last_bias[ax][run - 1] = bias;
    CHECK(sign == (run % 2 == 1 ? 1 : -1));
  }
  fclose(f);
  int n = (int)(0.8 / 0.01 + 1e-9) + 1; /* window_s / T_s + 1 samples */
  CHECK(rows == 2 * 2 * n);
  for (int a = 0; a < 2; a++)
    for (int k = 0; k < 2; k++) {
      CHECK(cnt[a][k] == n);
      CHECK_REL(sqrt(ss[a][k] / (cnt[a][k] ? cnt[a][k] : 1)), r.axis[a].rms_rad[k], 1e-4);
      CHECK(last_meas[a][k] > 0.0); /* sign-corrected: the released vehicle turns the positive way */
      CHECK_REL(last_meas[a][k], last_bias[a][k], 0.01);
    }
}

int main(void) {
  exp_ident_inertia_result r;
  mmc_params p0;
  mmc_err err;
  if (test_model_load(&g_mdl, k_model) != 0) return TEST_SUMMARY();
  CHECK(test_model_params(&g_mdl, NULL, 0, &p0, &err) == 0);

  run(NULL, 0, 0.0, 2, &r);
  double zc = 4 * p0.m * p0.z_m / p0.M, extra = 2 * p0.m * p0.dl * p0.dl + p0.M * zc * zc;
  CHECK_NEAR(r.axis[0].I_axis - p0.I_xx, extra, 1e-9);          /* parallel axis, exact */
  CHECK_NEAR(r.axis[1].I_axis - p0.I_yy, extra + 0.002, 1e-9);  /* + the ring (models/mmc_gimbal.xml) */
  for (int a = 0; a < 2; a++) {
    CHECK(fabs(r.axis[a].err_axis_rel) < 0.02);  /* required: within 2 % */
    CHECK(fabs(r.axis[a].err_param_rel) < 0.02); /* and in the paper's definition */
    CHECK_REL(r.axis[a].I_mean, r.axis[a].I_pred, 0.003); /* the bias is the predicted one (see top) */
    CHECK_NEAR(r.axis[a].stiffness_nm_rad, 4 * p0.m * p0.g * p0.z_m, 1e-3); /* mass plane, z_b = 0 */
    CHECK_NEAR(r.axis[a].tau_true_nm[0], 2 * p0.m * p0.g * p0.dl, 1e-9); /* (44) at level */
  }

  const char* zb[] = {"z_b=0.05"};
  run(zb, 1, 0.0, 2, &r);
  for (int a = 0; a < 2; a++) {
    CHECK(r.axis[a].err_axis_rel < -0.05); /* destabilising stiffness: reads a smaller I */
    CHECK_REL(r.axis[a].stiffness_nm_rad, p0.g * (p0.M * 0.05 + 4 * p0.m * p0.z_m), 1e-3); /* g M cz */
    CHECK_REL(r.axis[a].I_mean, r.axis[a].I_pred, 0.01); /* explained by the bias model */
    CHECK(strstr(r.axis[a].why, "destabilising") != NULL);
  }

  /* dry friction 0.5 N m: the net moment is 4.905 - 0.5, so (62) with the full torque reads I larger by
   * about 4.905 / 4.405 = +11 %; the bias model (friction included) predicts it within 1 % */
  const char* fr[] = {"gimbal_friction=0.5"};
  run(fr, 1, 0.0, 2, &r);
  for (int a = 0; a < 2; a++) {
    CHECK(r.axis[a].err_axis_rel > 0.08);
    CHECK_REL(r.axis[a].I_mean, r.axis[a].I_pred, 0.01);
  }

  run(NULL, 0, 0.002, 4, &r);
  for (int a = 0; a < 2; a++) {
    CHECK(r.axis[a].I_std > 0.0);             /* the seeds differ */
    CHECK(fabs(r.axis[a].err_axis_rel) < 0.02);
  }
  test_series();
  sim_model_free(&g_mdl);
  return TEST_SUMMARY();
}
