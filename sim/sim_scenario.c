#include "sim_scenario.h"

#include <cyaml/cyaml.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "mmc_parse.h"
#include "mmc_suggest.h"
#include "mmc_yaml.h"
#include "sim_modules.h"
#include "sim_scenario_ctl.h"

/* ---- the raw schema: every scalar is loaded as text and parsed here ---- */

typedef struct yaml_params {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) char* name;
#include "mmc_params_list.h"
#undef MMC_PARAM
} yaml_params;

typedef struct yaml_initial {
  char* height_m;
  char* roll_deg;
  char* pitch_deg;
  char* yaw_deg;
  char* x_m;
  char* y_m;
} yaml_initial;

typedef struct yaml_ref {
  char* t_s;
  char* roll_deg;
  char* pitch_deg;
  char* yaw_deg;
  char* height_m;
  char* x_m;
  char* y_m;
} yaml_ref;

typedef struct yaml_waypoint {
  char* x_m;
  char* y_m;
  char* height_m;
  char* yaw_deg;
  char* speed_m_s;
  char* radius_m;
  char* hold_s;
  char* land;
} yaml_waypoint;

typedef struct yaml_scenario {
  char* name;
  char* kind;
  char* model;
  char* duration_s;
  char* timestep_s;
  char* integrator;
  char* seed;
  yaml_params* params;
  yaml_initial* initial;
  yaml_ref* schedule;
  unsigned schedule_count;
  yaml_waypoint* waypoints;
  unsigned waypoints_count;
  void* block[SIM_BLOCKS_MAX]; /* the raw text of each block of the schema, NULL when absent */
} yaml_scenario;

#define STR_OPT MMC_YAML_STR_OPT
#define STR_REQ MMC_YAML_STR_REQ

/* The params: mapping's keys are exactly the canonical names (X-macro). */
static const cyaml_schema_field_t k_params_fields[] = {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) STR_OPT(#name, yaml_params, name),
#include "mmc_params_list.h"
#undef MMC_PARAM
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_initial_fields[] = {
    STR_OPT("height_m", yaml_initial, height_m), STR_OPT("roll_deg", yaml_initial, roll_deg),
    STR_OPT("pitch_deg", yaml_initial, pitch_deg), STR_OPT("yaw_deg", yaml_initial, yaw_deg),
    STR_OPT("x_m", yaml_initial, x_m), STR_OPT("y_m", yaml_initial, y_m),
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_ref_fields[] = {
    STR_REQ("t_s", yaml_ref, t_s),           STR_OPT("roll_deg", yaml_ref, roll_deg),
    STR_OPT("pitch_deg", yaml_ref, pitch_deg), STR_OPT("yaw_deg", yaml_ref, yaw_deg),
    STR_OPT("height_m", yaml_ref, height_m),  STR_OPT("x_m", yaml_ref, x_m),
    STR_OPT("y_m", yaml_ref, y_m),            CYAML_FIELD_END};

static const cyaml_schema_value_t k_ref_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, yaml_ref, k_ref_fields),
};

static const cyaml_schema_field_t k_waypoint_fields[] = {
    STR_REQ("x_m", yaml_waypoint, x_m),         STR_REQ("y_m", yaml_waypoint, y_m),
    STR_REQ("height_m", yaml_waypoint, height_m), STR_OPT("yaw_deg", yaml_waypoint, yaw_deg),
    STR_OPT("speed_m_s", yaml_waypoint, speed_m_s), STR_OPT("radius_m", yaml_waypoint, radius_m),
    STR_OPT("hold_s", yaml_waypoint, hold_s),   STR_OPT("land", yaml_waypoint, land),
    CYAML_FIELD_END};

static const cyaml_schema_value_t k_waypoint_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, yaml_waypoint, k_waypoint_fields),
};

/* The core fields; the blocks' fields follow them in the schema built for each load. */
static const cyaml_schema_field_t k_core_fields[] = {
    STR_OPT("name", yaml_scenario, name),
    STR_REQ("kind", yaml_scenario, kind),
    STR_REQ("model", yaml_scenario, model),
    STR_REQ("duration_s", yaml_scenario, duration_s),
    STR_REQ("timestep_s", yaml_scenario, timestep_s),
    STR_OPT("integrator", yaml_scenario, integrator),
    CYAML_FIELD_IGNORE("controller", CYAML_FLAG_DEFAULT), /* a name or a mapping: read by parse_controller */
    STR_OPT("seed", yaml_scenario, seed),
    CYAML_FIELD_MAPPING_PTR("params", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, params,
                            k_params_fields),
    CYAML_FIELD_MAPPING_PTR("initial", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, initial,
                            k_initial_fields),
    CYAML_FIELD_SEQUENCE("schedule", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, schedule,
                         &k_ref_value, 0, SIM_SCHEDULE_MAX),
    CYAML_FIELD_SEQUENCE("waypoints", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, waypoints,
                         &k_waypoint_value, 0, SIM_WAYPOINTS_MAX),
};
enum { k_n_core = sizeof k_core_fields / sizeof k_core_fields[0] };

