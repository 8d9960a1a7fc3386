#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_parse.h"
#include "mmc_servo.h"
#include "mmc_time.h"
#include "mmc_units.h"
#include "sim_engine.h"
#include "sim_servo.h"
#include "sim_modules.h"
#include "sim_step_check.h"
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

/* In free flight with thrust (thrust_scale > 0) the four rotors at omega_max must carry the weight:
 * 4 b_f omega_max^2 thrust_scale > M g, or the vehicle can only fall. */
static int check_hover(const sim* s, const char* where, mmc_err* e) {
  const mmc_params* p = &s->p;
  if (!where) where = "simulation";
  if (s->v.jnt_free < 0 || !(p->thrust_scale > 0.0)) return 0;
  double weight_n = p->M * p->g, thrust_max_n = 4.0 * p->b_f * p->omega_max * p->omega_max * p->thrust_scale;
  if (thrust_max_n > weight_n) return 0;
  return mmc_err_set(e, MMC_ERR_INPUT,
                     "%s: the vehicle cannot hover: its weight M g = %g kg * %g m/s^2 = %.6g N is not below the "
                     "rotors' largest thrust 4 b_f omega_max^2 thrust_scale = %.6g N (omega_max = %g rad/s; hover "
                     "needs omega = sqrt(M g / (4 b_f thrust_scale)) = %.6g rad/s)",
                     where, p->M, p->g, weight_n, thrust_max_n, p->omega_max,
                     sqrt(weight_n / (4.0 * p->b_f * p->thrust_scale)));
}

/* The rails' end stops are the slide joints' limits, soft in MuJoCo.  What a stop must hold is the
 * largest step the controller can command, mass at -dl at rest and the reference at +dl (the servo
 * clamps it there): stop_overtravel flies that one mass alone, relative to a body held still, with
 * the servo law itself (plugin/mmc_servo.h: PD, force and speed limits, the rail's drag) under
 * MuJoCo's Euler step (velocity first), and past +dl the limit as MuJoCo 2.2.2 solves a lone
 * constraint: a = (1 - d) a0 + d aref, aref = -b v - k d x, b = 2 / (d tc), k = 1 / (d^2 tc^2 zeta^2)
 * (solref tc, zeta; solimp's d at depth, solimp[1]).  The limit engages at the first step that
 * starts past +dl, so the depth depends on where the steps fall: the first step is a fraction
 * `phase` of dt.  Returns the deepest overtravel x (m) and the speed at the stop (m/s); a mass that
 * has not reached the stop within k_steps steps (a servo slower than ~0.01 rad/s) hits it at no
 * speed. */
static double stop_overtravel(const mmc_params* p, double dt, double phase, double tc, double zeta, double d,
                              double* v_hit_m_s) {
  enum { k_steps = 200000 };
  mmc_servo_cfg cfg;
  mmc_servo_cfg_from_params(p, &cfg);
  double x = -p->dl, v = 0.0, deepest = 0.0;
  double b = 2.0 / (d * tc), k = 1.0 / (d * d * tc * tc * zeta * zeta);
  *v_hit_m_s = 0.0;
  for (int i = 0; i < k_steps; i++) {
    double h = i == 0 ? phase * dt : dt;
    double a0 = (mmc_servo_force(&cfg, p->dl, x, v) - p->c_d * v) / p->m;
    double over = x - p->dl, a = a0;
    if (over > 0.0) a = (1.0 - d) * a0 + d * (-b * v - k * d * over);
    v += a * h;
    x += v * h;
    if (x > p->dl && *v_hit_m_s == 0.0) *v_hit_m_s = v;
    if (x - p->dl > deepest) deepest = x - p->dl;
    if (x > p->dl && v <= 0.0) break; /* turned back */
  }
  return deepest;
}

/* Refuse a parameter set whose stops cannot hold that step within SIM_RAIL_OVERTRAVEL_M (the run's
 * own check, sim_tick).  A critically damped limit (zeta 1) stops a mass arriving at v within
 * v tc / e: the speed it holds is SIM_RAIL_OVERTRAVEL_M e / tc. */
/* The limit's time constant as MuJoCo uses it (at least 2 timestep_s by its refsafe), or 0 when the
 * limit is not of the time-constant form (negative solref: direct stiffness and damping). */
