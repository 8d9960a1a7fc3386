/* sweep_spec: loading a sweep file, the case grid and the Monte Carlo draws
 * (no simulation). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sweep.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_casesXXXXXX";

/* Load sweep text; returns sweep_load's code, err filled. */
static int load(const char* text, sweep_spec* sw, char* err, size_t errsz) {
  test_write_in(g_dir, "s.yaml", text);
  char p[256];
  snprintf(p, sizeof p, "%s/s.yaml", g_dir);
  mmc_err e;
  mmc_err_clear(&e);
  int rc = sweep_load(p, sw, &e);
  snprintf(err, errsz, "%s", rc ? e.msg : "");
  return rc;
}

/* load, which must succeed (checked; the error printed when it does not); 0, or -1. */
static int load_ok(const char* text, sweep_spec* sw) {
  char err[1024] = "";
  int rc = load(text, sw, err, sizeof err);
  CHECK(rc == 0);
  if (rc) fprintf(stderr, "%s\n", err);
  return rc;
}

static void expect_error(const char* text, const char* needle) {
  static sweep_spec sw;
  char err[1024] = "";
  int rc = load(text, &sw, err, sizeof err);
  CHECK(rc == -1);
  if (rc == 0) sweep_free(&sw);
  CHECK(strstr(err, needle) != NULL);
  if (!strstr(err, needle)) fprintf(stderr, "  expected '%s' in: %s\n", needle, err);
  CHECK(strstr(err, "s.yaml") != NULL); /* the message names the file */
}

