/* Acceptance tests on the full pipeline (model, plugin, controllers,
 * runner): scenarios/flight_steps.yaml and scenarios/hover.yaml, and --set
 * reaching the compiled model.  Bounds are the issue's, except where a comment
 * derives one from the linearised model (MODEL.md (38) with the section 5 cascade). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ana_report.h"
#include "exp_flight.h"
#include "exp_plant.h"
#include "mmc_units.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;
static sim_summary sum;

/* Wrong-way undershoot (% of the step) of the linear model: plant (38),
 *   Iv w' = 2 m g x - 2 m (1 - 4 mu) z_m x'',  x = PT2S(omega_mm, zeta_mm) of u,
 * angle theta' = w, the cascade u = Kp_in (Kp_out (ref - theta) - w) held over
 * T_s (ZOH), saturated at +-dl; integrated with explicit Euler at 1e-5 s (the
 * fastest mode, omega_mm = 17 rad/s, is resolved by 6000 steps per period).
 * It is an independent prediction from MODEL.md, not from MuJoCo. */
static double linear_undershoot_pct(double Iv, const mmc_params* p) {
  const double dt = 1e-5, ref = 0.1; /* rad; linear, so the size does not matter */
  double mu = p->m / p->M, wn = p->omega_mm, z = p->zeta_mm;
  double x = 0, v = 0, th = 0, w = 0, u = 0, smin = 0;
  int per = (int)floor(p->T_s / dt + 0.5);
  for (int i = 0; i <= (int)(3.0 / dt); i++) { /* the wrong-way start is over within 0.3 s */
    if (i % per == 0) {
      u = p->Kp_in * (p->Kp_out * (ref - th) - w);
      u = u > p->dl ? p->dl : u < -p->dl ? -p->dl : u;
      if (th / ref < smin) smin = th / ref;
    }
    double a = wn * wn * (u - x) - 2.0 * z * wn * v;
    double wd = (2.0 * p->m * p->g * x - 2.0 * p->m * (1.0 - 4.0 * mu) * p->z_m * a) / Iv;
    x += v * dt;
    v += a * dt;
    th += w * dt;
    w += wd * dt;
  }
  return -100.0 * smin;
}

static int fly(const char* const* sets, int n) {
  mmc_err err;
  if (exp_fly(&sc, sets, n, NULL, &sum, &err) != 0) {
    fprintf(stderr, "%s\n", err.msg);
    return -1;
  }
  if (sum.diverged) fprintf(stderr, "%s\n", sum.status);
  return sum.diverged ? -1 : 0;
}

