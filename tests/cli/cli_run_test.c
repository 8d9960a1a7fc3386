/* Tests of the `mmcsim run` command line: --json round-trips through cJSON and
 * carries the numbers of the in-process run; a diverging run stops with exit 1,
 * names the quantity and keeps its log; bad input exits 2 with a useful message;
 * --help documents every log column.  argv[1]: the mmcsim executable. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_cli.h"
#include "test_exp.h"
#include "test_util.h"

static const char* g_exe;
static char g_dir[] = "/tmp/mmc_cli_testXXXXXX";
static sim_scenario sc;
static sim_summary sum;

static int run(const char* args, char* out, size_t outsz, int merge) {
  return test_cli_run(g_exe, NULL, args, out, outsz, merge);
}

/* Equal up to cJSON's printing: it writes %1.15g when reading that back gives
 * the value to within its compare_double (DBL_EPSILON relative), else %1.17g,
 * so a printed double is exact to about 1e-15 relative; 1e-14 allows that. */
static int same(double a, double b) {
  return (isnan(a) && isnan(b)) || a == b || fabs(a - b) <= 1e-14 * fabs(b);
}

static void test_json(void) {
  static char out[1 << 20];
  char args[1024], path[512];
  mmc_err err;
  snprintf(path, sizeof path, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  snprintf(args, sizeof args, "run '%s' --json --out '%s/json' --set I_yy=4 --set I_zz=10", path, g_dir);
  CHECK(run(args, out, sizeof out, 0) == 0);
  cJSON* o = cJSON_Parse(out);
  CHECK(o != NULL);
  if (!o) {
    fprintf(stderr, "not JSON: %.300s\n", out);
    return;
  }
  /* the same run in-process: the simulation is deterministic, so every number
   * must agree up to cJSON's printing precision (see same()) */
  CHECK(test_scenario(path, &sc) == 0);
  const char* sets[] = {"I_yy=4", "I_zz=10"}; /* I_zz <= I_xx + I_yy: a real body */
  CHECK(exp_fly(&sc, sets, 2, NULL, &sum, &err) == 0);
  const cJSON* status = cJSON_GetObjectItemCaseSensitive(o, "status");
  CHECK(cJSON_IsString(status) && !strcmp(status->valuestring, "ok"));
  CHECK(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(o, "diverged")));
  const cJSON* params = cJSON_GetObjectItemCaseSensitive(o, "params");
  CHECK(test_json_num(params, "I_yy") == 4.0);
  CHECK(cJSON_GetArraySize(params) == mmc_param_count());
  for (int i = 0; i < mmc_param_count(); i++)
    CHECK(same(test_json_num(params, mmc_param_table()[i].name), mmc_param_get(&sum.params, i)));
  const cJSON* steps = cJSON_GetObjectItemCaseSensitive(o, "steps");
  CHECK(cJSON_GetArraySize(steps) == sum.n_steps && sum.n_steps == 1);
  const cJSON* s0 = cJSON_GetArrayItem(steps, 0);
  const sim_step_metrics* m = &sum.steps[0];
  CHECK(s0 && !strcmp(cJSON_GetObjectItemCaseSensitive(s0, "axis")->valuestring, "roll"));
  CHECK(same(test_json_num(s0, "rise_time_s"), m->resp.rise_time_s));
  CHECK(same(test_json_num(s0, "overshoot_pct"), m->resp.overshoot_pct));
  CHECK(same(test_json_num(s0, "settling_time_s"), m->resp.settling_time_s));
  CHECK(same(test_json_num(s0, "ss_error"), m->resp.ss_error));
  CHECK(same(test_json_num(s0, "undershoot_pct"), m->resp.undershoot_pct));
  CHECK(same(test_json_num(s0, "cross_dev_deg"), m->cross_dev_deg));
  CHECK(same(test_json_num(s0, "altitude_dev_m"), m->altitude_dev_m));
  CHECK(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(s0, "mass_at_stop")));
  CHECK(cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(s0, "mass_stop_t_s"))); /* NaN -> null */
  CHECK(test_json_num(s0, "rise_time_s") > 0.0);
  /* printed again and parsed again: identical */
  char* again = cJSON_PrintUnformatted(o);
  cJSON* o2 = cJSON_Parse(again);
  CHECK(o2 && cJSON_Compare(o, o2, 1));
  free(again);
  cJSON_Delete(o2);
  /* the log the JSON names exists and is complete */
  const cJSON* log = cJSON_GetObjectItemCaseSensitive(o, "log");
  CHECK(cJSON_IsString(log));
  if (cJSON_IsString(log)) {
    FILE* f = fopen(log->valuestring, "r");
    CHECK(f != NULL);
    if (f) {
      char line[8192], last[8192] = "";
      long rows = -1; /* header */
      while (fgets(line, sizeof line, f)) {
        CHECK(line[0] != '#'); /* plain CSV: no comment or status line */
        rows++;
        snprintf(last, sizeof last, "%s", line);
      }
      fclose(f);
      CHECK(rows == 501); /* 5 s at T_s = 0.01: ticks 0..500 */
      CHECK_NEAR(atof(last), 5.0, 1e-9); /* the last line is the last tick's row */
      CHECK(!strcmp(cJSON_GetObjectItemCaseSensitive(o, "status")->valuestring, "ok"));
    }
  }
  cJSON_Delete(o);
}

