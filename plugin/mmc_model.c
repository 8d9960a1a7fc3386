/* Reading the canonical parameters from a compiled model, editing the model to match them, and the
 * state / command interface between the simulation and the controllers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mmc_plugin.h"
#include "mmc_rotor.h"

/* Edge of the moving mass cube: its own inertia is m a^2 / 6 about every axis. */
#define MMC_MASS_CUBE_EDGE_M 0.08

/* Unit direction of arm j (0-based): +x, +y, -x, -y. */
static const double k_arm_dir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

/* Append text to err (bounded); used to list every missing element at once. */
static void err_append(char* err, size_t errsz, const char* text) {
  if (!err || errsz == 0) return;
  size_t n = strlen(err);
  if (n + 1 < errsz) snprintf(err + n, errsz - n, "%s", text);
}

/* Is the unit vector a along +axis_idx (the slide axes of masses 1, 3 are body x, of 2, 4 body y)? */
static int axis_along(const mjtNum a[3], int axis_idx) {
  return fabs(a[axis_idx] - 1.0) < 1e-9;
}

/* Does the site's z axis (third column of its rotation) coincide with the body's z axis? */
static int site_z_up(const mjtNum q[4]) {
  mjtNum z[3], ez[3] = {0, 0, 1};
  mju_rotVecQuat(z, ez, q);
  return fabs(z[2] - 1.0) < 1e-9;
}

int mmc_vehicle_find(const mjModel* m, mmc_vehicle* v, char* err, size_t errsz) {
  char name[32], item[96];
  int missing = 0;
  if (err && errsz) err[0] = '\0';
  err_append(err, errsz, "model lacks:");
  memset(v, 0, sizeof(*v));
  v->body = mj_name2id(m, mjOBJ_BODY, "vehicle");
  if (v->body < 0) {
    err_append(err, errsz, " body 'vehicle';");
    missing++;
  }
  for (int j = 0; j < 4; j++) {
    snprintf(name, sizeof(name), "mass%d", j + 1);
    v->body_mass[j] = mj_name2id(m, mjOBJ_BODY, name);
    v->jnt_mass[j] = mj_name2id(m, mjOBJ_JOINT, name);
    snprintf(name, sizeof(name), "rotor%d", j + 1);
    v->site_rotor[j] = mj_name2id(m, mjOBJ_SITE, name);
    v->act_rotor[j] = mj_name2id(m, mjOBJ_ACTUATOR, name);
    snprintf(name, sizeof(name), "servo%d", j + 1);
    v->act_servo[j] = mj_name2id(m, mjOBJ_ACTUATOR, name);
    const struct { int id; const char* what; const char* stem; } need[5] = {
        {v->body_mass[j], "body", "mass"},      {v->jnt_mass[j], "joint", "mass"},
        {v->site_rotor[j], "site", "rotor"},    {v->act_rotor[j], "actuator", "rotor"},
        {v->act_servo[j], "actuator", "servo"},
    };
    for (int k = 0; k < 5; k++) {
      if (need[k].id < 0) {
        snprintf(item, sizeof(item), " %s '%s%d';", need[k].what, need[k].stem, j + 1);
        err_append(err, errsz, item);
        missing++;
      }
    }
  }
  if (missing) return -1;

  /* Everything exists: now check that each element is what the plugin expects. */
  if (err && errsz) err[0] = '\0';
  int nstateless = m->nu - m->na;
  v->jnt_free = -1;
  for (int i = 0; i < m->njnt; i++) {
    if (m->jnt_bodyid[i] == v->body && m->jnt_type[i] == mjJNT_FREE) v->jnt_free = i;
  }
  for (int j = 0; j < 4; j++) {
    const char* why = NULL;
    int jn = v->jnt_mass[j], ar = v->act_rotor[j], as = v->act_servo[j];
    if (m->body_parentid[v->body_mass[j]] != v->body) why = "body 'mass%d' must be a child of body 'vehicle'";
    else if (m->jnt_bodyid[jn] != v->body_mass[j]) why = "joint 'mass%d' must belong to body 'mass%d'";
    else if (m->jnt_type[jn] != mjJNT_SLIDE) why = "joint 'mass%d' must be a slide joint";
    else if (m->site_bodyid[v->site_rotor[j]] != v->body) why = "site 'rotor%d' must be on body 'vehicle'";
    else if (m->actuator_trntype[ar] != mjTRN_SITE || m->actuator_trnid[2 * ar] != v->site_rotor[j])
      why = "actuator 'rotor%d' must act on site 'rotor%d'";
    else if ((m->actuator_dyntype[ar] != mjDYN_FILTER && m->actuator_dyntype[ar] != mjDYN_USER) ||
             m->actuator_gaintype[ar] != mjGAIN_USER || m->actuator_biastype[ar] != mjBIAS_NONE)
      why = "actuator 'rotor%d' must have dyntype filter, gaintype user, biastype none";
    else if (m->actuator_trntype[as] != mjTRN_JOINT || m->actuator_trnid[2 * as] != jn)
      why = "actuator 'servo%d' must act on joint 'mass%d'";
    else if (m->actuator_gaintype[as] != mjGAIN_USER || m->actuator_biastype[as] != mjBIAS_USER ||
             m->actuator_dyntype[as] != mjDYN_NONE)
      why = "actuator 'servo%d' must have gaintype user, biastype user, dyntype none";
    else if (m->actuator_gear[6 * as] != 1.0) why = "actuator 'servo%d' must have gear 1";
    else if (!axis_along(m->jnt_axis + 3 * jn, j % 2 == 0 ? 0 : 1))
      why = j % 2 == 0 ? "joint 'mass%d' must slide along body x" : "joint 'mass%d' must slide along body y";
    else if (!site_z_up(m->site_quat + 4 * v->site_rotor[j]))
      why = "site 'rotor%d' must have its z axis along body z (thrust direction)";
    if (why) {
      char fmt[160];
      snprintf(fmt, sizeof(fmt), "%s", why);
      snprintf(err, errsz, fmt, j + 1, j + 1);
      return -1;
    }
    v->qpos_mass[j] = m->jnt_qposadr[jn];
    v->dof_mass[j] = m->jnt_dofadr[jn];
    v->actadr_rotor[j] = ar - nstateless; /* MuJoCo 2.2.2: act holds the last na actuators */
  }
  return 0;
}