const char sim_scenario_help[] =
    "  name: flight_steps            optional; default: the file name without .yaml\n"
    "  kind: flight                  what is simulated (below)\n"
    "  model: ../models/mmc_quad.xml MJCF, relative to the scenario file\n"
    "  duration_s: 40                simulated time, s\n"
    "  timestep_s: 0.001             physics step, s: <= T_s, T_s / timestep_s an integer\n"
    "  integrator: rk4               optional: euler (MuJoCo's semi-implicit Euler, first order)\n"
    "                                or rk4 (its Runge-Kutta, 4th order: the crossover and the\n"
    "                                critical gain within 0.1 % of the analysis up to\n"
    "                                timestep_s = T_s); default: the model's <option>\n"
    "  controller: mmc               the control law (below), or a user's controller from a shared\n"
    "                                object: {plugin: PATH.so, params: {NAME: VALUE, ...}} (PATH\n"
    "                                relative to the scenario file; mmcsim/controller.h)\n"
    "  seed: 1                       optional, for seeded noise\n"
    "  params: {Kp_in: 0.7}          optional overrides, canonical names ('mmcsim params')\n"
    "  initial: {height_m: 5, roll_deg: 0, pitch_deg: 0, yaw_deg: 0, x_m: 0, y_m: 0}\n"
    "                                optional, default 0 (x_m, y_m: the vehicle's world position)\n"
    "  schedule:                     reference steps, times strictly increasing, within duration,\n"
    "                                at most 256 entries\n"
    "    - {t_s: 2, roll_deg: 5}     keys: t_s, roll_deg, pitch_deg, yaw_deg, height_m, x_m, y_m;\n"
    "    - {t_s: 8, roll_deg: 0}     absent keys keep the previous reference\n"
    "  waypoints:                    optional, flown in order from t = 0, at most 64:\n"
    "    - {x_m: 0, y_m: 0, height_m: 5, speed_m_s: 1, radius_m: 0.1, hold_s: 5}\n"
    "                                the reference moves from the last point to this one at\n"
    "                                speed_m_s (default v_xy_max; climbing at most 1 m/s), the\n"
    "                                point is reached when the vehicle is within radius_m (default\n"
    "                                0.1 m) of it, then held hold_s (default 0); yaw_deg optional\n"
    "    - {x_m: 0, y_m: 0, height_m: 0.535, land: true, speed_m_s: 0.5}\n"
    "                                land: descend at speed_m_s (at most 0.9 m/s) to the ground\n"
    "                                and stay there, rotors drawn down (height_m: where it stands)\n"
    "  x_m, y_m (in initial or the schedule) or waypoints switch the horizontal position loop on: roll and\n"
    "  pitch then follow from it (Kp_xy, Kp_vxy, Ki_vxy, v_xy_max, tilt_max) and a schedule\n"
    "  may not set roll_deg or pitch_deg.  Without them the attitude references are flown as\n"
    "  given (the paper's experiments) and the position is free.\n"
    "  Before the first entry the references equal the initial state.  Numbers are checked\n"
    "  strictly (no trailing text, no NaN/Inf, ranges); errors name file, line and field.\n";

/* ---- one load: the schema (core fields + blocks), the file, libcyaml's log ---- */

typedef struct load_ctx {
  mmc_yaml_doc doc; /* doc.text: the file's contents, for locating keys */
  mmc_yaml_log log;
  char* text;
  const sim_scenario_schema* schema;
  const sim_block* blocks[SIM_BLOCKS_MAX]; /* the simulation's own, then the schema's, no duplicates */
  int n_blocks;
  cyaml_schema_field_t fields[k_n_core + SIM_BLOCKS_MAX + 1];
  cyaml_schema_value_t top;
  const char* controller_set; /* controller: set from outside the file (sim_scenario_load_set), or NULL */
} load_ctx;

#define fail(c, line, err, errsz, ...) mmc_yaml_fail(&(c)->doc, line, err, errsz, __VA_ARGS__)
#define find_key_line mmc_yaml_key_line

static int add_block(load_ctx* c, const sim_block* b, mmc_err* e) {
  for (int i = 0; i < c->n_blocks; i++)
    if (c->blocks[i] == b) return 0;
  if (c->n_blocks == SIM_BLOCKS_MAX)
    return mmc_err_set(e, MMC_ERR_INTERNAL, "more than %d scenario blocks", SIM_BLOCKS_MAX);
  if (b->cfg_size > SIM_BLOCK_CFG_MAX)
    return mmc_err_set(e, MMC_ERR_INTERNAL, "block %s: configuration of %zu bytes (at most %d)", b->key, b->cfg_size,
                       SIM_BLOCK_CFG_MAX);
  c->blocks[c->n_blocks++] = b;
  return 0;
}

