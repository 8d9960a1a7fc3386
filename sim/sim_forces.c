#include "sim_forces.h"

#include <stdlib.h>
#include <string.h>

#include "mmc_yaml.h"
#include "sim.h"
#include "sim_modules.h"

void sim_forces_at(const sim_forces_cfg* c, double t_s, const double R[9], double f_w_n[3], double tau_w_nm[3]) {
  memset(f_w_n, 0, 3 * sizeof *f_w_n);
  memset(tau_w_nm, 0, 3 * sizeof *tau_w_nm);
  for (int i = 0; i < c->n; i++) {
    const sim_pulse* p = &c->pulse[i];
    if (!(t_s >= p->t_s && t_s < p->t_s + p->duration_s)) continue;
    for (int k = 0; k < 3; k++) {
      double f = p->force_n[k], t = p->torque_nm[k];
      if (p->body_frame) {
        f = R[3 * k] * p->force_n[0] + R[3 * k + 1] * p->force_n[1] + R[3 * k + 2] * p->force_n[2];
        t = R[3 * k] * p->torque_nm[0] + R[3 * k + 1] * p->torque_nm[1] + R[3 * k + 2] * p->torque_nm[2];
      }
      f_w_n[k] += f;
      tau_w_nm[k] += t;
    }
  }
}

/* ---- the forces: block ---- */

typedef struct yaml_pulse {
  char* t_s;
  char* duration_s;
  char** force_n;
  unsigned force_n_count;
  char** torque_nm;
  unsigned torque_nm_count;
  char* frame;
} yaml_pulse;

typedef struct yaml_forces {
  yaml_pulse* pulses;
  unsigned pulses_count;
} yaml_forces;

static const cyaml_schema_field_t k_pulse_fields[] = {
    MMC_YAML_STR_REQ("t_s", yaml_pulse, t_s),
    MMC_YAML_STR_REQ("duration_s", yaml_pulse, duration_s),
    MMC_YAML_STR_LIST("force_n", 0, yaml_pulse, force_n, 1, 32),
    MMC_YAML_STR_LIST("torque_nm", 0, yaml_pulse, torque_nm, 1, 32),
    MMC_YAML_STR_OPT("frame", yaml_pulse, frame),
    CYAML_FIELD_END};
static const cyaml_schema_value_t k_pulse_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, yaml_pulse, k_pulse_fields)};

static const cyaml_schema_field_t k_fields[] = {
    CYAML_FIELD_SEQUENCE("pulses", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_forces, pulses, &k_pulse_value, 0,
                         SIM_FORCES_PULSES_MAX),
    CYAML_FIELD_END};

static const mmc_num_rule k_time = {0.0, 1.0e6, 0, 0, "s"};
static const mmc_num_rule k_dur = {0.0, 1.0e6, 1, 0, "s"};
static const mmc_num_rule k_force = {-1.0e4, 1.0e4, 0, 0, "N"};
static const mmc_num_rule k_torque = {-1.0e4, 1.0e4, 0, 0, "N m"};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  (void)sc;
  memset(cfg, 0, sizeof(sim_forces_cfg));
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  const yaml_forces* v = raw;
  sim_forces_cfg* o = cfg;
  (void)sc;
  o->n = (int)v->pulses_count;
  int from = mmc_yaml_key_line(d->text, "pulses", 0, mmc_yaml_key_line(d->text, "forces", 0, 1));
  for (int i = 0; i < o->n; i++) {
    const yaml_pulse* y = &v->pulses[i];
    sim_pulse* p = &o->pulse[i];
    char b[32];
    snprintf(b, sizeof b, "forces.pulses[%d]", i);
    int line = mmc_yaml_key_line(d->text, "duration_s", i, from);
    int nf = 0, nt = 0;
    if (mmc_yaml_opt_number(d, b, "t_s", y->t_s, &k_time, &p->t_s, err, errsz) ||
        mmc_yaml_opt_number(d, b, "duration_s", y->duration_s, &k_dur, &p->duration_s, err, errsz) ||
        mmc_yaml_opt_list(d, b, "force_n", y->force_n, y->force_n_count > 3 ? 3 : y->force_n_count, &k_force,
                          p->force_n, &nf, err, errsz) ||
        mmc_yaml_opt_list(d, b, "torque_nm", y->torque_nm, y->torque_nm_count > 3 ? 3 : y->torque_nm_count,
                          &k_torque, p->torque_nm, &nt, err, errsz))
      return -1;
    if ((y->force_n && y->force_n_count != 3) || (y->torque_nm && y->torque_nm_count != 3))
      return mmc_yaml_fail(d, line, err, errsz, "%s: force_n and torque_nm are lists of 3 (x, y, z)", b);
    if (y->frame && strcmp(y->frame, "world") && strcmp(y->frame, "body"))
      return mmc_yaml_fail(d, line, err, errsz, "%s.frame: '%s' is not a frame (allowed: world, body)", b, y->frame);
    p->body_frame = y->frame && !strcmp(y->frame, "body");
  }
  return 0;
}

const sim_block sim_forces_block =
    SIM_BLOCK("forces", k_fields, yaml_forces, sim_forces_cfg, block_defaults, block_convert,
              "  forces: {pulses: [{t_s: 5, duration_s: 0.5, force_n: [20, 0, 0], torque_nm: [0, 0, 0],\n"
              "                     frame: world}]}\n"
              "    any kind: force and torque pulses on body vehicle (force at its CoG), world or body frame\n");

/* ---- the forces module (sim_modules.h) ---- */

static int module_after_kinematics(void* ctx, const sim* s, double t_s, mmc_err* e) {
  (void)e;
  double R[9], f[3], tau[3];
  sim_vehicle_rotation(s, R);
  sim_forces_at(ctx, t_s, R, f, tau);
  sim_loads_add(s->loads, NULL, f, tau);
  return 0;
}

static int module_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  (void)e;
  double R[9], f[3], tau[3];
  sim_vehicle_rotation(s, R);
  sim_forces_at(ctx, t_s, R, f, tau);
  double* x = s->d->xfrc_applied + 6 * s->v.body;
  for (int k = 0; k < 3; k++) {
    x[k] += f[k];
    x[3 + k] += tau[k];
  }
  return 0;
}

static int module_attach(sim* s, const void* cfg, mmc_err* e) {
  sim_forces_cfg* c = malloc(sizeof *c);
  if (!c) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the force pulses");
  *c = *(const sim_forces_cfg*)cfg;
  sim_hooks h = {.name = "forces", .ctx = c, .after_kinematics = module_after_kinematics,
                 .substep = module_substep, .close = free};
  if (sim_hook_add(s, &h, e) == 0) return 0;
  free(c);
  return -1;
}

const sim_module sim_module_forces = {.block = &sim_forces_block, .attach = module_attach};
