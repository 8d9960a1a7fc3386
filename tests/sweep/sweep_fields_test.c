/* Sweeping scenario fields (vary: {field: PATH, ...}): any field of the scenario loader's schema,
 * by its dotted path, numbers or words.  Each case is the base scenario loaded with the case's
 * values in place, so a row equals `mmcsim run` of the scenario file written with those values, and
 * a bad path or value is refused when the sweep file is loaded, with the loader's own message (the
 * field, its allowed range or values) after the sweep file, its line and the vary entry.
 * argv[1]: the mmcsim executable. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep.h"
#include "test_cli.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_fields_XXXXXX";

/* The base: a 4 s flight with one roll step (tests/data/short_step.yaml, shorter). */
#define BASE_REST "initial: {height_m: 5}\nschedule:\n  - {t_s: 1, roll_deg: 5}\n"

/* Load the sweep file DIR/name holding text; 0 or -1 with err. */
static int load_text(const char* name, const char* text, sweep_spec* sw, mmc_err* err) {
  test_write_in(g_dir, name, text);
  char path[600];
  snprintf(path, sizeof path, "%s/%s", g_dir, name);
  mmc_err_clear(err);
  return sweep_load(path, sw, err);
}

/* A sweep file whose only vary entry is entry is refused with a message holding want (and the
 * sweep file's line 3, where the entry is). */
static void refused(const char* entry, const char* want) {
  char text[1024];
  snprintf(text, sizeof text, "base: base.yaml\nvary:\n  - %s\nmetrics:\n  - {path: status}\n", entry);
  sweep_spec sw;
  mmc_err err;
  int rc = load_text("bad.yaml", text, &sw, &err);
  CHECK(rc == -1 && err.code == MMC_ERR_INPUT);
  int ok = strstr(err.msg, want) && strstr(err.msg, "bad.yaml:3:");
  CHECK(ok);
  if (!ok) fprintf(stderr, "for %s: said '%s', wanted '%s'\n", entry, err.msg, want);
  if (rc == 0) sweep_free(&sw);
}

