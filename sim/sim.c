#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_time.h"
#include "mmc_units.h"
#include "sim_modules.h"
#include "sim_stop.h"

/* ZYX Euler angles (roll about x, pitch about y, yaw about z) to a quaternion
 * (w, x, y, z): q = q_z(yaw) q_y(pitch) q_x(roll). */
static void euler_to_quat(double roll, double pitch, double yaw, double q[4]) {
  double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
  double cp = cos(0.5 * pitch), sp = sin(0.5 * pitch);
  double cy = cos(0.5 * yaw), sy = sin(0.5 * yaw);
  q[0] = cy * cp * cr + sy * sp * sr;
  q[1] = cy * cp * sr - sy * sp * cr;
  q[2] = cy * sp * cr + sy * cp * sr;
  q[3] = sy * cp * cr - cy * sp * sr;
}

/* The mass servo (the plugin's PD force, explicit) under MuJoCo's Euler step (velocity, then position
 * with the new velocity) on x'' = -w^2 x - 2 zeta w x' with h = w dt: the step matrix has det
 * 1 - 2 zeta h and trace 2 - h^2 - 2 zeta h, stable (Jury) iff h < 2 (sqrt(zeta^2 + 1) - zeta) (0.925
 * at zeta 0.85).  Beyond it the masses chatter between their rails, bounded by the force limit, and
 * the run would end "ok" with a meaningless result: refuse it.  where: the scenario, or NULL. */
static int check_servo_step(const char* where, double timestep_s, const mmc_params* p, mmc_err* e) {
  double z = p->zeta_mm, h = p->omega_mm * timestep_s;
  double h_max = 2.0 * (sqrt(z * z + 1.0) - z);
  if (h < h_max) return 0;
  return mmc_err_set(e, MMC_ERR_INPUT,
                     "%s%stimestep_s = %g s is too coarse for the mass servo: omega_mm * timestep_s = %g >= %.4g, the "
                     "stability limit of MuJoCo's Euler step on it (2 (sqrt(zeta_mm^2 + 1) - zeta_mm), zeta_mm = %g); "
                     "use timestep_s < %.3g s",
                     where ? where : "", where ? ": " : "", timestep_s, h, h_max, z, h_max / p->omega_mm);
}

/* A free joint (flight), or the gimbal testbed's hinges, as the kind requires (models: SIM_MODEL_*). */
static int check_mounting(sim* s, const char* where, const char* kind, unsigned models, const char* model_path,
                          mmc_err* e) {
  s->gimbal = mmc_gimbal_find(s->m, &s->g) == 0;
  if (!(models & SIM_MODEL_FREE) && !s->gimbal)
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s: kind %s needs a gimbal testbed model (hinges 'gimbal_pitch', 'gimbal_roll', see "
                       "models/mmc_gimbal.xml); %s is not one",
                       where, kind, model_path);
  if (s->v.jnt_free < 0 && !(s->gimbal && (models & SIM_MODEL_GIMBAL)))
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: kind %s needs a free joint on body 'vehicle' (model %s has none%s)",
                       where, kind, model_path, s->gimbal ? "; it is a gimbal testbed: use kind gimbal_steps" : "");
  s->free_qpos = s->v.jnt_free >= 0 ? s->m->jnt_qposadr[s->v.jnt_free] : -1;
  return 0;
}

/* What every simulation needs: the working model edited to p with the step timestep_s, the vehicle
 * and its mounting, the plugin, the data. */
