/* Experiment 3: rate-loop steps with P gain 1.5 over z_m (Fig. 13,
 * scenarios/rate_steps_zm.yaml), simulated against the discrete step response
 * of the ZOH of (38) and of the MuJoCo linearisation, same parameters. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "exp.h"
#include "exp_rate.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

TEST_EXP_RUNNER(run_rate, exp_rate, exp_rate_result)

int main(void) {
  char path[512];
  mmc_err err;
  mmc_err_clear(&err);
  snprintf(path, sizeof path, "%s/scenarios/rate_steps_zm.yaml", MMC_SOURCE_DIR);
  if (test_scenario(path, &sc) != 0) return 1;
  const exp_rate_cfg* rc_cfg = sim_scenario_block(&sc, &exp_rate_block, NULL);
  CHECK(!strcmp(sc.kind_name, "rate_steps") && exp_kind_of(&sc) == exp_kind_find("rate_steps") && rc_cfg &&
        rc_cfg->n_z == 3 && rc_cfg->Kp_rate == 1.5);
  static exp_rate_result r;
  int rc = run_rate(&sc, NULL, 0, NULL, &r, &err);
  CHECK(rc == 0 && r.n == 3);
  if (rc != 0 || r.n != 3) {
    fprintf(stderr, "%s\n", err.msg);
    return TEST_SUMMARY();
  }
  exp_rate_print(stdout, &r);
  const exp_rate_case *neg = &r.c[0], *zero = &r.c[1], *pos = &r.c[2];
  CHECK(neg->z_m == -0.2 && zero->z_m == 0.0 && pos->z_m == 0.2);
  for (int i = 0; i < 3; i++) CHECK(!r.c[i].diverged);
  /* the paper: -0.2 stable (oscillation gone after 3 s: envelope ratio tiny),
   * no wrong-way start for z_m <= 0 (minimum phase) */
  CHECK(neg->growth_sim < 0.01 && zero->growth_sim < 0.01);
  CHECK(neg->undershoot_sim < 1e-3 && zero->undershoot_sim < 1e-3);
  /* +0.2: at the edge.  The analysis puts the rate loop's critical gain within
   * 2 % of 1.5 (1.515 for (38), 1.534 for the linearisation) */
  CHECK_REL(pos->critical_gain_ana, 1.5, 0.02);
  CHECK_REL(pos->critical_gain_lin, 1.5, 0.03);
  /* an oscillation that is still there after 10 s (envelope > 0.2 of the middle
   * third's) and does not grow (< 1: just inside the boundary) */
  CHECK(pos->growth_sim > 0.2 && pos->growth_sim < 1.0);
  /* a wrong-way start of the order of the step itself (RHP zero at 7 rad/s with
   * the mass loop's overshoot): within 10 % of both linear predictions */
  CHECK(pos->undershoot_sim > 0.5);
  CHECK_REL(pos->undershoot_sim, pos->undershoot_ana, 0.10);
  CHECK_REL(pos->undershoot_sim, pos->undershoot_lin, 0.10);
  /* stable cases: overshoot within 5 % of (38)'s (measured 0.2 %, 3 %) */
  CHECK_REL(neg->overshoot_sim_pct, neg->overshoot_ana_pct, 0.05);
  CHECK_REL(zero->overshoot_sim_pct, zero->overshoot_ana_pct, 0.05);
  /* near the edge the envelope is very sensitive to the margin (1 % in gain):
   * the simulation follows its own linearisation (5 %), not (38) (0.36 vs 0.67),
   * whose welded-body PT2S lacks the recoil of the free body */
  CHECK_REL(pos->growth_sim, pos->growth_lin, 0.05);

  /* rate_steps.csv is written through a temporary (util/mmc_fs): after a run it
   * is there whole (header, one row per sample of each z_m, a final newline) and
   * no temporary is left; when it cannot be put in place the run fails naming it
   * and leaves no temporary either. */
  char dir[] = "/tmp/mmc_rate_csv_XXXXXX";
  if (!mkdtemp(dir)) return TEST_SUMMARY();
  char csv[600], tmp[700];
  snprintf(csv, sizeof csv, "%s/rate_steps.csv", dir);
  snprintf(tmp, sizeof tmp, "%s.tmp", csv);
  static exp_rate_result r2;
  CHECK(run_rate(&sc, NULL, 0, dir, &r2, &err) == 0);
  CHECK(access(tmp, F_OK) != 0);
  FILE* f = fopen(csv, "r");
  CHECK(f != NULL);
  if (f) {
    char line[256];
    int n_lines = 0, last_nl = 0, z_changes = 0;
    double z_prev = NAN;
    CHECK(fgets(line, sizeof line, f) && !strcmp(line, "z_m,t_s,rate_sim_norm,rate_ana_norm\n"));
    while (fgets(line, sizeof line, f)) {
      double z, t, ys, ya;
      n_lines++;
      last_nl = strchr(line, '\n') != NULL;
      if (sscanf(line, "%lf,%lf,%lf,%lf", &z, &t, &ys, &ya) != 4) break;
      if (!(z == z_prev)) z_changes++;
      z_prev = z;
    }
    fclose(f);
    CHECK(n_lines > 3 && last_nl);
    CHECK(z_changes == 3); /* the three z_m of the scenario, in order */
  }
  remove(csv);
  /* a run that fails after the CSV was opened (the third z_m outside the
   * parameter's range [-10, 10] m, found when its simulation opens, after the
   * first two wrote their rows): no CSV, half or whole, and no temporary */
  static sim_scenario bad;
  bad = sc;
  exp_rate_cfg* bad_cfg = test_block(&bad, &exp_rate_block);
  CHECK(bad_cfg != NULL);
  if (!bad_cfg) return TEST_SUMMARY();
  bad_cfg->z_m[2] = 50.0;
  CHECK(run_rate(&bad, NULL, 0, dir, &r2, &err) != 0);
  CHECK(strstr(err.msg, "z_m") != NULL);
  CHECK(access(csv, F_OK) != 0 && access(tmp, F_OK) != 0);
  CHECK(mkdir(csv, 0755) == 0); /* a directory where the CSV goes: the rename fails */
  CHECK(run_rate(&sc, NULL, 0, dir, &r2, &err) != 0);
  CHECK(strstr(err.msg, "rate_steps.csv") != NULL);
  CHECK(access(tmp, F_OK) != 0);
  rmdir(csv);
  CHECK(rmdir(dir) == 0); /* nothing else was left in the directory */
  return TEST_SUMMARY();
}