int mmc_params_from_model(const mjModel* m, mmc_params* p, char* err, size_t errsz) {
  const mmc_param_info* t = mmc_param_table();
  int bad = 0;
  if (err && errsz) err[0] = '\0';
  for (int i = 0; i < mmc_param_count(); i++) {
    int id = mj_name2id(m, mjOBJ_NUMERIC, t[i].name);
    char item[96];
    if (id < 0 || m->numeric_size[id] != 1) {
      if (!bad) err_append(err, errsz, "model lacks scalar <custom><numeric> for:");
      snprintf(item, sizeof(item), " %s%s", t[i].name, id < 0 ? "" : " (not a single value)");
      err_append(err, errsz, item);
      bad++;
      continue;
    }
    mmc_param_set(p, i, m->numeric_data[m->numeric_adr[id]]);
  }
  return bad ? -1 : 0;
}

/* Overall inertia about the system CoG that the masses (own inertia plus parallel-axis terms) and the
 * rigid body's parallel-axis term contribute, masses at rest; the rigid body's own inertia is the
 * remainder.  System CoG: z_c = 4 m z_m / M above the body origin (32). */
static void rigid_inertia(const mmc_params* p, double i_rb[3]) {
  double m_rb = p->M - 4.0 * p->m;
  double zc = 4.0 * p->m * p->z_m / p->M;
  double i_cube = p->m * MMC_MASS_CUBE_EDGE_M * MMC_MASS_CUBE_EDGE_M / 6.0;
  double half = mmc_params_mass_rest(p), dz = p->z_m - zc;
  /* about x: masses 2, 4 are at y = +-l_m (the rest position, L/2 by default); all four at dz; the rigid
   * body at -zc */
  double common = m_rb * zc * zc + 4.0 * i_cube + 4.0 * p->m * dz * dz;
  i_rb[0] = p->I_xx - common - 2.0 * p->m * half * half;
  i_rb[1] = p->I_yy - common - 2.0 * p->m * half * half;
  i_rb[2] = p->I_zz - 4.0 * i_cube - 4.0 * p->m * half * half;
}