/* The schema of this load: the core fields, then one optional mapping per block. */
static int build_schema(load_ctx* c, const sim_scenario_schema* schema, mmc_err* e) {
  c->schema = schema;
  for (int i = 0; i < sim_module_count(); i++) /* the simulation's own: sensors, ... */
    if (add_block(c, sim_module_at(i)->block, e) != 0) return -1;
  for (int i = 0; i < schema->n_kinds; i++)
    if (schema->kinds[i].block && add_block(c, schema->kinds[i].block, e) != 0) return -1;
  for (int i = 0; i < schema->n_blocks; i++)
    if (add_block(c, schema->blocks[i], e) != 0) return -1;
  memcpy(c->fields, k_core_fields, sizeof k_core_fields);
  for (int i = 0; i < c->n_blocks; i++) {
    cyaml_schema_field_t* f = &c->fields[k_n_core + i];
    memset(f, 0, sizeof *f);
    f->key = c->blocks[i]->key;
    f->data_offset = (uint32_t)(offsetof(yaml_scenario, block) + (size_t)i * sizeof(void*));
    f->value.type = CYAML_MAPPING;
    f->value.flags = (enum cyaml_flag)(CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL);
    f->value.data_size = (uint32_t)c->blocks[i]->raw_size;
    f->value.mapping.fields = c->blocks[i]->fields;
  }
  memset(&c->fields[k_n_core + c->n_blocks], 0, sizeof c->fields[0]); /* CYAML_FIELD_END */
  memset(&c->top, 0, sizeof c->top);
  c->top.type = CYAML_MAPPING;
  c->top.flags = CYAML_FLAG_POINTER;
  c->top.data_size = sizeof(yaml_scenario);
  c->top.mapping.fields = c->fields;
  return 0;
}

/* Line of schedule entry i (0-based): the (i)-th "t_s:" after "schedule:". */
static int schedule_line(const load_ctx* c, int i) {
  int s = find_key_line(c->text, "schedule", 0, 1);
  return find_key_line(c->text, "t_s", i, s ? s : 1);
}

typedef mmc_num_rule num_rule;

static int get_number(const load_ctx* c, int line, const char* field, const char* text, const num_rule* r,
                      double* out, char* err, size_t errsz) {
  return mmc_yaml_number(&c->doc, line, field, text, r, out, err, errsz);
}

/* ---- ranges of the scenario's own fields ---- */

static const num_rule k_duration = {0.0, 1.0e6, 1, 0, "s"};
static const num_rule k_timestep = {0.0, 1.0, 1, 0, "s"};
static const num_rule k_angle = {-80.0, 80.0, 1, 1, "deg"}; /* the divergence bound is 80 deg */
static const num_rule k_yaw = {-180.0, 180.0, 0, 0, "deg"};
static const num_rule k_height = {-1.0e4, 1.0e4, 0, 0, "m"};
static const num_rule k_pos = {-1.0e5, 1.0e5, 0, 0, "m"};

static const num_rule* axis_rule(int axis) {
  return axis == SIM_AXIS_YAW ? &k_yaw : axis == SIM_AXIS_HEIGHT ? &k_height : axis >= SIM_AXIS_X ? &k_pos : &k_angle;
}

static const char* const k_axis_key[SIM_AXIS_COUNT] = {"roll_deg", "pitch_deg", "yaw_deg", "height_m", "x_m", "y_m"};

const char* sim_axis_key(int axis) { return axis >= 0 && axis < SIM_AXIS_COUNT ? k_axis_key[axis] : NULL; }

void sim_scenario_resolve_path(const char* scenario_path, const char* model, char* out, size_t outsz) {
  if (model[0] == '/') {
    snprintf(out, outsz, "%s", model);
    return;
  }
  const char* slash = strrchr(scenario_path, '/');
  if (!slash)
    snprintf(out, outsz, "%s", model);
  else
    snprintf(out, outsz, "%.*s/%s", (int)(slash - scenario_path), scenario_path, model);
}

static void default_name(const char* path, char* out, size_t outsz) {
  const char* base = strrchr(path, '/');
  base = base ? base + 1 : path;
  size_t n = strlen(base);
  if (n > 5 && strcmp(base + n - 5, ".yaml") == 0) n -= 5;
  else if (n > 4 && strcmp(base + n - 4, ".yml") == 0) n -= 4;
  if (n >= outsz) n = outsz - 1;
  memcpy(out, base, n);
  out[n] = '\0';
}

static int convert_kind(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  const sim_scenario_schema* sch = c->schema;
  for (int k = 0; k < sch->n_kinds; k++)
    if (!strcmp(y->kind, sch->kinds[k].name)) {
      sc->kind = k;
      snprintf(sc->kind_name, sizeof sc->kind_name, "%s", sch->kinds[k].name);
      sc->models = sch->kinds[k].models;
      return 0;
    }
  char allowed[512] = "";
  for (int i = 0; i < sch->n_kinds; i++)
    snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s%s", i ? ", " : "", sch->kinds[i].name);
  return fail(c, find_key_line(c->text, "kind", 0, 1), err, errsz, "kind: '%s' is not a known kind (allowed: %s)",
              y->kind, allowed);
}

/* Every block of the schema: defaults, then the file's values when it has the block. */
static int convert_blocks(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  sc->n_blocks = c->n_blocks;
  for (int i = 0; i < c->n_blocks; i++) {
    sim_block_slot* s = &sc->block[i];
    s->def = c->blocks[i];
    s->present = y->block[i] != NULL;
    memset(s->cfg, 0, sizeof s->cfg);
    if (s->def->defaults) s->def->defaults(s->cfg, sc);
  }
  for (int i = 0; i < c->n_blocks; i++) {
    sim_block_slot* s = &sc->block[i];
    if (s->present && s->def->convert && s->def->convert(&c->doc, y->block[i], s->cfg, sc, err, errsz) != 0)
      return -1;
  }
  return 0;
}

