#include "view_keys.h"

#include <GLFW/glfw3.h>
#include <stdio.h>
#include <string.h>

view_action view_key_action(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: return VIEW_PAUSE;
    case GLFW_KEY_RIGHT: return VIEW_STEP;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return VIEW_SLOWER;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: return VIEW_FASTER;
    case GLFW_KEY_C: return VIEW_CAMERA;
    case GLFW_KEY_H: return VIEW_HUD;
    case GLFW_KEY_ESCAPE: return VIEW_QUIT;
    case GLFW_KEY_W: return VIEW_FWD;
    case GLFW_KEY_S: return VIEW_BACK;
    case GLFW_KEY_D: return VIEW_RIGHT;
    case GLFW_KEY_A: return VIEW_LEFT;
    case GLFW_KEY_E: return VIEW_YAW_UP;
    case GLFW_KEY_Q: return VIEW_YAW_DOWN;
    case GLFW_KEY_PAGE_UP: return VIEW_UP;
    case GLFW_KEY_PAGE_DOWN: return VIEW_DOWN;
    default: return VIEW_NONE;
  }
}

void view_ctl_init(view_ctl* c, int hud_on) {
  memset(c, 0, sizeof *c);
  c->speed = 1.0;
  c->hud = hud_on;
}

/* The reference of axis in force: the one held by a key, else that of the last tick (the schedule's
 * or the mission's), else the schedule's at the start. */
static double ref_now(const sim* s, int axis) {
  if (s->run.ref_hold_mask & (1u << axis)) return s->run.ref_hold[axis];
  if (s->run.k > 0) {
    const sim_log_row* r = sim_last_row(s);
    const double v[SIM_AXIS_COUNT] = {r->roll_ref_deg, r->pitch_ref_deg, r->yaw_ref_deg,
                                      r->height_ref_m, r->x_ref_m,       r->y_ref_m};
    return v[axis];
  }
  double ref[SIM_AXIS_COUNT];
  sim_scenario_refs_at(s->sc, s->d->time, ref);
  return ref[axis];
}

static int step_ref(view_ctl* c, sim* s, int axis, double by, mmc_err* e) {
  static const char* const names[SIM_AXIS_COUNT] = {"roll", "pitch", "yaw", "height", "x", "y"};
  double v = ref_now(s, axis) + by;
  if (sim_set_ref(s, axis, v, e) != 0) return -1;
  c->refs_touched = 1;
  snprintf(c->said, sizeof c->said, "%s reference %+.1f %s", names[axis], v, axis >= SIM_AXIS_HEIGHT ? "m" : "deg");
  return 0;
}

int view_ctl_apply(view_ctl* c, sim* s, view_action a, int n_cameras, mmc_err* e) {
  int pos = s->sc->position; /* the position loop flies x, y: W/S/A/D move its reference */
  switch (a) {
    case VIEW_PAUSE: c->paused = !c->paused; return 0;
    case VIEW_STEP:
      c->paused = 1;
      c->step_once = 1;
      return 0;
    case VIEW_SLOWER:
      if (c->speed > VIEW_SPEED_MIN) c->speed *= 0.5;
      snprintf(c->said, sizeof c->said, "speed x%g", c->speed);
      return 0;
    case VIEW_FASTER:
      if (c->speed < VIEW_SPEED_MAX) c->speed *= 2.0;
      snprintf(c->said, sizeof c->said, "speed x%g", c->speed);
      return 0;
    case VIEW_CAMERA: c->camera = (c->camera + 1) % (n_cameras + 1); return 0;
    case VIEW_HUD: c->hud = !c->hud; return 0;
    case VIEW_QUIT: c->quit = 1; return 0;
    case VIEW_FWD: return pos ? step_ref(c, s, SIM_AXIS_X, VIEW_POS_STEP_M, e) : step_ref(c, s, SIM_AXIS_PITCH, VIEW_ANGLE_STEP_DEG, e);
    case VIEW_BACK:
      return pos ? step_ref(c, s, SIM_AXIS_X, -VIEW_POS_STEP_M, e) : step_ref(c, s, SIM_AXIS_PITCH, -VIEW_ANGLE_STEP_DEG, e);
    case VIEW_RIGHT:
      return pos ? step_ref(c, s, SIM_AXIS_Y, -VIEW_POS_STEP_M, e) : step_ref(c, s, SIM_AXIS_ROLL, VIEW_ANGLE_STEP_DEG, e);
    case VIEW_LEFT:
      return pos ? step_ref(c, s, SIM_AXIS_Y, VIEW_POS_STEP_M, e) : step_ref(c, s, SIM_AXIS_ROLL, -VIEW_ANGLE_STEP_DEG, e);
    case VIEW_YAW_UP: return step_ref(c, s, SIM_AXIS_YAW, VIEW_YAW_STEP_DEG, e);
    case VIEW_YAW_DOWN: return step_ref(c, s, SIM_AXIS_YAW, -VIEW_YAW_STEP_DEG, e);
    case VIEW_UP: return s->gimbal ? 0 : step_ref(c, s, SIM_AXIS_HEIGHT, VIEW_HEIGHT_STEP_M, e);
    case VIEW_DOWN: return s->gimbal ? 0 : step_ref(c, s, SIM_AXIS_HEIGHT, -VIEW_HEIGHT_STEP_M, e);
    case VIEW_NONE: return 0;
  }
  return 0;
}
