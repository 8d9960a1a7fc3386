#include "view.h"

#include <GLFW/glfw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmc_png.h"
#include "mmc_render.h"
#include "mmc_time.h"

/* The scene holds the model's geoms plus the decorations (mass markers, perturbation). */
#define SCENE_GEOMS 2000
/* The free camera at the start: behind and above the vehicle, as the frames' chase camera. */
#define CAM_AZIMUTH_DEG 30.0
#define CAM_ELEVATION_DEG -20.0
#define CAM_DISTANCE_M 4.0

static const char k_help[] =
    "space: pause, right: one tick\n- / =: slower / faster\nW/S A/D Q/E PgUp/PgDn: references\n"
    "C: camera, H: HUD, esc: quit\nctrl+right drag: pull a body";

/* ---- the hooks on the simulation ---- */

/* The HUD at the tick's own time (d's kinematics are those of t_s here). */
static int hud_after_kinematics(void* ctx, const sim* s, double t_s, mmc_err* e) {
  view* v = ctx;
  (void)t_s, (void)e;
  sim_hud_make(&v->hud, s, v->status);
  return 0;
}

/* The mouse's pull before every physics step, added to what the modules apply (mjv_applyPerturbForce
 * writes the selected body's xfrc_applied: what was there is kept and added back). */
static int perturb_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  view* v = ctx;
  (void)t_s, (void)e;
  int b = v->pert.select;
  if (!v->pert.active || b <= 0 || b >= s->m->nbody) return 0;
  mjtNum keep[6];
  mjtNum* x = s->d->xfrc_applied + 6 * b;
  mju_copy(keep, x, 6);
  mju_zero(x, 6);
  mjv_applyPerturbForce(s->m, s->d, &v->pert);
  mju_addTo(x, keep, 6);
  return 0;
}

sim_hooks view_pull_hook(view* v) { return (sim_hooks){.name = "view pull", .ctx = v, .substep = perturb_substep}; }

/* ---- GLFW callbacks ---- */

static view* of(GLFWwindow* w) { return glfwGetWindowUserPointer(w); }

static void on_key(GLFWwindow* w, int key, int scancode, int act, int mods) {
  (void)scancode, (void)mods;
  if (act == GLFW_RELEASE) return;
  view* v = of(w);
  view_action a = view_key_action(key);
  if (a == VIEW_NONE) return;
  mmc_err e;
  mmc_err_clear(&e);
  if (view_ctl_apply(&v->ctl, v->s, a, v->s->m->ncam, &e) != 0)
    snprintf(v->ctl.said, sizeof v->ctl.said, "%.150s", e.msg);
  if (a == VIEW_CAMERA) {
    if (v->ctl.camera == 0) {
      v->cam.type = mjCAMERA_TRACKING;
      v->cam.trackbodyid = v->vehicle_body;
    } else {
      v->cam.type = mjCAMERA_FIXED;
      v->cam.fixedcamid = v->ctl.camera - 1;
    }
  }
}

/* The body under the cursor (the vehicle when the cursor is on none), selected for the mouse's pull. */
static void select_body(view* v, double x, double y) {
  int ww, wh;
  glfwGetWindowSize(v->win, &ww, &wh);
  if (ww < 1 || wh < 1) return;
  mjtNum pnt[3];
  int geom = -1, skin = -1;
  const mjModel* m = v->s->m;
  mjData* d = v->s->d;
  int b = mjv_select(m, d, &v->opt, (mjtNum)ww / wh, x / ww, (wh - y) / wh, &v->scn, pnt, &geom, &skin);
  if (b <= 0) {
    b = v->vehicle_body;
    mju_copy3(pnt, d->xipos + 3 * b);
  }
  mjtNum tmp[3];
  mju_sub3(tmp, pnt, d->xpos + 3 * b);
  mju_mulMatTVec(v->pert.localpos, d->xmat + 9 * b, tmp, 3, 3);
  v->pert.select = b;
  v->pert.skinselect = -1;
  mjv_initPerturb(m, d, &v->scn, &v->pert);
}

