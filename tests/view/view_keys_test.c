/* view/view_keys: the viewer's keys without a window.
 *  - every key of the help maps to its action, and no two keys of the help to the same but the
 *    named pairs (- and keypad -, = and keypad +);
 *  - the speed halves and doubles within VIEW_SPEED_MIN .. VIEW_SPEED_MAX, the camera cycles over
 *    the free one and the model's, space toggles the pause, the right arrow pauses and asks a tick;
 *  - a reference key steps the reference in force: on tests/data/short_step.yaml (roll 0 until a
 *    5 deg step at 1 s) W holds pitch at 0 + 1 deg and A roll at 0 - 1 deg from the next tick on
 *    (the log's references, exactly: the held value is the logged one), and the schedule's step at
 *    1 s no longer moves the held roll; on scenarios/hover_hold.yaml (the position loop at x = 0, y = 0)
 *    W moves the x reference to +1 m and A the y reference to +1 m; a reference beyond its range
 *    (pitch 80 deg, sim_set_ref's bound) is refused and stays. */
#include <GLFW/glfw3.h>
#include <string.h>

#include "test_exp.h"
#include "test_util.h"
#include "view.h"
#include "view_keys.h"

static void keys(void) {
  const int k[] = {GLFW_KEY_SPACE, GLFW_KEY_RIGHT, GLFW_KEY_MINUS, GLFW_KEY_EQUAL, GLFW_KEY_C, GLFW_KEY_H,
                   GLFW_KEY_ESCAPE, GLFW_KEY_W, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_A, GLFW_KEY_E, GLFW_KEY_Q,
                   GLFW_KEY_PAGE_UP, GLFW_KEY_PAGE_DOWN};
  const view_action a[] = {VIEW_PAUSE, VIEW_STEP, VIEW_SLOWER, VIEW_FASTER, VIEW_CAMERA, VIEW_HUD, VIEW_QUIT, VIEW_FWD,
                           VIEW_BACK, VIEW_RIGHT, VIEW_LEFT, VIEW_YAW_UP, VIEW_YAW_DOWN, VIEW_UP, VIEW_DOWN};
  for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) CHECK(view_key_action(k[i]) == a[i]);
  CHECK(view_key_action(GLFW_KEY_KP_SUBTRACT) == VIEW_SLOWER && view_key_action(GLFW_KEY_KP_ADD) == VIEW_FASTER);
  CHECK(view_key_action(GLFW_KEY_Z) == VIEW_NONE && view_key_action(GLFW_KEY_LEFT) == VIEW_NONE);
}

/* Open sc as mmcsim run does and start it (no log). */
static int open_run(test_ctx* t, const sim_scenario* sc, sim* s) {
  if (test_ctx_open(t, sc, NULL, 0, NULL) != 0 || exp_open(s, &t->c, NULL, 0, &t->e) != 0 ||
      sim_begin(s, NULL, 0, 0, &t->e) != 0) {
    fprintf(stderr, "%s\n", t->e.msg);
    CHECK(0);
    return -1;
  }
  return 0;
}

static void close_run(test_ctx* t, sim* s) {
  sim_result r;
  mmc_err e;
  if (sim_end(s, 0, &r, &e) == 0) sim_result_free(&r);
  sim_close(s);
  test_ctx_close(t);
}

static void controls_and_attitude(void) {
  static sim_scenario sc;
  if (test_source_scenario("tests/data/short_step.yaml", &sc) != 0) {
    CHECK(0);
    return;
  }
  test_ctx t;
  sim s;
  if (open_run(&t, &sc, &s) != 0) return;
  view_ctl c;
  view_ctl_init(&c, 1);
  mmc_err e;
  CHECK(c.speed == 1.0 && c.hud == 1 && !c.paused && c.camera == 0);
  for (int i = 0; i < 10; i++) CHECK(view_ctl_apply(&c, &s, VIEW_SLOWER, 0, &e) == 0);
  CHECK(c.speed == VIEW_SPEED_MIN);
  for (int i = 0; i < 20; i++) CHECK(view_ctl_apply(&c, &s, VIEW_FASTER, 0, &e) == 0);
  CHECK(c.speed == VIEW_SPEED_MAX);
  int ncam = s.m->ncam;
  for (int i = 1; i <= ncam + 1; i++) {
    view_ctl_apply(&c, &s, VIEW_CAMERA, ncam, &e);
    CHECK(c.camera == i % (ncam + 1));
  }
  view_ctl_apply(&c, &s, VIEW_PAUSE, ncam, &e);
  CHECK(c.paused);
  view_ctl_apply(&c, &s, VIEW_PAUSE, ncam, &e);
  CHECK(!c.paused);
  view_ctl_apply(&c, &s, VIEW_STEP, ncam, &e);
  CHECK(c.paused && c.step_once);
  view_ctl_apply(&c, &s, VIEW_HUD, ncam, &e);
  CHECK(!c.hud && !c.refs_touched);

  CHECK(sim_tick(&s, &e) == 1); /* t = 0 */
  CHECK(view_ctl_apply(&c, &s, VIEW_FWD, ncam, &e) == 0);
  CHECK(view_ctl_apply(&c, &s, VIEW_LEFT, ncam, &e) == 0);
  CHECK(c.refs_touched);
  CHECK(sim_tick(&s, &e) == 1);
  CHECK(sim_last_row(&s)->pitch_ref_deg == 1.0 && sim_last_row(&s)->roll_ref_deg == -1.0);
  CHECK(view_ctl_apply(&c, &s, VIEW_FWD, ncam, &e) == 0);
  long to_2s = (long)(2.0 / s.p.T_s);
  for (long k = 0; k < to_2s; k++) CHECK(sim_tick(&s, &e) == 1); /* past the schedule's roll step at 1 s */
  CHECK(sim_last_row(&s)->pitch_ref_deg == 2.0 && sim_last_row(&s)->roll_ref_deg == -1.0);
  /* a reference out of its range is refused and the one in force stays */
  for (int i = 0; i < 77; i++) view_ctl_apply(&c, &s, VIEW_FWD, ncam, &e);
  CHECK(view_ctl_apply(&c, &s, VIEW_FWD, ncam, &e) == -1 && strstr(e.msg, "out of range"));
  CHECK(sim_tick(&s, &e) == 1);
  CHECK(sim_last_row(&s)->pitch_ref_deg == 79.0);
  close_run(&t, &s);
}

