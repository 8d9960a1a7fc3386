/* The adaptive controller (controller: adaptive, controllers/ctl_adapt.h) in closed loop on
 * scenarios/adaptive_pickup.yaml (Kp_in 2.3 designed on the nominal plant; 10 kg picked up 0.6 m
 * below the CoG at 5 s), and its compare: run with the fixed gains (mmc):
 *  - the carrying phase's analysis (exp/exp_plant.h): the fixed Kp_in is beyond the rate loop's
 *    critical gain on both axes;
 *  - the simulation agrees: the fixed gains end in a sustained oscillation (the body rates' RMS in
 *    the last tenth many times the adaptive run's), their steps never settle;
 *  - the adaptive run: its RLS estimates near the carrying plant, the scheduled Kp_in's gain margin on
 *    that plant within 20 % of the design margin (the bound), its steps settled. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "exp.h"
#include "exp_flight.h"
#include "exp_plant.h"
#include "sim.h"
#include "test_exp.h"
#include "test_util.h"

extern const exp_kind exp_kind_flight; /* exp/exp_flight.c */

TEST_EXP_RUNNER(run_flight, exp_kind_flight.run, exp_flight_result)

int main(void) {
  static sim_scenario sc;
  if (test_source_scenario("scenarios/adaptive_pickup.yaml", &sc) != 0) return 1;
  static exp_flight_result r;
  mmc_err e;
  memset(&r, 0, sizeof r);
  if (run_flight(&sc, NULL, 0, NULL, &r, &e) != 0) {
    fprintf(stderr, "%s\n", e.msg);
    CHECK(0);
    return TEST_SUMMARY();
  }
  CHECK(r.adapt.have && r.compared && !strcmp(r.other_sc->controller->name, "mmc"));
  CHECK(r.sum.n_phases == 2 && !r.sum.diverged);
  exp_plant_lin car;
  CHECK(exp_plant_analyse(&r.sum.params, &r.sum.phase[1].plant, &car) == 0);
  for (int ax = 0; ax < 2; ax++) {
    double gd = NAN, ge = NAN, Ip = NAN, zp = NAN;
    CHECK(exp_flight_adapt_margins(&r.sum, &r.adapt, ax, &gd, &ge, &Ip, &zp) == 0);
    const sim_hold_metrics *ha = &r.sum.hold, *hf = &r.other->hold;
    printf("%s: fixed Kp_in %.3f against the carrying plant's critical %.4f; adaptive Kp_in %.4f, GM design %.4f, "
           "end %.4f; I %.4f (plant %.4f), z %.5f (plant %.5f); rate rms adaptive %.4f, fixed %.4f deg/s\n",
           ax ? "pitch" : "roll", r.sum.params.Kp_in, car.axis[ax].kp_in_crit, r.adapt.Kp_in[ax], gd, ge,
           r.adapt.I_kgm2[ax], Ip, r.adapt.z_m[ax], zp, ha->final_rate_rms_deg_s[ax], hf->final_rate_rms_deg_s[ax]);
    /* the analysis: the fixed gain is beyond the carrying plant's critical gain */
    CHECK(r.sum.params.Kp_in > car.axis[ax].kp_in_crit);
    /* the bound: the designed margin kept within 20 % */
    CHECK(fabs(ge / gd - 1.0) < 0.20);
    /* the estimates: I within 5 %, z within 20 %: the gyro noise (0.005 rad/s) is in the regression's
     * output and, through the loop, in its regressors (a closed-loop bias), against 3 deg steps; z
     * rests on the second derivative of the masses' motion, the weaker regressor */
    CHECK_REL(r.adapt.I_kgm2[ax], Ip, 0.05);
    CHECK_REL(r.adapt.z_m[ax], zp, 0.20);
    /* the simulation: the fixed gains oscillate on (a limit cycle bounded by the servo), the adaptive
     * run settles to its noise: a factor 10 between the two is far from both */
    CHECK(hf->final_rate_rms_deg_s[ax] > 10.0 * ha->final_rate_rms_deg_s[ax]);
  }
  /* the steps after the pickup: settled within 2 % and an overshoot below 20 % with the scheduled gains;
   * with the fixed ones the steps after the first never settle */
  int n_settled = 0, n_fixed_settled = 0;
  for (int i = 0; i < r.sum.n_steps; i++) {
    const sim_step_metrics* m = &r.sum.steps[i];
    n_settled += isfinite(m->resp.settling_time_s) && m->resp.overshoot_pct < 20.0;
  }
  for (int i = 0; i < r.other->n_steps; i++) n_fixed_settled += isfinite(r.other->steps[i].resp.settling_time_s);
  CHECK(r.sum.n_steps == 4 && n_settled == 4);
  CHECK(n_fixed_settled < 2);
  exp_kind_flight.free(&r);
  return TEST_SUMMARY();
}