static void test_flight_steps(void) {
  if (test_source_scenario("scenarios/flight_steps.yaml", &sc)) {
    CHECK(0);
    return;
  }
  CHECK(fly(NULL, 0) == 0);
  CHECK(sum.params.Kp_in == 0.7 && sum.params.Kp_out == 1.4); /* the gains */
  CHECK(sum.params.z_m == 0.05);                              /* Table 1: masses above the CoG */
  CHECK(sum.n_steps >= 8);                                    /* roll and pitch, +-5 and +-10 */
  double lin[2] = {linear_undershoot_pct(sum.params.I_xx, &sum.params),
                   linear_undershoot_pct(sum.params.I_yy, &sum.params)};
  printf("linear model wrong-way start: roll %.3f %%, pitch %.3f %% of the step\n", lin[0], lin[1]);
  CHECK(lin[0] > 0.1 && lin[1] > 0.1); /* z_m > 0: a right-half-plane zero (38) */
  /* the analysis' exact sampled cascade of (38) for each axis (roll: I_xx), the same parameters */
  static ana_results ana[2];
  char aerr[256];
  for (int a = 0; a < 2; a++) {
    mmc_params q = sum.params;
    if (a == SIM_AXIS_ROLL) q.I_yy = q.I_xx;
    CHECK(ana_results_compute(&q, 0, &ana[a], aerr, sizeof aerr) == 0);
  }
  int n_roll = 0, n_pitch = 0;
  for (int i = 0; i < sum.n_steps; i++) {
    const sim_step_metrics* m = &sum.steps[i];
    if (m->axis != SIM_AXIS_ROLL && m->axis != SIM_AXIS_PITCH) continue;
    n_roll += m->axis == SIM_AXIS_ROLL;
    n_pitch += m->axis == SIM_AXIS_PITCH;
    printf("step %d %s %g -> %g: rise %.3f s, wrong-way %.3f %% (linear %.3f %%), cross %.4f deg, alt %.4f m\n", i,
           sim_axis_name(m->axis), m->ref_from, m->ref_to, m->resp.rise_time_s, m->resp.undershoot_pct,
           lin[m->axis], m->cross_dev_deg, m->altitude_dev_m);
    /* required: rise times in [0.6, 1.5] s */
    CHECK(m->resp.rise_time_s >= 0.6 && m->resp.rise_time_s <= 1.5);
    /* required: the other axis within 0.5 deg during a step */
    CHECK(m->cross_axis >= 0 && m->cross_dev_deg <= 0.5);
    /* required: altitude within 5 cm */
    CHECK(m->altitude_dev_m <= 0.05);
    /* required: no mass at its stop */
    CHECK(!m->mass_at_stop);
    /* the wrong-way start is the linear model's, within +-10 %: what (38) neglects, each a few
     * per cent: in free flight the servo acts on the reduced mass (omega_mm and zeta_mm +3.1 %, the
     * linearisation's 17.53 / 0.877), the tilt of up to 10 deg (1 - cos 10 deg = 1.5 %), the inertia
     * the displaced masses add (2 m x^2 / Iv < 0.7 %); twice their sum (measured: within 3 %) */
    CHECK_REL(m->resp.undershoot_pct, lin[m->axis], 0.10);
    /* rise time and overshoot against the exact sampled cascade of (38) (analysis/): the same three
     * effects act on a loop whose crossover (3.1 rad/s) is 5.5 times below the servo's frequency, so
     * the rise time within 3 % and the overshoot within 1.5 points of the step (the reduced-mass
     * servo's phase at the crossover, about 0.3 deg less lag, is worth ~0.5 point; measured: rise
     * within 1.5 %, overshoot within 0.8 point) */
    const ana_step_info* as = &ana[m->axis].cascade_step_exact;
    printf("  analysis: rise %.4f s, overshoot %.3f %%\n", as->rise_s, as->overshoot_pct);
    CHECK_REL(m->resp.rise_time_s, as->rise_s, 0.03);
    CHECK_NEAR(m->resp.overshoot_pct, as->overshoot_pct, 1.5);
  }
  CHECK(n_roll >= 4 && n_pitch >= 4);
  CHECK(sum.hold.altitude_err_max_m <= 0.05); /* required: altitude within 5 cm, whole run */
  /* the held attitude (the steps' transients left out): every step here settles, so what is left is
   * the rows inside each step's 2 % band after it settles and the other axis's coupling (cross_dev,
   * 0.007 deg); the largest step is 10 deg, its band 0.2 deg.  The tracking error includes each
   * step's first row, where the error is the whole amplitude A = ref - y0. */
  double band[2] = {0.0, 0.0}, amp[2] = {0.0, 0.0};
  for (int i = 0; i < sum.n_steps; i++) {
    const sim_step_metrics* m = &sum.steps[i];
    if (m->axis > SIM_AXIS_PITCH) continue;
    band[m->axis] = fmax(band[m->axis], 0.02 * fabs(m->resp.amplitude));
    amp[m->axis] = fmax(amp[m->axis], fabs(m->resp.amplitude));
  }
  printf("held roll %.4f pitch %.4f deg (bands %.4f %.4f), tracking roll %.4f pitch %.4f deg, unsettled %d\n",
         sum.hold.roll_dev_deg, sum.hold.pitch_dev_deg, band[0], band[1], sum.hold.roll_err_max_deg,
         sum.hold.pitch_err_max_deg, sum.hold.unsettled_steps);
  CHECK(sum.hold.unsettled_steps == 0);
  CHECK(sum.hold.roll_dev_deg <= band[0] && sum.hold.pitch_dev_deg <= band[1]);
  CHECK(sum.hold.roll_err_max_deg >= amp[0] && sum.hold.pitch_err_max_deg >= amp[1]);

  /* z_m = 0: no zeros in (38), so no wrong-way start; "none" is read as below
   * 5 % of the z_m = 0.05 prediction (what remains is the previous step's
   * unsettled residue, 2 % band, not a start in the wrong direction) */
  const char* sets[] = {"z_m=0"};
  CHECK(fly(sets, 1) == 0);
  CHECK(sum.params.z_m == 0.0);
  for (int i = 0; i < sum.n_steps; i++) {
    const sim_step_metrics* m = &sum.steps[i];
    if (m->axis != SIM_AXIS_ROLL && m->axis != SIM_AXIS_PITCH) continue;
    CHECK(m->resp.undershoot_pct <= 0.05 * lin[m->axis]);
    CHECK(m->resp.rise_time_s >= 0.6 && m->resp.rise_time_s <= 1.5); /* the required bound, also at z_m = 0 */
  }
}

