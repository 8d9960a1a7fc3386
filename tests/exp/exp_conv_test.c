/* Kind convergence (exp/exp_conv.c) on tests/data/convergence_quick.yaml: the MMC crossover at 1, 2, 5
 * and 10 ms under MuJoCo's Euler and RK4, the reference RK4 at 1 ms.  The observed orders must be the
 * integrators' own: 1 for the semi-implicit Euler step, 4 for RK4 (the simulation converges, and at
 * the rate its integrator promises), and RK4 at timestep_s = T_s must stay on the reference (the
 * cheapest accurate step). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exp_conv.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

TEST_EXP_RUNNER(run_conv, exp_conv, exp_conv_result)

int main(void) {
  static exp_conv_result r;
  mmc_err err;
  if (test_source_scenario("tests/data/convergence_quick.yaml", &sc) != 0) return 1;
  CHECK(!strcmp(sc.kind_name, "convergence") && exp_kind_of(&sc) == exp_kind_find("convergence"));
  int rc = run_conv(&sc, NULL, 0, NULL, &r, &err);
  CHECK(rc == 0);
  if (rc != 0) {
    fprintf(stderr, "%s\n", err.msg);
    return TEST_SUMMARY();
  }
  exp_conv_print(stdout, &r);
  CHECK(r.n_runs == 8 && r.n_integrators == 2);
  CHECK(r.run[r.ref_run].integrator == SIM_INTEGRATOR_RK4 && r.run[r.ref_run].timestep_s == 0.001);
  /* not measured: the critical gain (quantities: [crossover]) */
  for (int i = 0; i < r.n_runs; i++) CHECK(isnan(r.run[i].critical_gain) && isfinite(r.run[i].crossover_rad_s));
  for (int a = 0; a < 2; a++) {
    int rk4 = r.integrators[a] == SIM_INTEGRATOR_RK4;
    CHECK(r.expected_order[a] == (rk4 ? 4.0 : 1.0));
    /* Euler: 1 +- 0.15, the leading error term is first order in the step; the second-order terms
     * are of relative size omega_mm dt ~ 0.17 at 10 ms, which bends a slope over 1-10 ms by about that
     * much (measured 0.975).  RK4: 4 +- 0.5, its errors from 2 to 10 ms are 7e-10 to 5e-7 of the
     * crossover, above the floor 1e-10 but within a decade of it at 2 ms (measured 4.069). */
    CHECK_NEAR(r.order_crossover[a], r.expected_order[a], rk4 ? 0.5 : 0.15);
    CHECK(isnan(r.order_critical[a]));
  }
  for (int i = 0; i < r.n_runs; i++) {
    const exp_conv_run* u = &r.run[i];
    if (u->integrator == SIM_INTEGRATOR_RK4) {
      /* RK4 at every step up to T_s within 1e-5 of its 1 ms value: the step is free for the accuracy */
      CHECK(fabs(u->err_crossover) < 1e-5);
    } else {
      /* Euler's error: below the reference, growing with the step (measured -0.040 % at 1 ms, -0.38 %
       * at 10 ms); 1 %: twice the largest */
      CHECK(u->err_crossover < 0.0 && fabs(u->err_crossover) < 0.01);
    }
    /* every run within 0.5 % of the free-flight plant (the physics the plant leaves out is 0.06 %;
     * measured: Euler -0.10 to -0.44 %, RK4 -0.064 %) */
    CHECK_REL(u->crossover_rad_s, r.ana_crossover_rad_s, 0.005);
  }
  return TEST_SUMMARY();
}
