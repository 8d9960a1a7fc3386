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

static void write_file(const char* path, const char* text) {
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s MMCSIM\n", argv[0]);
    return 2;
  }
  g_exe = argv[1];
  if (!mkdtemp(g_dir)) return 2;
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
  char bad[600];
  snprintf(bad, sizeof bad, "%s/bad.yaml", g_dir);
  char model[600];
  snprintf(model, sizeof model,
           "kind: frequency_response\nmodel: %s/models/mmc_quad.xml\nduration_s: 10\ntimestep_s: 0.001\n"
           "controller: mmc\nfrequency_response:\n  axis: yaw\n  w_rad_s: [1, 2]\n",
           MMC_SOURCE_DIR);
  write_file(bad, model);
  snprintf(args, sizeof args, "run '%s'", bad);
  CHECK(run(args, out, sizeof out, 1) == 2);
  CHECK(strstr(out, "bad.yaml:7:") && strstr(out, "frequency_response.axis") && strstr(out, "roll, pitch"));
  snprintf(model, sizeof model,
           "kind: frequency_response\nmodel: %s/models/mmc_quad.xml\nduration_s: 10\ntimestep_s: 0.001\n"
           "controller: mmc\nfrequency_response:\n  axis: pitch\n  w_rad_s: [1, 2x]\n",
           MMC_SOURCE_DIR);
  write_file(bad, model);
  CHECK(run(args, out, sizeof out, 1) == 2);
  CHECK(strstr(out, "bad.yaml:8:") && strstr(out, "frequency_response.w_rad_s[1]") && strstr(out, "not a finite"));
  snprintf(model, sizeof model,
           "kind: frequency_respons\nmodel: %s/models/mmc_quad.xml\nduration_s: 10\ntimestep_s: 0.001\n"
           "controller: mmc\n",
           MMC_SOURCE_DIR);
  write_file(bad, model);
  CHECK(run(args, out, sizeof out, 1) == 2);
  CHECK(strstr(out, "bad.yaml:1:") && strstr(out, "frequency_response") && strstr(out, "critical_gain"));
  /* one frequency is not a frequency response */
  snprintf(model, sizeof model,
           "kind: frequency_response\nmodel: %s/models/mmc_quad.xml\nduration_s: 10\ntimestep_s: 0.001\n"
           "controller: mmc\nfrequency_response: {w_rad_s: [2]}\n",
           MMC_SOURCE_DIR);
  write_file(bad, model);
  CHECK(run(args, out, sizeof out, 1) != 0 && strstr(out, "at least 2"));

  snprintf(args, sizeof args, "rm -rf '%s'", g_dir);
  if (system(args) != 0) fprintf(stderr, "could not remove %s\n", g_dir);
  return TEST_SUMMARY();
}