static void test_hover(void) {
  if (test_source_scenario("scenarios/hover.yaml", &sc)) {
    CHECK(0);
    return;
  }
  CHECK(sc.duration_s >= 60.0); /* required: a 60 s hover */
  CHECK(fly(NULL, 0) == 0);
  printf("hover: altitude %.3g m, roll %.3g deg, pitch %.3g deg, horizontal %.3g m\n", sum.hold.altitude_dev_m,
         sum.hold.roll_dev_deg, sum.hold.pitch_dev_deg, sum.hold.horiz_drift_m);
  CHECK(sum.t_end_s >= 60.0 - 1e-9);
  CHECK(sum.hold.altitude_dev_m < 0.01); /* required: drift < 1 cm */
  CHECK(sum.hold.roll_dev_deg < 0.1);    /* required: < 0.1 degree */
  CHECK(sum.hold.pitch_dev_deg < 0.1);
}

/* --set I_yy=4 must make the overall I_yy of the compiled, edited model 4 (with I_zz = 10, so that the
 * body is a real one: I_zz <= I_xx + I_yy = 10.8). */
static void test_set_inertia(void) {
  if (test_source_scenario("scenarios/hover.yaml", &sc)) {
    CHECK(0);
    return;
  }
  sim sim;
  test_ctx t;
  double mass, Iv[9];
  int rc = test_sim_open(&sim, &sc, NULL, 0, &t);
  if (rc) fprintf(stderr, "%s\n", t.e.msg);
  CHECK(rc == 0);
  if (rc) return;
  sim_vehicle_inertia(sim.m, sim.d, &sim.v, &mass, Iv);
  /* the model's own values (Table 1), 0.5 % as required for the model */
  CHECK_REL(Iv[4], 6.5, 5e-3);
  CHECK_REL(Iv[0], 6.8, 5e-3);
  CHECK_REL(mass, 34.0, 5e-3);
  sim_close(&sim);
  test_ctx_close(&t);

  const char* sets[] = {"I_yy=4", "I_zz=10", "z_m=-0.1"};
  rc = test_sim_open(&sim, &sc, sets, 3, &t);
  if (rc) fprintf(stderr, "%s\n", t.e.msg);
  CHECK(rc == 0);
  if (rc) return;
  CHECK(sim.p.I_yy == 4.0 && sim.p.z_m == -0.1);
  sim_vehicle_inertia(sim.m, sim.d, &sim.v, &mass, Iv);
  printf("--set I_yy=4 z_m=-0.1: overall I_xx %.6f I_yy %.6f I_zz %.6f, mass %.6f\n", Iv[0], Iv[4], Iv[8], mass);
  CHECK_REL(Iv[4], 4.0, 5e-3); /* required: really 4 (0.5 %, the model's tolerance) */
  CHECK_REL(Iv[8], 10.0, 5e-3);
  CHECK_REL(Iv[0], 6.8, 5e-3); /* the others untouched */
  CHECK_REL(mass, 34.0, 5e-3);
  /* the masses really sit at z_m = -0.1 relative to the rigid body's origin */
  for (int k = 0; k < 4; k++) {
    int b = sim.v.body_mass[k];
    double rel[3], loc_z = 0.0;
    for (int j = 0; j < 3; j++) rel[j] = sim.d->xipos[3 * b + j] - sim.d->xpos[3 * sim.v.body + j];
    for (int j = 0; j < 3; j++) loc_z += sim.d->xmat[9 * sim.v.body + 3 * j + 2] * rel[j];
    CHECK_NEAR(loc_z, -0.1, 1e-9); /* exact geometry, rounding only */
  }
  sim_close(&sim);
  test_ctx_close(&t);
}

/* A bounded limit cycle is no stable result.  scenarios/sweep_base_pitch_small.yaml (a 0.5 deg pitch
 * step, 20 s) at Kp_in 1.2, Kp_out 9: the exact sampled cascade is unstable there (its critical Kp_out
 * at Kp_in 1.2 is below 9: analysis.stable false, checked here), the oscillation grows until the
 * masses hit their stops and then chatters between them, bounded: the summary flags it and the
 * sweep's response.stable is false.  At the paper's gains (0.7, 1.4) no mass reaches a stop. */
