/* `mmcsim run` of the issue-4 experiment kinds: --json round-trips through cJSON
 * and carries the numbers of the in-process experiment, the CSV of the figure is
 * written, --set reaches the experiment, and a bad experiment block is a usage
 * error naming file, line and field.  argv[1]: the mmcsim executable. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "exp.h"
#include "exp_freq.h"
#include "test_cli.h"
#include "test_exp.h"
#include "test_util.h"

static const char* g_exe;
static char g_dir[] = "/tmp/mmc_exp_cli_testXXXXXX";
static sim_scenario sc;

static int run(const char* args, char* out, size_t outsz, int merge) {
  return test_cli_run(g_exe, NULL, args, out, outsz, merge);
}

/* cJSON prints doubles to ~1e-15 relative (see run_cli_test.c) */
static int same(double a, double b) { return a == b || fabs(a - b) <= 1e-14 * fabs(b); }

/* `mmcsim run` of DIR/bad.yaml, a scenario of kind on models/mmc_quad.xml (10 s, mmc) and then tail, with
 * stderr into out; the exit code. */
static int run_bad(const char* kind, const char* tail, char* out, size_t outsz) {
  char args[700];
  test_write_scenario(g_dir, "bad.yaml", kind, "mmc_quad.xml", 10, tail);
  snprintf(args, sizeof args, "run '%s/bad.yaml'", g_dir);
  return run(args, out, outsz, 1);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  static char out[1 << 20];
  char args[2048], path[512];

  /* frequency response with --set, JSON vs in-process */
  snprintf(path, sizeof path, "%s/scenarios/crossover_mmc.yaml", MMC_SOURCE_DIR);
  snprintf(args, sizeof args, "run '%s' --json --out '%s/fr' --set z_m=-0.1", path, g_dir);
  CHECK(run(args, out, sizeof out, 0) == 0);
  cJSON* o = cJSON_Parse(out);
  CHECK(o != NULL);
  if (o) {
    static exp_freq_result r;
    const char* sets[] = {"z_m=-0.1"};
    CHECK(test_scenario(path, &sc) == 0);
    test_ctx t;
    int rc = test_ctx_open(&t, &sc, sets, 1, NULL);
    if (rc == 0) rc = exp_freq(&t.c, &r, &t.e);
    if (rc) fprintf(stderr, "%s\n", t.e.msg);
    test_ctx_close(&t);
    CHECK(rc == 0);
    CHECK(same(test_json_num(o, "crossover_rad_s"), r.crossover_rad_s));
    CHECK(same(test_json_num(o, "analytical_crossover_rad_s"), r.crossover_ana_rad_s));
    CHECK(same(test_json_num(o, "rel_diff"), (r.crossover_rad_s - r.crossover_ana_rad_s) / r.crossover_ana_rad_s));
    const cJSON* par = cJSON_GetObjectItemCaseSensitive(o, "params");
    CHECK(test_json_num(par, "z_m") == -0.1); /* --set reached the run */
    const cJSON* pts = cJSON_GetObjectItemCaseSensitive(o, "points");
    CHECK(cJSON_IsArray(pts) && cJSON_GetArraySize(pts) == r.n);
    for (int i = 0; i < r.n && i < cJSON_GetArraySize(pts); i++) {
      const cJSON* q = cJSON_GetArrayItem(pts, i);
      CHECK(same(test_json_num(q, "w"), r.pt[i].w_rad_s) && same(test_json_num(q, "mag"), r.pt[i].mag) &&
            same(test_json_num(q, "phase_deg"), r.pt[i].phase_deg));
    }
    /* the figure's CSV: header and one row per point */
    char csv[600];
    snprintf(csv, sizeof csv, "%s/fr/frequency_response.csv", g_dir);
    FILE* f = fopen(csv, "r");
    CHECK(f != NULL);
    if (f) {
      char line[512];
      int rows = 0;
      CHECK(fgets(line, sizeof line, f) && strncmp(line, "w_rad_s,mag_sim,", 16) == 0);
      while (fgets(line, sizeof line, f)) rows++;
      fclose(f);
      CHECK(rows == r.n);
    }
    cJSON_Delete(o);
  }

  /* linearize: JSON fields */
  snprintf(path, sizeof path, "%s/tests/data/exp_linearize.yaml", MMC_SOURCE_DIR);
  snprintf(args, sizeof args, "run '%s' --json --out '%s/lin'", path, g_dir);
  CHECK(run(args, out, sizeof out, 0) == 0);
  o = cJSON_Parse(out);
  CHECK(o != NULL && cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(o, "poles_linearised")) == 3);
  CHECK(o && isfinite(test_json_num(o, "dc_slope_linearised")));
  cJSON_Delete(o);

  /* bad experiment blocks: exit 2, file:line: block.field and the allowed values */
  const char* fr = "frequency_response";
  CHECK(run_bad(fr, "frequency_response:\n  axis: yaw\n  w_rad_s: [1, 2]\n", out, sizeof out) == 2);
  CHECK(strstr(out, "bad.yaml:7:") && strstr(out, "frequency_response.axis") && strstr(out, "roll, pitch"));
  CHECK(run_bad(fr, "frequency_response:\n  axis: pitch\n  w_rad_s: [1, 2x]\n", out, sizeof out) == 2);
  CHECK(strstr(out, "bad.yaml:8:") && strstr(out, "frequency_response.w_rad_s[1]") && strstr(out, "not a finite"));
  CHECK(run_bad("frequency_respons", "", out, sizeof out) == 2);
  CHECK(strstr(out, "bad.yaml:1:") && strstr(out, "frequency_response") && strstr(out, "critical_gain"));
  /* one frequency is not a frequency response */
  CHECK(run_bad(fr, "frequency_response: {w_rad_s: [2]}\n", out, sizeof out) != 0 && strstr(out, "at least 2"));

  test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
