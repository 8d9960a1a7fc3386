/* view_keys: what the keys of `mmcsim view` do, apart from the window (so that they are tested
 * without a display).
 *
 *   space          pause / resume
 *   right arrow    one controller tick (pauses first)
 *   - / =  (+)     slow motion / faster: the speed halved / doubled, VIEW_SPEED_MIN .. VIEW_SPEED_MAX
 *                  times real time
 *   W / S          pitch reference +1 / -1 deg; with the position loop on (x_m, y_m in the
 *                  scenario): x reference +1 / -1 m
 *   D / A          roll reference +1 / -1 deg; position loop on: y reference -1 / +1 m
 *   E / Q          yaw reference +5 / -5 deg
 *   page up / down height reference +0.5 / -0.5 m (free flight)
 *   C              the next camera: the free one (mouse, tracking the vehicle), then the model's
 *   H              the head-up display on / off
 *   escape         quit
 *
 * A reference key holds the axis' reference from the next tick on in place of the schedule's
 * (sim_set_ref), one step from the reference in force. */
#ifndef VIEW_KEYS_H
#define VIEW_KEYS_H

#include "mmc_err.h"
#include "sim.h"

#define VIEW_SPEED_MIN (1.0 / 16.0)
#define VIEW_SPEED_MAX 16.0
/* The reference steps of one key press. */
#define VIEW_ANGLE_STEP_DEG 1.0
#define VIEW_YAW_STEP_DEG 5.0
#define VIEW_POS_STEP_M 1.0
#define VIEW_HEIGHT_STEP_M 0.5

typedef enum view_action {
  VIEW_NONE = 0,
  VIEW_PAUSE,
  VIEW_STEP,
  VIEW_SLOWER,
  VIEW_FASTER,
  VIEW_CAMERA,
  VIEW_HUD,
  VIEW_QUIT,
  VIEW_FWD,   /* W: pitch +, or x + */
  VIEW_BACK,  /* S */
  VIEW_RIGHT, /* D: roll +, or y - */
  VIEW_LEFT,  /* A */
  VIEW_YAW_UP,
  VIEW_YAW_DOWN,
  VIEW_UP,    /* page up: height + */
  VIEW_DOWN
} view_action;

/* The action of a GLFW key code (GLFW_KEY_*), VIEW_NONE for the others. */
view_action view_key_action(int glfw_key);

/* The viewer's controls (state). */
typedef struct view_ctl {
  int paused;
  int step_once;    /* one tick asked for (right arrow) */
  double speed;     /* simulated seconds per wall second */
  int camera;       /* 0: the free camera, k >= 1: the model's camera k - 1 */
  int hud;          /* 1: shown */
  int quit;
  int refs_touched; /* a reference key was used: the log is no longer the scenario's */
  char said[160];   /* what the last action did, for the window ("pitch ref +3.0 deg") */
} view_ctl;

/* Running at real time, the free camera, the HUD as hud_on. */
void view_ctl_init(view_ctl* c, int hud_on);

/* Apply action a: the controls, or a reference of s (the one in force stepped, sim_set_ref).
 * n_cameras: the model's cameras.  0, or -1 with e when the reference would leave its range (the
 * reference is then unchanged). */
int view_ctl_apply(view_ctl* c, sim* s, view_action a, int n_cameras, mmc_err* e);

#endif
