/* Tests of runner/sim_scenario: a good file loads into the expected struct; bad
 * files fail with messages naming the file, the line, the field and the range. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp.h"
#include "sim_scenario.h"
#include "test_util.h"

static char dir[] = "/tmp/mmc_scenario_testXXXXXX";
static sim_scenario sc; /* large (schedule array): static */

static const char* write_file(const char* name, const char* text) {
  static char path[512];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE* f = fopen(path, "w");
  fputs(text, f);
  fclose(f);
  return path;
}

static const char* k_good =
    "# a comment\n"
    "kind: flight\n"
    "model: ../models/mmc_quad.xml\n"
    "duration_s: 20\n"
    "timestep_s: 0.001\n"
    "controller: mmc\n"
    "seed: 42\n"
    "params:\n"
    "  Kp_in: 0.7\n"
    "  z_m: -0.1\n"
    "initial: {height_m: 5, yaw_deg: 10}\n"
    "schedule:\n"
    "  - {t_s: 2, roll_deg: 5}\n"
    "  - t_s: 8\n"
    "    pitch_deg: -10\n"
    "  - {t_s: 14, roll_deg: 0, height_m: 6}\n";

static char e_last[1024]; /* expect_error's last message */

/* Load text expecting failure; every fragment must be in the message. */
static void expect_error(const char* text, const char* f1, const char* f2, const char* f3) {
  const char* path = write_file("bad.yaml", text);
  mmc_err e;
  int rc = exp_scenario_load(path, &sc, &e);
  CHECK(rc == -1);
  const char* err = rc == -1 ? e.msg : "";
  snprintf(e_last, sizeof e_last, "%s", err);
  int ok = strstr(err, path) && (!f1 || strstr(err, f1)) && (!f2 || strstr(err, f2)) && (!f3 || strstr(err, f3));
  if (!ok) fprintf(stderr, "unexpected message: %s\n  (wanted '%s' '%s' '%s')\n", err, f1, f2 ? f2 : "", f3 ? f3 : "");
  CHECK(ok);
}

/* The good file with one line replaced. */
static const char* mutate(const char* from, const char* to) {
  static char buf[4096];
  const char* p = strstr(k_good, from);
  if (!p) {
    fprintf(stderr, "mutate: '%s' not in the good file\n", from);
    exit(1);
  }
  snprintf(buf, sizeof buf, "%.*s%s%s", (int)(p - k_good), k_good, to, p + strlen(from));
  return buf;
}