int main(void) {
  if (!mkdtemp(g_dir)) return 2;
  test_write_scenario(g_dir, "base.yaml", "flight", "mmc_quad.xml", 2,
                      "initial: {height_m: 5}\nschedule:\n  - {t_s: 1, pitch_deg: 1}\n");
  static sweep_spec sw;

  /* grid: the first entry varies slowest; linspace and logspace end points exact */
  load_ok("base: base.yaml\n"
          "vary:\n"
          "  - {param: Kp_in, values: [0.5, 0.7]}\n"
          "  - {param: Kp_out, linspace: [1, 3, 5]}\n"
          "  - {param: I_yy, logspace: [4, 9, 3]}\n"
          "metrics:\n  - {column: rise, path: steps.0.rise_time_s}\n", &sw);
  CHECK(sw.n_cases == 2 * 5 * 3);
  CHECK(sw.samples == 1);
  CHECK(!strcmp(sw.name, "s"));
  double v[SWEEP_VARY_MAX];
  sweep_case_values(&sw, 0, v);
  CHECK(v[0] == 0.5 && v[1] == 1.0 && v[2] == 4.0);
  sweep_case_values(&sw, 1, v); /* innermost: I_yy, geometric mean of 4 and 9 is 6 */
  CHECK_NEAR(v[2], 6.0, 1e-12);      /* sqrt(4 * 9), rounding only */
  CHECK(v[0] == 0.5 && v[1] == 1.0);
  sweep_case_values(&sw, 3, v); /* next Kp_out: 1 + (3 - 1) / 4 */
  CHECK_NEAR(v[1], 1.5, 1e-12);     /* linspace step, rounding only */
  CHECK(v[2] == 4.0);
  sweep_case_values(&sw, 29, v); /* the last case: every last value, exactly */
  CHECK(v[0] == 0.7 && v[1] == 3.0 && v[2] == 9.0);
  sweep_case_values(&sw, 15, v); /* 15 = 1 * 15: second Kp_in, first of the rest */
  CHECK(v[0] == 0.7 && v[1] == 1.0 && v[2] == 4.0);
  CHECK(!sw.needs_analysis);
  sweep_free(&sw);

  /* Monte Carlo: reproducible per (seed, case), moments of the distributions */
  load_ok("name: mc\nbase: base.yaml\nseed: 11\nsamples: 20000\n"
          "vary:\n"
          "  - {param: z_m, uniform: [-0.1, 0.3]}\n"
          "  - {param: I_yy, normal: [6.5, 0.5]}\n"
          "metrics:\n  - {path: analysis.stable}\n", &sw);
  CHECK(sw.n_cases == 20000);
  CHECK(sw.needs_analysis);
  CHECK(!strcmp(sw.name, "mc"));
  double su = 0, su2 = 0, sn = 0, sn2 = 0, lo = 1, hi = -1, a[2], b[2];
  const int n = 20000;
  for (long i = 0; i < n; i++) {
    sweep_case_values(&sw, i, v);
    su += v[0];
    su2 += v[0] * v[0];
    sn += v[1];
    sn2 += v[1] * v[1];
    if (v[0] < lo) lo = v[0];
    if (v[0] > hi) hi = v[0];
  }
  double mu_u = su / n, var_u = su2 / n - mu_u * mu_u, mu_n = sn / n, var_n = sn2 / n - mu_n * mu_n;
  /* uniform [-0.1, 0.3]: mean 0.1, sd 0.4 / sqrt(12) = 0.1155; 4 standard errors of the mean
   * (0.1155 / sqrt(20000) = 8.2e-4) and of the variance (about 0.4^2 / 12 * sqrt(0.8 / n) = 8.4e-5) */
  CHECK_NEAR(mu_u, 0.1, 4 * 8.2e-4);
  CHECK_NEAR(var_u, 0.16 / 12.0, 4 * 8.4e-5);
  CHECK(lo >= -0.1 && hi <= 0.3);
  /* normal (6.5, 0.5): mean within 4 standard errors (0.5 / sqrt(n) = 3.5e-3), variance 0.25
   * within 4 of its standard errors (0.25 sqrt(2 / n) = 2.5e-3) */
  CHECK_NEAR(mu_n, 6.5, 4 * 3.5e-3);
  CHECK_NEAR(var_n, 0.25, 4 * 2.5e-3);
  sweep_case_values(&sw, 123, a);
  sweep_case_values(&sw, 123, b);
  CHECK(a[0] == b[0] && a[1] == b[1]); /* same seed, same case: the same draw */
  sweep_case_values(&sw, 124, b);
  CHECK(a[0] != b[0] && a[1] != b[1]);
  sw.seed = 12;
  sweep_case_values(&sw, 123, b);
  CHECK(a[0] != b[0] && a[1] != b[1]); /* another seed, another draw */
  sweep_free(&sw);

  /* grid x samples: the sample index is innermost, grid values shared by a block */
  load_ok("base: base.yaml\nsamples: 3\nvary:\n  - {param: Kp_out, values: [1, 2]}\n"
          "  - {param: z_m, normal: [0, 0.01]}\nmetrics:\n  - {path: diverged}\n", &sw);
  CHECK(sw.n_cases == 6);
  sweep_case_values(&sw, 2, a);
  sweep_case_values(&sw, 3, b);
  CHECK(a[0] == 1.0 && b[0] == 2.0);
  sweep_free(&sw);

  /* errors name the file, the line and the field */
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\n  - {param: z_m, values: [0]}\n"
               "  - {param: Kp_inn, values: [1]}\nmetrics:\n  - {path: x}\n",
               "s.yaml:5: vary[2].param");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x, bogus: 1}\n",
               "s.yaml:5: ");
  expect_error("base: base.yaml\nseed: 1.5\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\n",
               "s.yaml:2: seed");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_inn, values: [1]}\nmetrics:\n  - {path: x}\n",
               "did you mean 'Kp_in'");
  /* unknown keys as in scenario files: the key's own line, the closest key of
   * the schema at any depth (here each 1 edit away), none when nothing is
   * within 2 edits */
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, valuez: [1]}\nmetrics:\n  - {path: x}\n",
               "s.yaml:3: unknown key 'valuez' (did you mean 'values'?)");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {colum: a, path: x}\n",
               "s.yaml:5: unknown key 'colum' (did you mean 'column'?)");
  expect_error("base: base.yaml\nsed: 3\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\n",
               "s.yaml:2: unknown key 'sed' (did you mean 'seed'?)");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\nxyzzy: 1\n",
               "s.yaml:6: unknown key 'xyzzy' (allowed: name base seed");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1], linspace: [1, 2, 3]}\nmetrics:\n  - {path: x}\n",
               "exactly one of");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1, 2x]}\nmetrics:\n  - {path: x}\n",
               "vary[0].values[1]: '2x' is not a finite number");
  expect_error("base: base.yaml\nvary:\n  - {param: I_yy, values: [-1]}\nmetrics:\n  - {path: x}\n",
               "out of range");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, linspace: [1, 2]}\nmetrics:\n  - {path: x}\n",
               "[first, last, count]");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, logspace: [0, 2, 3]}\nmetrics:\n  - {path: x}\n",
               "must be > 0");
  expect_error("base: base.yaml\nsamples: 4\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\n",
               "no vary entry is a distribution");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\n  - {param: Kp_in, values: [2]}\n"
               "metrics:\n  - {path: x}\n",
               "already varied");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\n"
               "compare:\n  - {a: x, b: y}\n",
               "compare[0]: 'y' is not a metrics column");
  expect_error("base: nothere.yaml\nvary:\n  - {param: Kp_in, values: [1]}\nmetrics:\n  - {path: x}\n",
               "base:");
  expect_error("base: base.yaml\nvary:\n  - {param: z_m, uniform: [0.3, 0.1]}\nmetrics:\n  - {path: x}\n",
               "lo 0.3 > hi 0.1");
  expect_error("base: base.yaml\nvary:\n  - {param: Kp_in, values: [1]}\n", "metrics");

  char p[300];
  snprintf(p, sizeof p, "%s/s.yaml", g_dir);
  remove(p);
  snprintf(p, sizeof p, "%s/base.yaml", g_dir);
  remove(p);
  rmdir(g_dir);
  return TEST_SUMMARY();
}