static void on_button(GLFWwindow* w, int button, int act, int mods) {
  view* v = of(w);
  v->button_left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v->button_right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  v->button_middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  /* the cursor where the press happened: the last motion event's (on_move), not glfwGetCursorPos, which
   * asks the X server for the pointer now, past the motions still queued behind this press (the events
   * are read once a frame): a drag would lose them */
  if (act == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) && button != GLFW_MOUSE_BUTTON_MIDDLE) {
    select_body(v, v->last_x, v->last_y);
    v->pert.active = button == GLFW_MOUSE_BUTTON_RIGHT ? mjPERT_TRANSLATE : mjPERT_ROTATE;
    v->perturbed = 1;
    if (v->pulls++ == 0) v->pull_on_s = v->s->d->time;
    v->pull_body = v->pert.select;
  }
  if (act == GLFW_RELEASE && v->pert.active) {
    v->pert.active = 0;
    v->pull_off_s = v->s->d->time;
  }
}

static void on_move(GLFWwindow* w, double x, double y) {
  view* v = of(w);
  double dx = x - v->last_x, dy = y - v->last_y;
  v->last_x = x;
  v->last_y = y;
  if (!v->button_left && !v->button_right && !v->button_middle) return;
  int ww, wh;
  glfwGetWindowSize(w, &ww, &wh);
  if (wh < 1) return;
  int shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  mjtMouse action = mjMOUSE_ZOOM;
  if (v->button_right) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  else if (v->button_left) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  if (v->pert.active)
    mjv_movePerturb(v->s->m, v->s->d, action, dx / wh, dy / wh, &v->scn, &v->pert);
  else
    mjv_moveCamera(v->s->m, action, dx / wh, dy / wh, &v->scn, &v->cam);
}

static void on_scroll(GLFWwindow* w, double xoff, double yoff) {
  view* v = of(w);
  (void)xoff;
  mjv_moveCamera(v->s->m, mjMOUSE_ZOOM, 0, -0.05 * yoff, &v->scn, &v->cam);
}

/* ---- open, run, close ---- */

int view_open(view* v, const view_cfg* cfg, sim* s, mmc_err* e) {
  memset(v, 0, sizeof *v);
  v->cfg = *cfg;
  v->s = s;
  v->real_speed = 1.0;
  view_ctl_init(&v->ctl, cfg->hud);
  if (cfg->width_px < MMC_RENDER_MIN_PX || cfg->width_px > MMC_RENDER_MAX_PX || cfg->height_px < MMC_RENDER_MIN_PX ||
      cfg->height_px > MMC_RENDER_MAX_PX)
    return mmc_err_set(e, MMC_ERR_INPUT, "--size %dx%d: width and height must be in [%d, %d]", cfg->width_px,
                       cfg->height_px, MMC_RENDER_MIN_PX, MMC_RENDER_MAX_PX);
  v->vehicle_body = mj_name2id(s->m, mjOBJ_BODY, "vehicle");
  if (v->vehicle_body < 0) return mmc_err_set(e, MMC_ERR_INPUT, "%s: the model has no body 'vehicle'", s->sc->model_path);
  if (!glfwInit())
    return mmc_err_set(e, MMC_ERR_TOOL,
                       "cannot open a window (no display?): under a virtual X server run it as xvfb-run -a -s "
                       "\"-screen 0 1280x1024x24\" mmcsim view ... (Debian: xvfb)");
  v->glfw_up = 1;
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_VISIBLE, 1);
  v->win = glfwCreateWindow(cfg->width_px, cfg->height_px, cfg->title ? cfg->title : "mmcsim view", NULL, NULL);
  if (!v->win)
    return mmc_err_set(e, MMC_ERR_TOOL,
                       "cannot create an OpenGL window of %dx%d (a virtual X server needs a 24-bit screen: xvfb-run "
                       "-s \"-screen 0 1280x1024x24\")",
                       cfg->width_px, cfg->height_px);
  glfwMakeContextCurrent(v->win);
  glfwSwapInterval(1);
  mjv_defaultCamera(&v->cam);
  mjv_defaultOption(&v->opt);
  mjv_defaultPerturb(&v->pert);
  mjv_defaultScene(&v->scn);
  mjr_defaultContext(&v->con);
  mjv_makeScene(s->m, &v->scn, SCENE_GEOMS);
  /* the HUD's eleven lines take the bottom-left corner of a 640x480 window at the normal font */
  mjr_makeContext(s->m, &v->con, cfg->height_px >= 700 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  v->gl_made = 1;
  v->cam.type = mjCAMERA_TRACKING;
  v->cam.trackbodyid = v->vehicle_body;
  v->cam.azimuth = CAM_AZIMUTH_DEG;
  v->cam.elevation = CAM_ELEVATION_DEG;
  v->cam.distance = CAM_DISTANCE_M;
  mju_copy3(v->cam.lookat, s->d->xpos + 3 * v->vehicle_body);
  glfwGetCursorPos(v->win, &v->last_x, &v->last_y); /* then kept by the motion events */
  glfwSetWindowUserPointer(v->win, v);
  glfwSetKeyCallback(v->win, on_key);
  glfwSetMouseButtonCallback(v->win, on_button);
  glfwSetCursorPosCallback(v->win, on_move);
  glfwSetScrollCallback(v->win, on_scroll);
  snprintf(v->status, sizeof v->status, "running");
  sim_hooks h = {.name = "view HUD", .ctx = v, .after_kinematics = hud_after_kinematics};
  sim_hooks pull = view_pull_hook(v);
  return sim_hook_add(s, &h, e) == 0 ? sim_hook_add(s, &pull, e) : -1;
}