static const num_rule k_speed = {0.0, 100.0, 1, 0, "m/s"};
static const num_rule k_radius = {0.0, 100.0, 1, 0, "m"};
static const num_rule k_hold = {0.0, 1.0e6, 0, 0, "s"};

/* The waypoints; a schedule may then set only yaw_deg (the waypoints give x, y, height). */
static int convert_waypoints(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  char field[96];
  sc->n_waypoints = (int)y->waypoints_count;
  int wline = find_key_line(c->text, "waypoints", 0, 1);
  for (int i = 0; i < sc->n_waypoints; i++) {
    const yaml_waypoint* w = &y->waypoints[i];
    sim_waypoint* o = &sc->waypoints[i];
    int line = find_key_line(c->text, "x_m", i, wline ? wline : 1);
    memset(o, 0, sizeof *o);
    o->speed_m_s = 0.0; /* 0: the parameter v_xy_max */
    o->radius_m = 0.1;
    const char* txt[3] = {w->x_m, w->y_m, w->height_m};
    const char* key[3] = {"x_m", "y_m", "height_m"};
    for (int a = 0; a < 3; a++) {
      snprintf(field, sizeof field, "waypoints[%d].%s", i, key[a]);
      if (get_number(c, line, field, txt[a], a == 2 ? &k_height : &k_pos, &o->pos_m[a], err, errsz)) return -1;
    }
    struct { const char* text; const char* key; const num_rule* r; double* dst; } opt[] = {
        {w->yaw_deg, "yaw_deg", &k_yaw, &o->yaw_deg},
        {w->speed_m_s, "speed_m_s", &k_speed, &o->speed_m_s},
        {w->radius_m, "radius_m", &k_radius, &o->radius_m},
        {w->hold_s, "hold_s", &k_hold, &o->hold_s}};
    for (size_t k = 0; k < sizeof opt / sizeof opt[0]; k++) {
      if (!opt[k].text) continue;
      snprintf(field, sizeof field, "waypoints[%d].%s", i, opt[k].key);
      if (get_number(c, line, field, opt[k].text, opt[k].r, opt[k].dst, err, errsz)) return -1;
    }
    o->has_yaw = w->yaw_deg != NULL;
    if (w->land) {
      if (strcmp(w->land, "true") && strcmp(w->land, "false"))
        return fail(c, line, err, errsz, "waypoints[%d].land: '%s' is not a boolean (allowed true, false)", i, w->land);
      o->land = !strcmp(w->land, "true");
    }
    if (o->land && o->speed_m_s > SIM_LAND_SPEED_MAX_M_S)
      return fail(c, line, err, errsz,
                  "waypoints[%d].speed_m_s = %s: a landing descends at most at %g m/s (a touchdown faster than 1 m/s "
                  "is a crash)",
                  i, mmc_num_str(o->speed_m_s).s, SIM_LAND_SPEED_MAX_M_S);
  }
  if (sc->n_waypoints == 0) return 0;
  sc->position = 1;
  for (int i = 0; i < sc->n_schedule; i++)
    if (sc->schedule[i].set_mask & (SIM_REF_X | SIM_REF_Y | SIM_REF_HEIGHT))
      return fail(c, schedule_line(c, i), err, errsz,
                  "schedule[%d]: with waypoints the waypoints give x_m, y_m and height_m (allowed keys then: t_s, "
                  "yaw_deg)",
                  i);
  return 0;
}

/* params: canonical names only (libcyaml rejects others), each range-checked. */
static int convert_params(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  char field[96];
  memset(sc->param_set, 0, sizeof sc->param_set);
  if (y->params) {
    static const size_t k_off[] = {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) offsetof(yaml_params, name),
#include "mmc_params_list.h"
#undef MMC_PARAM
    };
    int pline = find_key_line(c->text, "params", 0, 1);
    for (int i = 0; i < mmc_param_count(); i++) {
      const char* val = *(char* const*)(const void*)((const char*)y->params + k_off[i]);
      if (!val) continue;
      const mmc_param_info* t = &mmc_param_table()[i];
      num_rule r = {t->lo, t->hi, (t->flags & MMC_LO_OPEN) != 0, (t->flags & MMC_HI_OPEN) != 0, t->unit};
      snprintf(field, sizeof field, "params.%s", t->name);
      double v;
      if (get_number(c, find_key_line(c->text, t->name, 0, pline), field, val, &r, &v, err, errsz)) return -1;
      if (!mmc_param_in_range(i, v))
        return fail(c, find_key_line(c->text, t->name, 0, pline), err, errsz, "%s = %s is out of range", field, mmc_num_str(v).s);
      sc->param_set[i] = 1;
      sc->param_value[i] = v;
    }
  }
  return 0;
}

