/* Tests of `mmcsim analyze`: the --json output round-trips through a JSON parser
 * (cJSON) with every key the issue lists, the paper's (39) and (61) come out of the
 * default model (Table 1), --set / --gimbal reach the models, bad --set is an error
 * naming the parameter, --plot-data writes its files.
 * usage: ana_cmd_test PATH_TO_MMCSIM SCRATCH_DIR */
#include <cjson/cJSON.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

#include "analysis/ana_fixture.h"
#include "test_util.h"

static const char* g_exe;

/* Run mmcsim with args; capture stdout (and stderr when err_too) into a malloc'd string. */
static char* run(const char* args, int err_too, int* rc) {
  char cmd[4096];
  snprintf(cmd, sizeof cmd, "'%s' analyze %s%s", g_exe, args, err_too ? " 2>&1" : " 2>/dev/null");
  FILE* f = popen(cmd, "r");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char* buf = malloc(cap);
  size_t k;
  while (buf && (k = fread(buf + n, 1, cap - n - 1, f)) > 0) {
    n += k;
    if (cap - n < 2) buf = realloc(buf, cap *= 2);
  }
  if (buf) buf[n] = '\0';
  int st = pclose(f);
  *rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return buf;
}

static cJSON* path(cJSON* o, const char* a, const char* b) {
  cJSON* x = cJSON_GetObjectItemCaseSensitive(o, a);
  return b ? cJSON_GetObjectItemCaseSensitive(x, b) : x;
}

static double num_at(cJSON* arr, int i) {
  cJSON* x = cJSON_GetArrayItem(arr, i);
  return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}

/* A JSON polynomial (highest power first) at x. */
static double complex jpoly_eval(cJSON* arr, double complex x) {
  double complex v = 0.0;
  for (int i = 0; i < cJSON_GetArraySize(arr); i++) v = v * x + num_at(arr, i);
  return v;
}

static double complex jtf_freq(cJSON* tf, double w) {
  return jpoly_eval(path(tf, "num", NULL), I * w) / jpoly_eval(path(tf, "den", NULL), I * w);
}

static void test_json_default(void) {
  int rc;
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  char* out = run("--json", 0, &rc);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  /* a benchmark, not a test: printed for the log */
  printf("mmcsim analyze --json: %.3f s\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  CHECK(rc == 0);
  cJSON* o = out ? cJSON_Parse(out) : NULL;
  CHECK(o != NULL);
  if (!o) {
    free(out);
    return;
  }
  /* every key the issue lists */
  const char* top[] = {"params", "plant", "crossover_rad_s", "phase_margin_deg", "gain_margin",
                       "inner_critical_gain", "outer_plant", "outer_critical_gain", "outer_critical_gain_exact",
                       "cascade_step", "max_ang_acc_rad_s2", "optimal_arm_length_m", "omega_mm_min_rad_s",
                       "servo_peak_torque_nm", "servo_peak_speed_rad_s", "paper", "continuous"};
  for (size_t i = 0; i < sizeof(top) / sizeof(top[0]); i++) {
    if (!cJSON_GetObjectItemCaseSensitive(o, top[i])) fprintf(stderr, "missing key %s\n", top[i]);
    CHECK(cJSON_GetObjectItemCaseSensitive(o, top[i]) != NULL);
  }
  const char* loops[] = {"mmc", "mmc_pt1", "rotor"};
  const char* per_loop[] = {"crossover_rad_s", "phase_margin_deg", "gain_margin"};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      CHECK(path(o, per_loop[i], loops[j]) != NULL);
      CHECK(cJSON_GetObjectItemCaseSensitive(path(o, "continuous", per_loop[i]), loops[j]) != NULL);
    }
  const char* steps[] = {"rise_s", "overshoot_pct", "settling_s", "undershoot"};
  for (int i = 0; i < 4; i++) CHECK(cJSON_IsNumber(path(o, "cascade_step", steps[i])));
  /* params: every canonical name */
  mmc_params fx;
  ana_fixture_table1(&fx);
  for (int i = 0; i < mmc_param_count(); i++)
    CHECK(cJSON_IsNumber(path(o, "params", mmc_param_table()[i].name)));
  /* the default model holds Table 1: (39) and (61) to 4 significant digits */
  const double n39[3] = {-0.03377, 0.06832, -0.03379}, d39[4] = {1.0, -2.724, 2.473, -0.749};
  const double n61[3] = {-0.0002364, 0.0004782, -0.0002365}, d61[5] = {1.0, -3.748, 5.268, -3.293, 0.7727};
  cJSON* zoh = path(path(o, "plant", "zoh"), "num", NULL);
  cJSON* zd = path(path(o, "plant", "zoh"), "den", NULL);
  CHECK(cJSON_GetArraySize(zoh) == 3 && cJSON_GetArraySize(zd) == 4);
  for (int i = 0; i < 3; i++) CHECK_NEAR(num_at(zoh, i), n39[i], sig4_tol(n39[i]));
  for (int i = 0; i < 4; i++) CHECK_NEAR(num_at(zd, i), d39[i], sig4_tol(d39[i]));
  cJSON* on = path(o, "outer_plant", "num");
  cJSON* od = path(o, "outer_plant", "den");
  CHECK(cJSON_GetArraySize(on) == 3 && cJSON_GetArraySize(od) == 5);
  for (int i = 0; i < 3; i++) CHECK_NEAR(num_at(on, i), n61[i], sig4_tol(n61[i]));
  for (int i = 0; i < 5; i++) CHECK_NEAR(num_at(od, i), d61[i], sig4_tol(d61[i]));
  /* the continuous PT1 loop has an infinite gain margin (paper A2): JSON null */
  CHECK(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(path(o, "continuous", "gain_margin"), "mmc_pt1")));
  /* the discrete rate loop: gain margin = critical gain (one phase crossover) */
  double gm = path(o, "gain_margin", "mmc")->valuedouble;
  CHECK_REL(gm, path(o, "inner_critical_gain", NULL)->valuedouble, 1e-6);
  /* the exact cascade differs from the paper's convention by several percent */
  double kp = path(o, "outer_critical_gain", NULL)->valuedouble;
  double ke = path(o, "outer_critical_gain_exact", NULL)->valuedouble;
  CHECK(fabs(ke / kp - 1.0) > 0.01);
  /* A5 closed form: peak torque m w_mm^2 dl r at t = 0+ */
  CHECK_REL(path(o, "servo_peak_torque_nm", NULL)->valuedouble,
            fx.m * fx.omega_mm * fx.omega_mm * fx.dl * fx.r, 1e-9);
  cJSON_Delete(o);
  free(out);
}