static void position(void) {
  static sim_scenario sc;
  if (test_source_scenario("scenarios/hover_hold.yaml", &sc) != 0) {
    CHECK(0);
    return;
  }
  CHECK(sc.position);
  test_ctx t;
  sim s;
  if (open_run(&t, &sc, &s) != 0) return;
  view_ctl c;
  view_ctl_init(&c, 1);
  mmc_err e;
  CHECK(sim_tick(&s, &e) == 1);
  CHECK(sim_last_row(&s)->x_ref_m == 0.0 && sim_last_row(&s)->y_ref_m == 0.0);
  CHECK(view_ctl_apply(&c, &s, VIEW_FWD, 0, &e) == 0 && view_ctl_apply(&c, &s, VIEW_LEFT, 0, &e) == 0);
  CHECK(sim_tick(&s, &e) == 1);
  CHECK(sim_last_row(&s)->x_ref_m == VIEW_POS_STEP_M && sim_last_row(&s)->y_ref_m == VIEW_POS_STEP_M);
  CHECK(view_ctl_apply(&c, &s, VIEW_UP, 0, &e) == 0);
  CHECK(sim_tick(&s, &e) == 1);
  CHECK(sim_last_row(&s)->height_ref_m == 5.0 + VIEW_HEIGHT_STEP_M); /* hover_hold holds 5 m */
  close_run(&t, &s);
}

/* The mouse's pull without a window (view_pull_hook with the perturbation set as ctrl+right drag
 * sets it): on short_step's hover, body vehicle pulled towards a point 5 cm ahead (+x) of its centre
 * of mass from t = 0.5 s for 1 s.  MuJoCo's pull is a spring-damper towards the point (stiffness
 * m->vis.map.stiffness per unit of the body's subtree mass), so the vehicle moves by about those
 * 5 cm (accepted 2..8 cm: the damping and the controller's thrust tilt are not modelled here) and
 * towards +x only (|y| below 1 cm); the attitude controller keeps roll and pitch within 2 deg while
 * it is pulled and after the release (the pull acts at the hub's centre of mass, near the system's).
 * Without the pull (active 0) the same hook leaves the flight as it was: x within 1 mm of its start. */
static void pull(void) {
  static sim_scenario sc;
  if (test_source_scenario("tests/data/short_step.yaml", &sc) != 0) {
    CHECK(0);
    return;
  }
  sc.n_schedule = 0; /* hover: no roll step */
  for (int active = 0; active <= 1; active++) {
    test_ctx t;
    if (test_ctx_open(&t, &sc, NULL, 0, NULL) != 0) {
      CHECK(0);
      return;
    }
    sim s;
    static view v;
    memset(&v, 0, sizeof v);
    v.s = &s;
    mjv_defaultPerturb(&v.pert);
    sim_hooks h = view_pull_hook(&v);
    if (exp_open(&s, &t.c, NULL, 0, &t.e) != 0 || sim_hook_add(&s, &h, &t.e) != 0 || sim_begin(&s, NULL, 0, 0, &t.e) != 0) {
      fprintf(stderr, "%s\n", t.e.msg);
      CHECK(0);
      return;
    }
    int b = mj_name2id(s.m, mjOBJ_BODY, "vehicle");
    mmc_err e;
    double x0 = 0, max_tilt = 0;
    long n = (long)(3.0 / s.p.T_s);
    for (long k = 0; k < n && sim_tick(&s, &e) == 1; k++) {
      double t_s = s.d->time;
      if (k == (long)(0.5 / s.p.T_s)) {
        x0 = s.d->xipos[3 * b];
        v.pert.select = b;
        mju_copy3(v.pert.refpos, s.d->xipos + 3 * b);
        v.pert.refpos[0] += 0.05;
        mju_copy(v.pert.refquat, s.d->xquat + 4 * b, 4);
        v.pert.active = active ? mjPERT_TRANSLATE : 0;
      }
      if (t_s >= 1.5) v.pert.active = 0;
      const sim_log_row* r = sim_last_row(&s);
      if (fabs(r->roll_deg) > max_tilt) max_tilt = fabs(r->roll_deg);
      if (fabs(r->pitch_deg) > max_tilt) max_tilt = fabs(r->pitch_deg);
      if (k == (long)(1.5 / s.p.T_s)) {
        double dx = s.d->xipos[3 * b] - x0, dy = s.d->xipos[3 * b + 1];
        printf("pull %s: moved %.4f m in x, %.4f m in y by t = 1.5 s\n", active ? "on" : "off", dx, dy);
        if (active) CHECK(dx > 0.02 && dx < 0.08 && fabs(dy) < 0.01);
        else CHECK(fabs(dx) < 0.001);
      }
    }
    printf("pull %s: peak |roll|, |pitch| %.3f deg\n", active ? "on" : "off", max_tilt);
    CHECK(max_tilt < 2.0);
    close_run(&t, &s);
  }
}

int main(void) {
  keys();
  pull();
  controls_and_attitude();
  position();
  return TEST_SUMMARY();
}