static int convert(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  char field[96];

  if (y->name) {
    if (!y->name[0] || strlen(y->name) >= SIM_NAME_MAX || strchr(y->name, '/'))
      return fail(c, find_key_line(c->text, "name", 0, 1), err, errsz,
                  "name: '%s' must be 1 to %d characters without '/'", y->name, SIM_NAME_MAX - 1);
    snprintf(sc->name, sizeof sc->name, "%s", y->name);
  } else {
    default_name(c->doc.path, sc->name, sizeof sc->name);
  }
  if (convert_kind(c, y, sc, err, errsz) != 0) return -1;

  if (!y->model[0]) return fail(c, find_key_line(c->text, "model", 0, 1), err, errsz, "model: empty path");
  sim_scenario_resolve_path(c->doc.path, y->model, sc->model_path, sizeof sc->model_path);
  if (sim_scenario_parse_controller(&c->doc, c->controller_set, sc, err, errsz) != 0) return -1;

  if (get_number(c, find_key_line(c->text, "duration_s", 0, 1), "duration_s", y->duration_s, &k_duration,
                 &sc->duration_s, err, errsz))
    return -1;
  sc->timestep_line = find_key_line(c->text, "timestep_s", 0, 1);
  if (get_number(c, sc->timestep_line, "timestep_s", y->timestep_s, &k_timestep,
                 &sc->timestep_s, err, errsz))
    return -1;
  if (sc->timestep_s > sc->duration_s)
    return fail(c, find_key_line(c->text, "timestep_s", 0, 1), err, errsz,
                "timestep_s = %s is longer than duration_s = %s (allowed (0, duration_s] s)",
                mmc_num_str(sc->timestep_s).s, mmc_num_str(sc->duration_s).s);

  sc->integrator = SIM_INTEGRATOR_MODEL;
  if (y->integrator) {
    if (!strcmp(y->integrator, "euler"))
      sc->integrator = SIM_INTEGRATOR_EULER;
    else if (!strcmp(y->integrator, "rk4"))
      sc->integrator = SIM_INTEGRATOR_RK4;
    else
      return fail(c, find_key_line(c->text, "integrator", 0, 1), err, errsz,
                  "integrator: '%s' is not an integrator (allowed: euler, rk4)", y->integrator);
  }

  sc->seed = 0;
  if (y->seed) {
    char* end = NULL;
    errno = 0;
    const char* s = y->seed;
    unsigned long long v = strtoull(s, &end, 10);
    if (*s == '-' || *s == '+' || end == s || *end != '\0' || errno == ERANGE)
      return fail(c, find_key_line(c->text, "seed", 0, 1), err, errsz,
                  "seed: '%s' is not a non-negative integer (allowed [0, 2^64-1])", s);
    sc->seed = v;
  }

  if (convert_params(c, y, sc, err, errsz) != 0) return -1;

  /* initial state */
  sc->init_height_m = 0.0;
  sc->init_euler_deg[0] = sc->init_euler_deg[1] = sc->init_euler_deg[2] = 0.0;
  sc->init_xy_m[0] = sc->init_xy_m[1] = 0.0;
  sc->position = 0;
  if (y->initial) {
    int iline = find_key_line(c->text, "initial", 0, 1);
    const char* txt[SIM_AXIS_COUNT] = {y->initial->roll_deg, y->initial->pitch_deg, y->initial->yaw_deg,
                                       y->initial->height_m, y->initial->x_m,     y->initial->y_m};
    double* dst[SIM_AXIS_COUNT] = {&sc->init_euler_deg[0], &sc->init_euler_deg[1], &sc->init_euler_deg[2],
                                   &sc->init_height_m,     &sc->init_xy_m[0],     &sc->init_xy_m[1]};
    sc->position = y->initial->x_m || y->initial->y_m;
    for (int a = 0; a < SIM_AXIS_COUNT; a++) {
      if (!txt[a]) continue;
      snprintf(field, sizeof field, "initial.%s", k_axis_key[a]);
      if (get_number(c, find_key_line(c->text, k_axis_key[a], 0, iline), field, txt[a], axis_rule(a), dst[a], err,
                     errsz))
        return -1;
    }
  }

  /* schedule: resolved so that every entry carries every reference */
  double prev[SIM_AXIS_COUNT] = {sc->init_euler_deg[0], sc->init_euler_deg[1], sc->init_euler_deg[2],
                                 sc->init_height_m,     sc->init_xy_m[0],     sc->init_xy_m[1]};
  sc->n_schedule = (int)y->schedule_count;
  for (int i = 0; i < sc->n_schedule; i++) {
    const yaml_ref* e = &y->schedule[i];
    sim_ref_point* pt = &sc->schedule[i];
    int line = schedule_line(c, i);
    num_rule tr = {0.0, sc->duration_s, 0, 0, "s"};
    snprintf(field, sizeof field, "schedule[%d].t_s", i);
    if (get_number(c, line, field, e->t_s, &tr, &pt->t_s, err, errsz)) return -1;
    if (i > 0 && !(pt->t_s > sc->schedule[i - 1].t_s))
      return fail(c, line, err, errsz, "%s = %g must be later than schedule[%d].t_s = %g (times strictly increasing)",
                  field, pt->t_s, i - 1, sc->schedule[i - 1].t_s);
    const char* txt[SIM_AXIS_COUNT] = {e->roll_deg, e->pitch_deg, e->yaw_deg, e->height_m, e->x_m, e->y_m};
    pt->set_mask = 0;
    for (int a = 0; a < SIM_AXIS_COUNT; a++) {
      pt->ref[a] = prev[a];
      if (!txt[a]) continue;
      snprintf(field, sizeof field, "schedule[%d].%s", i, k_axis_key[a]);
      if (get_number(c, line, field, txt[a], axis_rule(a), &pt->ref[a], err, errsz)) return -1;
      pt->set_mask |= 1u << a;
      prev[a] = pt->ref[a];
    }
    if (pt->set_mask & (SIM_REF_X | SIM_REF_Y)) sc->position = 1;
  }
  if (convert_waypoints(c, y, sc, err, errsz) != 0) return -1;
  /* position control gives the roll and pitch references: a schedule cannot give them too */
  for (int i = 0; sc->position && i < sc->n_schedule; i++)
    if (sc->schedule[i].set_mask & (SIM_REF_ROLL | SIM_REF_PITCH))
      return fail(c, schedule_line(c, i), err, errsz,
                  "schedule[%d].%s: with x_m, y_m (position control) the roll and pitch references come from the "
                  "position loop (allowed keys then: t_s, x_m, y_m, height_m, yaw_deg)",
                  i, sc->schedule[i].set_mask & SIM_REF_ROLL ? "roll_deg" : "pitch_deg");
  return convert_blocks(c, y, sc, err, errsz);
}

