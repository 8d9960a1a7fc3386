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

  /* (b) bisection to 0.2 % (RK4 at the 1 ms step), at Table 1, z_m = -0.1, I_yy = 4 (I_zz = 10: a real
   * body) and masses twice as heavy */
  if (test_source_scenario("scenarios/critical_gain.yaml", &sc) != 0) return 1;
  exp_gain_cfg* gc = test_block(&sc, &exp_critical_gain_block);
  CHECK(!strcmp(sc.kind_name, "critical_gain") && exp_kind_of(&sc) == &exp_kind_critical_gain && gc &&
        gc->rel_tol == 0.002 && sc.timestep_s == 0.001 && sc.integrator == SIM_INTEGRATOR_RK4);
  if (!gc) return TEST_SUMMARY();
  const char* sets[4][2] = {{NULL}, {"z_m=-0.1"}, {"I_yy=4", "I_zz=10"}, {"m=2"}};
  const int n_sets[4] = {0, 1, 2, 1};
  for (int k = 0; k < 4; k++) {
    /* the scenario's bracket [4, 16] at Table 1; [7.5, 9.5] for the others (their exact values are
     * 7.95 to 8.94): two trials fewer each */
    if (k == 1) gc->k_lo = 7.5, gc->k_hi = 9.5;
    int rc = run_gain(&sc, (const char* const*)sets[k], n_sets[k], NULL, &r, &err);
    CHECK(rc == 0);
    if (rc != 0) {
      fprintf(stderr, "%s\n", err.msg);
      continue;
    }
    exp_gain_print(stdout, &r);
    double kx = exact_critical(&r.p);
    CHECK_REL(r.analytical_exact, kx, 1e-9); /* the runner asked the analysis the same question */
    printf("%s: simulated %.5g, free-flight plant %.5g (%+.3f %%), (38) as printed %.5g (%+.3f %%)\n",
           k ? sets[k][0] : "nominal", r.critical_gain, kx, 100.0 * (r.critical_gain / kx - 1.0),
           r.analytical_printed, 100.0 * (r.critical_gain / r.analytical_printed - 1.0));
    /* 0.3 %: the bisection stops at a 0.2 % bracket (midpoint within 0.1 % of the simulation's own
     * boundary), and what the free-flight plant leaves out (the rails' rotation with the body, the
     * masses' CoG motion: the exact cascade on the MuJoCo linearisation is 0.06 % from it at Table 1)
     * with the finite windows' classification is below 0.2 %.  RK4's integration error is below
     * 1e-5 here (the same bracket at 1 and 10 ms).  Measured (these brackets): +0.077 % (Table 1),
     * -0.125 % (z_m = -0.1), +0.099 % (I_yy = 4), +0.196 % (m = 2); MuJoCo's Euler step at 1 ms (bracket
     * [4, 16]): +0.61, +0.38, +0.60, +0.71 % (first order in the step); against (38) as printed +0.55,
     * +0.24, +1.00, +2.55 %. */
    CHECK_REL(r.critical_gain, kx, 0.003);
    CHECK((r.bracket_hi - r.bracket_lo) / r.bracket_lo < 0.002);
    /* the bracket's ends were classified as such by the simulation */
    int lo_ok = 0, hi_ok = 0;
    for (int i = 0; i < r.n_trials; i++) {
      if (r.trial[i].Kp_out == r.bracket_lo && r.trial[i].stable) lo_ok = 1;
      if (r.trial[i].Kp_out == r.bracket_hi && !r.trial[i].stable) hi_ok = 1;
    }
    CHECK(lo_ok && hi_ok);
    /* third column: the exact cascade on the MuJoCo linearisation, the same physics as the
     * simulation: 0.3 % as above (measured +0.02 %, ...; see the printout) */
    CHECK_REL(r.critical_gain, r.linearised_exact, 0.003);
    /* the free-flight servo is what separates (38) as printed from the simulated vehicle: the
     * linearisation agrees with the free-flight plant far better than with (38) as printed */
    CHECK(fabs(r.linearised_exact - kx) < 0.25 * fabs(r.linearised_exact - r.analytical_printed));
  }

  /* (c) a gain far above the critical one can swing at a bounded amplitude: the rotor cascade with the
   * engine lag T_r = 0.05 s on RK4 at 10 ms (scenarios/sweep_base_critical_gain_rotor.yaml) at Kp_out
   * 30 grows out of the linear regime within the first third and swings about +-75 deg, its envelope
   * ratio just below 1.  It is unstable (beyond EXP_GAIN_LINEAR_P2P times the 0.2 deg step), so the
   * bracket [1, 30] holds the critical gain, the analysis' 18.015 */
  if (test_source_scenario("scenarios/sweep_base_critical_gain_rotor.yaml", &sc) != 0) return 1;
  exp_gain_cfg* gk = test_block(&sc, &exp_critical_gain_block);
  CHECK(gk && sc.integrator == SIM_INTEGRATOR_RK4 && sc.timestep_s == 0.01);
  if (!gk) return TEST_SUMMARY();
  gk->k_hi = 30.0;
  const char* lag[1] = {"T_r=0.05"};
  int rc = run_gain(&sc, lag, 1, NULL, &r, &err);
  CHECK(rc == 0);
  if (rc != 0) {
    fprintf(stderr, "%s\n", err.msg);
  } else {
    exp_gain_print(stdout, &r);
    CHECK(r.n_trials >= 2 && r.trial[1].Kp_out == 30.0 && !r.trial[1].stable && r.trial[1].beyond_linear);
    CHECK(r.trial[1].p2p_end_deg > EXP_GAIN_LINEAR_P2P * gk->ref_deg);
    /* 1 %: the bisection to 1 % (its midpoint within 0.5 %) and RK4 at 10 ms (the report's sweep on
     * this base: +0.01 % at T_r = 0.05 s, -0.27 % at 0.5 s) */
    CHECK_REL(r.critical_gain, r.analytical_exact, 0.01);
    printf("rotors, T_r 0.05 s, bracket [1, 30]: simulated %.5g, analysis %.5g (%+.3f %%)\n", r.critical_gain,
           r.analytical_exact, 100.0 * r.rel_diff);
  }

  /* (a) the paper's ramp (Fig. 17, 18), Table 1 */
  if (test_source_scenario("scenarios/gain_ramp.yaml", &sc) != 0) return 1;
  const exp_gain_cfg* gr = sim_scenario_block(&sc, &exp_gain_ramp_block, NULL);
  CHECK(!strcmp(sc.kind_name, "gain_ramp") && exp_kind_of(&sc) == &exp_kind_gain_ramp && gr && gr->k_start == 1.4 &&
        gr->k_step == 1.0);
  rc = run_gain(&sc, NULL, 0, NULL, &r, &err);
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