static void test_divergence(void) {
  static char out[1 << 16];
  char args[1024], logp[600];
  snprintf(args, sizeof args, "run '%s/tests/data/diverge.yaml' --out '%s/div'", MMC_SOURCE_DIR, g_dir);
  CHECK(run(args, out, sizeof out, 1) == 1);
  CHECK(strstr(out, "diverged at t = ") && strstr(out, "roll = ") && strstr(out, "80 deg"));
  snprintf(logp, sizeof logp, "%s/div/log.csv", g_dir);
  FILE* f = fopen(logp, "r");
  CHECK(f != NULL);
  if (f) {
    char line[8192], last[8192] = "";
    long rows = -1;
    while (fgets(line, sizeof line, f)) {
      CHECK(line[0] != '#'); /* plain CSV: the status is in summary.json */
      rows++;
      snprintf(last, sizeof last, "%s", line);
    }
    fclose(f);
    char jsonp[600];
    snprintf(jsonp, sizeof jsonp, "%s/div/summary.json", g_dir);
    cJSON* js = test_json_load(jsonp);
    const cJSON* st = js ? cJSON_GetObjectItemCaseSensitive(js, "status") : NULL;
    CHECK(cJSON_IsString(st) && strncmp(st->valuestring, "diverged at t = ", 16) == 0);
    cJSON_Delete(js);
    CHECK(rows > 100 && rows < 3001); /* stopped early: fewer than the 30 s of ticks */
    double roll = 0.0;
    sscanf(strchr(last, ',') + 1, "%lf", &roll); /* the last row shows the offending roll */
    CHECK(fabs(roll) > 80.0);
  }
}

static void test_bad_input(void) {
  static char out[1 << 16];
  char args[1024];
  snprintf(args, sizeof args, "run '%s/tests/data/short_step.yaml' --out '%s/x' --set z_mm=1", MMC_SOURCE_DIR,
           g_dir);
  CHECK(run(args, out, sizeof out, 1) == 2);
  CHECK(strstr(out, "z_mm") && strstr(out, "did you mean"));
  snprintf(args, sizeof args, "run '%s/tests/data/short_step.yaml' --out '%s/x' --set T_s=0.0015",
           MMC_SOURCE_DIR, g_dir);
  CHECK(run(args, out, sizeof out, 1) == 2); /* 0.0015 is not a multiple of timestep_s = 0.001 */
  CHECK(strstr(out, "timestep_s") && strstr(out, "T_s"));
  CHECK(run("run /nonexistent/s.yaml", out, sizeof out, 1) == 2);
  CHECK(strstr(out, "/nonexistent/s.yaml"));
  CHECK(run("run", out, sizeof out, 1) == 2);
  CHECK(run("run a.yaml --frobnicate", out, sizeof out, 1) == 2);
  CHECK(run("run --help", out, sizeof out, 0) == 0);
  for (int i = 0; i < sim_log_column_count(); i++) CHECK(strstr(out, sim_log_columns()[i].name) != NULL);
  CHECK(strstr(out, "--set") && strstr(out, "mmcsim params") && strstr(out, "schedule"));
}

int main(int argc, char** argv) {
  if (argc < 2 || !mkdtemp(g_dir)) return 1;
  g_exe = argv[1];
  test_json();
  test_divergence();
  test_bad_input();
  return TEST_SUMMARY();
}