static int open_physics(sim* s, const sim_model* mdl, double timestep_s, const char* where, const char* kind,
                        unsigned models, mjModel* m_work, mjData* d_work, mmc_err* e) {
  char lerr[512] = "";
  if (check_servo_step(where, timestep_s, &s->p, e) != 0) return -1;
  s->steps_per_tick = (int)floor(s->p.T_s / timestep_s + 0.5);
  s->m = m_work ? mj_copyModel(m_work, mdl->m) : mj_copyModel(NULL, mdl->m);
  s->own_m = m_work == NULL;
  if (!s->m) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for a copy of %s", mdl->path);
  s->m->opt.timestep = timestep_s;
  if (mmc_model_apply(s->m, &s->p, lerr, sizeof lerr) != 0 || mmc_vehicle_find(s->m, &s->v, lerr, sizeof lerr) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: %s", mdl->path, lerr);
  if (check_mounting(s, where, kind, models, mdl->path, e) != 0) return -1;
  s->plugin = mmc_plugin_attach(s->m, &s->p, lerr, sizeof lerr);
  if (!s->plugin) return mmc_err_set(e, MMC_ERR_INPUT, "%s: plugin: %s", mdl->path, lerr);
  s->d = d_work ? d_work : mj_makeData(s->m);
  s->own_d = d_work == NULL;
  if (!s->d) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the simulation's data");
  return 0;
}

int sim_open_bare(sim* s, const sim_model* mdl, const mmc_params* p, double timestep_s, unsigned models,
                  const char* what, mmc_err* e) {
  memset(s, 0, sizeof *s);
  s->p = *p;
  double n = p->T_s / timestep_s;
  if (!(timestep_s > 0.0) || timestep_s > p->T_s) {
    mmc_err_set(e, MMC_ERR_INPUT, "timestep_s = %g must be in (0, T_s = %g]", timestep_s, p->T_s);
  } else if (fabs(n - floor(n + 0.5)) > 1e-9 * n) {
    mmc_err_set(e, MMC_ERR_INPUT, "T_s = %g is not an integer multiple of timestep_s = %g", p->T_s, timestep_s);
  } else if (open_physics(s, mdl, timestep_s, what, what, models, NULL, NULL, e) == 0) {
    return 0;
  }
  sim_close(s);
  return -1;
}

int sim_open(sim* s, const sim_scenario* sc, const sim_model* mdl, const mmc_params* p, mjModel* m_work,
             mjData* d_work, mmc_err* e) {
  memset(s, 0, sizeof *s);
  s->sc = sc;
  s->p = *p;
  if (sim_scenario_check_timing(sc, s->p.T_s, e) != 0) goto fail;
  s->n_ticks = (long)floor(sc->duration_s / s->p.T_s + 1e-9);
  if (open_physics(s, mdl, sc->timestep_s, sc->path, sc->kind_name, sc->models, m_work, d_work, e) != 0) goto fail;
  s->law = sc->controller;
  s->ctl = calloc(1, s->law->state_size);
  if (!s->ctl) {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the controller");
    goto fail;
  }
  ctl_law_env env = {.height_locked = s->gimbal, .yaw_locked = s->gimbal}; /* the testbed locks both */
  s->law->init(s->ctl, &s->p, &env);
  for (int i = 0; i < sim_module_count(); i++) { /* what the scenario's blocks add (sensors, ...) */
    const sim_module* mod = sim_module_at(i);
    int present = 0;
    const void* cfg = sim_scenario_block(sc, mod->block, &present);
    if (present && mod->attach(s, cfg, e) != 0) goto fail;
  }
  /* A data of the run's own is put in the initial state now; a borrowed one (a sweep worker's)
   * is reset by sim_begin only (resetting twice would clear the 1.3 MB of mjData twice per case). */
  if (s->own_d) sim_reset(s);
  return 0;
fail:
  sim_close(s);
  return -1;
}

void sim_close(sim* s) {
  if (s->run.log) {
    sim_log_abort(s->run.log);
    free(s->run.log);
  }
  sim_result_free(&s->run.res);
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].close) s->hooks[i].close(s->hooks[i].ctx);
  s->n_hooks = 0;
  if (s->plugin) mmc_plugin_detach(s->plugin);
  if (s->d && s->own_d) mj_deleteData(s->d);
  if (s->m && s->own_m) mj_deleteModel(s->m);
  free(s->ctl);
  s->run.log = NULL;
  s->plugin = NULL;
  s->d = NULL;
  s->m = NULL;
  s->ctl = NULL;
}

int sim_hook_add(sim* s, const sim_hooks* h, mmc_err* e) {
  if (s->n_hooks == SIM_HOOKS_MAX)
    return mmc_err_set(e, MMC_ERR_INTERNAL, "more than %d simulation hooks (%s)", SIM_HOOKS_MAX, h->name ? h->name : "?");
  s->hooks[s->n_hooks++] = *h;
  return 0;
}

int sim_hook_count(const sim* s) { return s->n_hooks; }

