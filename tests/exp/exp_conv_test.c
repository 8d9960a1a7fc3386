/* Kind convergence (exp/exp_conv.c) on tests/data/convergence_quick.yaml: the MMC crossover at 1, 2, 5
 * and 10 ms under MuJoCo's Euler and RK4, the reference RK4 at 1 ms.  The observed orders must be the
 * integrators' own: 1 for the semi-implicit Euler step, 4 for RK4 (the simulation converges, and at
 * the rate its integrator promises), and RK4 at timestep_s = T_s must stay on the reference (the
 * cheapest accurate step).  The same result, number for number, with its parts run in two threads and
 * with each part run on its own, passed through its JSON and merged (what `mmcsim run --part` and the
 * report's queue do). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp_conv.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

TEST_EXP_RUNNER(run_conv, exp_conv, exp_conv_result)

/* Every number of a and b the same (NAN where NAN), but the wall times. */
static int same_result(const exp_conv_result* a, const exp_conv_result* b) {
  int same = a->n_runs == b->n_runs && a->ref_run == b->ref_run;
#define SAME(x, y) (((x) == (y)) || (isnan(x) && isnan(y)))
  for (int i = 0; same && i < a->n_runs; i++) {
    const exp_conv_run *u = &a->run[i], *v = &b->run[i];
    same = u->integrator == v->integrator && SAME(u->timestep_s, v->timestep_s) &&
           SAME(u->crossover_rad_s, v->crossover_rad_s) && SAME(u->critical_gain, v->critical_gain) &&
           SAME(u->critical_mid, v->critical_mid) && SAME(u->err_crossover, v->err_crossover) &&
           SAME(u->err_critical, v->err_critical);
  }
  for (int k = 0; same && k < a->n_integrators; k++)
    same = SAME(a->order_crossover[k], b->order_crossover[k]) && SAME(a->order_critical[k], b->order_critical[k]);
  same = same && SAME(a->ana_crossover_rad_s, b->ana_crossover_rad_s) && SAME(a->ana_critical_gain, b->ana_critical_gain);
#undef SAME
  return same;
}

/* The parts of sc in two threads (jobs 2), and each on its own through its JSON text, merged. */
static void check_parts(const sim_scenario* s, const exp_conv_result* serial) {
  static exp_conv_result r2, r3;
  const exp_kind* k = exp_kind_of(s);
  test_ctx t;
  CHECK(k->parts != NULL);
  if (!k->parts || test_ctx_open(&t, s, NULL, 0, NULL) != 0) return;
  t.c.jobs = 2;
  int rc = exp_conv(&t.c, &r2, &t.e);
  CHECK(rc == 0 && same_result(serial, &r2));
  t.c.jobs = 1;
  int n = k->parts->count(&t.c, &t.e);
  CHECK(n == serial->n_runs); /* one quantity: a part per run */
  static exp_part parts[EXP_PARTS_MAX];
  for (int i = 0; i < n && n <= EXP_PARTS_MAX; i++) {
    exp_part pt;
    int np = 0;
    CHECK(exp_part_run(k->parts, &t.c, i, &np, &pt, &t.e) == 0 && np == n);
    cJSON* o = exp_part_json("convergence", i, n, &pt);
    char* text = o ? cJSON_PrintUnformatted(o) : NULL;
    cJSON* back = text ? cJSON_Parse(text) : NULL;
    CHECK(back && exp_part_from_json(back, "convergence", i, n, &parts[i], "part", &t.e) == 0);
    /* read back exactly */
    CHECK(back && memcmp(parts[i].v, pt.v, sizeof pt.v) == 0);
    /* another part's document is refused, naming what it is */
    CHECK(back && exp_part_from_json(back, "convergence", i + 1, n, &pt, "part", &t.e) == -1 &&
          t.e.code == MMC_ERR_INPUT && strstr(t.e.msg, "expected part"));
    cJSON_Delete(o);
    cJSON_Delete(back);
    free(text);
  }
  int np = 0;
  exp_part pt;
  CHECK(exp_part_run(k->parts, &t.c, n, &np, &pt, &t.e) == -1 && t.e.code == MMC_ERR_INPUT);
  CHECK(k->parts->merge(&t.c, parts, n, &r3, &t.e) == 0 && same_result(serial, &r3));
  test_ctx_close(&t);
}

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
  check_parts(&sc, &r);
  return TEST_SUMMARY();
}