/* The status line: how the run goes, the speed, what the last key did. */
static void make_status(view* v, const char* ended) {
  char speed[64] = "";
  if (!ended && !v->ctl.paused) {
    if (fabs(v->real_speed - v->ctl.speed) > 0.1 * v->ctl.speed)
      snprintf(speed, sizeof speed, "x%g asked, x%.2f reached", v->ctl.speed, v->real_speed);
    else
      snprintf(speed, sizeof speed, "x%g real time", v->ctl.speed);
  }
  snprintf(v->status, sizeof v->status, "%.200s%s%s%.150s%s", ended ? ended : v->ctl.paused ? "paused" : "running ",
           speed, v->ctl.said[0] ? "; " : "", v->ctl.said, v->perturbed ? "; pulled by the mouse" : "");
}

/* Draw the scene of d, the HUD and the help. */
static void draw(view* v) {
  int fw, fh;
  glfwGetFramebufferSize(v->win, &fw, &fh);
  mjrRect vp = {0, 0, fw, fh};
  /* MuJoCo 2.2.2's tracking camera moves its look-at a fifth of the way to the body per update (so
   * per frame: the picture would depend on the frame rate); put it there, as render/ does */
  if (v->cam.type == mjCAMERA_TRACKING) mju_copy3(v->cam.lookat, v->s->d->subtree_com + 3 * v->vehicle_body);
  mjv_updateScene(v->s->m, v->s->d, &v->opt, &v->pert, &v->cam, mjCAT_ALL, &v->scn);
  mmc_render_mark_masses(v->s->m, v->s->d, &v->scn);
  mjr_render(vp, &v->scn, &v->con);
  if (v->ctl.hud) {
    if (v->ended || v->ctl.paused) sim_hud_make(&v->hud, v->s, v->status); /* no tick to make it */
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, vp, v->hud.labels, v->hud.values, &v->con);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, vp, k_help, NULL, &v->con);
  }
}

static int screenshot(view* v, mmc_err* e) {
  int fw, fh;
  glfwGetFramebufferSize(v->win, &fw, &fh);
  unsigned char* rgb = malloc(3u * (size_t)fw * (size_t)fh);
  if (!rgb) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for a %dx%d screenshot", fw, fh);
  mjrRect vp = {0, 0, fw, fh};
  mjr_readPixels(rgb, NULL, vp, &v->con);
  char err[600];
  int rc = mmc_png_write_rgb(v->cfg.screenshot, rgb, fw, fh, 1, err, sizeof err); /* mjr_readPixels: bottom row first */
  free(rgb);
  return rc == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "--screenshot: %s", err);
}