void sim_hooks_keep(sim* s, int n) {
  for (int i = n; i < s->n_hooks; i++)
    if (s->hooks[i].close) s->hooks[i].close(s->hooks[i].ctx);
  if (n >= 0 && n < s->n_hooks) s->n_hooks = n;
}

ctl_flight* sim_flight(sim* s) { return s->law && s->law->flight ? s->ctl : NULL; }

void sim_reset(sim* s) {
  const sim_scenario* sc = s->sc;
  mj_resetData(s->m, s->d);
  if (s->free_qpos >= 0) {
    double* q = s->d->qpos + s->free_qpos;
    q[2] = sc->init_height_m; /* x, y as in the model */
    euler_to_quat(sc->init_euler_deg[0] / MMC_DEG_PER_RAD, sc->init_euler_deg[1] / MMC_DEG_PER_RAD,
                  sc->init_euler_deg[2] / MMC_DEG_PER_RAD, q + 3);
  } else if (s->gimbal) { /* the hinge angles are the Euler pitch and roll; yaw is locked at 0 */
    s->d->qpos[s->g.qpos_roll] = sc->init_euler_deg[0] / MMC_DEG_PER_RAD;
    s->d->qpos[s->g.qpos_pitch] = sc->init_euler_deg[1] / MMC_DEG_PER_RAD;
  }
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].reset) s->hooks[i].reset(s->hooks[i].ctx, s);
  mmc_state_set_rotors(s->d, &s->v, mmc_params_hover_omega(&s->p));
  mj_forward(s->m, s->d);
  s->law->reset(s->ctl);
  s->run.ref_hold_mask = 0;
}

int sim_set_ref(sim* s, int axis, double value, mmc_err* e) {
  /* the scenario's own ranges: roll and pitch (-80, 80) deg (the divergence bound), yaw [-180, 180] deg,
   * height [-1e4, 1e4] m */
  static const double k_lim[SIM_AXIS_COUNT] = {80.0, 80.0, 180.0, 1.0e4};
  if (axis < 0 || axis >= SIM_AXIS_COUNT)
    return mmc_err_set(e, MMC_ERR_INPUT, "reference axis %d: allowed 0..%d", axis, SIM_AXIS_COUNT - 1);
  int open = axis <= SIM_AXIS_PITCH;
  if (!(open ? fabs(value) < k_lim[axis] : fabs(value) <= k_lim[axis]))
    return mmc_err_set(e, MMC_ERR_INPUT, "reference %g is out of range (allowed %c-%g, %g%c %s)", value, open ? '(' : '[',
                       k_lim[axis], k_lim[axis], open ? ')' : ']', axis == SIM_AXIS_HEIGHT ? "m" : "deg");
  s->run.ref_hold[axis] = value;
  s->run.ref_hold_mask |= 1u << axis;
  return 0;
}

/* First non-finite entry of x[0..n), or -1. */
static int first_bad(const mjtNum* x, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(x[i])) return i;
  return -1;
}

static const char* const k_warn_name[mjNWARNING] = {
    "mjWARN_INERTIA (singular inertia)", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL",    "mjWARN_VGEOMFULL",
    "mjWARN_BADQPOS (bad qpos)",         "mjWARN_BADQVEL (bad qvel)", "mjWARN_BADQACC (bad qacc)",
    "mjWARN_BADCTRL (bad ctrl)"};

