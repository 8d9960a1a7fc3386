/* view: the interactive window of `mmcsim view`: a simulation opened as `mmcsim run` opens it
 * (exp_open: the one setup path, the plugin and the controller live), flown tick by tick with
 * sim_tick, paced to real time, drawn with MuJoCo 2.2.2's mjv_/mjr_ functions in a GLFW window as
 * MuJoCo's own `simulate` draws (mjv_updateScene with the perturbation, mjr_render, mjr_overlay),
 * with the masses marked (render/mmc_render_mark_masses) and the head-up display of sim/sim_hud.
 *
 * Pacing: every frame the simulation advances by the wall time since the last frame times the
 * speed (view_keys.h), whole controller ticks; when the machine cannot keep up, at most
 * VIEW_LAG_MAX_S of simulated time per frame (it then runs slower than asked, and the HUD's
 * status says the speed it reaches).
 *
 * Mouse, as simulate: left drag rotates the camera, right drag moves it, the wheel zooms; ctrl+right
 * drag pulls the body under the cursor (the vehicle when none is) towards the cursor's point,
 * ctrl+left drag turns it: mjv_movePerturb moves the perturbation's reference, a substep hook
 * applies mjv_applyPerturbForce before every physics step (added to what the modules apply).  The
 * controller then rejects it.
 *
 * With nobody touching keys or mouse the simulation is the same as `mmcsim run`'s: the same setup,
 * the same ticks, the hooks only read (tests/view checks the logs byte for byte).  The scene of a
 * frame is built from d after the tick (its kinematics one physics step behind qpos: not seen);
 * the HUD's text at the tick's own time (an after-kinematics hook).
 *
 * --screenshot / --quit-after: the frame at the simulated time quit_after_s (the ticks stop exactly
 * there, whatever the machine's speed) written as PNG, then the window closes.  Under a virtual X
 * server: xvfb-run -a -s "-screen 0 1280x1024x24" mmcsim view ... */
#ifndef VIEW_H
#define VIEW_H

#include <mujoco/mujoco.h>

#include "mmc_err.h"
#include "sim.h"
#include "sim_hud.h"
#include "view_keys.h"

/* At most this much simulated time per frame when the machine is slower than the speed asked. */
#define VIEW_LAG_MAX_S 0.25

typedef struct view_cfg {
  int width_px, height_px; /* the window's size */
  const char* title;       /* the window's title */
  const char* screenshot;  /* a PNG of the last frame, written when the viewer quits (NULL: none) */
  double quit_after_s;     /* quit when the simulation reaches this time (< 0: when the window closes) */
  int hud;                 /* 1: the HUD on at the start */
} view_cfg;

typedef struct GLFWwindow GLFWwindow;

typedef struct view {
  view_cfg cfg;
  sim* s;
  GLFWwindow* win;
  int glfw_up;
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjvPerturb pert;
  mjrContext con;
  int gl_made;          /* scn and con made (freed by view_close) */
  int vehicle_body;     /* body "vehicle" */
  view_ctl ctl;
  sim_hud hud;          /* the HUD of the last tick */
  char status[400];     /* the run's status line */
  int ended;            /* the run has ended (sim_tick returned 0) */
  double real_speed;    /* simulated seconds per wall second over the last frames */
  /* the mouse */
  int button_left, button_right, button_middle;
  double last_x, last_y;
  int perturbed;        /* the mouse pulled a body once: the log is no longer the scenario's */
  int pulls;            /* ctrl+drags begun */
  int pull_body;        /* the body of the last one */
  double pull_on_s;     /* simulated time the first began */
  double pull_off_s;    /* ... and the last ended (< pull_on_s while it lasts) */
} view;

/* The window for s (opened by the caller with exp_open, before sim_begin), its contexts and the
 * viewer's hooks on s.  MMC_ERR_TOOL when no window can be opened (no display: the message says
 * how to use xvfb-run), MMC_ERR_INPUT for a size out of range.  On failure view_close releases
 * what was made. */
int view_open(view* v, const view_cfg* cfg, sim* s, mmc_err* e);

/* Fly s (sim_begin with the log into out_dir when not NULL) until the window is closed, escape, or
 * quit_after_s; the result of sim_end into r (the run's status in r->status; stopped before its
 * end: "stopped in the viewer at t = ..."; pulled by the mouse: "; pulled by the mouse (body B)
 * from t = ... s to ... s", the first drag's start and the last one's end), the screenshot
 * written.  0, or -1 with e. */
int view_run(view* v, const char* out_dir, sim_result* r, mmc_err* e);

/* The mouse's pull as a hook of the simulation (substep: mjv_applyPerturbForce of v->pert before
 * every physics step, added to the other loads on that body), what view_open adds; a test sets
 * v->pert itself. */
sim_hooks view_pull_hook(view* v);

/* The window and contexts released (the hooks stay on s until sim_close, inert). */
void view_close(view* v);

#endif