/* The closest key of the schema, walked through every mapping and sequence (so a key added to the
 * schema, a block's too, is suggested without a list to keep), then the canonical parameter names
 * (a parameter written outside params:): util/mmc_suggest.h's distance, accepted when at most 2 and
 * less than half the key's length, for both. */
static const char* suggest_key(const load_ctx* c, const char* key) {
  mmc_suggester sg;
  mmc_suggest_init(&sg, key, 2, MMC_SUGGEST_HALF);
  mmc_yaml_suggest_walk(c->fields, 6, &sg);
  if (sg.best) return sg.best;
  const mmc_param_info* t = mmc_param_table();
  for (int i = 0; i < mmc_param_count(); i++) mmc_suggest_offer(&sg, t[i].name);
  return sg.best;
}

static int load_failed(load_ctx* c, cyaml_err_t ce, char* err, size_t errsz) {
  char msg[256];
  mmc_yaml_log_first_message(c->log.text, msg, sizeof msg);
  int log_line = mmc_yaml_log_line(c->log.text);
  const char* unk = strstr(msg, "Unexpected key: ");
  if (unk) {
    const char* key = unk + strlen("Unexpected key: ");
    const char* best = suggest_key(c, key);
    char hint[96] = "";
    if (mmc_param_find(key) >= 0) /* a parameter outside params: */
      snprintf(hint, sizeof hint, " ('%s' is a parameter: write it under params:)", key);
    else if (best)
      snprintf(hint, sizeof hint, " (did you mean '%s'?)", best);
    int kl = find_key_line(c->text, key, 0, log_line);
    char blocks[256] = "";
    for (int i = 0; i < c->n_blocks; i++)
      snprintf(blocks + strlen(blocks), sizeof blocks - strlen(blocks), " %s", c->blocks[i]->key);
    return fail(c, kl ? kl : log_line, err, errsz,
                "unknown key '%s'%s (allowed: name kind model duration_s timestep_s controller seed params "
                "initial schedule%s; params: the names of 'mmcsim params'; initial: height_m roll_deg pitch_deg "
                "yaw_deg x_m y_m; schedule entries: t_s roll_deg pitch_deg yaw_deg height_m x_m y_m; waypoints: x_m y_m "
                "height_m yaw_deg speed_m_s radius_m hold_s land)",
                key, hint, blocks);
  }
  char what[512];
  mmc_yaml_describe(c->log.text, ce, what, sizeof what);
  if (ce == CYAML_ERR_MAPPING_FIELD_MISSING) /* what the mapping needs: a schedule entry's t_s, or the top level's */
    return fail(c, log_line, err, errsz, "%s (required: %s)", what,
                strncmp(what, "required", 8) ? "t_s in every schedule entry" : "kind model duration_s timestep_s controller");
  return fail(c, log_line, err, errsz, "%s", what);
}

const char* sim_integrator_name(int integrator) {
  return integrator == SIM_INTEGRATOR_EULER ? "euler" : integrator == SIM_INTEGRATOR_RK4 ? "rk4" : "model";
}

/* ---- fields set from outside the file (sim_scenario_load_set) ---- */

/* The fields allowed at one level, into buf ("a b c"). */
static void field_keys(const cyaml_schema_field_t* f, char* buf, size_t n) {
  buf[0] = '\0';
  for (; f && f->key; f++) snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", buf[0] ? " " : "", f->key);
}

/* The next segment of *p (up to '.') into seg; 0, or -1 when empty or too long. */
static int next_seg(const char** p, char* seg, size_t n) {
  size_t k = strcspn(*p, ".");
  if (k == 0 || k >= n) return -1;
  memcpy(seg, *p, k);
  seg[k] = '\0';
  *p += k + ((*p)[k] == '.');
  return 0;
}