/* Divergence check of one tick: 1 with a message, or 0. */
static int diverged(const sim* s, const mmc_state* st, double t, char* msg, size_t msgsz) {
  const mjModel* m = s->m;
  const mjData* d = s->d;
  const int* warn0 = s->run.warn0;
  int i;
  if ((i = first_bad(d->qpos, m->nq)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: qpos[%d] = %g", t, i, d->qpos[i]), 1;
  if ((i = first_bad(d->qvel, m->nv)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: qvel[%d] = %g", t, i, d->qvel[i]), 1;
  if ((i = first_bad(d->act, m->na)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: act[%d] = %g", t, i, d->act[i]), 1;
  for (i = 0; i < mjNWARNING; i++)
    if (d->warning[i].number > warn0[i])
      return snprintf(msg, msgsz, "diverged at t = %.3f s: MuJoCo warning %s (info %d)", t, k_warn_name[i],
                      d->warning[i].lastinfo),
             1;
  static const char* const axis[2] = {"roll", "pitch"};
  for (i = 0; i < 2; i++)
    if (!(fabs(st->euler_rad[i]) * MMC_DEG_PER_RAD <= SIM_DIVERGE_ANGLE_DEG))
      return snprintf(msg, msgsz, "diverged at t = %.3f s: %s = %.1f deg beyond +-%g deg", t, axis[i],
                      st->euler_rad[i] * MMC_DEG_PER_RAD, SIM_DIVERGE_ANGLE_DEG),
             1;
  static const char* const rate[3] = {"roll rate p", "pitch rate q", "yaw rate r"};
  for (i = 0; i < 3; i++)
    if (!(fabs(st->rate_b_rad_s[i]) * MMC_DEG_PER_RAD <= SIM_DIVERGE_RATE_DEG_S))
      return snprintf(msg, msgsz, "diverged at t = %.3f s: %s = %.0f deg/s beyond +-%g deg/s", t, rate[i],
                      st->rate_b_rad_s[i] * MMC_DEG_PER_RAD, SIM_DIVERGE_RATE_DEG_S),
             1;
  return 0;
}

static void fill_row(sim_log_row* r, double t, const mmc_state* st, const double ref[SIM_AXIS_COUNT],
                     const ctl_flight_output* out) {
  r->t_s = t;
  r->roll_deg = st->euler_rad[0] * MMC_DEG_PER_RAD;
  r->pitch_deg = st->euler_rad[1] * MMC_DEG_PER_RAD;
  r->yaw_deg = st->euler_rad[2] * MMC_DEG_PER_RAD;
  r->p_deg_s = st->rate_b_rad_s[0] * MMC_DEG_PER_RAD;
  r->q_deg_s = st->rate_b_rad_s[1] * MMC_DEG_PER_RAD;
  r->r_deg_s = st->rate_b_rad_s[2] * MMC_DEG_PER_RAD;
  r->roll_ref_deg = ref[SIM_AXIS_ROLL];
  r->pitch_ref_deg = ref[SIM_AXIS_PITCH];
  r->yaw_ref_deg = ref[SIM_AXIS_YAW];
  r->height_ref_m = ref[SIM_AXIS_HEIGHT];
  r->p_ref_deg_s = out->rate_ref_rad_s[0] * MMC_DEG_PER_RAD;
  r->q_ref_deg_s = out->rate_ref_rad_s[1] * MMC_DEG_PER_RAD;
  r->pos_x_m = st->pos_w_m[0];
  r->pos_y_m = st->pos_w_m[1];
  r->pos_z_m = st->pos_w_m[2];
  r->vel_z_m_s = st->vel_w_m_s[2];
  r->mass1_m = st->mass_pos_m[0];
  r->mass2_m = st->mass_pos_m[1];
  r->mass3_m = st->mass_pos_m[2];
  r->mass4_m = st->mass_pos_m[3];
  r->mass1_ref_m = out->mass_ref_m[0];
  r->mass2_ref_m = out->mass_ref_m[1];
  r->mass3_ref_m = out->mass_ref_m[2];
  r->mass4_ref_m = out->mass_ref_m[3];
  r->omega1_rad_s = st->omega_rad_s[0];
  r->omega2_rad_s = st->omega_rad_s[1];
  r->omega3_rad_s = st->omega_rad_s[2];
  r->omega4_rad_s = st->omega_rad_s[3];
  r->omega1_ref_rad_s = out->omega_ref_rad_s[0];
  r->omega2_ref_rad_s = out->omega_ref_rad_s[1];
  r->omega3_ref_rad_s = out->omega_ref_rad_s[2];
  r->omega4_ref_rad_s = out->omega_ref_rad_s[3];
  r->thrust1_n = st->thrust_n[0];
  r->thrust2_n = st->thrust_n[1];
  r->thrust3_n = st->thrust_n[2];
  r->thrust4_n = st->thrust_n[3];
}

int sim_begin(sim* s, const char* out_dir, int keep_rows, long n_ticks, mmc_err* e) {
  struct sim_run_state* r = &s->run;
  sim_result_free(&r->res);
  if (r->log) {
    sim_log_abort(r->log);
    free(r->log);
  }
  memset(r, 0, sizeof *r);
  sim_reset(s);
  snprintf(r->res.status, sizeof r->res.status, "ok");
  r->n_ticks = n_ticks > 0 ? n_ticks : s->n_ticks;
  size_t cap = (size_t)r->n_ticks + 1;
  if (keep_rows && !(r->res.rows = calloc(cap, sizeof *r->res.rows)))
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %zu log rows", cap);
  if (out_dir) { /* heap: it holds its 64 kB stdio buffer */
    char lerr[1024];
    r->log = malloc(sizeof *r->log);
    if (!r->log) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the log");
    if (sim_log_open(r->log, out_dir, lerr, sizeof lerr) != 0) {
      free(r->log);
      r->log = NULL;
      return mmc_err_set(e, MMC_ERR_IO, "%s", lerr);
    }
  }
  for (int i = 0; i < mjNWARNING; i++) r->warn0[i] = s->d->warning[i].number;
  r->active = 1;
  r->t0_wall_s = mmc_now_s();
  return 0;
}

/* The run ends at this tick. */
static int end_tick(sim* s) {
  s->run.done = 1;
  return 0;
}

int sim_tick(sim* s, mmc_err* e) {
  struct sim_run_state* r = &s->run;
  if (!r->active || r->done) return 0;
  const sim_scenario* sc = s->sc;
  mjModel* m = s->m;
  mjData* d = s->d;
  long k = r->k;
  double t = (double)k * s->p.T_s;
  mj_step1(m, d); /* kinematics of the current state, for the sensors */
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].after_kinematics && s->hooks[i].after_kinematics(s->hooks[i].ctx, s, t, e) != 0) return -1;
  mmc_state st;
  double ref[SIM_AXIS_COUNT];
  mmc_state_read(m, d, &s->v, &s->p, &st);
  sim_scenario_refs_at(sc, t, ref);
  for (int a = 0; a < SIM_AXIS_COUNT; a++)
    if (r->ref_hold_mask & (1u << a)) ref[a] = r->ref_hold[a];
  ctl_flight_input in;
  ctl_flight_output out;
  memset(&in, 0, sizeof in);
  memset(&out, 0, sizeof out);
  for (int a = 0; a < 3; a++) {
    in.euler_rad[a] = st.euler_rad[a];
    in.rate_b_rad_s[a] = st.rate_b_rad_s[a];
    in.ref_euler_rad[a] = ref[a] / MMC_DEG_PER_RAD;
  }
  in.height_m = st.pos_w_m[2];
  in.vz_m_s = st.vel_w_m_s[2];
  in.ref_height_m = ref[SIM_AXIS_HEIGHT];
  sim_tick_info tk = {.k = k, .t_s = t, .st = &st, .ref = ref};
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].before_control && s->hooks[i].before_control(s->hooks[i].ctx, s, &tk, &in, e) != 0) return -1;
  s->law->step(s->ctl, &in, &out);
  mmc_command_write(d, &s->v, out.mass_ref_m, out.omega_ref_rad_s);
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].after_control && s->hooks[i].after_control(s->hooks[i].ctx, s, &tk, &out, e) != 0) return -1;

  sim_result* res = &r->res;
  sim_log_row* row = res->rows ? &res->rows[res->n_rows] : &r->last;
  fill_row(row, t, &st, ref, &out);
  if (res->rows) {
    res->n_rows++;
    r->last = *row;
  }
  if (r->log && sim_log_append(r->log, row) != 0) r->io_error = 1;
  res->t_end_s = t;
  r->k = k + 1;
  if (diverged(s, &st, t, res->status, sizeof res->status)) {
    res->diverged = 1;
    res->end = MMC_ERR_DIVERGED;
    return end_tick(s);
  }
  if (sim_stop_requested()) { /* stop at this tick; the log keeps it and says why */
    int sig = sim_stop_requested();
    snprintf(res->status, sizeof res->status, "interrupted by %s at t = %.3f s", sim_signal_name(sig), t);
    res->diverged = 1; /* stopped early */
    res->end = MMC_ERR_INTERRUPTED;
    res->signal = sig;
    return end_tick(s);
  }
  if (k == r->n_ticks || r->io_error) return end_tick(s);
  for (int j = 0; j < s->steps_per_tick; j++) {
    double tj = t + j * sc->timestep_s;
    for (int i = 0; i < s->n_hooks; i++)
      if (s->hooks[i].substep && s->hooks[i].substep(s->hooks[i].ctx, s, tj, e) != 0) return -1;
    if (j == 0)
      mj_step2(m, d);
    else
      mj_step(m, d);
  }
  res->physics_steps += s->steps_per_tick;
  return 1;
}