static void set_geom(mjModel* m, const char* name, double x, double y, double z, int size_idx, double size) {
  int g = mj_name2id(m, mjOBJ_GEOM, name);
  if (g < 0) return; /* the visual geoms are optional */
  m->geom_pos[3 * g] = x;
  m->geom_pos[3 * g + 1] = y;
  m->geom_pos[3 * g + 2] = z;
  if (size_idx >= 0) m->geom_size[3 * g + size_idx] = size;
}

/* Arm j's visual geoms (by name, optional): arm, rail, end stops, engine and rotor disc follow L, z_m,
 * z_r and the masses' rest position. */
static void arm_geoms(mjModel* m, const mmc_params* p, int j, double dx, double dy, double rest) {
  double half = 0.5 * p->L;
  char name[32];
  snprintf(name, sizeof(name), "arm%d", j + 1);
  set_geom(m, name, dx * half, dy * half, 0.0, 1, half);
  snprintf(name, sizeof(name), "rail%d", j + 1);
  set_geom(m, name, dx * rest, dy * rest, p->z_m - 0.046, j % 2 == 0 ? 0 : 1, p->dl + 0.04);
  /* the rails' end stops (check-model): 5 mm beyond the mass cube at -+dl */
  snprintf(name, sizeof(name), "stop%d_in", j + 1);
  set_geom(m, name, dx * (rest - p->dl - 0.05), dy * (rest - p->dl - 0.05), p->z_m, -1, 0.0);
  snprintf(name, sizeof(name), "stop%d_out", j + 1);
  set_geom(m, name, dx * (rest + p->dl + 0.05), dy * (rest + p->dl + 0.05), p->z_m, -1, 0.0);
  /* the engine (radius 0.06) narrowed where a mass at its outer stop would touch it: its face
   * 5 mm beyond the mass cube at +dl (Table 1 leaves 0.125 m, the Gazebo set 0.05 m), at least 5 mm */
  snprintf(name, sizeof(name), "engine%d", j + 1);
  double r_eng = fmax(p->L - (rest + p->dl + 0.045), 0.005);
  set_geom(m, name, dx * p->L, dy * p->L, p->z_r - 0.09, 0, r_eng < 0.06 ? r_eng : 0.06);
  snprintf(name, sizeof(name), "disc%d", j + 1);
  set_geom(m, name, dx * p->L, dy * p->L, p->z_r, -1, 0.0);
}

