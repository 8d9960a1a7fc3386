/* The issue-5 command lines (argv[1]: the mmcsim executable):
 *  - mmcsim check-model: exit 0 on both shipped models, 1 with the limiting part named on a model whose
 *    travel runs into a collar, 1 naming the missing parts on a broken model, 2 on a missing file;
 *    --json round-trips and carries the travel;
 *  - mmcsim run scenarios/identify_servo.yaml --json: omega and zeta within 3 % of the parameters
 *   , --set reaches the identification;
 *  - mmcsim run scenarios/identify_inertia.yaml --json: I_yy within 2 % of the axis truth;
 *  - mmcsim run scenarios/gimbal_steps.yaml --json: exit 0, the integrator comparison (P only at the
 *    statics within the friction band, PI below 0.2 deg); kind gimbal_steps on the free-flight model: exit 2
 *    with a message naming the model; kind flight on the gimbal: exit 2. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_cli.h"
#include "test_util.h"

static const char* g_exe;
static char g_out[1 << 16];

static int run(const char* args, int merge) {
  return test_cli_run(g_exe, MMC_SOURCE_DIR, args, g_out, sizeof g_out, merge);
}

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  g_exe = argv[1];
  CHECK(run("check-model models/mmc_quad.xml", 1) == 0);
  CHECK(strstr(g_out, "the whole travel is clear") != NULL);
  CHECK(run("check-model models/mmc_gimbal.xml", 1) == 0);
  CHECK(strstr(g_out, "gimbal testbed") != NULL);
  CHECK(run("check-model tests/data/check_hub.xml", 1) == 1);
  CHECK(strstr(g_out, "hub_collar") != NULL);
  CHECK(run("check-model tests/plugin/broken_elements.xml", 1) == 1);
  CHECK(strstr(g_out, "mass3") != NULL);
  CHECK(run("check-model /nonexistent/model.xml", 1) == 2);
  CHECK(run("check-model models/mmc_quad.xml --set dl=0.3 --json", 0) == 1);
  cJSON* o = cJSON_Parse(g_out);
  CHECK(o != NULL);
  const cJSON* tr = cJSON_GetObjectItemCaseSensitive(o, "travel");
  CHECK(cJSON_GetArraySize(tr) == 4);
  /* the hub (radius 0.125) meets the inner face L/2 + x - 0.04 at x = -0.255 (0.1 mm: bisection) */
  CHECK_NEAR(test_json_num(cJSON_GetArrayItem(tr, 0), "lo_m"), -0.255, 1e-4);
  cJSON_Delete(o);

  /* Every run writes into its own temporary directory: a default out/<name> in the source tree would
   * race with other tests running the same scenario under ctest -j. */
  char dir[] = "/tmp/mmc_gimbal_cli_XXXXXX", args[1400], yaml[600];
  CHECK(mkdtemp(dir) != NULL);
  snprintf(args, sizeof args, "run scenarios/identify_servo.yaml --json --set omega_mm=20 --out %s/servo", dir);
  CHECK(run(args, 0) == 0);
  o = cJSON_Parse(g_out);
  CHECK(o != NULL);
  CHECK_REL(test_json_num(o, "omega_mean_rad_s"), 20.0, 0.03); /* required: within 3 % */
  CHECK_REL(test_json_num(o, "zeta_mean"), 0.85, 0.03);
  CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(o, "clears_a4_zm0")));
  cJSON_Delete(o);

  snprintf(args, sizeof args, "run scenarios/identify_inertia.yaml --json --out %s/inertia", dir);
  CHECK(run(args, 0) == 0);
  o = cJSON_Parse(g_out);
  CHECK(o != NULL);
  const cJSON* iy = cJSON_GetObjectItemCaseSensitive(o, "I_yy");
  CHECK(fabs(test_json_num(iy, "rel_diff_axis")) < 0.02); /* required: within 2 % */
  CHECK(fabs(test_json_num(iy, "rel_diff_parameter")) < 0.02);
  cJSON_Delete(o);

  snprintf(args, sizeof args, "run scenarios/gimbal_steps.yaml --json --out %s/steps", dir);
  CHECK(run(args, 0) == 0);
  /* the integrator comparison: P only within the statics' friction band (plus 0.1 deg: the gyro bias
   * 0.002 rad/s over Kp_out = 1.4 is 0.08 deg), PI below 0.2 deg (noise, stick-slip) */
  o = cJSON_Parse(g_out);
  CHECK(o != NULL);
  const cJSON* steps = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(o, "integrator"), "steps");
  CHECK(cJSON_GetArraySize(steps) == 5);
  for (int i = 0; i < cJSON_GetArraySize(steps); i++) {
    const cJSON* e = cJSON_GetArrayItem(steps, i);
    CHECK(fabs(test_json_num(e, "ss_error_pi_deg")) < 0.2);
    CHECK(fabs(test_json_num(e, "ss_error_p_deg") - test_json_num(e, "ss_error_p_statics_deg")) <= test_json_num(e, "friction_band_deg") + 0.1);
    CHECK(fabs(test_json_num(e, "ss_error_p_deg")) > 1.0);
  }
  cJSON_Delete(o);
  /* kind gimbal_steps on the free-flight model, kind flight on the testbed: bad input */
  snprintf(yaml, sizeof yaml, "%s/wrong.yaml", dir);
  test_write_scenario(dir, "wrong.yaml", "gimbal_steps", "mmc_quad.xml", 1, "");
  snprintf(args, sizeof args, "run %s --out %s/w1", yaml, dir);
  CHECK(run(args, 1) == 2);
  CHECK(strstr(g_out, "gimbal testbed model") != NULL);
  test_write_scenario(dir, "wrong.yaml", "flight", "mmc_gimbal.xml", 1, "");
  snprintf(args, sizeof args, "run %s --out %s/w2", yaml, dir);
  CHECK(run(args, 1) == 2);
  CHECK(strstr(g_out, "use kind gimbal_steps") != NULL);
  snprintf(args, sizeof args, "rm -rf '%s'", dir);
  CHECK(system(args) == 0);
  return TEST_SUMMARY();
}
