/* controllers/ctl_plugin.c through `mmcsim run`: the built-in cascade behind the plugin ABI flies
 * flight_steps to the same log, byte for byte; so does examples/mmc_cascade.c, the MMC cascade
 * re-implemented on mmcsim/controller.h alone (the masses; the built-in height and yaw loops beside
 * it), on flight_steps and on gimbal_steps (the testbed's PI-P with its rate filter, sensors, both
 * integrator runs); the PD example holds its design; bad plugins (a missing file, no entry point,
 * another ABI version, NaN commands, a failing init, a misspelt key) get their messages.
 * usage: ctl_plugin_test MMCSIM CASCADE.so PD.so BAD_ABI.so NO_SYMBOL.so NAN.so MMC.so */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "test_cli.h"
#include "test_util.h"

static const char* g_exe;
static char g_dir[] = "/tmp/mmc_plugin_XXXXXX";

/* DIR/name: scenarios/base with its model absolute and its controller line replaced. */
static void write_scenario(const char* base, const char* name, const char* controller) {
  char src_path[600];
  snprintf(src_path, sizeof src_path, "%s/scenarios/%s", MMC_SOURCE_DIR, base);
  char* src = test_slurp(src_path);
  if (!src) exit(2);
  char text[8192] = "";
  size_t used = 0;
  for (char* line = strtok(src, "\n"); line; line = strtok(NULL, "\n")) {
    if (!strncmp(line, "model:", 6))
      used += (size_t)snprintf(text + used, sizeof text - used, "model: %s/models/%s\n", MMC_SOURCE_DIR,
                               strstr(line, "gimbal") ? "mmc_gimbal.xml" : "mmc_quad.xml");
    else if (!strncmp(line, "controller:", 11))
      used += (size_t)snprintf(text + used, sizeof text - used, "controller: %s\n", controller);
    else
      used += (size_t)snprintf(text + used, sizeof text - used, "%s\n", line);
  }
  free(src);
  test_write_in(g_dir, name, text);
}

static void write_flight(const char* name, const char* controller) { write_scenario("flight_steps.yaml", name, controller); }

/* mmcsim run DIR/scen --out DIR/out, stdout and stderr into msg: the exit code. */
static int run(const char* scen, const char* out, char* msg, size_t n) {
  char args[2048];
  snprintf(args, sizeof args, "run '%s/%s' --out '%s/%s'", g_dir, scen, g_dir, out);
  return test_cli_run(g_exe, NULL, args, msg, n, 1);
}

static cJSON* summary(const char* out) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s/summary.json", g_dir, out);
  return test_json_load(p);
}

static char* text_of(const char* out, const char* file) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s/%s", g_dir, out, file);
  return test_slurp(p);
}

static char* json_item(const cJSON* o, const char* key) {
  return cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(o, key));
}

/* base flown with controller: mmc and with the plugin so: the same log.csv (and, for the testbed, the
 * second run's log.csv with the integrator the other way), the same steps, hold, status. */
static void cascade_same(const char* base, const char* so, const char* tag) {
  char ctl[1200], msg[8192], sb_[64], sc_[64], ob[64], oc[64];
  snprintf(ctl, sizeof ctl, "{plugin: %s}", so);
  snprintf(sb_, sizeof sb_, "builtin_%s.yaml", tag);
  snprintf(sc_, sizeof sc_, "plugin_%s.yaml", tag);
  snprintf(ob, sizeof ob, "builtin_%s", tag);
  snprintf(oc, sizeof oc, "plugin_%s", tag);
  write_scenario(base, sb_, "mmc");
  write_scenario(base, sc_, ctl);
  CHECK(run(sb_, ob, msg, sizeof msg) == 0);
  CHECK(run(sc_, oc, msg, sizeof msg) == 0);
  if (strstr(msg, "error")) fprintf(stderr, "%s: %s\n", tag, msg);
  char *a = text_of(ob, "log.csv"), *b = text_of(oc, "log.csv");
  CHECK(a && b && strlen(a) > 100000 && !strcmp(a, b)); /* every digit of every row */
  free(a);
  free(b);
  cJSON *sa = summary(ob), *sb = summary(oc);
  CHECK(sa && sb);
  if (!sa || !sb) return;
  /* the testbed's second run, the integrator the other way, is summarised in "integrator" */
  const char* keys[] = {"steps", "hold", "status", "t_end_s", "integrator"};
  for (int i = 0; i < 5; i++) {
    int has_a = cJSON_HasObjectItem(sa, keys[i]), has_b = cJSON_HasObjectItem(sb, keys[i]);
    CHECK(has_a == has_b && (has_a || i == 4)); /* integrator: the testbed's only */
    if (!has_a) continue;
    char *ja = json_item(sa, keys[i]), *jb = json_item(sb, keys[i]);
    CHECK(ja && jb && !strcmp(ja, jb));
    free(ja);
    free(jb);
  }
  cJSON_Delete(sa);
  cJSON_Delete(sb);
}

