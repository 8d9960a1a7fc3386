/* Missions on the nonlinear model: the horizontal position loop, waypoints, take-off and landing.
 *   - scenarios/hover_hold.yaml (60 s at (0, 0, 5 m), noisy sensors with a 0.002 rad roll bias and 2 cm navigation noise): the
 *     position loop ends within 0.05 m of the point (the target; the velocity integral removes
 *     the bias's steady offset, the noise leaves centimetres); the same run without the position loop
 *     drifts: the thrust tilted by the bias accelerates the vehicle at g 0.002 = 0.0196 m/s^2, which
 *     gives 0.5 a t^2 = 35 m in 60 s if nothing else acts (more than 10 m asserted: the bias is not
 *     the only input, the attitude loop's own small errors add or subtract);
 *   - scenarios/waypoints.yaml (take-off from the ground, a 10 m square at 5 m, back, landing): ends
 *     "ok" (a landing below 1 m/s is no crash), standing on its gear within 0.05 m of the start
 *     point (the target), having reached 5 m; past each corner the vehicle overshoots the 10 m leg by
 *     less than 2 % of it (0.2 m: the reference slows down at 0.25 m/s^2 and the loops follow its
 *     velocity and acceleration);
 *   - a held push in position hold against the linear position loop (analysis/ana_vehicle.h,
 *     ana_position_loops_build on the free-flight plant): a 20 N world-x force at the vehicle's CoG
 *     from t = 5 s moves it at most (20 / M) X_peak, X_peak the peak of X_d's unit-step response, at
 *     the time the analysis gives.  One nonlinear effect is not in the near-hover model and is
 *     computed instead: held tilted by theta, each mass feels g sin(theta) along its rail and the servo
 *     (stiffness m omega_mm^2) gives way by g theta / omega_mm^2, which the P-P attitude loop reads as
 *     an attitude error; the tilt asked for, and the displacement, are short by the fraction
 *     g / (omega_mm^2 Kp_in Kp_out) (3.5 % at Table 1).  Asserted: the simulated peak within 1 % of
 *     the linear one times (1 - that fraction) (measured 0.13 %: the rest is the sampled controller's
 *     delay, 0.2 deg at the 0.22 rad/s crossover), its time within 0.2 s (3 % of the 6.6 s);
 *   - a touchdown tilted beyond the gear's tip-over angle (29.3 deg, atan(0.30 / 0.535)) is a crash,
 *     with its reason, even slow. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ana_vehicle.h"
#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_util.h"

static sim_summary g_sum;

/* Fly sc with rows kept: 0 and *res (free it), or -1. */
static int fly_rows(const sim_scenario* sc, const char* const* sets, int n, sim_result* res) {
  sim s;
  test_ctx t;
  mmc_err e;
  if (test_sim_open(&s, sc, sets, n, &t) != 0) {
    fprintf(stderr, "open: %s\n", t.e.msg);
    return -1;
  }
  int rc = sim_run_for(&s, 0, 1, res, &e);
  if (rc != 0) fprintf(stderr, "run: %s\n", e.msg);
  sim_close(&s);
  test_ctx_close(&t);
  return rc;
}

static void hover_hold(void) {
  static sim_scenario sc;
  CHECK(test_source_scenario("scenarios/hover_hold.yaml", &sc) == 0);
  CHECK(sc.position == 1);
  sim_result res;
  CHECK(fly_rows(&sc, NULL, 0, &res) == 0);
  CHECK(!res.diverged);
  CHECK(res.hold.horiz_err_final_m < 0.05);
  CHECK(res.hold.mass_stop_share == 0.0);
  printf("hover_hold: final error %.4f m (horizontal %.4f m), max %.4f m, rms %.4f m, settled into 0.1 m at %.2f s, "
         "peak tilt %.3f deg\n",
         res.hold.pos_err_final_m, res.hold.horiz_err_final_m, res.hold.pos_err_max_m, res.hold.pos_err_rms_m,
         res.hold.settle_01_s, res.hold.tilt_max_deg);
  sim_result_free(&res);
  /* the same without the position loop */
  sc.position = 0;
  CHECK(fly_rows(&sc, NULL, 0, &res) == 0);
  printf("hover_hold without the position loop: drift %.2f m in 60 s\n", res.hold.horiz_drift_m);
  CHECK(res.hold.horiz_drift_m > 10.0);
  sim_result_free(&res);
}

