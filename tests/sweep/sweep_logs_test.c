/* Kept time series and their envelope: --keep-logs all writes every case's log.csv under
 * DIR/logs/case-IDX/, --keep-logs N a sample of N cases drawn with the sweep's seed (sweep_keep_log:
 * the same cases whatever the shards); envelope.csv holds, per time of the logs' grid, the number
 * of logs, the min, max, mean and the chosen quantiles of the chosen columns, recomputed here from
 * the logs themselves (sorting, the type-7 quantile: linear between order statistics at (n-1) q);
 * the merge of the shards writes the same envelope as the unsharded run.
 * argv[1]: the mmcsim executable. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "report_figs.h"
#include "sweep.h"
#include "test_cli.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_logs_XXXXXX";

enum { k_cases = 6, k_rows_max = 1000 };

static int cmp_d(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* Column col (0-based) of every data row of the CSV at path into v (at most k_rows_max); the count. */
static long column(const char* path, int col, double* v) {
  char* t = test_slurp(path);
  long n = 0;
  char* save = NULL;
  for (char* line = t ? strtok_r(t, "\n", &save) : NULL; line; line = strtok_r(NULL, "\n", &save)) {
    if (line == t) continue; /* the header */
    const char* c = line;
    for (int k = 0; k < col && c; k++) {
      c = strchr(c, ',');
      if (c) c++;
    }
    if (c && n < k_rows_max) v[n++] = strtod(c, NULL);
  }
  free(t);
  return n;
}

/* The index of name in the header of the CSV at path, -1 when absent. */
static int column_of(const char* path, const char* name) {
  char* t = test_slurp(path);
  int col = -1, k = 0;
  char* nl = t ? strchr(t, '\n') : NULL;
  if (nl) *nl = '\0';
  for (char* c = t ? strtok(t, ",") : NULL; c; c = strtok(NULL, ","), k++)
    if (!strcmp(c, name)) col = k;
  free(t);
  return col;
}

static double g_logs[k_cases][k_rows_max];

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  const char* exe = argv[1];
  test_write_scenario(g_dir, "base.yaml", "flight", "mmc_quad.xml", 3.0,
                      "initial: {height_m: 5}\nschedule:\n  - {t_s: 0.5, roll_deg: 5}\n");
  test_write_in(g_dir, "mc.yaml",
                "name: mc\nbase: base.yaml\nseed: 3\nsamples: 6\nvary:\n  - {param: z_m, uniform: [-0.1, 0.1]}\n"
                "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n"
                "envelope: {columns: [roll_deg], quantiles: [0.1, 0.5, 0.9]}\n");
  char cmd[2400], out[4096], p[800];

  /* every case's log, and the band */
  snprintf(cmd, sizeof cmd, "sweep %s/mc.yaml --jobs 2 --quiet --no-progress --keep-logs all --out %s/all", g_dir,
           g_dir);
  CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  long n_rows = -1;
  int roll_col = -1;
  for (int c = 0; c < k_cases; c++) {
    snprintf(p, sizeof p, "%s/all/logs/case-%d/log.csv", g_dir, c); /* 6 cases: one digit */
    if (roll_col < 0) roll_col = column_of(p, "roll_deg");
    long n = column(p, roll_col, g_logs[c]);
    CHECK(n > 100 && (n_rows < 0 || n == n_rows)); /* one grid: 3 s of 10 ms rows */
    n_rows = n;
  }
  CHECK(roll_col >= 0);
  snprintf(p, sizeof p, "%s/all/envelope.csv", g_dir);
  const char* names[] = {"n", "roll_deg_min", "roll_deg_max", "roll_deg_mean", "roll_deg_q10", "roll_deg_q50",
                         "roll_deg_q90"};
  static double env[7][k_rows_max];
  for (int k = 0; k < 7; k++) {
    int col = column_of(p, names[k]);
    CHECK(col >= 0);
    CHECK(column(p, col, env[k]) == n_rows);
  }
  int agree = 1;
  for (long r = 0; r < n_rows && r < k_rows_max; r++) {
    double v[k_cases], sum = 0;
    for (int c = 0; c < k_cases; c++) v[c] = g_logs[c][r], sum += v[c];
    qsort(v, k_cases, sizeof v[0], cmp_d);
    double want[7] = {k_cases, v[0], v[k_cases - 1], sum / k_cases, 0, 0, 0};
    const double q[3] = {0.1, 0.5, 0.9};
    for (int k = 0; k < 3; k++) {
      double h = (k_cases - 1) * q[k];
      int lo = (int)floor(h);
      want[4 + k] = lo + 1 < k_cases ? v[lo] + (h - lo) * (v[lo + 1] - v[lo]) : v[lo];
    }
    /* %.9g in both files: 1e-8 relative, and 1e-12 deg absolute near 0 */
    for (int k = 0; k < 7; k++)
      if (!(fabs(env[k][r] - want[k]) <= 1e-8 * fabs(want[k]) + 1e-12)) agree = 0;
  }
  CHECK(agree);
  CHECK(env[2][n_rows - 1] > env[1][n_rows - 1]); /* the draws of z_m spread the response: a band */
  if (report_have_pngcairo()) { /* its figure: drawn, not blank (a plot with curves and text: > 500) */
    double var = 0;
    snprintf(p, sizeof p, "%s/all/envelope_roll_deg.png", g_dir);
    CHECK(report_png_ok(p, 500, &var));
  }

  /* a sample of 2, unsharded and as 2 shards merged: the same cases, the same envelope */
  sweep_spec sw;
  mmc_err err;
  snprintf(p, sizeof p, "%s/mc.yaml", g_dir);
  CHECK(sweep_load(p, &sw, &err) == 0);
  int kept[k_cases], n_kept = 0;
  for (int c = 0; c < k_cases; c++) n_kept += kept[c] = sweep_keep_log(&sw, 2, c);
  CHECK(n_kept == 2);
  sweep_free(&sw);
  snprintf(cmd, sizeof cmd, "sweep %s/mc.yaml --jobs 2 --quiet --no-progress --keep-logs 2 --out %s/two", g_dir, g_dir);
  CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  for (int s = 0; s < 2; s++) {
    snprintf(cmd, sizeof cmd, "sweep %s/mc.yaml --quiet --no-progress --keep-logs 2 --shard %d/2 --out %s/sh", g_dir,
             s, g_dir);
    CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  }
  snprintf(cmd, sizeof cmd, "sweep --merge %s/mc.yaml --quiet --out %s/sh %s/sh/cases.shard-0-of-2.csv "
           "%s/sh/cases.shard-1-of-2.csv", g_dir, g_dir, g_dir, g_dir);
  CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  for (int c = 0; c < k_cases; c++) {
    char a[800], b[800];
    snprintf(a, sizeof a, "%s/two/logs/case-%d/log.csv", g_dir, c);
    snprintf(b, sizeof b, "%s/sh/logs/case-%d/log.csv", g_dir, c);
    CHECK(mmc_fs_exists(a) == kept[c] && mmc_fs_exists(b) == kept[c]);
  }
  snprintf(cmd, sizeof cmd, "cmp -s %s/two/envelope.csv %s/sh/envelope.csv", g_dir, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
