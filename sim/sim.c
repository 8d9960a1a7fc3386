#include "mmc_time.h"
#include "mmc_units.h"
#include "sim.h"

#include "sim_stop.h" /* [issue 7] stop on SIGINT / SIGTERM */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>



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

mjModel* sim_load_model(const char* path, char* err, size_t errsz) {
  char lerr[1024] = "";
  mjModel* m = mj_loadXML(path, NULL, lerr, sizeof lerr);
  if (!m) {
    for (char* c = lerr; *c; c++) /* [issue 7] MuJoCo's message spans lines: one line */
      if (*c == '\n') *c = (c[1] == '\0') ? '\0' : ' ';
    snprintf(err, errsz, "cannot load '%.500s': %.500s", path, lerr);
  }
  return m;
}

int sim_params_resolve(const sim_scenario* sc, mmc_params* p, const char* const* sets, int n_sets, char* err,
                   size_t errsz) {
  char lerr[512] = "";
  sim_scenario_apply_params(sc, p);
  for (int i = 0; i < n_sets; i++) {
    if (mmc_params_set_assignment(p, sets[i], lerr, sizeof lerr) != 0) {
      snprintf(err, errsz, "%s", lerr);
      return -1;
    }
  }
  if (mmc_params_validate(p, lerr, sizeof lerr) != 0) {
    /* [issue 7] name the line of a parameter of the message that the scenario sets */
    int line = 0;
    const char* name = NULL;
    for (int i = 0; i < mmc_param_count() && !line; i++) {
      if (!sc->param_set[i]) continue;
      char pat[80];
      snprintf(pat, sizeof pat, "%s = ", mmc_param_table()[i].name);
      for (const char* q = strstr(lerr, pat); q && !line; q = strstr(q + 1, pat))
        if (q == lerr || q[-1] == ' ') {
          name = mmc_param_table()[i].name;
          line = sim_scenario_key_line(sc, "params", name);
        }
    }
    if (line > 0)
      snprintf(err, errsz, "%s:%d: params.%s: %s (after the scenario's params: and --set)", sc->path, line, name,
               lerr);
    else
      snprintf(err, errsz, "%s (after the scenario's params: and --set): %s", sc->path, lerr);
    return -1;
  }
  return 0;
}

int sim_open(sim* s, const sim_scenario* sc, const char* const* sets, int n_sets, char* err,
                 size_t errsz) {
  memset(s, 0, sizeof *s);
  char lerr[1024] = "";
  mjModel* m = sim_load_model(sc->model_path, lerr, sizeof lerr);
  if (!m) {
    snprintf(err, errsz, "%s: model: %s", sc->path, lerr);
    return -1;
  }
  mmc_params p;
  if (mmc_params_from_model(m, &p, lerr, sizeof lerr) != 0) {
    snprintf(err, errsz, "%s: %s", sc->model_path, lerr);
    mj_deleteModel(m);
    return -1;
  }
  if (sim_params_resolve(sc, &p, sets, n_sets, err, errsz) != 0) {
    mj_deleteModel(m);
    return -1;
  }
  return sim_open_on(s, sc, m, NULL, &p, err, errsz);
}