static void test_set_and_gimbal(void) {
  int rc;
  /* z_m = 0: (38) loses its zeros, num = 2 m g w_mm^2 / I_yy (den monic) */
  char* out = run("--json --set z_m=0 --set I_yy=4 --set I_zz=10", 0, &rc); /* I_zz <= I_xx + I_yy */
  CHECK(rc == 0);
  cJSON* o = out ? cJSON_Parse(out) : NULL;
  CHECK(o != NULL);
  if (o) {
    cJSON* n = path(path(o, "plant", "continuous"), "num", NULL);
    CHECK(cJSON_GetArraySize(n) == 1);
    CHECK_REL(num_at(n, 0), 2 * 1.0 * 9.81 * 17.0 * 17.0 / 4.0, 1e-12);
    CHECK(path(o, "params", "I_yy")->valuedouble == 4.0);
    CHECK(path(o, "plant_testbed", NULL) == NULL); /* free flight: no testbed plant */
    cJSON_Delete(o);
  }
  free(out);
  /* gimbal (47): mu = 0, the s^2 coefficient is -2 m z_m w_mm^2 / I_yy */
  out = run("--json --gimbal", 0, &rc);
  CHECK(rc == 0);
  o = out ? cJSON_Parse(out) : NULL;
  CHECK(o != NULL);
  if (o) {
    cJSON* n = path(path(o, "plant", "continuous"), "num", NULL);
    CHECK_REL(num_at(n, 0), -2 * 1.0 * 0.05 * 17.0 * 17.0 / 6.5, 1e-12);
    CHECK(cJSON_IsTrue(path(o, "gimbal", NULL)));
    /* the testbed's plant with its gravity stiffness (Table 1, z_b = 0): k = the weight at the CoG height
     * 4 m z_m / M above the point plus the pitch masses sliding down their rails against the servo
     * spring m w_mm^2, 2 m g (g / w_mm^2) */
    mmc_params p;
    ana_fixture_table1(&p);
    cJSON* tb = path(o, "plant_testbed", NULL);
    CHECK(tb != NULL);
    double k = p.g * 4 * p.m * p.z_m + 2 * p.m * p.g * p.g / (p.omega_mm * p.omega_mm);
    CHECK_REL(path(tb, "stiffness_nm_rad", NULL)->valuedouble, k, 1e-9);
    /* at s = jw, G_tb / (47) = I_yy w^2 / (I_p w^2 + k) (z_b = 0): rounding of the printed digits */
    double Ip = path(tb, "inertia_kgm2", NULL)->valuedouble;
    for (double w = 0.5; w < 40; w *= 2)
      CHECK_REL(cabs(jtf_freq(tb, w) / jtf_freq(path(o, "plant", "continuous"), w)), p.I_yy * w * w / (Ip * w * w + k), 1e-9);
    /* its crossover is where |G_tb| = 1 (the margin search's tolerance is far below 1e-6), below (47)'s */
    double gc = path(tb, "crossover_rad_s", NULL)->valuedouble;
    CHECK_NEAR(cabs(jtf_freq(tb, gc)), 1.0, 1e-6);
    CHECK(gc < path(path(o, "continuous", "crossover_rad_s"), "mmc", NULL)->valuedouble);
    cJSON_Delete(o);
  }
  free(out);
}