int mmc_model_apply(mjModel* m, const mmc_params* p, char* err, size_t errsz) {
  mmc_vehicle v;
  if (mmc_params_validate(p, err, errsz) != 0) return -1;
  if (mmc_vehicle_find(m, &v, err, errsz) != 0) return -1;
  double i_rb[3];
  rigid_inertia(p, i_rb);
  const char* axis = "xyz";
  const char* iname[3] = {"I_xx", "I_yy", "I_zz"};
  for (int k = 0; k < 3; k++) {
    if (!(i_rb[k] > 0.0)) {
      snprintf(err, errsz,
               "parameter %s = %g is too small: the masses alone give %g kg m^2 about %c at the CoG, "
               "so the rigid body would need a moment of inertia of %g",
               iname[k], mmc_param_get(p, mmc_param_find(iname[k])),
               mmc_param_get(p, mmc_param_find(iname[k])) - i_rb[k], axis[k], i_rb[k]);
      return -1;
    }
  }
  /* The overall moments obey the triangle rule (mmc_params_validate); the rigid body without the
   * masses must as well (the masses' own and offset inertia take some of the margin: 0.022 kg m^2
   * for Table 1's vehicle) */
  for (int k = 0; k < 3; k++) {
    int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    if (i_rb[k] > i_rb[k1] + i_rb[k2]) {
      snprintf(err, errsz,
               "parameters I_xx, I_yy, I_zz = %g, %g, %g kg m^2: the rigid body without the masses would have "
               "principal moments %.6g, %.6g, %.6g kg m^2, and its %c moment exceeds the sum of the other two "
               "(no rigid body has these)",
               p->I_xx, p->I_yy, p->I_zz, i_rb[0], i_rb[1], i_rb[2], axis[k]);
      return -1;
    }
  }
  /* the PID servo's integrals, D kicks and previous references are the first twelve of d->userdata
   * (the simulation steps them, sim/sim_servo.h) */
  if (p->servo_law == 1.0 && m->nuserdata < 12) {
    snprintf(err, errsz,
             "parameter servo_law = 1 (the PID servo) needs a model with <size nuserdata=\"12\"/> (its integrals, "
             "D kicks and previous references; "
             "this model has %d)",
             m->nuserdata);
    return -1;
  }
  /* Every numeric must exist before anything is edited, so a failure leaves the model untouched. */
  mmc_params probe;
  if (mmc_params_from_model(m, &probe, err, errsz) != 0) return -1;

  /* masses and inertias; the rigid body's inertial frame is its body frame */
  int b = v.body;
  m->body_mass[b] = p->M - 4.0 * p->m;
  for (int k = 0; k < 3; k++) {
    m->body_inertia[3 * b + k] = i_rb[k];
    m->body_ipos[3 * b + k] = 0.0;
  }
  m->body_iquat[4 * b] = 1.0;
  m->body_iquat[4 * b + 1] = m->body_iquat[4 * b + 2] = m->body_iquat[4 * b + 3] = 0.0;
  double i_cube = p->m * MMC_MASS_CUBE_EDGE_M * MMC_MASS_CUBE_EDGE_M / 6.0;
  mmc_rotor_cfg rotor;
  mmc_rotor_cfg_from_params(p, &rotor);
  double rest = mmc_params_mass_rest(p);
  for (int j = 0; j < 4; j++) {
    double dx = k_arm_dir[j][0], dy = k_arm_dir[j][1];
    int mb = v.body_mass[j];
    m->body_mass[mb] = p->m;
    for (int k = 0; k < 3; k++) {
      m->body_inertia[3 * mb + k] = i_cube;
      m->body_ipos[3 * mb + k] = 0.0;
    }
    m->body_pos[3 * mb] = dx * rest;
    m->body_pos[3 * mb + 1] = dy * rest;
    m->body_pos[3 * mb + 2] = p->z_m;
    int s = v.site_rotor[j];
    m->site_pos[3 * s] = dx * p->L;
    m->site_pos[3 * s + 1] = dy * p->L;
    m->site_pos[3 * s + 2] = p->z_r;

    int jn = v.jnt_mass[j];
    m->jnt_limited[jn] = 1;
    m->jnt_range[2 * jn] = -p->dl;
    m->jnt_range[2 * jn + 1] = p->dl;
    m->dof_damping[v.dof_mass[j]] = p->c_d;

    int ar = v.act_rotor[j], as = v.act_servo[j];
    m->actuator_dynprm[mjNDYN * ar] = p->T_r;
    m->actuator_ctrllimited[ar] = 1;
    m->actuator_ctrlrange[2 * ar] = 0.0;
    m->actuator_ctrlrange[2 * ar + 1] = p->omega_max;
    double gear[6] = {0, 0, 1, 0, 0, mmc_rotor_zeta(j) * p->b_m};
    memcpy(m->actuator_gear + 6 * ar, gear, sizeof(gear));
    m->actuator_ctrllimited[as] = 1;
    m->actuator_ctrlrange[2 * as] = -p->dl;
    m->actuator_ctrlrange[2 * as + 1] = p->dl;

    arm_geoms(m, p, j, dx, dy, rest);
  }
  m->opt.gravity[0] = 0.0;
  m->opt.gravity[1] = 0.0;
  m->opt.gravity[2] = -p->g;
  mmc_gimbal_apply(m, p); /* the testbed's joints, if the model has them (mmc_gimbal.c) */

  /* the numerics hold the values in force, so a saved or re-read model says what was simulated */
  const mmc_param_info* t = mmc_param_table();
  for (int i = 0; i < mmc_param_count(); i++) {
    int id = mj_name2id(m, mjOBJ_NUMERIC, t[i].name);
    m->numeric_data[m->numeric_adr[id]] = mmc_param_get(p, i);
  }

  /* derived constants (subtree masses, invweights, actuator_acc0, ...) for the new values */
  mjData* d = mj_makeData(m);
  if (!d) {
    snprintf(err, errsz, "mmc_model_apply: out of memory for mjData");
    return -1;
  }
  mj_setConst(m, d);
  mj_deleteData(d);
  return 0;
}