const sim_log_row* sim_last_row(const sim* s) { return &s->run.last; }

int sim_end(sim* s, int aborted, sim_result* out, mmc_err* e) {
  struct sim_run_state* r = &s->run;
  memset(out, 0, sizeof *out);
  r->res.wall_s = mmc_now_s() - r->t0_wall_s;
  int rc = 0;
  if (r->log) {
    char lerr[1024];
    if (aborted) {
      sim_log_abort(r->log);
    } else if (r->io_error) {
      sim_log_abort(r->log);
      mmc_err_set(e, MMC_ERR_IO, "error writing the log '%s'", r->log->file.path);
      rc = -1;
    } else if (sim_log_close(r->log, r->res.status, lerr, sizeof lerr) != 0) {
      mmc_err_set(e, MMC_ERR_IO, "%s", lerr);
      rc = -1;
    }
    free(r->log);
    r->log = NULL;
  }
  r->active = 0;
  if (rc != 0 || aborted) {
    sim_result_free(&r->res);
    return rc;
  }
  *out = r->res;
  memset(&r->res, 0, sizeof r->res);
  return 0;
}

static int run(sim* s, const char* out_dir, int keep_rows, long n_ticks, sim_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  if (sim_begin(s, out_dir, keep_rows, n_ticks, e) != 0) {
    sim_end(s, 1, r, NULL);
    return -1;
  }
  int t;
  while ((t = sim_tick(s, e)) > 0) {
  }
  if (t < 0) {
    sim_end(s, 1, r, NULL);
    return -1;
  }
  return sim_end(s, 0, r, e);
}