/* The PD example, omega_n 2 rad/s, zeta 0.7 on theta'' = (2 m g / I) u: a second-order step of 4.6 %
 * overshoot (exp(-pi zeta / sqrt(1 - zeta^2))) and 2 % settling at 4 / (zeta omega_n) = 2.9 s.  The
 * plant it was designed on leaves out the servo (omega_mm 17 rad/s, 8.5 omega_n) and the wrong-way
 * term of z_m = 0.05, and the axes couple a little in flight: the design's overshoot within 2.5
 * points (measured 4.0 to 4.6 %), settled (2 %) within the 6 s of each step. */
static void pd_example(const char* so) {
  char ctl[1200], msg[8192];
  snprintf(ctl, sizeof ctl, "{plugin: %s, params: {omega_n_rad_s: 2.0, zeta: 0.7}}", so);
  write_flight("pd.yaml", ctl);
  CHECK(run("pd.yaml", "pd", msg, sizeof msg) == 0);
  cJSON* s = summary("pd");
  CHECK(s != NULL);
  if (!s) return;
  const cJSON* st;
  int n = 0;
  cJSON_ArrayForEach(st, cJSON_GetObjectItemCaseSensitive(s, "steps")) {
    double over = test_json_num(st, "overshoot_pct"), settle = test_json_num(st, "settling_time_s");
    CHECK_NEAR(over, 100.0 * exp(-3.14159265358979323846 * 0.7 / sqrt(1 - 0.7 * 0.7)), 2.5);
    CHECK(settle > 0 && settle < 6.0);
    n++;
  }
  CHECK(n >= 4);
  cJSON_Delete(s);
  /* its init refuses a bad parameter, before anything is written */
  snprintf(ctl, sizeof ctl, "{plugin: %s, params: {omega_n_rad_s: 2.0, zeta: -1}}", so);
  write_flight("pd_bad.yaml", ctl);
  CHECK(run("pd_bad.yaml", "pd_bad", msg, sizeof msg) == 2);
  CHECK(strstr(msg, "pd_bad.yaml") && strstr(msg, "controller pd_attitude") && strstr(msg, "params.zeta = -1"));
  char p[1200];
  struct stat sb;
  snprintf(p, sizeof p, "%s/pd_bad/log.csv", g_dir);
  CHECK(stat(p, &sb) != 0); /* no half-written output */
}

static void refused(const char* name, const char* controller, const char* frag1, const char* frag2) {
  char msg[8192], scen[128];
  snprintf(scen, sizeof scen, "%s.yaml", name);
  write_flight(scen, controller);
  CHECK(run(scen, name, msg, sizeof msg) == 2);
  CHECK(strstr(msg, scen) && strstr(msg, frag1) && strstr(msg, frag2));
  if (!strstr(msg, frag1) || !strstr(msg, frag2)) fprintf(stderr, "%s: %s\n", name, msg);
  char p[1200];
  struct stat sb;
  snprintf(p, sizeof p, "%s/%s", g_dir, name);
  CHECK(stat(p, &sb) != 0);
}

static void nan_commands(const char* so) {
  char ctl[1200], msg[8192];
  snprintf(ctl, sizeof ctl, "{plugin: %s}", so);
  write_flight("nan.yaml", ctl);
  CHECK(run("nan.yaml", "nan", msg, sizeof msg) == 1); /* a run-time failure */
  cJSON* s = summary("nan");
  CHECK(s != NULL);
  if (!s) return;
  const cJSON* st = cJSON_GetObjectItemCaseSensitive(s, "status");
  CHECK(cJSON_IsString(st) && strstr(st->valuestring, "controller nan_after_1s (") &&
        strstr(st->valuestring, "mass1_ref_m = nan") && strstr(st->valuestring, "t = 1.000 s"));
  CHECK_NEAR(test_json_num(s, "t_end_s"), 0.99, 1e-9); /* the log ends with the tick before */
  cJSON_Delete(s);
}

int main(int argc, char** argv) {
  if (argc < 8 || test_cli_begin(argc, argv, g_dir) != 0) {
    fprintf(stderr, "usage: ctl_plugin_test MMCSIM CASCADE.so PD.so BAD_ABI.so NO_SYMBOL.so NAN.so MMC.so\n");
    return 2;
  }
  g_exe = argv[1];
  cascade_same("flight_steps.yaml", argv[2], "wrapped");
  cascade_same("flight_steps.yaml", argv[7], "flight");
  cascade_same("gimbal_steps.yaml", argv[7], "gimbal");
  pd_example(argv[3]);
  char ctl[1200];
  refused("missing", "{plugin: no_such_plugin.so}", "no_such_plugin.so': cannot load", "No such file");
  snprintf(ctl, sizeof ctl, "{plugin: %s}", argv[4]);
  refused("bad_abi", ctl, "controller ABI version 999", "this mmcsim takes version 1");
  snprintf(ctl, sizeof ctl, "{plugin: %s}", argv[5]);
  refused("no_symbol", ctl, "no function mmcsim_controller_get", argv[5]);
  snprintf(ctl, sizeof ctl, "{plugn: %s}", argv[2]);
  refused("misspelt", ctl, "unknown key 'plugn'", "did you mean 'plugin'");
  snprintf(ctl, sizeof ctl, "{plugin: %s, params: {zeta: 0.7x}}", argv[3]);
  refused("param_text", ctl, "controller.params.zeta", "0.7x");
  nan_commands(argv[6]);
  test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