/* One tick; the end of the run noted.  0, or -1 with e. */
static int tick(view* v, mmc_err* e) {
  int t = sim_tick(v->s, e);
  if (t < 0) return -1;
  if (t == 0) v->ended = 1;
  return 0;
}

/* The simulated time reached quit_after_s. */
static int at_quit_time(const view* v) { return v->cfg.quit_after_s >= 0 && v->s->d->time >= v->cfg.quit_after_s - 1e-9; }

int view_run(view* v, const char* out_dir, sim_result* r, mmc_err* e) {
  sim* s = v->s;
  memset(r, 0, sizeof *r);
  if (sim_begin(s, out_dir, 0, 0, e) != 0) {
    sim_end(s, 1, r, NULL);
    return -1;
  }
  double T_s = s->p.T_s, budget_s = 0.0, prev = mmc_now_s(), sim_prev = s->d->time, wall_acc = 0.0;
  int rc = 0;
  while (!v->ctl.quit && !glfwWindowShouldClose(v->win)) {
    glfwPollEvents();
    double now = mmc_now_s(), dt = now - prev;
    prev = now;
    if (!v->ended && !v->ctl.paused && !at_quit_time(v)) {
      budget_s += dt * v->ctl.speed;
      if (budget_s > VIEW_LAG_MAX_S) budget_s = VIEW_LAG_MAX_S; /* the machine is slower than asked */
      while (rc == 0 && budget_s >= T_s && !v->ended && !at_quit_time(v)) {
        rc = tick(v, e);
        budget_s -= T_s;
      }
    } else {
      budget_s = 0.0;
    }
    if (rc == 0 && v->ctl.step_once && !v->ended) rc = tick(v, e);
    v->ctl.step_once = 0;
    if (rc != 0) break;
    wall_acc += dt;
    if (wall_acc >= 0.5) { /* the speed reached, over half a second */
      v->real_speed = (s->d->time - sim_prev) / wall_acc;
      sim_prev = s->d->time;
      wall_acc = 0.0;
    }
    char ended[360];
    if (v->ended) snprintf(ended, sizeof ended, "ended: %s", s->run.res.status);
    make_status(v, v->ended ? ended : NULL);
    int quitting = at_quit_time(v) || (v->ended && v->cfg.quit_after_s >= 0) || v->ctl.quit ||
                   glfwWindowShouldClose(v->win);
    draw(v);
    if (quitting) {
      if (v->cfg.screenshot) rc = screenshot(v, e);
      v->ctl.quit = 1;
    }
    glfwSwapBuffers(v->win);
  }
  if (rc != 0) {
    sim_end(s, 1, r, NULL);
    return -1;
  }
  int ended = v->ended;
  double t_end = s->d->time;
  if (sim_end(s, 0, r, e) != 0) return -1;
  if (!ended)
    snprintf(r->status, sizeof r->status, "stopped in the viewer at t = %.3f s (of %.3f s)", t_end,
             (double)s->n_ticks * s->p.T_s);
  if (v->pulls > 0) { /* the log is no longer the scenario's: say where the mouse acted */
    const char* body = mj_id2name(s->m, mjOBJ_BODY, v->pull_body);
    double off_s = v->pert.active ? t_end : v->pull_off_s;
    size_t n = strlen(r->status);
    snprintf(r->status + n, sizeof r->status - n, "; pulled by the mouse (body %.40s) from t = %.3f s to %.3f s%s",
             body ? body : "?", v->pull_on_s, off_s, v->pulls > 1 ? " in several drags" : "");
  }
  return 0;
}

void view_close(view* v) {
  if (v->gl_made) {
    mjr_freeContext(&v->con);
    mjv_freeScene(&v->scn);
    v->gl_made = 0;
  }
  if (v->win) glfwDestroyWindow(v->win);
  v->win = NULL;
  if (v->glfw_up) glfwTerminate();
  v->glfw_up = 0;
}
