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
 *   - a touchdown tilted beyond the gear's tip-over angle (29.3 deg, atan(0.30 / 0.535)) is a crash,
 *     with its reason, even slow. */
#include <math.h>
#include <stdio.h>
#include <string.h>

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

int main(void) {
  hover_hold();
  waypoints();
  tipped();
  return TEST_SUMMARY();
}
