/* Physical plausibility: a run that is meaningless does not end "ok".  Refused at open, with the
 * numbers: a free flight whose rotors cannot carry its weight, a rotor lag shorter than the physics
 * step, a servo whose full-rail step goes through the end stops, inconsistent inertia, a start
 * inside the ground.  Stopped at run time: a mass through its stop, a touchdown faster than a
 * landing.  Not stopped: a flight standing on the ground, a landing.  The fixture is
 * tests/data/short_step.yaml (5 s at 5 m, a 5 deg roll step at 1 s, timestep 1 ms, T_s 10 ms). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_table1.h"
#include "test_util.h"

static sim_scenario g_sc;
static sim_summary g_sum;

/* exp_fly of the fixture with sets; 0 or -1 (err). */
static int fly(const char* const* sets, int n, mmc_err* err) {
  mmc_err_clear(err);
  return exp_fly(&g_sc, sets, n, NULL, &g_sum, err);
}

static void expect_refused(const char* const* sets, int n, const char* f1, const char* f2) {
  mmc_err err;
  int rc = fly(sets, n, &err);
  CHECK(rc == -1 && err.code == MMC_ERR_INPUT);
  CHECK(strstr(err.msg, f1) != NULL && (!f2 || strstr(err.msg, f2) != NULL));
  if (rc != -1 || !strstr(err.msg, f1) || (f2 && !strstr(err.msg, f2)))
    fprintf(stderr, "%s: rc %d, '%s' (wanted '%s' '%s')\n", sets[0], rc, rc ? err.msg : g_sum.status, f1,
            f2 ? f2 : "");
}

static void expect_flies(const char* const* sets, int n) {
  mmc_err err;
  int rc = fly(sets, n, &err);
  CHECK(rc == 0 && !g_sum.diverged);
  if (rc != 0 || g_sum.diverged) fprintf(stderr, "%s: %s\n", n ? sets[0] : "-", rc ? err.msg : g_sum.status);
}

/* Hover: 4 b_f omega_max^2 = 4 * 4.56e-4 * 656^2 = 784.933 N of thrust (Table 1) against M g. */
static void hover(void) {
  const char* heavy[] = {"g=100"}; /* 34 kg * 100 m/s^2 = 3400 N */
  expect_refused(heavy, 1, "cannot hover", "M g = 34 kg * 100 m/s^2 = 3400 N");
  const char* slow[] = {"omega_max=400"}; /* 4 * 4.56e-4 * 400^2 = 291.84 N < 333.54 N */
  expect_refused(slow, 1, "291.84 N", "hover needs omega = sqrt(M g / (4 b_f thrust_scale)) = 427.623 rad/s");
  /* 2 % above the hover speed sqrt(34 * 9.81 / (4 * 4.56e-4)) = 427.62 rad/s: 4 % of thrust to spare,
   * enough for a 5 deg roll step (cos 5 deg = 0.996) */
  mmc_params t1;
  test_table1(&t1);
  char ok[64];
  snprintf(ok, sizeof ok, "omega_max=%.6g", 1.02 * sqrt(t1.M * t1.g / (4.0 * t1.b_f)));
  const char* spare[] = {ok};
  expect_flies(spare, 1);
}

/* Inertia: each principal moment at most the sum of the other two (6.8 + 6.5 = 13.3 for I_zz), for
 * the whole vehicle and for its rigid body without the masses, whose own and offset inertia about x
 * and y (plugin/mmc_model.c rigid_inertia: 30 zc^2 + 4 m a^2 / 6 + 4 m (z_m - zc)^2 each, zc = 4 m
 * z_m / M) exceed their share about z by 60 zc^2 + 4 m a^2 / 6 + 8 m (z_m - zc)^2 = 0.0219 kg m^2. */
static void inertia(void) {
  const char* bad[] = {"I_zz=13.4"};
  expect_refused(bad, 1, "I_zz = 13.4 kg m^2 > I_xx + I_yy = 6.8 + 6.5 = 13.3 kg m^2", NULL);
  const char* flat[] = {"I_zz=13.29"}; /* the whole obeys it, the rigid body (0.0219 short) does not */
  expect_refused(flat, 1, "the rigid body without the masses would have principal moments", "its z moment");
  const char* real[] = {"I_zz=13.27"}; /* 0.03 of margin: the rigid body too */
  expect_flies(real, 1);
}

/* ---- the end stops ---- */

typedef struct rail_probe {
  double dl_m;
  double deepest_m;  /* largest mass1 - dl over every physics step after the step */
  double t_step_s;
  double v_hit;
} rail_probe;

/* after_control: servo 1's reference held at -dl, then stepped to +dl at t_step (the controller's own
 * command overwritten: the worst step the stop must take). */