void mmc_model_engine_hold(mjModel* m, const mmc_vehicle* v) {
  for (int j = 0; j < 4; j++) m->actuator_dyntype[v->act_rotor[j]] = mjDYN_USER;
}

void mmc_state_read(const mjModel* m, const mjData* d, const mmc_vehicle* v, const mmc_params* p,
                    mmc_state* s) {
  const double* q = d->xquat + 4 * v->body;
  for (int k = 0; k < 4; k++) s->quat_w[k] = q[k];
  double w = q[0], x = q[1], y = q[2], z = q[3];
  double sp = 2.0 * (w * y - z * x);
  if (sp > 1.0) sp = 1.0;
  if (sp < -1.0) sp = -1.0;
  s->euler_rad[0] = atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  s->euler_rad[1] = asin(sp);
  s->euler_rad[2] = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));

  /* body-frame quantities from cvel, so the same code serves a free joint and a gimbal */
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_XBODY, v->body, vel, 1);
  for (int k = 0; k < 3; k++) s->rate_b_rad_s[k] = vel[k];
  mj_objectVelocity(m, d, mjOBJ_XBODY, v->body, vel, 0);
  for (int k = 0; k < 3; k++) {
    s->vel_w_m_s[k] = vel[3 + k];
    s->pos_w_m[k] = d->xpos[3 * v->body + k];
  }
  for (int j = 0; j < 4; j++) {
    s->mass_pos_m[j] = d->qpos[v->qpos_mass[j]];
    s->mass_vel_m_s[j] = d->qvel[v->dof_mass[j]];
    double om = d->act[v->actadr_rotor[j]];
    s->omega_rad_s[j] = om;
    s->thrust_n[j] = p->thrust_scale * p->b_f * om * om;
  }
}

void mmc_command_write(mjData* d, const mmc_vehicle* v, const double mass_ref_m[4],
                       const double omega_ref_rad_s[4]) {
  for (int j = 0; j < 4; j++) {
    if (mass_ref_m) d->ctrl[v->act_servo[j]] = mass_ref_m[j];
    if (omega_ref_rad_s) d->ctrl[v->act_rotor[j]] = omega_ref_rad_s[j];
  }
}

void mmc_state_set_rotors(mjData* d, const mmc_vehicle* v, double omega_rad_s) {
  for (int j = 0; j < 4; j++) {
    d->act[v->actadr_rotor[j]] = omega_rad_s;
    d->ctrl[v->act_rotor[j]] = omega_rad_s;
    d->qpos[v->qpos_mass[j]] = 0.0;
    d->qvel[v->dof_mass[j]] = 0.0;
    d->ctrl[v->act_servo[j]] = 0.0;
  }
}