static double stop_timeconst(const mjModel* m, int jn) {
  double tc = m->jnt_solref[mjNREF * jn], zeta = m->jnt_solref[mjNREF * jn + 1];
  if (!(tc > 0.0) || !(zeta > 0.0)) return 0.0;
  if (!(m->opt.disableflags & mjDSBL_REFSAFE) && tc < 2.0 * m->opt.timestep) tc = 2.0 * m->opt.timestep;
  return tc;
}

double sim_stop_overtravel(const sim* s, double* v_hit_m_s, double* shallowest_m) {
  const mjModel* m = s->m;
  int jn = s->v.jnt_mass[0]; /* the four rails are alike (mmc_model_apply) */
  double tc = stop_timeconst(m, jn);
  *v_hit_m_s = NAN;
  if (shallowest_m) *shallowest_m = NAN;
  if (!(tc > 0.0)) return NAN;
  enum { k_phases = 16 }; /* where the steps fall against the stop: 1/16 of a step apart */
  double deepest = 0.0, shallowest = INFINITY, zeta = m->jnt_solref[mjNREF * jn + 1];
  double d = m->jnt_solimp[mjNIMP * jn + 1];
  for (int i = 1; i <= k_phases; i++) {
    double v_hit, x = stop_overtravel(&s->p, m->opt.timestep, (double)i / k_phases, tc, zeta, d, &v_hit);
    if (x > deepest) {
      deepest = x;
      *v_hit_m_s = v_hit;
    }
    if (x < shallowest) shallowest = x;
  }
  if (shallowest_m) *shallowest_m = shallowest;
  return deepest;
}