/* The count of a libcyaml sequence (count_size bytes at count_offset). */
static unsigned long seq_count(const char* base, const cyaml_schema_field_t* f) {
  const char* c = base + f->count_offset;
  switch (f->count_size) {
    case 1: return *(const uint8_t*)c;
    case 2: return *(const uint16_t*)(const void*)c;
    case 4: return *(const uint32_t*)(const void*)c;
    default: return (unsigned long)*(const uint64_t*)(const void*)c;
  }
}

/* Walk path through fields (the top level: the raw document at base, which may be NULL for a
 * check only); at its end, when base is not NULL, put value there (libcyaml's allocator: freed with
 * the document).  0, or -1 with err. */
static int walk_field(const cyaml_schema_field_t* fields, char* base, const char* path, const char* value, char* err,
                      size_t errsz) {
  const char* p = path;
  char seg[96], keys[512];
  for (;;) {
    if (next_seg(&p, seg, sizeof seg) != 0) {
      snprintf(err, errsz, "field '%s': an empty or overlong segment", path);
      return -1;
    }
    const cyaml_schema_field_t* f = fields;
    while (f->key && strcmp(f->key, seg)) f++;
    if (!f->key) {
      field_keys(fields, keys, sizeof keys);
      snprintf(err, errsz, "field '%s': no '%s' there (allowed: %s)", path, seg, keys);
      return -1;
    }
    void** slot = base ? (void**)(void*)(base + f->data_offset) : NULL;
    if (!*p) { /* the value */
      if (f->value.type != CYAML_STRING) {
        snprintf(err, errsz, "field '%s' is a %s, not a value: name a field below it", path,
                 f->value.type == CYAML_MAPPING ? "mapping" : "list");
        return -1;
      }
      if (!slot) return 0;
      size_t n = strlen(value) + 1;
      char* t = cyaml_mem(NULL, NULL, n);
      if (!t) {
        snprintf(err, errsz, "out of memory");
        return -1;
      }
      memcpy(t, value, n);
      cyaml_mem(NULL, *slot, 0);
      *slot = t;
      return 0;
    }
    if (f->value.type == CYAML_MAPPING && !(f->value.flags & CYAML_FLAG_POINTER)) { /* inline */
      base = base ? base + f->data_offset : NULL;
      fields = f->value.mapping.fields;
    } else if (f->value.type == CYAML_MAPPING) {
      if (slot && !*slot) { /* absent in the file: added, empty */
        *slot = cyaml_mem(NULL, NULL, f->value.data_size);
        if (!*slot) {
          snprintf(err, errsz, "out of memory");
          return -1;
        }
        memset(*slot, 0, f->value.data_size);
      }
      base = slot ? *slot : NULL;
      fields = f->value.mapping.fields;
    } else if (f->value.type == CYAML_SEQUENCE && f->value.sequence.entry->type == CYAML_MAPPING) {
      char* end = NULL;
      if (next_seg(&p, seg, sizeof seg) != 0 || (strtoul(seg, &end, 10), *end) || !*p) {
        snprintf(err, errsz, "field '%s': '%s' is a list: name an entry and its field (%s.0.FIELD)", path, f->key,
                 f->key);
        return -1;
      }
      unsigned long idx = strtoul(seg, NULL, 10);
      if (base) {
        unsigned long n = seq_count(base, f);
        if (idx >= n) {
          snprintf(err, errsz, "field '%s': the scenario's %s has %lu entries (0..%lu)", path, f->key, n,
                   n ? n - 1 : 0);
          return -1;
        }
        base = (char*)*slot + idx * f->value.sequence.entry->data_size;
      }
      fields = f->value.sequence.entry->mapping.fields;
    } else {
      snprintf(err, errsz, "field '%s': '%s' is a value: nothing below it", path, f->key);
      return -1;
    }
  }
}

int sim_scenario_load(const char* path, const sim_scenario_schema* schema, sim_scenario* sc, mmc_err* e) {
  return sim_scenario_load_set(path, schema, NULL, 0, sc, e);
}

int sim_scenario_field_check(const sim_scenario_schema* schema, const char* path, char* err, size_t errsz) {
  if (!strcmp(path, "controller")) return 0; /* a name or a mapping (parse_controller) */
  load_ctx* c = calloc(1, sizeof *c);
  mmc_err e;
  int rc = !c ? -1 : build_schema(c, schema, &e) != 0 ? -1 : walk_field(c->fields, NULL, path, "", err, errsz);
  if (!c) snprintf(err, errsz, "out of memory");
  free(c);
  return rc;
}