int sim_run(sim* s, const char* out_dir, sim_result* r, mmc_err* e) { return run(s, out_dir, 1, 0, r, e); }

int sim_run_for(sim* s, long n_ticks, int keep_rows, sim_result* r, mmc_err* e) {
  return run(s, NULL, keep_rows, n_ticks, r, e);
}

void sim_result_free(sim_result* r) {
  free(r->rows);
  r->rows = NULL;
  r->n_rows = 0;
}

/* 1 if body b is b0 or below it. */
static int in_subtree(const mjModel* m, int b, int b0) {
  while (b > 0 && b != b0) b = m->body_parentid[b];
  return b == b0;
}

void sim_vehicle_inertia(const mjModel* m, const mjData* d, const mmc_vehicle* v, double* mass_kg,
                         double inertia_b[9]) {
  int b0 = v->body;
  double mt = 0.0, com[3] = {0, 0, 0};
  for (int b = 1; b < m->nbody; b++) {
    if (!in_subtree(m, b, b0)) continue;
    mt += m->body_mass[b];
    for (int k = 0; k < 3; k++) com[k] += m->body_mass[b] * d->xipos[3 * b + k];
  }
  for (int k = 0; k < 3; k++) com[k] /= mt;
  double I[9] = {0};
  for (int b = 1; b < m->nbody; b++) {
    if (!in_subtree(m, b, b0)) continue;
    const double* R = d->ximat + 9 * b; /* principal inertia frame to world */
    const double* dI = m->body_inertia + 3 * b;
    double rr[3] = {d->xipos[3 * b] - com[0], d->xipos[3 * b + 1] - com[1], d->xipos[3 * b + 2] - com[2]};
    double r2 = rr[0] * rr[0] + rr[1] * rr[1] + rr[2] * rr[2];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double rot = 0.0;
        for (int k = 0; k < 3; k++) rot += R[3 * i + k] * dI[k] * R[3 * j + k];
        I[3 * i + j] += rot + m->body_mass[b] * ((i == j ? r2 : 0.0) - rr[i] * rr[j]);
      }
  }
  /* world to the rigid body's frame: Rv^T I Rv */
  const double* Rv = d->xmat + 9 * b0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double acc = 0.0;
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) acc += Rv[3 * k + i] * I[3 * k + l] * Rv[3 * l + j];
      inertia_b[3 * i + j] = acc;
    }
  *mass_kg = mt;
}

