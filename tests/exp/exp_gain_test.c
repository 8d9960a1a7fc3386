/* Experiment 2: the critical outer gain on the nonlinear simulation
 * (scenarios/critical_gain.yaml, gain_ramp.yaml) against the exact sampled-data
 * value of the analysis (ana_cascade_exact_critical_gain of (38) with the free-flight servo, the
 * value `mmcsim analyze` prints as free_flight.outer_critical_gain_exact), same parameters. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ana_vehicle.h"
#include "exp.h"
#include "exp_gain.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

/* exp_gain of sc (its kind: gain_ramp or critical_gain) */
TEST_EXP_RUNNER(run_gain, exp_gain, exp_gain_result)

/* The exact sampled-data critical gain, computed here from the run's parameters. */
static double exact_critical(const mmc_params* p) {
  ana_tf g;
  double k = NAN;
  mmc_params q = *p; /* (38) with the free-flight servo: stiffness and damping on m (1 - 2 mu) */
  double c = 1.0 / sqrt(1.0 - 2.0 * p->m / p->M);
  q.omega_mm *= c;
  q.zeta_mm *= c;
  if (ana_g_mm(&q, 0, &g) == 0) ana_cascade_exact_critical_gain(&g, p->T_s, p->Kp_in, &k);
  return k;
}

int main(void) {
  static exp_gain_result r;
  mmc_err err;

  /* (b) bisection, at Table 1 and at z_m = -0.1 */
  if (test_source_scenario("scenarios/critical_gain.yaml", &sc) != 0) return 1;
  const exp_gain_cfg* gc = sim_scenario_block(&sc, &exp_critical_gain_block, NULL);
  CHECK(!strcmp(sc.kind_name, "critical_gain") && exp_kind_of(&sc) == &exp_kind_critical_gain && gc &&
        gc->rel_tol == 0.01);
  const char* sets[2] = {NULL, "z_m=-0.1"};
  for (int k = 0; k < 2; k++) {
    int rc = run_gain(&sc, k ? &sets[k] : NULL, k, NULL, &r, &err);
    CHECK(rc == 0);
    if (rc != 0) {
      fprintf(stderr, "%s\n", err.msg);
      continue;
    }
    exp_gain_print(stdout, &r);
    double kx = exact_critical(&r.p);
    CHECK_REL(r.analytical_exact, kx, 1e-9); /* the runner asked the analysis the same question */
    /* 1 %: the bisection stops at a 1 % bracket (midpoint within 0.5 % of the simulation's own
     * boundary), and what the free-flight plant still leaves out (the servo's first-order
     * integration error at the 1 ms step, the rotation of the rails) is below 0.5 % (the exact cascade
     * on the MuJoCo linearisation is 0.06 % from it).  Measured: +0.55 % (Table 1), +0.57 % (z_m = -0.1);
     * against (38) as printed +1.0 %, +0.9 %. */
    CHECK_REL(r.critical_gain, kx, 0.01);
    CHECK((r.bracket_hi - r.bracket_lo) / r.bracket_lo < 0.01);
    /* the bracket's ends were classified as such by the simulation */
    int lo_ok = 0, hi_ok = 0;
    for (int i = 0; i < r.n_trials; i++) {
      if (r.trial[i].Kp_out == r.bracket_lo && r.trial[i].stable) lo_ok = 1;
      if (r.trial[i].Kp_out == r.bracket_hi && !r.trial[i].stable) hi_ok = 1;
    }
    CHECK(lo_ok && hi_ok);
    /* third column: the simulation is closer to its own linearisation than to
     * (38): 1 % = the bracket's width (the midpoint may sit anywhere in it; the
     * linearised value lies 0.2-0.4 % below the bracket's stable end, which is
     * what finite windows of 10 s and the step's own transient leave).
     * Measured: 0.49 %, 0.62 %, against 1.0 %, 0.9 % for (38). */
    CHECK_REL(r.critical_gain, r.linearised_exact, 0.01);
    /* the free-flight servo is what separates (38) as printed from the simulated vehicle: the
     * linearisation agrees with the free-flight plant far better than with (38) as printed */
    CHECK(fabs(r.linearised_exact - kx) < 0.25 * fabs(r.linearised_exact - r.analytical_printed));
  }

  /* (a) the paper's ramp (Fig. 17, 18), Table 1 */
  if (test_source_scenario("scenarios/gain_ramp.yaml", &sc) != 0) return 1;
  const exp_gain_cfg* gr = sim_scenario_block(&sc, &exp_gain_ramp_block, NULL);
  CHECK(!strcmp(sc.kind_name, "gain_ramp") && exp_kind_of(&sc) == &exp_kind_gain_ramp && gr && gr->k_start == 1.4 &&
        gr->k_step == 1.0);
  int rc = run_gain(&sc, NULL, 0, NULL, &r, &err);
  CHECK(rc == 0);
  if (rc != 0) {
    fprintf(stderr, "%s\n", err.msg);
  } else {
    exp_gain_print(stdout, &r);
    double kx = exact_critical(&r.p);
    /* the issue: onset below the exact critical gain and within 20 % of it (a ramp
     * sees a slowly decaying oscillation as sustained; its levels are 1 apart) */
    CHECK(r.onset_gain < kx);
    CHECK(r.onset_gain > 0.8 * kx);
    /* the same criterion on the exact linear cascade picks the same level: both
     * decay ratios lie far from the 0.5 threshold (sim 0.36 at 7.4, 0.76 at 8.4) */
    CHECK_NEAR(r.onset_gain, r.predicted_onset_gain, 1e-9);
    /* Fig. 18: the masses reach their stops after the onset, never before it */
    CHECK(r.onset_mass_at_stop);
    for (int i = 0; i < r.n_levels; i++)
      if (r.level[i].Kp_out < r.onset_gain) CHECK(!r.level[i].mass_at_stop);
    /* well below the critical gain the loop is well damped: nominal 1.4 level */
    CHECK(r.level[0].decay < 0.05);
  }
  return TEST_SUMMARY();
}