int sim_scenario_load_set(const char* path, const sim_scenario_schema* schema, const sim_field_set* sets, int n_sets,
                          sim_scenario* sc, mmc_err* e) {
  _Static_assert(sizeof(((sim_scenario*)0)->param_set) / sizeof(int) >= sizeof(yaml_params) / sizeof(char*),
                 "sim_scenario.param_set too small for the canonical parameter list");
  memset(sc, 0, sizeof *sc);
  load_ctx* c = calloc(1, sizeof *c);
  if (!c) return mmc_err_set(e, MMC_ERR_NOMEM, "%s: out of memory", path);
  c->doc.path = path;
  char err[1024] = "";
  int rc = -1;
  if (strlen(path) >= SIM_PATH_MAX) {
    fail(c, 0, err, sizeof err, "path too long");
    mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
    goto done;
  }
  if (build_schema(c, schema, e) != 0) goto done;
  snprintf(sc->path, sizeof sc->path, "%s", path);
  c->text = mmc_fs_read_text(path, NULL);
  c->doc.text = c->text;
  if (!c->text) {
    mmc_err_set(e, MMC_ERR_INPUT, /* the input the user named */
                "%s: cannot read the scenario file: %s", path, mmc_err_reason(errno));
    goto done;
  }
  cyaml_config_t cfg = {
      .log_fn = mmc_yaml_log_fn,
      .log_ctx = &c->log,
      .mem_fn = cyaml_mem,
      .log_level = CYAML_LOG_WARNING,
      .flags = CYAML_CFG_NO_ALIAS,
  };
  yaml_scenario* y = NULL;
  cyaml_err_t ce = cyaml_load_file(path, &cfg, &c->top, (cyaml_data_t**)&y, NULL);
  if (ce != CYAML_OK)
    rc = load_failed(c, ce, err, sizeof err);
  else if (!y) /* an empty document loads as NULL */
    rc = fail(c, 1, err, sizeof err, "empty scenario (required: kind model duration_s timestep_s controller)");
  else
    rc = 0;
  for (int i = 0; rc == 0 && i < n_sets; i++) {
    char why[700];
    if (!strcmp(sets[i].path, "controller")) { /* read from the text, not libcyaml's (parse_controller) */
      c->controller_set = sets[i].value;
      continue;
    }
    if (walk_field(c->fields, (char*)y, sets[i].path, sets[i].value, why, sizeof why) != 0)
      rc = fail(c, 0, err, sizeof err, "%s", why);
  }
  if (rc == 0 && y) rc = convert(c, y, sc, err, sizeof err);
  if (rc != 0) mmc_err_set(e, ce == CYAML_ERR_OOM ? MMC_ERR_NOMEM : MMC_ERR_INPUT, "%s", err);
  if (y) cyaml_free(&cfg, &c->top, y, 0);
done:
  free(c->text);
  free(c);
  return rc;
}

const void* sim_scenario_block(const sim_scenario* sc, const sim_block* def, int* present) {
  for (int i = 0; i < sc->n_blocks; i++)
    if (sc->block[i].def == def) {
      if (present) *present = sc->block[i].present;
      return sc->block[i].cfg;
    }
  if (present) *present = 0;
  return NULL;
}

void sim_scenario_apply_params(const sim_scenario* sc, mmc_params* p) {
  for (int i = 0; i < mmc_param_count(); i++)
    if (sc->param_set[i]) mmc_param_set(p, i, sc->param_value[i]);
}

int sim_scenario_check_timing(const sim_scenario* sc, double T_s, mmc_err* e) {
  double ratio = T_s / sc->timestep_s;
  double n = floor(ratio + 0.5);
  if (!(sc->timestep_s <= T_s * (1.0 + 1e-9)) || n < 1.0 || fabs(ratio - n) > 1e-9 * ratio)
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s:%d: timestep_s = %g must divide the controller period T_s = %g an integer number of times "
                       "(allowed (0, T_s], T_s / timestep_s integer)",
                       sc->path, sc->timestep_line, sc->timestep_s, T_s);
  if (sc->duration_s < T_s) {
    int line = sim_scenario_key_line(sc, NULL, "duration_s");
    char where[SIM_PATH_MAX + 16];
    if (line > 0)
      snprintf(where, sizeof where, "%s:%d", sc->path, line);
    else
      snprintf(where, sizeof where, "%s", sc->path);
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s: duration_s = %g is shorter than one controller period T_s = %g (allowed [T_s, 1e+06] s)",
                       where, sc->duration_s, T_s);
  }
  return 0;
}

int sim_scenario_key_line(const sim_scenario* sc, const char* under, const char* key) {
  char* text = mmc_fs_read_text(sc->path, NULL);
  if (!text) return 0;
  int from = under ? find_key_line(text, under, 0, 1) : 1;
  int line = from > 0 ? find_key_line(text, key, 0, from) : 0;
  free(text);
  return line;
}

void sim_scenario_refs_at(const sim_scenario* sc, double t_s, double ref[SIM_AXIS_COUNT]) {
  ref[SIM_AXIS_ROLL] = sc->init_euler_deg[0];
  ref[SIM_AXIS_PITCH] = sc->init_euler_deg[1];
  ref[SIM_AXIS_YAW] = sc->init_euler_deg[2];
  ref[SIM_AXIS_HEIGHT] = sc->init_height_m;
  ref[SIM_AXIS_X] = sc->init_xy_m[0];
  ref[SIM_AXIS_Y] = sc->init_xy_m[1];
  for (int i = 0; i < sc->n_schedule && sc->schedule[i].t_s <= t_s + 1e-9; i++) /* tick times carry rounding */
    for (int a = 0; a < SIM_AXIS_COUNT; a++) ref[a] = sc->schedule[i].ref[a];
}
