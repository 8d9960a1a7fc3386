/* scenarios/sweep_engine_lag.yaml flown as a user flies it (mmcsim sweep, two jobs): the simulated
 * critical outer gain of the classic rotor cascade and of the mass cascade over the engine lag T_r,
 * against the analysis recomputed here for each row (analysis/ana_engine.h: the sampled rotor
 * cascade with T_r; the mass loop (38), which does not contain T_r).
 *   - every case ran and bisected (a number in kp_crit_sim);
 *   - the sweep's analytical column is the analysis' (the same code path, to the CSV's 9 digits);
 *   - simulated vs analytical within the bisection's half bracket (rel_tol 1 % -> 0.5 %), MuJoCo's
 *     explicit filter (it integrates the lag with the factor 1 - dt / T_r: an effective time constant
 *     T_r - dt / 2, so dt / (2 T_r) of the rotor loop's speed) and 0.5 % for the free flight the
 *     linear plant leaves out (the mass loop's measured offset: +0.55 %, docs/MODEL.md section 10);
 *   - the rotor's critical gain falls with T_r (a factor 9 over [0.05, 0.5] s in the analysis), the
 *     mass loop's stays within that tolerance of its one analytical value.
 * argv[1]: the mmcsim executable. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ana_engine.h"
#include "ana_report.h"
#include "ana_vehicle.h"
#include "test_cli.h"
#include "test_exp.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_engine_XXXXXX";

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  char cmd[2048], path[600];
  snprintf(cmd, sizeof cmd, "'%s' sweep '%s/scenarios/sweep_engine_lag.yaml' --jobs 2 --out '%s/out' > '%s/out.txt' 2>&1",
           argv[1], MMC_SOURCE_DIR, g_dir, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(path, sizeof path, "%s/out/cases.csv", g_dir);
  char* csv = test_slurp(path);
  CHECK(csv != NULL);
  if (!csv) return TEST_SUMMARY();
  /* the nominal parameters, as the sweep's base scenario has them */
  mmc_params p0;
  if (test_quad_params(&p0) != 0) return TEST_SUMMARY();
  /* the header names the columns; find them */
  char* line = strtok(csv, "\n");
  int col_ctl = -1, col_tr = -1, col_sim = -1, col_ana = -1, nc = 0;
  char hdr[1024];
  snprintf(hdr, sizeof hdr, "%s", line ? line : "");
  for (char* t = strtok(hdr, ","); t; t = strtok(NULL, ","), nc++) {
    if (!strcmp(t, "controller")) col_ctl = nc;
    if (!strcmp(t, "T_r")) col_tr = nc;
    if (!strcmp(t, "kp_crit_sim")) col_sim = nc;
    if (!strcmp(t, "kp_crit_analytical")) col_ana = nc;
  }
  CHECK(col_ctl >= 0 && col_tr >= 0 && col_sim >= 0 && col_ana >= 0);
  int rows = 0, rotor_rows = 0;
  double rotor_first = NAN, rotor_last = NAN;
  char* rest = line ? line + strlen(line) + 1 : NULL;
  for (char* r = rest ? strtok(rest, "\n") : NULL; r && col_ana >= 0; r = strtok(NULL, "\n")) {
    char buf[1024], ctl[32] = "";
    double v[64];
    int k = 0;
    snprintf(buf, sizeof buf, "%s", r);
    for (char* q = buf; k < 64; k++) {
      char* comma = strchr(q, ',');
      if (comma) *comma = '\0';
      if (k == col_ctl) snprintf(ctl, sizeof ctl, "%.31s", q);
      v[k] = strtod(q, NULL);
      if (!comma) break;
      q = comma + 1;
    }
    rows++;
    int rotor = !strcmp(ctl, "rotor");
    mmc_params p = p0;
    p.T_r = v[col_tr];
    double ana;
    if (rotor) {
      ana_tf g;
      ana_cascade_margins m;
      CHECK(ana_plant_rotor_pitch(&p, &g) == 0 &&
            ana_cascade_margins_compute(&g, p.T_s, p.T_dead, p.Kp_in_rotor, 0.0, p.Kp_out_rotor, &m) == 0);
      ana = m.outer_crit_gain;
      if (rotor_rows++ == 0) rotor_first = v[col_sim];
      rotor_last = v[col_sim];
    } else {
      static ana_results a;
      char err[256];
      CHECK(ana_results_compute(&p, 0, &a, err, sizeof err) == 0);
      ana = a.ff_outer_critical_gain_exact; /* no T_r in it */
    }
    CHECK(isfinite(v[col_sim]));
    CHECK_REL(v[col_ana], ana, 1e-8); /* the same computation, printed with 9 significant digits */
    double tol = 0.005 + (rotor ? 0.001 / (2.0 * p.T_r) : 0.0) + 0.005; /* see the header */
    CHECK_REL(v[col_sim], ana, tol);
    printf("%-5s T_r %.2f s: critical Kp_out simulated %.4g, analytical %.4g (%+.2f %%, tolerance %.2f %%)\n", ctl,
           p.T_r, v[col_sim], ana, 100.0 * (v[col_sim] / ana - 1.0), 100.0 * tol);
  }
  CHECK(rows == 10 && rotor_rows == 5);
  CHECK(rotor_first > 8.0 * rotor_last); /* the analysis: 18.0 at 0.05 s, 1.96 at 0.5 s */
  free(csv);
  if (!test_failures) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