/* The cell of column col (0-based) in data row r (0-based) of csv (no quoted commas). */
static void cell(const char* csv, int r, int col, char* out, size_t n) {
  const char* p = strchr(csv, '\n');
  for (int i = 0; p && i < r; i++) p = strchr(p + 1, '\n');
  out[0] = '\0';
  if (!p) return;
  p++;
  for (int c = 0; c < col && p; c++) {
    p = strpbrk(p, ",\n");
    if (p && *p == ',') p++;
    else p = NULL;
  }
  if (!p) return;
  size_t k = strcspn(p, ",\n");
  snprintf(out, n, "%.*s", (int)(k < n ? k : n - 1), p);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  const char* exe = argv[1];
  test_write_scenario(g_dir, "base.yaml", "flight", "mmc_quad.xml", 4.0, BASE_REST);

  /* refused at load: paths outside the schema, values outside the fields' ranges or lists */
  refused("{field: timestep, values: [0.001]}", "no 'timestep' there (allowed: name kind model duration_s timestep_s");
  refused("{field: initial.height, values: [1]}", "no 'height' there (allowed: height_m roll_deg pitch_deg yaw_deg x_m y_m)");
  refused("{field: schedule.3.roll_deg, values: [1]}", "the scenario's schedule has 1 entries (0..0)");
  refused("{field: schedule.roll_deg, values: [1]}", "'schedule' is a list: name an entry and its field");
  refused("{field: initial, values: [1]}", "field 'initial' is a mapping, not a value");
  refused("{field: timestep_s, values: [0.001, 2]}", "(field timestep_s = 2): ");
  refused("{field: timestep_s, values: [0.001, 2]}", "base.yaml:4: timestep_s = 2 is out of range (allowed (0, 1] s)");
  refused("{field: schedule.0.roll_deg, linspace: [0, 90, 3]}", "schedule[0].roll_deg");
  refused("{field: controller, values: [mmc, pid]}", "base.yaml: controller: 'pid' is not a known controller (allowed: mmc, rotor");
  refused("{field: kind, values: [flight]}", "the kind and the model are the base's");
  refused("{field: controller, values: [mmc], linspace: [1, 2, 2]}", "give exactly one of values");
  refused("{param: z_m, field: controller, values: [mmc]}", "give one of param");

  /* a grid over two fields, a word and a number: 2 x 2 cases, rows in case order */
  const char* text =
      "name: fields\nbase: base.yaml\nvary:\n  - {field: controller, values: [mmc, rotor]}\n"
      "  - {field: schedule.0.roll_deg, values: [2, 5]}\n  - {param: z_m, values: [0.05]}\n"
      "metrics:\n  - {column: ctl, path: controller}\n  - {column: rise_s, path: steps.0.rise_time_s}\n"
      "  - {column: step_deg, path: steps.0.to}\n";
  sweep_spec sw;
  mmc_err err;
  CHECK(load_text("fields.yaml", text, &sw, &err) == 0);
  if (err.code) fprintf(stderr, "%s\n", err.msg);
  CHECK(sw.n_cases == 4);
  sweep_free(&sw);
  char cmd[2400], out[8192];
  snprintf(cmd, sizeof cmd, "sweep %s/fields.yaml --jobs 2 --quiet --no-progress --out %s/out", g_dir, g_dir);
  CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  char p[700];
  snprintf(p, sizeof p, "%s/out/cases.csv", g_dir);
  char* csv = test_slurp(p);
  const char* header = "case,controller,schedule.0.roll_deg,z_m,status,ctl,rise_s,step_deg,message\n";
  CHECK(csv && !strncmp(csv, header, strlen(header)));
  static const char* const k_ctl[4] = {"mmc", "mmc", "rotor", "rotor"};
  static const char* const k_roll[4] = {"2", "5", "2", "5"};
  for (int r = 0; csv && r < 4; r++) {
    char c_ctl[32], c_roll[32], c_st[16], c_doc_ctl[32], c_rise[40];
    cell(csv, r, 1, c_ctl, sizeof c_ctl);
    cell(csv, r, 2, c_roll, sizeof c_roll);
    cell(csv, r, 4, c_st, sizeof c_st);
    cell(csv, r, 5, c_doc_ctl, sizeof c_doc_ctl);
    cell(csv, r, 6, c_rise, sizeof c_rise);
    CHECK(!strcmp(c_ctl, k_ctl[r]) && !strcmp(c_roll, k_roll[r])); /* the values as written */
    CHECK(!strcmp(c_st, "ok"));
    CHECK(!strcmp(c_doc_ctl, k_ctl[r])); /* the case ran with that controller */
    /* the same case as a scenario file of its own: the same rise time, to the digit */
    char name[64], rest[256];
    snprintf(name, sizeof name, "case%d.yaml", r);
    snprintf(rest, sizeof rest, "initial: {height_m: 5}\nschedule:\n  - {t_s: 1, roll_deg: %s}\nparams: {z_m: 0.05}\n",
             k_roll[r]);
    char scen[4096];
    snprintf(scen, sizeof scen, "kind: flight\nmodel: %s/models/mmc_quad.xml\nduration_s: 4\ntimestep_s: 0.001\n"
             "controller: %s\n%s", MMC_SOURCE_DIR, k_ctl[r], rest);
    test_write_in(g_dir, name, scen);
    snprintf(cmd, sizeof cmd, "run %s/%s --json --out %s/run%d", g_dir, name, g_dir, r);
    CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 0) == 0);
    cJSON* o = cJSON_Parse(out);
    const cJSON* steps = cJSON_GetObjectItemCaseSensitive(o, "steps");
    double rise = test_json_num(cJSON_GetArrayItem(steps, 0), "rise_time_s");
    char want[40];
    snprintf(want, sizeof want, "%.9g", rise); /* the CSV's digits */
    CHECK(!strcmp(c_rise, want));
    if (strcmp(c_rise, want)) fprintf(stderr, "case %d: sweep rise %s, run %s\n", r, c_rise, want);
    cJSON_Delete(o);
  }
  free(csv);

  /* the physics step and a Monte Carlo draw of a field: each case ran with its own (the case
   * document's timestep_s and duration_s are the ones set) */
  text = "name: step\nbase: base.yaml\nsamples: 2\nvary:\n  - {field: timestep_s, values: [0.001, 0.0005]}\n"
         "  - {field: duration_s, uniform: [2, 3]}\n"
         "metrics:\n  - {column: dt, path: timestep_s}\n  - {column: T, path: duration_s}\n";
  CHECK(load_text("step.yaml", text, &sw, &err) == 0);
  double vals[SWEEP_VARY_MAX];
  for (long k = 0; k < 4; k++) {
    sweep_case_values(&sw, k, vals);
    CHECK(vals[0] == (k < 2 ? 0.001 : 0.0005) && vals[1] >= 2 && vals[1] <= 3);
  }
  snprintf(cmd, sizeof cmd, "sweep %s/step.yaml --jobs 2 --quiet --no-progress --out %s/step", g_dir, g_dir);
  CHECK(test_cli_run(exe, NULL, cmd, out, sizeof out, 1) == 0);
  snprintf(p, sizeof p, "%s/step/cases.csv", g_dir);
  csv = test_slurp(p);
  for (int r = 0; csv && r < 4; r++) {
    char c_dt[32], c_T[40], c_doc_dt[32], c_doc_T[40], want_T[40];
    sweep_case_values(&sw, r, vals);
    cell(csv, r, 1, c_dt, sizeof c_dt);
    cell(csv, r, 2, c_T, sizeof c_T);
    cell(csv, r, 4, c_doc_dt, sizeof c_doc_dt);
    cell(csv, r, 5, c_doc_T, sizeof c_doc_T);
    snprintf(want_T, sizeof want_T, "%.9g", vals[1]); /* the draw, with the CSV's digits */
    CHECK(!strcmp(c_dt, r < 2 ? "0.001" : "0.0005") && !strcmp(c_doc_dt, c_dt));
    CHECK(!strcmp(c_T, want_T) && !strcmp(c_doc_T, want_T));
  }
  free(csv);
  sweep_free(&sw);
  refused("{field: duration_s, uniform: [0.5, 3]}", "schedule[0].t_s = 1 is out of range (allowed [0, 0.5] s)"); /* a bound */
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