static void test_limit_cycle(void) {
  if (test_source_scenario("scenarios/sweep_base_pitch_small.yaml", &sc)) {
    CHECK(0);
    return;
  }
  static exp_flight_result r;
  const exp_kind* k = exp_kind_find("flight");
  const char* sets[2][2] = {{"Kp_in=1.2", "Kp_out=9"}, {"Kp_in=0.7", "Kp_out=1.4"}};
  for (int i = 0; i < 2; i++) {
    test_ctx t;
    memset(&r, 0, sizeof r);
    int rc = test_ctx_open(&t, &sc, sets[i], 2, NULL);
    if (rc == 0) rc = k->run(&t.c, &r, &t.e);
    CHECK(rc == 0);
    if (rc) {
      fprintf(stderr, "%s\n", t.e.msg);
      test_ctx_close(&t);
      continue;
    }
    cJSON* doc = k->sweep_doc(&r, 1);
    const cJSON* resp = cJSON_GetObjectItemCaseSensitive(doc, "response");
    const cJSON* ana = cJSON_GetObjectItemCaseSensitive(doc, "analysis");
    int lc = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(resp, "limit_cycle"));
    int stable = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(resp, "stable"));
    int lin_stable = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(ana, "stable"));
    printf("Kp_in %s Kp_out %s: rail swings %d in the last quarter, limit cycle %d, stable %d (linear %d), %s\n",
           sets[i][0] + 6, sets[i][1] + 7, r.sum.hold.rail_swings, lc, stable, lin_stable, r.sum.status);
    CHECK(!r.sum.diverged);
    if (i == 0) {
      CHECK(!lin_stable);
      CHECK(r.sum.hold.limit_cycle && lc && r.sum.hold.rail_swings >= SIM_LIMIT_CYCLE_SWINGS && !stable);
    } else {
      CHECK(lin_stable && !lc && r.sum.hold.rail_swings == 0 && stable);
    }
    cJSON_Delete(doc);
    k->free(&r);
    test_ctx_close(&t);
  }
}

/* A limit cycle short of the stops.  scenarios/flight_steps.yaml at Kp_in = 5, above the rate loop's
 * critical gain (A7's exact ZOH loop on the free-flight plant, ~4.0 for pitch at Table 1, taken from
 * the analysis here): the loop grows until the servo's speed-torque bound limits it, and the masses
 * keep swinging about +-0.2 m, short of their stops at +-0.25 m; the run ends with a status that says
 * so.  At Kp_in = 3.5 (13 % below the critical gain) and at the paper's 0.7 the swings die out. */
static void test_oscillation(void) {
  if (test_source_scenario("scenarios/flight_steps.yaml", &sc)) {
    CHECK(0);
    return;
  }
  const char* sets[3][1] = {{"Kp_in=5"}, {"Kp_in=3.5"}, {"Kp_in=0.7"}};
  for (int i = 0; i < 3; i++) {
    CHECK(fly(sets[i], 1) == 0);
    exp_plant_lin lin;
    CHECK(sum.n_phases >= 1 && exp_plant_analyse(&sum.params, &sum.phase[0].plant, &lin) == 0);
    const sim_hold_metrics* h = &sum.hold;
    printf("%s (critical Kp_in roll %.4f, pitch %.4f; phase crossover %.3f rad/s): oscillating %d mass %d "
           "+-%.4f m, period %.4f s (%.3f rad/s), decay %.3f, cv %.3f, rail swings %d; %s\n",
           sets[i][0], lin.axis[0].kp_in_crit, lin.axis[1].kp_in_crit, lin.axis[1].rate.pc_rad_s, h->oscillating,
           h->osc_mass, h->osc_amp_m, h->osc_period_s, 2.0 * MMC_PI / h->osc_period_s, h->osc_decay_ratio,
           h->osc_period_cv, h->rail_swings, sum.status);
    if (i == 0) {
      CHECK(sum.params.Kp_in > lin.axis[1].kp_in_crit);
      CHECK(h->oscillating && h->limit_cycle && !h->rail_cycle && !sum.diverged);
      CHECK(strstr(sum.status, "limit cycle: mass") == sum.status);
      /* short of the stops: the amplitude below dl by more than the stop margin */
      CHECK(h->osc_amp_m > SIM_OSC_SWING_DL * sum.params.dl && h->osc_amp_m < sum.params.dl - SIM_STOP_MARGIN_M);
      /* the rate loop's cycle: near the frequency where its linear phase is -180 deg, below it (the
       * servo's speed bound, a saturation, adds phase lag: the describing function's balance lies
       * lower); within 15 % (measured 14.57 against 16.28 rad/s, 10.5 % below) */
      int ax = h->osc_mass % 2 ? 1 : 0; /* masses 1, 3 on the pitch arm, 2, 4 on the roll arm */
      double w_osc = 2.0 * MMC_PI / h->osc_period_s, w_pc = lin.axis[ax].rate.pc_rad_s;
      CHECK(w_osc < w_pc && w_osc > 0.85 * w_pc);
    } else {
      CHECK(sum.params.Kp_in < lin.axis[1].kp_in_crit && sum.params.Kp_in < lin.axis[0].kp_in_crit);
      CHECK(!h->oscillating && !h->limit_cycle && !strcmp(sum.status, "ok"));
    }
  }
}

int main(void) {
  test_oscillation();
  test_limit_cycle();
  test_set_inertia();
  test_hover();
  test_flight_steps();
  return TEST_SUMMARY();
}