static int rail_command(void* ctx, sim* s, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e) {
  rail_probe* p = ctx;
  (void)out;
  (void)e;
  s->d->ctrl[s->v.act_servo[0]] = tk->t_s < p->t_step_s - 1e-9 ? -p->dl_m : p->dl_m;
  return 0;
}

static int rail_watch(void* ctx, sim* s, double t_s, mmc_err* e) {
  rail_probe* p = ctx;
  (void)e;
  double over = s->d->qpos[s->v.qpos_mass[0]] - p->dl_m;
  if (t_s > p->t_step_s && over > 0 && p->v_hit == 0) p->v_hit = s->d->qvel[s->v.dof_mass[0]];
  if (t_s > p->t_step_s && over > p->deepest_m) p->deepest_m = over;
  return 0;
}

/* The prediction of sim_stop_overtravel (the servo alone on a body held still, over the positions of
 * the steps against the stop) against MuJoCo's flight with the same command: the flight's depth lies
 * between the shallowest and the deepest, within 5 %: the flying body recoils under the mass (the
 * relative motion's effective mass is m (M - m) / M, 3 % below m for 1 kg of 34 kg). */
static void stops_predicted(const char* zeta) {
  const char* sets[] = {zeta, "servo_speed_max=1000"}; /* a fast servo: impacts of metres a second */
  sim s;
  test_ctx t;
  int rc = test_sim_open(&s, &g_sc, sets, 2, &t);
  CHECK(rc == 0);
  if (rc) {
    fprintf(stderr, "%s: %s\n", zeta, t.e.msg);
    return;
  }
  double v_hit, shallowest, predicted = sim_stop_overtravel(&s, &v_hit, &shallowest);
  rail_probe p = {s.p.dl, 0.0, 1.0, 0.0};
  sim_hooks h = {.name = "rail", .ctx = &p, .after_control = rail_command, .substep = rail_watch};
  mmc_err err;
  CHECK(sim_hook_add(&s, &h, &err) == 0);
  sim_result r;
  CHECK(sim_run_for(&s, 150, 0, &r, &err) == 0); /* 1.5 s: the step at 1 s and its impact */
  CHECK(!r.diverged);
  CHECK(shallowest > 1e-3); /* a real impact, millimetres deep */
  CHECK(p.deepest_m <= 1.05 * predicted && p.deepest_m >= 0.95 * shallowest);
  CHECK_REL(p.v_hit, v_hit, 0.05); /* the same impact speed, to the recoil's 3 % and a step's phase */
  fprintf(stderr, "stops, %s: predicted %.3f to %.3f mm at %.2f m/s, MuJoCo's flight %.3f mm at %.2f m/s\n", zeta,
          1e3 * shallowest, 1e3 * predicted, v_hit, 1e3 * p.deepest_m, p.v_hit);
  sim_result_free(&r);
  sim_close(&s);
  test_ctx_close(&t);
}

static void stops(void) {
  stops_predicted("zeta_mm=0.3");
  stops_predicted("zeta_mm=0.6");
  /* the case: a 1e4 N m servo at 1e5 rad/s, omega_mm 900, no damping (1.02 m on a 0.25 m rail) */
  const char* wild[] = {"servo_torque_max=1e4", "servo_speed_max=1e5", "omega_mm=900", "zeta_mm=0"};
  expect_refused(wild, 4, "the rails' end stops cannot hold the masses", "more than 10 mm");
  /* its speed-torque curve alone is too stiff for a 1 ms step: 1 ms * 1e4 / 0.045 N / (1 kg * 0.045 m *
   * 300 rad/s) = 16.5 > 1 */
  const char* stiff[] = {"servo_torque_max=1e4"};
  expect_refused(stiff, 1, "too coarse for the servo's speed-torque curve", "= 16.46 > 1");
}

/* substep: mass 1 thrown outwards at 30 m/s at t = 1 s (an impact the stop cannot take, 55 mm:
 * 30 m/s * 5 ms / e), the run must stop, not carry on "ok". */
static int throw_mass(void* ctx, sim* s, double t_s, mmc_err* e) {
  int* done = ctx;
  (void)e;
  if (!*done && t_s >= 1.0 - 1e-9) {
    s->d->qvel[s->v.dof_mass[0]] = 30.0;
    *done = 1;
  }
  return 0;
}