int sim_open_on(sim* s, const sim_scenario* sc, mjModel* m, mjData* d, const mmc_params* p, char* err,
                    size_t errsz) {
  memset(s, 0, sizeof *s);
  s->sc = sc;
  s->m = m;
  s->d = d;
  s->borrowed = d != NULL;
  s->p = *p;
  char lerr[512] = "";
  if (sim_scenario_check_timing(sc, s->p.T_s, err, errsz) != 0) goto fail;
  {
    /* The mass servo (the plugin's PD force, explicit) under MuJoCo's Euler step
     * (velocity, then position with the new velocity) on x'' = -w^2 x - 2 zeta w x'
     * with h = w dt: the step matrix has det 1 - 2 zeta h and trace 2 - h^2 - 2 zeta h,
     * stable (Jury) iff h < 2 (sqrt(zeta^2 + 1) - zeta) (0.925 at zeta 0.85).  Beyond
     * it the masses chatter between their rails, bounded by the force limit, and
     * the run would end "ok" with a meaningless result: refuse it. */
    double z = s->p.zeta_mm, h = s->p.omega_mm * sc->timestep_s;
    double h_max = 2.0 * (sqrt(z * z + 1.0) - z);
    if (!(h < h_max)) {
      snprintf(err, errsz,
               "%s: timestep_s = %g s is too coarse for the mass servo: omega_mm * timestep_s = %g >= %.4g, the "
               "stability limit of MuJoCo's Euler step on it (2 (sqrt(zeta_mm^2 + 1) - zeta_mm), zeta_mm = %g); "
               "use timestep_s < %.3g s",
               sc->path, sc->timestep_s, h, h_max, z, h_max / s->p.omega_mm);
      goto fail;
    }
  }
  s->steps_per_tick = (int)floor(s->p.T_s / sc->timestep_s + 0.5);
  s->n_ticks = (long)floor(sc->duration_s / s->p.T_s + 1e-9);

  s->m->opt.timestep = sc->timestep_s;
  if (mmc_model_apply(s->m, &s->p, lerr, sizeof lerr) != 0) {
    snprintf(err, errsz, "%s: %s", sc->model_path, lerr);
    goto fail;
  }
  if (mmc_vehicle_find(s->m, &s->v, lerr, sizeof lerr) != 0) {
    snprintf(err, errsz, "%s: %s", sc->model_path, lerr);
    goto fail;
  }
  /* [issue 5] a free joint (flight), or the gimbal testbed's hinges */
  s->gimbal = mmc_gimbal_find(s->m, &s->g) == 0;
  if (sc->kind == SIM_KIND_GIMBAL_STEPS && !s->gimbal) {
    snprintf(err, errsz, "%s: kind gimbal_steps needs a gimbal testbed model (hinges 'gimbal_pitch', 'gimbal_roll', "
             "see models/mmc_gimbal.xml); %s is not one", sc->path, sc->model_path);
    goto fail;
  }
  if (s->v.jnt_free < 0 && !(s->gimbal && sc->kind != SIM_KIND_FLIGHT)) {
    snprintf(err, errsz, "%s: kind %s needs a free joint on body 'vehicle' (model %s has none%s)", sc->path,
             sim_kind_name(sc->kind), sc->model_path, s->gimbal ? "; it is a gimbal testbed: use kind gimbal_steps" : "");
    goto fail;
  }
  s->free_qpos = s->v.jnt_free >= 0 ? s->m->jnt_qposadr[s->v.jnt_free] : -1;
  /* [/issue 5] */
  s->plugin = mmc_plugin_attach(s->m, &s->p, lerr, sizeof lerr);
  if (!s->plugin) {
    snprintf(err, errsz, "%s: plugin: %s", sc->model_path, lerr);
    goto fail;
  }
  if (!s->d) s->d = mj_makeData(s->m);
  if (!s->d) {
    snprintf(err, errsz, "mj_makeData failed");
    goto fail;
  }
  ctl_flight_cfg_from_params(&s->p, sc->controller == SIM_CTL_ROTOR ? CTL_ATT_ROTOR : CTL_ATT_MMC, &s->ctl_cfg);
  if (s->gimbal) { /* [issue 5] height and yaw are locked on the testbed */
    s->ctl_cfg.height_enabled = 0;
    s->ctl_cfg.yaw_enabled = 0;
  }
  {
    sim_sensors_cfg sc_cfg = sc->sensors; /* [issue 5] all zero without a sensors: block: the truth */
    sc_cfg.T_s = s->p.T_s;
    sc_cfg.seed = sc->seed;
    sim_sensors_init(&s->sensors, &sc_cfg);
  }
  ctl_flight_init(&s->ctl, &s->ctl_cfg);
  if (!s->borrowed) sim_reset(s);
  return 0;
fail:
  sim_close(s);
  return -1;
}