static int check_stops(const sim* s, const char* where, mmc_err* e) {
  if (!where) where = "simulation";
  double v_hit, over = sim_stop_overtravel(s, &v_hit, NULL);
  double tc = stop_timeconst(s->m, s->v.jnt_mass[0]);
  if (!(over > SIM_RAIL_OVERTRAVEL_M)) return 0; /* NaN: a limit of another form, not judged */
  return mmc_err_set(e, MMC_ERR_INPUT,
                     "%s: the rails' end stops cannot hold the masses: a full-rail step (-dl to +dl, dl = %g m) "
                     "with omega_mm = %g rad/s, zeta_mm = %g, servo_torque_max = %g N m, servo_speed_max = %g rad/s "
                     "hits the stop at %.3g m/s and goes %.3g mm through it, more than %g mm (MuJoCo's soft joint "
                     "limit, time constant tc = %g s, holds impacts up to about %.2g m/s = %g mm e / tc): slow the "
                     "servo (omega_mm, servo_torque_max, servo_speed_max) or damp it (zeta_mm)",
                     where, s->p.dl, s->p.omega_mm, s->p.zeta_mm, s->p.servo_torque_max, s->p.servo_speed_max, v_hit,
                     1e3 * over, 1e3 * SIM_RAIL_OVERTRAVEL_M, tc, SIM_RAIL_OVERTRAVEL_M * exp(1.0) / tc,
                     1e3 * SIM_RAIL_OVERTRAVEL_M);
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

/* The tilt at which the vehicle standing on its gear tips over: atan(b / h), b the smallest
 * distance of a foot (a sphere of the vehicle that collides) from the body's x or y axis, h the
 * height of the origin (about the CoG) above the feet's lowest points; NaN without such feet.
 * The nominal gear: atan(0.30 / 0.535) = 29.3 deg. */
static double gear_tilt_rad(const mjModel* m, int body) {
  double b = INFINITY, h = 0.0;
  for (int g = 0; g < m->ngeom; g++) {
    if (m->geom_bodyid[g] != body || m->geom_type[g] != mjGEOM_SPHERE || !(m->geom_contype[g] || m->geom_conaffinity[g]))
      continue;
    const mjtNum* pos = m->geom_pos + 3 * g;
    b = fmin(b, fmin(fabs(pos[0]), fabs(pos[1])));
    h = fmax(h, -(pos[2] - m->geom_size[3 * g]));
  }
  return isfinite(b) && h > 0.0 ? atan(b / h) : NAN;
}

/* What every simulation needs: the working model edited to p with the step timestep_s, the vehicle
 * and its mounting, the plugin, the data. */
static int open_physics(sim* s, const sim_model* mdl, double timestep_s, int integrator, const char* where,
                        const char* kind, unsigned models, mjModel* m_work, mjData* d_work, mmc_err* e) {
  char lerr[512] = "";
  if (integrator == SIM_INTEGRATOR_MODEL)
    integrator = mdl->m->opt.integrator == mjINT_RK4 ? SIM_INTEGRATOR_RK4 : SIM_INTEGRATOR_EULER;
  if (sim_step_check(where, timestep_s, integrator, &s->p, e) != 0)
    return -1;
  s->steps_per_tick = (int)floor(s->p.T_s / timestep_s + 0.5);
  s->m = m_work ? mj_copyModel(m_work, mdl->m) : mj_copyModel(NULL, mdl->m);
  s->own_m = m_work == NULL;
  if (!s->m) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for a copy of %s", mdl->path);
  s->m->opt.timestep = timestep_s;
  s->m->opt.integrator = integrator == SIM_INTEGRATOR_RK4 ? mjINT_RK4 : mjINT_EULER;
  if (mmc_model_apply(s->m, &s->p, lerr, sizeof lerr) != 0 || mmc_vehicle_find(s->m, &s->v, lerr, sizeof lerr) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: %s", mdl->path, lerr);
  if (check_mounting(s, where, kind, models, mdl->path, e) != 0 || check_hover(s, where, e) != 0 ||
      check_stops(s, where, e) != 0)
    return -1;
  s->gear_tilt_rad = gear_tilt_rad(s->m, s->v.body);
  s->plugin = mmc_plugin_attach(s->m, &s->p, lerr, sizeof lerr);
  if (!s->plugin) return mmc_err_set(e, MMC_ERR_INPUT, "%s: plugin: %s", mdl->path, lerr);
  s->d = d_work ? d_work : mj_makeData(s->m);
  s->own_d = d_work == NULL;
  if (!s->d) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the simulation's data");
  return 0;
}

int sim_open_bare(sim* s, const sim_model* mdl, const mmc_params* p, double timestep_s, int integrator,
                  unsigned models, const char* what, mmc_err* e) {
  memset(s, 0, sizeof *s);
  s->loads = &s->loads_rec;
  s->p = *p;
  double n = p->T_s / timestep_s;
  if (!(timestep_s > 0.0) || timestep_s > p->T_s) {
    mmc_err_set(e, MMC_ERR_INPUT, "timestep_s = %g must be in (0, T_s = %g]", timestep_s, p->T_s);
  } else if (fabs(n - floor(n + 0.5)) > 1e-9 * n) {
    mmc_err_set(e, MMC_ERR_INPUT, "T_s = %g is not an integer multiple of timestep_s = %g", p->T_s, timestep_s);
  } else if (open_physics(s, mdl, timestep_s, integrator, what, what, models, NULL, NULL, e) == 0) {
    return 0;
  }
  sim_close(s);
  return -1;
}

int sim_open(sim* s, const sim_scenario* sc, const sim_model* mdl, const mmc_params* p, mjModel* m_work,
             mjData* d_work, mmc_err* e) {
  memset(s, 0, sizeof *s);
  s->loads = &s->loads_rec;
  s->sc = sc;
  s->p = *p;
  if (sim_scenario_check_timing(sc, s->p.T_s, e) != 0) goto fail;
  s->n_ticks = (long)floor(sc->duration_s / s->p.T_s + 1e-9);
  if (open_physics(s, mdl, sc->timestep_s, sc->integrator, sc->path, sc->kind_name, sc->models, m_work, d_work, e) != 0) goto fail;
  s->law = sc->controller;
  s->ctl = calloc(1, s->law->state_size);
  if (!s->ctl) {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the controller");
    goto fail;
  }
  s->n_phases = 1;
  snprintf(s->phase[0].name, sizeof s->phase[0].name, "run");
  if (sim_plant_from_model(s->m, &s->v, &s->phase[0].plant) != 0) {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the vehicle's mass properties");
    goto fail;
  }
  /* the testbed locks height and yaw (and so translation: no position loop there) */
  ctl_law_env env = {.height_locked = s->gimbal, .yaw_locked = s->gimbal, .position = sc->position && !s->gimbal};
  if (s->law->open) { /* a user's controller: its file, its own init */
    char lerr[MMC_ERR_MSG_MAX];
    if (s->law->open(s->ctl, &sc->controller_cfg, &s->p, &env, lerr, sizeof lerr) != 0) {
      mmc_err_set(e, MMC_ERR_INPUT, "%s: %s", sc->path, lerr);
      goto fail;
    }
    s->ctl_open = 1;
  }
  s->law->init(s->ctl, &s->p, &env);
  if (sim_engine_attach(s, e) != 0) goto fail; /* the first substep hook: the rotors' speeds of the step */
  if (sim_servo_attach(s, e) != 0) goto fail; /* the PID servo's integrals (servo_law 1) */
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
  if (s->ctl_open) s->law->close(s->ctl);
  s->ctl_open = 0;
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
    q[0] = sc->init_xy_m[0];
    q[1] = sc->init_xy_m[1];
    q[2] = sc->init_height_m;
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
  static const double k_lim[SIM_AXIS_COUNT] = {80.0, 80.0, 180.0, 1.0e4, 1.0e5, 1.0e5};
  if (axis < 0 || axis >= SIM_AXIS_COUNT)
    return mmc_err_set(e, MMC_ERR_INPUT, "reference axis %d: allowed 0..%d", axis, SIM_AXIS_COUNT - 1);
  int open = axis <= SIM_AXIS_PITCH;
  if (!(open ? fabs(value) < k_lim[axis] : fabs(value) <= k_lim[axis]))
    return mmc_err_set(e, MMC_ERR_INPUT, "reference %s is out of range (allowed %c-%g, %g%c %s)", mmc_num_str(value).s, open ? '(' : '[',
                       k_lim[axis], k_lim[axis], open ? ')' : ']', axis >= SIM_AXIS_HEIGHT ? "m" : "deg");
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

/* The deepest contact between the vehicle and anything else (the ground) in d's contacts (of the last
 * mj_step1 or mj_forward): 1 with its distance (negative: penetration) and the vehicle's geom, or 0. */
static int ground_contact(const sim* s, double* dist_m, int* geom) {
  const mjModel* m = s->m;
  const mjData* d = s->d;
  int found = 0;
  for (int i = 0; i < d->ncon; i++) {
    const mjContact* c = &d->contact[i];
    int in1 = sim_body_in_subtree(m, m->geom_bodyid[c->geom1], s->v.body);
    int in2 = sim_body_in_subtree(m, m->geom_bodyid[c->geom2], s->v.body);
    if (in1 == in2) continue;
    if (!found || c->dist < *dist_m) {
      *dist_m = c->dist;
      *geom = in1 ? c->geom1 : c->geom2;
    }
    found = 1;
  }
  return found;
}

/* A MuJoCo warning since the run began (MuJoCo resets the state of a bad qpos, qvel or qacc in the
 * step that finds it, and says so with the warning): 1 with a message, or 0. */
static int warned(const sim* s, double t, char* msg, size_t msgsz) {
  const mjData* d = s->d;
  for (int i = 0; i < mjNWARNING; i++)
    if (d->warning[i].number > s->run.warn0[i])
      return snprintf(msg, msgsz, "diverged at t = %.3f s: MuJoCo warning %s (info %d)", t, k_warn_name[i],
                      d->warning[i].lastinfo),
             1;
  return 0;
}

/* Divergence check of one tick: 1 with a message, or 0. */
static int diverged(const sim* s, const mmc_state* st, double t, char* msg, size_t msgsz) {
  const mjModel* m = s->m;
  const mjData* d = s->d;
  int i;
  if ((i = first_bad(d->qpos, m->nq)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: qpos[%d] = %g", t, i, d->qpos[i]), 1;
  if ((i = first_bad(d->qvel, m->nv)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: qvel[%d] = %g", t, i, d->qvel[i]), 1;
  if ((i = first_bad(d->act, m->na)) >= 0)
    return snprintf(msg, msgsz, "diverged at t = %.3f s: act[%d] = %g", t, i, d->act[i]), 1;
  if (warned(s, t, msg, msgsz)) return 1;
  static const char* const axis[2] = {"roll", "pitch"};
  for (i = 0; i < 2; i++)
    if (!(fabs(st->euler_rad[i]) * MMC_DEG_PER_RAD <= SIM_DIVERGE_ANGLE_DEG))
      return snprintf(msg, msgsz, "diverged at t = %.3f s: %s = %.1f deg beyond +-%g deg", t, axis[i],
                      st->euler_rad[i] * MMC_DEG_PER_RAD, SIM_DIVERGE_ANGLE_DEG),
             1;
  double dist;
  int geom;
  /* the speed of the touchdown: the ground has been braking since the contact began, up to a tick
   * ago, so the descent of the tick before counts as well */
  double descent = fmax(-st->vel_w_m_s[2], s->run.descent_prev_m_s);
  if (s->free_qpos >= 0 && descent > SIM_TOUCHDOWN_MAX_M_S && ground_contact(s, &dist, &geom))
    return snprintf(msg, msgsz,
                    "crashed at t = %.3f s: hit the ground at %.2f m/s (geom '%s'; a landing touches down at "
                    "most at %g m/s)",
                    t, descent, mj_id2name(m, mjOBJ_GEOM, geom) ? mj_id2name(m, mjOBJ_GEOM, geom) : "?",
                    SIM_TOUCHDOWN_MAX_M_S),
           1;
  /* on the ground tilted beyond what the gear stands: it tips over */
  double tilt = acos(fmin(1.0, cos(st->euler_rad[0]) * cos(st->euler_rad[1])));
  if (s->free_qpos >= 0 && tilt > s->gear_tilt_rad && ground_contact(s, &dist, &geom))
    return snprintf(msg, msgsz,
                    "crashed at t = %.3f s: touched the ground (geom '%s') tilted %.1f deg, beyond the %.1f deg at "
                    "which the landing gear tips over",
                    t, mj_id2name(m, mjOBJ_GEOM, geom) ? mj_id2name(m, mjOBJ_GEOM, geom) : "?", tilt * MMC_DEG_PER_RAD,
                    s->gear_tilt_rad * MMC_DEG_PER_RAD),
           1;
  for (i = 0; i < 4; i++)
    if (!(fabs(st->mass_pos_m[i]) <= s->p.dl + SIM_RAIL_OVERTRAVEL_M))
      return snprintf(msg, msgsz,
                      "diverged at t = %.3f s: mass %d at %.4f m, through its end stop at +-%g m (by more than %g mm)",
                      t, i + 1, st->mass_pos_m[i], s->p.dl, 1e3 * SIM_RAIL_OVERTRAVEL_M),
             1;
  static const char* const rate[3] = {"roll rate p", "pitch rate q", "yaw rate r"};
  for (i = 0; i < 3; i++)
    if (!(fabs(st->rate_b_rad_s[i]) * MMC_DEG_PER_RAD <= SIM_DIVERGE_RATE_DEG_S))
      return snprintf(msg, msgsz, "diverged at t = %.3f s: %s = %.0f deg/s beyond +-%g deg/s", t, rate[i],
                      st->rate_b_rad_s[i] * MMC_DEG_PER_RAD, SIM_DIVERGE_RATE_DEG_S),
             1;
  return 0;
}

void sim_loads_add(sim_loads* l, const double air_w_m_s[3], const double force_w_n[3], const double torque_w_nm[3]) {
  for (int k = 0; k < 3; k++) {
    if (air_w_m_s) l->air_w_m_s[k] += air_w_m_s[k];
    if (force_w_n) l->force_w_n[k] += force_w_n[k];
    if (torque_w_nm) l->torque_w_nm[k] += torque_w_nm[k];
  }
}

void sim_vehicle_rotation(const sim* s, double R[9]) {
  if (s->free_qpos >= 0)
    mju_quat2Mat(R, s->d->qpos + s->free_qpos + 3);
  else
    memcpy(R, s->d->xmat + 9 * s->v.body, 9 * sizeof *R);
}

/* MuJoCo's fluid force on the vehicle (the log's aero_f*_n): the free joint's translational passive
 * force, the drag of every body of the vehicle, world frame; 0 on the testbed. */
double sim_fluid_force_w(const sim* s, int k) {
  return s->free_qpos >= 0 ? s->d->qfrc_passive[s->m->jnt_dofadr[s->v.jnt_free] + k] : 0.0;
}

/* The row of a tick: every column's value expression of the table (sim_log.h). */
static void fill_row(sim_log_row* r, const sim* s, double t, const mmc_state* st, const double ref[SIM_AXIS_COUNT],
                     const ctl_flight_output* out) {
  (void)s;
#define SIM_LOG_X(name, unit, desc, value) r->name = (value);
  SIM_LOG_FIELDS(SIM_LOG_X)
#undef SIM_LOG_X
}

/* The phase of the row's time: its largest deviations. */
static void phase_metrics_add(sim* s, const sim_log_row* r) {
  int i = 0;
  while (i + 1 < s->n_phases && r->t_s >= s->phase[i + 1].t0_s - 1e-9) i++; /* tick times carry rounding */
  sim_phase* ph = &s->phase[i];
  double dh = r->height_ref_m - r->pos_z_m;
  double tilt = fmax(fabs(r->roll_deg), fabs(r->pitch_deg));
  double att = fmax(fabs(r->roll_deg - r->roll_ref_deg), fabs(r->pitch_deg - r->pitch_ref_deg));
  ph->alt_dev_max_m = fmax(ph->alt_dev_max_m, fabs(dh));
  ph->alt_dip_max_m = fmax(ph->alt_dip_max_m, dh);
  ph->tilt_max_deg = fmax(ph->tilt_max_deg, tilt);
  ph->att_dev_max_deg = fmax(ph->att_dev_max_deg, att);
  if (s->sc->position) ph->horiz_dev_max_m = fmax(ph->horiz_dev_max_m, hypot(r->pos_x_m - r->x_ref_m, r->pos_y_m - r->y_ref_m));
  ph->ticks++;
}

int sim_phase_add(sim* s, const char* name, double t0_s, const sim_plant* plant, mmc_err* e) {
  if (s->n_phases >= SIM_PHASES_MAX || !(t0_s > s->phase[s->n_phases - 1].t0_s))
    return mmc_err_set(e, MMC_ERR_INTERNAL, "phase %s at t = %g s: at most %d phases, times increasing", name, t0_s,
                       SIM_PHASES_MAX);
  sim_phase* ph = &s->phase[s->n_phases++];
  memset(ph, 0, sizeof *ph);
  snprintf(ph->name, sizeof ph->name, "%s", name);
  ph->t0_s = t0_s;
  ph->plant = *plant;
  return 0;
}

int sim_begin(sim* s, const char* out_dir, int keep_rows, long n_ticks, mmc_err* e) {
  struct sim_run_state* r = &s->run;
  sim_result_free(&r->res);
  if (r->log) {
    sim_log_abort(r->log);
    free(r->log);
  }
  memset(r, 0, sizeof *r);
  for (int i = 0; i < s->n_phases; i++) {
    sim_phase* ph = &s->phase[i];
    ph->alt_dev_max_m = ph->alt_dip_max_m = ph->tilt_max_deg = ph->att_dev_max_deg = 0.0;
    ph->horiz_dev_max_m = s->sc->position ? 0.0 : NAN;
    ph->ticks = 0;
  }
  sim_reset(s);
  double dist;
  int geom;
  if (s->free_qpos >= 0 && ground_contact(s, &dist, &geom) && dist < -SIM_GROUND_START_TOL_M) {
    const char* gn = mj_id2name(s->m, mjOBJ_GEOM, geom);
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s: initial.height_m = %g m starts the vehicle %.1f mm inside the ground (geom '%s'); "
                       "standing on it is height_m = %.4g m, anything lower is refused",
                       s->sc ? s->sc->path : "simulation", s->d->qpos[s->free_qpos + 2], -1e3 * dist, gn ? gn : "?",
                       s->d->qpos[s->free_qpos + 2] - dist);
  }
  snprintf(r->res.status, sizeof r->res.status, "ok");
  r->res.integrator = s->m->opt.integrator == mjINT_RK4 ? SIM_INTEGRATOR_RK4 : SIM_INTEGRATOR_EULER;
  if (s->sc->n_waypoints > 0) {
    sim_wp_cfg wc = {.wp = s->sc->waypoints,
                     .n = s->sc->n_waypoints,
                     .T_s = s->p.T_s,
                     .v_default_m_s = s->p.v_xy_max,
                     .vz_max_m_s = SIM_WP_VZ_MAX_M_S};
    double start[3] = {s->sc->init_xy_m[0], s->sc->init_xy_m[1], s->sc->init_height_m};
    sim_wp_init(&r->wp, &wc, start, s->sc->init_euler_deg[2]);
  }
  r->n_ticks = n_ticks > 0 ? n_ticks : s->n_ticks;
  size_t cap = (size_t)r->n_ticks + 1;
  if (keep_rows && !(r->res.rows = calloc(cap, sizeof *r->res.rows)))
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %zu log rows", cap);
  /* a step per (schedule entry, axis whose reference changes): at most SIM_AXIS_COUNT an entry */
  int max_steps = SIM_AXIS_COUNT * s->sc->n_schedule;
  if (!(r->res.steps = calloc((size_t)max_steps + 1, sizeof *r->res.steps)))
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %d step metrics", max_steps);
  sim_metrics_begin(&r->metrics, s->sc, s->p.dl, r->res.steps, max_steps);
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
/* The first non-finite command of out (its log column in name) when the state it came from is
 * finite: a controller's fault, not the physics'; 0 when there is none. */
static int bad_command(const ctl_flight_output* out, const mmc_state* st, const char** name, double* value) {
  static const char* const k_mass[4] = {"mass1_ref_m", "mass2_ref_m", "mass3_ref_m", "mass4_ref_m"};
  static const char* const k_rotor[4] = {"omega1_ref_rad_s", "omega2_ref_rad_s", "omega3_ref_rad_s", "omega4_ref_rad_s"};
  for (int a = 0; a < 3; a++)
    if (!isfinite(st->euler_rad[a]) || !isfinite(st->rate_b_rad_s[a]) || !isfinite(st->pos_w_m[a])) return 0;
  for (int i = 0; i < 4; i++) {
    if (!isfinite(out->mass_ref_m[i])) return *name = k_mass[i], *value = out->mass_ref_m[i], 1;
    if (!isfinite(out->omega_ref_rad_s[i])) return *name = k_rotor[i], *value = out->omega_ref_rad_s[i], 1;
  }
  return 0;
}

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
  memset(s->loads, 0, sizeof *s->loads);
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].after_kinematics && s->hooks[i].after_kinematics(s->hooks[i].ctx, s, t, e) != 0) return -1;
  mmc_state st;
  double ref[SIM_AXIS_COUNT];
  mmc_state_read(m, d, &s->v, &s->p, &st);
  sim_scenario_refs_at(sc, t, ref);
  double wp_ctl[3] = {0.0, 0.0, 0.0}, ff[4] = {0.0, 0.0, 0.0, 0.0}; /* the mission's feed-forwards: vx, vy, ax, ay */
  if (sc->n_waypoints > 0) { /* the mission's reference (after mj_step1: the contacts are this state's) */
    double dist, wp_ref[3];
    int geom;
    int contact = s->free_qpos >= 0 && ground_contact(s, &dist, &geom);
    sim_wp_step(&r->wp, t, st.pos_w_m, contact, wp_ref, &ref[SIM_AXIS_YAW], wp_ctl, ff);
    ref[SIM_AXIS_X] = wp_ref[0];
    ref[SIM_AXIS_Y] = wp_ref[1];
    ref[SIM_AXIS_HEIGHT] = wp_ref[2];
  }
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
  in.t_s = t;
  memcpy(in.pos_w_m, st.pos_w_m, sizeof in.pos_w_m);
  memcpy(in.vel_w_m_s, st.vel_w_m_s, sizeof in.vel_w_m_s);
  memcpy(in.mass_pos_m, st.mass_pos_m, sizeof in.mass_pos_m);
  memcpy(in.omega_rad_s, st.omega_rad_s, sizeof in.omega_rad_s);
  for (int a = 0; a < 2; a++) {
    in.ref_xy_m[a] = ref[SIM_AXIS_X + a];
    in.ref_vel_xy_m_s[a] = ff[a];
    in.ref_acc_xy_m_s2[a] = ff[2 + a];
  }
  if (sc->n_waypoints > 0) { /* the controller's reference: below the ground and at the touchdown once landed */
    if (!(r->ref_hold_mask & (1u << SIM_AXIS_HEIGHT))) in.ref_height_m = wp_ctl[2];
    for (int a = 0; a < 2; a++)
      if (!(r->ref_hold_mask & (1u << (SIM_AXIS_X + a)))) in.ref_xy_m[a] = wp_ctl[a];
  }
  sim_tick_info tk = {.k = k, .t_s = t, .st = &st, .ref = ref};
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].before_control && s->hooks[i].before_control(s->hooks[i].ctx, s, &tk, &in, e) != 0) return -1;
  s->law->step(s->ctl, &in, &out);
  const char* bad_name;
  double bad_value;
  if (bad_command(&out, &st, &bad_name, &bad_value)) { /* the log ends with the tick before */
    sim_result* res = &r->res;
    snprintf(res->status, sizeof res->status, "stopped at t = %.3f s: controller %.160s gave %s = %g", t,
             s->law->describe ? s->law->describe(s->ctl) : s->law->name, bad_name, bad_value);
    res->diverged = 1;
    res->end = MMC_ERR_DIVERGED;
    return end_tick(s);
  }
  mmc_command_write(d, &s->v, out.mass_ref_m, out.omega_ref_rad_s);
  for (int i = 0; i < s->n_hooks; i++)
    if (s->hooks[i].after_control && s->hooks[i].after_control(s->hooks[i].ctx, s, &tk, &out, e) != 0) return -1;

  sim_result* res = &r->res;
  sim_log_row* row = res->rows ? &res->rows[res->n_rows] : &r->last;
  fill_row(row, s, t, &st, ref, &out);
  if (res->rows) r->last = *row;
  res->n_rows++;
  sim_metrics_add(&r->metrics, row);
  phase_metrics_add(s, row);
  if (r->log && sim_log_append(r->log, row) != 0) r->io_error = 1;
  res->t_end_s = t;
  r->k = k + 1;
  if (diverged(s, &st, t, res->status, sizeof res->status)) {
    res->diverged = 1;
    res->end = MMC_ERR_DIVERGED;
    return end_tick(s);
  }
  r->descent_prev_m_s = -st.vel_w_m_s[2];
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
    /* the substep hooks add their forces to cleared arrays (nothing else writes them) */
    memset(d->xfrc_applied, 0, sizeof(mjtNum) * 6 * (size_t)m->nbody);
    memset(d->qfrc_applied, 0, sizeof(mjtNum) * (size_t)m->nv);
    for (int i = 0; i < s->n_hooks; i++)
      if (s->hooks[i].substep && s->hooks[i].substep(s->hooks[i].ctx, s, tj, e) != 0) return -1;
    if (j == 0 && m->opt.integrator != mjINT_RK4) /* mj_step2 always ends with an Euler step */
      mj_step2(m, d);
    else
      mj_step(m, d);
    if (warned(s, tj, res->status, sizeof res->status)) { /* the log ends with the state before the reset */
      res->physics_steps += j + 1;
      res->diverged = 1;
      res->end = MMC_ERR_DIVERGED;
      return end_tick(s);
    }
  }
  res->physics_steps += s->steps_per_tick;
  return 1;
}

const sim_log_row* sim_last_row(const sim* s) { return &s->run.last; }

/* A run that completed in a limit cycle (sim_metrics.h) does not end "ok": its status names it (it is
 * no failure of the run: end stays MMC_OK, diverged 0, the outputs are whole). */
static void limit_cycle_status(sim_result* res, double dl_m) {
  const sim_hold_metrics* h = &res->hold;
  if (res->end != MMC_OK || res->diverged || !h->limit_cycle) return;
  if (h->rail_cycle)
    snprintf(res->status, sizeof res->status,
             "limit cycle: a mass swung from one end stop to the other (+-%g m) %d times in the last quarter of "
             "the run",
             dl_m, h->rail_swings);
  else
    snprintf(res->status, sizeof res->status,
             "limit cycle: mass %d oscillates +-%.3f m with a period of %.3f s, without decay, through the last "
             "quarter of the run (short of its stops at +-%g m)",
             h->osc_mass, h->osc_amp_m, h->osc_period_s, dl_m);
}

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
      mmc_err_set(e, MMC_ERR_IO, "%s", sim_log_error(r->log, lerr, sizeof lerr)); /* the reason, the bytes */
      rc = -1;
    } else if (sim_log_close(r->log, lerr, sizeof lerr) != 0) {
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
  r->res.n_steps = sim_metrics_end(&r->metrics, &r->res.hold);
  limit_cycle_status(&r->res, s->p.dl);
  r->res.n_phases = s->n_phases;
  memcpy(r->res.phase, s->phase, sizeof s->phase);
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

int sim_run(sim* s, const char* out_dir, sim_result* r, mmc_err* e) { return run(s, out_dir, 0, 0, r, e); }

int sim_run_for(sim* s, long n_ticks, int keep_rows, sim_result* r, mmc_err* e) {
  return run(s, NULL, keep_rows, n_ticks, r, e);
}

void sim_result_free(sim_result* r) {
  free(r->rows);
  free(r->steps);
  r->rows = NULL;
  r->n_rows = 0;
  r->steps = NULL;
  r->n_steps = 0;
}