static void through_stop(void) {
  int done = 0;
  sim_hooks h = {.name = "throw", .ctx = &done, .substep = throw_mass};
  mmc_err err;
  int rc = test_fly_hooked(&g_sc, NULL, 0, NULL, &h, 1, &g_sum, &err);
  CHECK(rc == 0 && g_sum.diverged);
  CHECK(strstr(g_sum.status, "mass 1 at") && strstr(g_sum.status, "through its end stop at +-0.25 m"));
  CHECK(g_sum.t_end_s > 1.0 - 1e-9 && g_sum.t_end_s < 1.05); /* within the impact's few ms, at a tick */
  if (!strstr(g_sum.status, "through its end stop")) fprintf(stderr, "status: %s\n", g_sum.status);
}

/* ---- the ground ---- */

/* The feet are spheres of radius 0.035 m centred 0.50 m below the body origin (vehicle_body.xml):
 * standing on the ground is height 0.535 m. */
#define STAND_M 0.535

static void ground(void) {
  sim_scenario low = g_sc;
  low.init_height_m = 0.3;
  mmc_err err;
  mmc_err_clear(&err);
  CHECK(exp_fly(&low, NULL, 0, NULL, &g_sum, &err) == -1 && err.code == MMC_ERR_INPUT);
  CHECK(strstr(err.msg, "initial.height_m = 0.3 m starts the vehicle 235.0 mm inside the ground") != NULL);
  CHECK(strstr(err.msg, "standing on it is height_m = 0.535 m") != NULL);
  if (!strstr(err.msg, "235.0 mm")) fprintf(stderr, "%s\n", err.msg);

  /* standing on the ground at the start, holding that height (the schedule's height is the start's) */
  sim_scenario stand = g_sc;
  stand.init_height_m = STAND_M;
  for (int i = 0; i < stand.n_schedule; i++) stand.schedule[i].ref[SIM_AXIS_HEIGHT] = STAND_M;
  mmc_err_clear(&err);
  CHECK(exp_fly(&stand, NULL, 0, NULL, &g_sum, &err) == 0 && !g_sum.diverged);
  if (g_sum.diverged) fprintf(stderr, "standing: %s\n", g_sum.status);

  /* a landing on purpose: from 1 m, level, the height reference 0.45 m (below the feet); the height
   * loop's climb-rate reference Kp_z (0.45 - z) is at most 0.55 m/s and -0.085 m/s at touchdown
   * (Kp_z = 1/s, z = 0.535 m), so the vehicle sets down slower than SIM_TOUCHDOWN_MAX_M_S and ends
   * standing: not a crash */
  sim_scenario land = g_sc;
  land.init_height_m = 1.0;
  for (int i = 0; i < land.n_schedule; i++) {
    land.schedule[i].ref[SIM_AXIS_HEIGHT] = 0.45;
    land.schedule[i].ref[SIM_AXIS_ROLL] = 0.0;
  }
  mmc_err_clear(&err);
  sim_result res;
  sim s;
  test_ctx t;
  CHECK(test_sim_open(&s, &land, NULL, 0, &t) == 0);
  CHECK(sim_run_for(&s, 0, 1, &res, &err) == 0 && !res.diverged); /* rows kept */
  if (res.diverged) fprintf(stderr, "landing: %s\n", res.status);
  CHECK(res.n_rows > 0 && fabs(res.rows[res.n_rows - 1].pos_z_m - STAND_M) < 0.005); /* the contact's depth */
  sim_result_free(&res);
  sim_close(&s);
  test_ctx_close(&t);

  /* no thrust (thrust_scale 0): a free fall from 5 m onto the feet, 4.465 m: sqrt(2 g h) = 9.36 m/s at
   * t = sqrt(2 h / g) = 0.954 s, seen at the first tick in contact (0.96 s); the speed reported is the
   * tick before's, 0.95 s (the ground has braked since 0.954 s): g 0.95 s = 9.32 m/s, within one
   * tick of free fall (g T_s = 0.098 m/s) below the impact's */
  const char* fall[] = {"thrust_scale=0"};
  mmc_err_clear(&err);
  CHECK(fly(fall, 1, &err) == 0 && g_sum.diverged);
  CHECK(strncmp(g_sum.status, "crashed at t = 0.960 s: hit the ground at ", 42) == 0);
  double v = strncmp(g_sum.status, "crashed at t = ", 15) == 0 ? atof(g_sum.status + 42) : NAN;
  double v_impact = sqrt(2.0 * 9.81 * (5.0 - STAND_M));
  CHECK(v <= v_impact + 0.005 && v >= v_impact - 9.81 * 0.01); /* 0.005: the status's 2 decimals */
  fprintf(stderr, "free fall: %s\n", g_sum.status);
}

int main(void) {
  char scen[512];
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  CHECK(test_scenario(scen, &g_sc) == 0);
  hover();
  inertia();
  stops();
  through_stop();
  ground();
  return TEST_SUMMARY();
}