void sim_reset(sim* s) {
  const sim_scenario* sc = s->sc;
  mj_resetData(s->m, s->d);
  if (s->free_qpos >= 0) {
    double* q = s->d->qpos + s->free_qpos;
    q[2] = sc->init_height_m; /* x, y as in the model */
    euler_to_quat(sc->init_euler_deg[0] / MMC_DEG_PER_RAD, sc->init_euler_deg[1] / MMC_DEG_PER_RAD, sc->init_euler_deg[2] / MMC_DEG_PER_RAD, q + 3);
  } else if (s->gimbal) { /* [issue 5] the hinge angles are the Euler pitch and roll; yaw is locked at 0 */
    s->d->qpos[s->g.qpos_roll] = sc->init_euler_deg[0] / MMC_DEG_PER_RAD;
    s->d->qpos[s->g.qpos_pitch] = sc->init_euler_deg[1] / MMC_DEG_PER_RAD;
  }
  sim_sensors_reset(&s->sensors); /* [issue 5] same seed, same noise */
  mmc_state_set_rotors(s->d, &s->v, mmc_params_hover_omega(&s->p));
  mj_forward(s->m, s->d);
  ctl_flight_reset(&s->ctl);
}

void sim_close(sim* s) {
  if (s->plugin) mmc_plugin_detach(s->plugin);
  if (s->d && !s->borrowed) mj_deleteData(s->d);
  if (s->m && !s->borrowed) mj_deleteModel(s->m);
  s->plugin = NULL;
  s->d = NULL;
  s->m = NULL;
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
static int diverged(const sim* s, const mmc_state* st, const int warn0[mjNWARNING], double t, char* msg,
                    size_t msgsz) {
  const mjModel* m = s->m;
  const mjData* d = s->d;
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
  static const char* const rate[3] = {"roll rate p", "pitch rate q", "yaw rate r"}; /* [issue 7] */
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

int sim_run(sim* s, const char* out_dir, sim_result* r, char* err, size_t errsz) {
  memset(r, 0, sizeof *r);
  const sim_scenario* sc = s->sc;
  mjModel* m = s->m;
  mjData* d = s->d;
  sim_reset(s);

  size_t cap = (size_t)s->n_ticks + 1;
  r->rows = calloc(cap, sizeof *r->rows);
  if (!r->rows) {
    snprintf(err, errsz, "out of memory for %zu log rows", cap);
    return -1;
  }
  sim_log* log = NULL; /* heap: it holds its 64 kB stdio buffer */
  if (out_dir) {
    log = malloc(sizeof *log);
    if (!log || sim_log_open(log, out_dir, err, errsz) != 0) {
      if (!log) snprintf(err, errsz, "out of memory for the log");
      free(log);
      sim_result_free(r);
      return -1;
    }
  }

  int warn0[mjNWARNING];
  for (int i = 0; i < mjNWARNING; i++) warn0[i] = d->warning[i].number;
  mmc_state st;
  ctl_flight_input in;
  ctl_flight_output out;
  memset(&in, 0, sizeof in);
  memset(&out, 0, sizeof out);
  double ref[SIM_AXIS_COUNT];
  snprintf(r->status, sizeof r->status, "ok");

  double t0 = mmc_now_s();
  int io_error = 0, hook_error = 0;
  for (long k = 0; k <= s->n_ticks; k++) {
    double t = (double)k * s->p.T_s;
    mj_step1(m, d); /* kinematics of the current state, for the sensors */
    if (s->tick_hook && s->tick_hook(s->tick_ctx, s, t, err, errsz) != 0) { /* [issue 6] frames */
      hook_error = 1;
      break;
    }
    mmc_state_read(m, d, &s->v, &s->p, &st);
    sim_scenario_refs_at(sc, t, ref);
    for (int a = 0; a < 3; a++) {
      in.euler_rad[a] = st.euler_rad[a];
      in.rate_b_rad_s[a] = st.rate_b_rad_s[a];
      in.ref_euler_rad[a] = ref[a] / MMC_DEG_PER_RAD;
    }
    if (sc->sensors_on) /* [issue 5] the controller sees the measurements (the log keeps the truth) */
      sim_sensors_step(&s->sensors, st.euler_rad, st.rate_b_rad_s, st.mass_vel_m_s, in.euler_rad, in.rate_b_rad_s);
    in.height_m = st.pos_w_m[2];
    in.vz_m_s = st.vel_w_m_s[2];
    in.ref_height_m = ref[SIM_AXIS_HEIGHT];
    if (s->exp_hook && s->exp_hook->pre) s->exp_hook->pre(s->exp_hook->ctx, s, k, t, &in); /* [issue 4] */
    ctl_flight_step(&s->ctl, &in, &out);
    mmc_command_write(d, &s->v, out.mass_ref_m, out.omega_ref_rad_s);
    if (s->exp_hook && s->exp_hook->post) s->exp_hook->post(s->exp_hook->ctx, s, k, t, &st, &out); /* [issue 4] */

    sim_log_row* row = &r->rows[r->n_rows++];
    fill_row(row, t, &st, ref, &out);
    if (log && sim_log_append(log, row) != 0) io_error = 1;
    r->t_end_s = t;
    if (diverged(s, &st, warn0, t, r->status, sizeof r->status)) {
      r->diverged = 1;
      break;
    }
    if (sim_stop_requested()) { /* [issue 7] stop at this tick; the log keeps it and says why */
      int sig = sim_stop_requested();
      snprintf(r->status, sizeof r->status, "interrupted by %s at t = %.3f s", sim_signal_name(sig), t);
      r->diverged = 1; /* stopped early */
      break;
    }
    if (k == s->n_ticks || io_error) break;
    mj_step2(m, d);
    for (int j = 1; j < s->steps_per_tick; j++) mj_step(m, d);
    r->physics_steps += s->steps_per_tick;
  }
  r->wall_s = mmc_now_s() - t0;

  if (hook_error) { /* [issue 6] err holds the hook's message */
    if (log) {
      char e2[256];
      sim_log_close(log, "frame error", e2, sizeof e2);
      free(log);
    }
    sim_result_free(r);
    return -1;
  }
  if (log) {
    if (io_error) {
      snprintf(err, errsz, "error writing the log in '%s'", out_dir);
      char e2[256];
      sim_log_close(log, "write error", e2, sizeof e2);
      free(log);
      sim_result_free(r);
      return -1;
    }
    int rc = sim_log_close(log, r->status, err, errsz);
    free(log);
    if (rc != 0) {
      sim_result_free(r);
      return -1;
    }
  }
  return 0;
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

void sim_summary_from_result(sim_summary* sum, const sim_scenario* sc, const mmc_params* p, const sim_result* res,
                             const char* out_dir) {
  memset(sum, 0, sizeof *sum);
  sum->sc = sc;
  sum->params = *p;
  snprintf(sum->status, sizeof sum->status, "%s", res->status);
  sum->diverged = res->diverged;
  sum->t_end_s = res->t_end_s;
  sum->wall_s = res->wall_s;
  sum->physics_steps = res->physics_steps;
  if (out_dir) snprintf(sum->log_path, sizeof sum->log_path, "%s/log.csv", out_dir);
  sim_metrics_hold(res->rows, res->n_rows, &sum->hold);
  sum->n_steps = sim_metrics_steps(sc, res->rows, res->n_rows, p->dl, sum->steps, SIM_STEPS_MAX);
}

int sim_fly(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, sim_summary* sum,
            char* err, size_t errsz) {
  return sim_fly_hooked(sc, sets, n_sets, out_dir, NULL, NULL, sum, err, errsz);
}

int sim_fly_hooked(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir,
                   sim_tick_hook hook, void* hook_ctx, sim_summary* sum, char* err, size_t errsz) {
  memset(sum, 0, sizeof *sum);
  sum->sc = sc;
  sim sim;
  if (sim_open(&sim, sc, sets, n_sets, err, errsz) != 0) return -1;
  sim.tick_hook = hook; /* [issue 6] */
  sim.tick_ctx = hook_ctx;
  sim_result res;
  int rc = sim_run(&sim, out_dir, &res, err, errsz);
  if (rc == 0) {
    sim_summary_from_result(sum, sc, &sim.p, &res, out_dir);
    sim_result_free(&res);
  }
  sim_close(&sim);
  return rc;
}
