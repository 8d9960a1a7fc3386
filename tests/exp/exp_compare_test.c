/* analysis/ana_compare (the actuators tuned for the same margins, `analyze` E2) confirmed in simulation at
 * two points: the mass path, and the classic rotor path at the paper's T_r = 0.2 s, each flown with its
 * tuned gains (--set) through a 2 deg pitch step in free flight (kind flight, the step metrics of the
 * summary), against the exact sampled cascade's step that the comparison reports.
 * Tolerances: the log's 10 ms rows place the 10 % and 90 % crossings by linear interpolation (a few ms
 * on these rise times) and the nonlinear flight adds what the linear near-hover plants leave out (the
 * free-flight coupling: the mass loop's crossover and critical gain are within 0.6 % of the linear
 * ones, docs/MODEL.md section 6.3): 3 % of the rise time; the overshoot within 1.5 percentage points
 * (the linear overshoots are 5.4 and 10.4 %).  argv[1]: the mmcsim executable (unused). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ana_compare.h"
#include "test_exp.h"
#include "test_util.h"

static void fly(const char* dir, const char* name, const char* controller, const char* gains, double* rise_s,
                double* overshoot_pct) {
  char rest[512], path[600];
  snprintf(rest, sizeof rest, "params: {%s}\ninitial: {height_m: 5}\nschedule:\n  - {t_s: 1, pitch_deg: 2}\n", gains);
  char text[1024];
  snprintf(text, sizeof text, "kind: flight\nmodel: %s/models/mmc_quad.xml\nduration_s: 15\ntimestep_s: 0.001\n"
           "controller: %s\n%s", MMC_SOURCE_DIR, controller, rest);
  test_write_in(dir, name, text);
  snprintf(path, sizeof path, "%s/%s", dir, name);
  static sim_scenario sc;
  sim_summary sum;
  mmc_err e;
  *rise_s = *overshoot_pct = NAN;
  if (test_scenario(path, &sc) != 0 || test_fly_hooked(&sc, NULL, 0, NULL, NULL, 0, &sum, &e) != 0) {
    CHECK(0);
    return;
  }
  CHECK(!sum.diverged && sum.n_steps >= 1);
  if (sum.n_steps < 1) return;
  *rise_s = sum.steps[0].resp.rise_time_s;
  *overshoot_pct = sum.steps[0].resp.overshoot_pct;
}

int main(int argc, char** argv) {
  (void)argc;
  (void)argv;
  char dir[] = "/tmp/exp_compare_test_XXXXXX";
  if (!mkdtemp(dir)) return 2;
  mmc_params p;
  if (test_quad_params(&p) != 0) return TEST_SUMMARY();
  static ana_compare c;
  CHECK(ana_compare_compute(&p, &c) == 0);
  int k = -1;
  for (int i = 0; i < c.n; i++)
    if (fabs(c.T_r_s[i] - p.T_r) < 1e-12) k = i;
  CHECK(k >= 0); /* the model's T_r (0.2 s) is a point of the study */
  if (k < 0) return TEST_SUMMARY();
  char gains[256];
  double rise, os;
  snprintf(gains, sizeof gains, "Kp_in: %.17g, Kp_out: %.17g", c.mmc.Kp_in, c.mmc.Kp_out);
  fly(dir, "mmc.yaml", "mmc", gains, &rise, &os);
  CHECK_REL(rise, c.mmc.step.rise_s, 0.03);
  CHECK_NEAR(os, c.mmc.step.overshoot_pct, 1.5);
  printf("masses (Kp_in %.4g, Kp_out %.4g): rise %.4f s (analysis %.4f), overshoot %.2f %% (%.2f)\n", c.mmc.Kp_in,
         c.mmc.Kp_out, rise, c.mmc.step.rise_s, os, c.mmc.step.overshoot_pct);
  const ana_tuned* t = &c.rotor[k];
  snprintf(gains, sizeof gains, "Kp_in_rotor: %.17g, Kp_out_rotor: %.17g", t->Kp_in, t->Kp_out);
  fly(dir, "rotor.yaml", "rotor", gains, &rise, &os);
  CHECK_REL(rise, t->step.rise_s, 0.03);
  CHECK_NEAR(os, t->step.overshoot_pct, 1.5);
  printf("rotors at T_r %.2f s (Kp_in_rotor %.4g, Kp_out_rotor %.4g): rise %.4f s (analysis %.4f), overshoot %.2f %% "
         "(%.2f)\n", p.T_r, t->Kp_in, t->Kp_out, rise, t->step.rise_s, os, t->step.overshoot_pct);
  /* the rotor path is the slower at 0.2 s and the curves cross between the study's ends */
  CHECK(t->step.rise_s > c.mmc.step.rise_s);
  CHECK(c.cross_rise_T_r_s > 0.05 && c.cross_rise_T_r_s < 0.2);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) return 2;
  return TEST_SUMMARY();
}