int main(void) {
  if (!mkdtemp(dir)) return 1;
  mmc_err e;
  const char* path = write_file("flight_test.yaml", k_good);
  int rc = exp_scenario_load(path, &sc, &e);
  if (rc) fprintf(stderr, "%s\n", e.msg);
  CHECK(rc == 0);
  CHECK(strcmp(sc.name, "flight_test") == 0); /* default: the file name */
  char want_model[600];
  snprintf(want_model, sizeof want_model, "%s/../models/mmc_quad.xml", dir); /* relative to the file */
  CHECK(strcmp(sc.model_path, want_model) == 0);
  CHECK(!strcmp(sc.kind_name, "flight") && exp_kind_of(&sc) == exp_kind_find("flight") &&
        sc.controller == ctl_law_find("mmc") && !strcmp(sc.controller->name, "mmc") && sc.seed == 42);
  CHECK(sc.duration_s == 20.0 && sc.timestep_s == 0.001);
  int i_kp = mmc_param_find("Kp_in"), i_zm = mmc_param_find("z_m"), i_iyy = mmc_param_find("I_yy");
  CHECK(sc.param_set[i_kp] && sc.param_value[i_kp] == 0.7);
  CHECK(sc.param_set[i_zm] && sc.param_value[i_zm] == -0.1);
  CHECK(!sc.param_set[i_iyy]);
  CHECK(sc.init_height_m == 5.0 && sc.init_euler_deg[2] == 10.0 && sc.init_euler_deg[0] == 0.0);
  CHECK(sc.n_schedule == 3);
  /* absent keys keep the previous reference; the first ones come from the initial state */
  CHECK(sc.schedule[0].t_s == 2.0 && sc.schedule[0].ref[SIM_AXIS_ROLL] == 5.0);
  CHECK(sc.schedule[0].ref[SIM_AXIS_PITCH] == 0.0 && sc.schedule[0].ref[SIM_AXIS_YAW] == 10.0);
  CHECK(sc.schedule[0].ref[SIM_AXIS_HEIGHT] == 5.0 && sc.schedule[0].set_mask == SIM_REF_ROLL);
  CHECK(sc.schedule[1].ref[SIM_AXIS_ROLL] == 5.0 && sc.schedule[1].ref[SIM_AXIS_PITCH] == -10.0);
  CHECK(sc.schedule[2].ref[SIM_AXIS_ROLL] == 0.0 && sc.schedule[2].ref[SIM_AXIS_PITCH] == -10.0);
  CHECK(sc.schedule[2].ref[SIM_AXIS_HEIGHT] == 6.0);
  double ref[SIM_AXIS_COUNT];
  sim_scenario_refs_at(&sc, 1.99, ref);
  CHECK(ref[SIM_AXIS_ROLL] == 0.0 && ref[SIM_AXIS_YAW] == 10.0 && ref[SIM_AXIS_HEIGHT] == 5.0);
  sim_scenario_refs_at(&sc, 200 * 0.01, ref); /* a tick time: 2.0 up to rounding */
  CHECK(ref[SIM_AXIS_ROLL] == 5.0);
  sim_scenario_refs_at(&sc, 9.0, ref);
  CHECK(ref[SIM_AXIS_ROLL] == 5.0 && ref[SIM_AXIS_PITCH] == -10.0);

  mmc_params p;
  memset(&p, 0, sizeof p);
  sim_scenario_apply_params(&sc, &p);
  CHECK(p.Kp_in == 0.7 && p.z_m == -0.1 && p.I_yy == 0.0);

  /* timing against T_s */
  CHECK(sim_scenario_check_timing(&sc, 0.01, &e) == 0);
  CHECK(sim_scenario_check_timing(&sc, 0.0105, &e) == -1 && strstr(e.msg, "timestep_s") &&
        strstr(e.msg, "flight_test.yaml:5:"));
  CHECK(sim_scenario_check_timing(&sc, 0.0005, &e) == -1 && strstr(e.msg, "T_s"));

  /* name given; rotor controller */
  path = write_file("other.yaml", mutate("controller: mmc\n", "name: hop\ncontroller: rotor\n"));
  CHECK(exp_scenario_load(path, &sc, &e) == 0 && !strcmp(sc.name, "hop") && sc.controller == ctl_law_find("rotor") &&
        !strcmp(sc.controller->name, "rotor"));

  /* --- bad files: file, line, field, range --- */
  expect_error(mutate("duration_s: 20", "duration_s: 20x"), ":4:", "duration_s", "not a finite number");
  expect_error(mutate("duration_s: 20", "duration_s: nan"), ":4:", "duration_s", "not a finite number");
  expect_error(mutate("duration_s: 20", "duration_s: 1e999"), ":4:", "duration_s", NULL);
  expect_error(mutate("duration_s: 20", "duration_s: -1"), ":4:", "duration_s = -1", "(0, 1e+06]");
  expect_error(mutate("timestep_s: 0.001", "timestep_s: 0"), ":5:", "timestep_s", "(0, 1]");
  expect_error(mutate("controller: mmc", "controller: pid"), ":6:", "controller", "mmc, rotor");
  expect_error(mutate("kind: flight", "kind: gimbal"), ":2:", "kind", "flight");
  expect_error(mutate("seed: 42", "seed: -3"), ":7:", "seed", NULL);
  expect_error(mutate("  Kp_in: 0.7", "  Kp_in: -0.7"), ":9:", "params.Kp_in", "[0, 1000]");
  expect_error(mutate("  z_m: -0.1", "  z_m: inf"), ":10:", "params.z_m", "not a finite number");
  expect_error(mutate("  Kp_in: 0.7", "  Kp_inn: 0.7"), ":9:", "unknown key 'Kp_inn'", "did you mean 'Kp_in'");
  /* a short top-level key gets no guess among the parameters ('x' is 1 edit from 'm', 'L', 'g', 'r') */
  expect_error(mutate("seed: 42\n", "seed: 42\nx: 1\n"), "unknown key 'x' (allowed:", NULL, NULL);
  CHECK(strstr(e_last, "did you mean") == NULL);
  /* a parameter written at the top level is named as one */
  expect_error(mutate("seed: 42\n", "seed: 42\nKp_in: 1\n"), "'Kp_in' is a parameter: write it under params:", NULL,
               NULL);
  expect_error(mutate("initial: {height_m: 5", "initial: {height_m: 5, roll_deg: 90"), ":11:", "initial.roll_deg",
               "(-80, 80)");
  expect_error(mutate("  - {t_s: 14,", "  - {t_s: 7,"), ":16:", "schedule[2].t_s = 7", "strictly increasing");
  expect_error(mutate("  - {t_s: 14,", "  - {t_s: 21,"), ":16:", "schedule[2].t_s = 21", "[0, 20]");
  expect_error(mutate("    pitch_deg: -10", "    pitch_deg: -10 deg"), ":14:", "schedule[1].pitch_deg", NULL);
  expect_error(mutate("    pitch_deg: -10", "    pich_deg: -10"), ":15:", "unknown key 'pich_deg'", NULL);
  expect_error(mutate("model: ../models/mmc_quad.xml\n", ""), "required key 'model' missing", NULL, NULL);
  expect_error(mutate("duration_s: 20", "duration_s: [20]"), ":4:", "duration_s", NULL);
  expect_error(mutate("timestep_s: 0.001", "timestep_s: 30"), ":5:", "timestep_s", NULL);

  char missing[600];
  snprintf(missing, sizeof missing, "%s/no_such.yaml", dir);
  CHECK(exp_scenario_load(missing, &sc, &e) == -1 && strstr(e.msg, "no_such.yaml"));
  return TEST_SUMMARY();
}