static void waypoints(void) {
  static sim_scenario sc;
  CHECK(test_source_scenario("scenarios/waypoints.yaml", &sc) == 0);
  sim_result res;
  CHECK(fly_rows(&sc, NULL, 0, &res) == 0);
  if (res.diverged) fprintf(stderr, "waypoints: %s\n", res.status);
  CHECK(!res.diverged && !strcmp(res.status, "ok"));
  const sim_log_row* last = &res.rows[res.n_rows - 1];
  const sim_waypoint* end = &sc.waypoints[sc.n_waypoints - 1];
  double final_m = hypot(last->pos_x_m - end->pos_m[0], last->pos_y_m - end->pos_m[1]);
  CHECK(final_m < 0.05);
  CHECK(fabs(last->pos_z_m - end->pos_m[2]) < 0.005); /* on its feet: the contact's depth */
  CHECK(last->omega1_rad_s < 300.0);                  /* rotors drawn down once landed */
  double z_max = 0.0, over_x = 0.0, over_y = 0.0, under_y = 0.0;
  for (size_t i = 0; i < res.n_rows; i++) {
    const sim_log_row* r = &res.rows[i];
    z_max = fmax(z_max, r->pos_z_m);
    over_x = fmax(over_x, r->pos_x_m - 10.0);
    over_y = fmax(over_y, r->pos_y_m - 10.0);
    under_y = fmax(under_y, -r->pos_y_m);
  }
  printf("waypoints: final %.4f m from the last waypoint, overshoot past x = 10 %.3f m, y = 10 %.3f m, y = 0 %.3f m, "
         "highest %.3f m; error rms %.3f m, max %.3f m, peak tilt %.2f deg\n",
         final_m, over_x, over_y, under_y, z_max, res.hold.pos_err_rms_m, res.hold.pos_err_max_m,
         res.hold.tilt_max_deg);
  CHECK(z_max > 4.9 && z_max < 5.2);
  CHECK(over_x < 0.2 && over_y < 0.2 && under_y < 0.2);
  sim_result_free(&res);
}

static void tipped(void) {
  static sim_scenario sc;
  CHECK(test_source_scenario("tests/data/short_step.yaml", &sc) == 0);
  /* standing 35 deg rolled with its lowest foot 1 cm above the ground (the origin 0.3 sin 35 +
   * 0.535 cos 35 = 0.610 m above the foot's lowest point), no thrust: it drops onto one foot at
   * sqrt(2 g 0.01) = 0.44 m/s, slower than a crash by speed, but tilted beyond 29.3 deg */
  sc.init_height_m = 0.62;
  sc.init_euler_deg[0] = 35.0;
  sc.n_schedule = 0;
  const char* sets[] = {"thrust_scale=0"};
  mmc_err err;
  CHECK(test_fly_hooked(&sc, sets, 1, NULL, NULL, 0, &g_sum, &err) == 0);
  fprintf(stderr, "tilted touchdown: %s\n", g_sum.status);
  CHECK(g_sum.diverged && strstr(g_sum.status, "crashed at t = ") && strstr(g_sum.status, "tilted 35.0 deg") &&
        strstr(g_sum.status, "29.3 deg"));
}

static void pushed(void) {
  char dir[] = "/tmp/mmc_pushed_XXXXXX";
  if (!mkdtemp(dir)) {
    CHECK(0);
    return;
  }
  static sim_scenario sc;
  const char* hold = "initial: {height_m: 5, x_m: 0, y_m: 0}\n";
  test_write_scenario(dir, "base.yaml", "flight", "mmc_quad.xml", 1.0, hold);
  char path[600], rest[1024];
  snprintf(path, sizeof path, "%s/base.yaml", dir);
  sim s;
  test_ctx t;
  if (test_scenario(path, &sc) != 0 || test_sim_open(&s, &sc, NULL, 0, &t) != 0) {
    CHECK(0);
    return;
  }
  mmc_params p = s.p;
  sim_close(&s);
  test_ctx_close(&t);
  /* the force acts at the rigid body's CoG, 4 m z_m / M below the vehicle's: a torque moves it to the
   * vehicle's CoG (pure translation, as the linear model has it) */
  const double F = 20.0, t0 = 5.0, c = 4.0 * p.m * p.z_m / p.M;
  snprintf(rest, sizeof rest,
           "%sforces:\n  pulses:\n    - {t_s: %g, duration_s: 50, force_n: [%g, 0, 0], torque_nm: [0, %.9g, 0], "
           "frame: world}\n",
           hold, t0, F, c * F);
  test_write_scenario(dir, "push.yaml", "flight", "mmc_quad.xml", 40.0, rest);
  snprintf(path, sizeof path, "%s/push.yaml", dir);
  sim_result res;
  if (test_scenario(path, &sc) != 0 || fly_rows(&sc, NULL, 0, &res) != 0) {
    CHECK(0);
    return;
  }
  double peak = 0.0, t_peak = 0.0;
  for (size_t k = 0; k < res.n_rows; k++)
    if (fabs(res.rows[k].pos_x_m) > peak) {
      peak = fabs(res.rows[k].pos_x_m);
      t_peak = res.rows[k].t_s - t0;
    }
  CHECK(!res.diverged);
  sim_result_free(&res);
  mmc_params q;
  ana_free_flight_servo(&p, &q);
  ana_position_loops pl;
  double x_peak = 0.0, x_t = 0.0;
  CHECK(ana_position_loops_build(&q, &pl) == 0 && ana_position_disturbance_peak(&pl, 0.01, 35.0, &x_peak, &x_t) == 0);
  double lin = F / p.M * x_peak, give = p.g / (p.omega_mm * p.omega_mm * p.Kp_in * p.Kp_out);
  printf("pushed: %.1f N held: peak %.4f m at %.2f s after the onset; linear %.4f m at %.2f s, times (1 - %.4f) = %.4f m\n",
         F, peak, t_peak, lin, x_t, give, lin * (1.0 - give));
  CHECK_REL(peak, lin * (1.0 - give), 0.01);
  CHECK_NEAR(t_peak, x_t, 0.2);
  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  CHECK(system(cmd) == 0);
}

int main(void) {
  hover_hold();
  pushed();
  waypoints();
  tipped();
  return TEST_SUMMARY();
}