static void expect_bad(const char* args, const char* must_contain) {
  int rc;
  char* out = run(args, 1, &rc);
  CHECK(rc == 2);
  CHECK(out && strstr(out, must_contain));
  if (out && !strstr(out, must_contain)) fprintf(stderr, "'%s' -> %s\n", args, out);
  free(out);
}

static void test_bad_set(void) {
  expect_bad("--set m=0", "m=0");
  expect_bad("--set m=0", "(0, ");
  expect_bad("--set zeta_mm=-0.1", "zeta_mm");
  expect_bad("--set T_s=0", "T_s");
  expect_bad("--set z_m=abc", "not a number");
  expect_bad("--set nonsense=1", "unknown parameter 'nonsense'");
  expect_bad("--bogus", "unknown option");
  expect_bad("--model /nonexistent/model.xml", "/nonexistent/model.xml");
}

/* engine_lag.csv (the report's curves of E1, T_r every 0.01 s) holds the very points of analyze --json's
 * engine_lag at T_r = 0.05, 0.10, ... 0.5 s: the same computation, printed to 9 digits (so 1e-8). */
static void test_engine_csv(const char* dir) {
  int rc;
  char* out = run("--json", 0, &rc);
  cJSON* o = out ? cJSON_Parse(out) : NULL;
  free(out);
  cJSON* pts = path(path(o, "engine_lag", NULL), "points", NULL);
  CHECK(cJSON_GetArraySize(pts) == 10);
  char p[4096], line[2048];
  snprintf(p, sizeof p, "%s/engine_lag.csv", dir);
  FILE* f = fopen(p, "r");
  CHECK(f && fgets(line, sizeof line, f));
  CHECK(f && !strncmp(line, "T_r_s,rotor_rate_pm_deg,", 24) && strstr(line, ",rotor_kp_out_crit,mmc_kp_out_crit,"));
  int rows = 0, matched = 0;
  double mmc_first = NAN;
  while (f && fgets(line, sizeof line, f)) {
    double v[22];
    int n = 0;
    for (char *q = line, *end; n < 22; q = end + 1, n++) {
      v[n] = strtod(q, &end);
      if (*end != ',') { n++; break; }
    }
    CHECK(n == 22);
    if (n != 22) continue;
    rows++;
    if (isnan(mmc_first)) mmc_first = v[18];
    CHECK(v[18] == mmc_first); /* the mass loop: (38) has no T_r */
    cJSON* pt;
    cJSON_ArrayForEach(pt, pts) {
      if (fabs(path(pt, "T_r_s", NULL)->valuedouble - v[0]) > 1e-12) continue;
      matched++;
      CHECK_REL(v[17], path(path(pt, "rotor", NULL), "critical_outer_gain", NULL)->valuedouble, 1e-8);
      CHECK_REL(v[4], path(path(path(pt, "rotor", NULL), "angle", NULL), "gain_margin", NULL)->valuedouble, 1e-8);
      CHECK_REL(v[7], path(path(path(pt, "height", NULL), "height", NULL), "phase_margin_deg", NULL)->valuedouble, 1e-8);
      CHECK_REL(v[12], path(path(path(pt, "yaw", NULL), "angle", NULL), "gain_margin", NULL)->valuedouble, 1e-8);
    }
  }
  if (f) fclose(f);
  CHECK(rows == 46 && matched == 10); /* 0.05 .. 0.5 s every 0.01 s, the study's ten among them */
  CHECK_REL(mmc_first, path(path(path(o, "engine_lag", NULL), "mmc", NULL), "critical_outer_gain", NULL)->valuedouble,
            1e-8);
  cJSON_Delete(o);
}

static void test_plot_data(const char* dir) {
  char args[2048];
  snprintf(args, sizeof args, "--plot-data '%s'", dir);
  int rc;
  char* out = run(args, 0, &rc);
  CHECK(rc == 0);
  free(out);
  const char* files[] = {"fig4_bode.csv", "fig5_surface.csv", "fig7_sweep.csv", "fig8_speed_torque.csv",
                         "fig9_sensitivity.csv", "fig10_12_root_loci.csv", "fig13_rate_steps.csv",
                         "fig14_root_loci_design.csv", "compare_actuators.csv", "engine_lag.csv"};
  for (size_t i = 0; i < sizeof(files) / sizeof(files[0]); i++) {
    char p[4096], line[512];
    snprintf(p, sizeof p, "%s/%s", dir, files[i]);
    FILE* f = fopen(p, "r");
    CHECK(f != NULL);
    if (!f) continue;
    int lines = 0;
    while (fgets(line, sizeof line, f)) lines++;
    fclose(f);
    CHECK(lines > 10); /* a header and data rows (compare_actuators.csv: one per T_r of the study, 10) */
  }
  test_engine_csv(dir);
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s MMCSIM SCRATCH_DIR\n", argv[0]);
    return 2;
  }
  g_exe = argv[1];
  test_json_default();
  test_set_and_gimbal();
  test_bad_set();
  test_plot_data(argv[2]);
  return TEST_SUMMARY();
}
