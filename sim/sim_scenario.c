#include "sim_scenario.h"

#include <cyaml/cyaml.h>
#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mmc_parse.h"
#include "mmc_fs.h"
#include "mmc_suggest.h"
#include "mmc_yaml.h"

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
} yaml_initial;

typedef struct yaml_ref {
  char* t_s;
  char* roll_deg;
  char* pitch_deg;
  char* yaw_deg;
  char* height_m;
} yaml_ref;

/* [issue 4: experiment blocks] raw text of each key */
typedef struct yaml_freq {
  char* axis;
  char* amplitude;
  char** w_rad_s;
  unsigned w_rad_s_count;
  char* settle_s;
  char* periods;
  char* refine;
} yaml_freq;

typedef struct yaml_gain {
  char* axis;
  char* k_start;
  char* k_step;
  char* period_s;
  char* ref_deg;
  char* k_lo;
  char* k_hi;
  char* rel_tol;
  char* window_s;
} yaml_gain;

typedef struct yaml_rate {
  char* axis;
  char* Kp_rate;
  char* rate_deg_s;
  char** z_m;
  unsigned z_m_count;
} yaml_rate;
/* [/issue 4] */

/* [issue 5: gimbal blocks] raw text of each key */
typedef struct yaml_sensors {
  char* gyro_noise_rad_s;
  char** gyro_bias_rad_s;
  unsigned gyro_bias_rad_s_count;
  char* att_noise_rad;
  char** att_bias_rad;
  unsigned att_bias_rad_count;
  char* vib_gain;
  char* vib_freq_hz;
} yaml_sensors;

typedef struct yaml_identify {
  char* runs;
  char* hold_s;
  char* window_s;
  char* step_m;
} yaml_identify;
/* [/issue 5] */

typedef struct yaml_scenario {
  char* name;
  char* kind;
  char* model;
  char* duration_s;
  char* timestep_s;
  char* controller;
  char* seed;
  yaml_params* params;
  yaml_initial* initial;
  yaml_ref* schedule;
  unsigned schedule_count;
  yaml_freq* freq; /* [issue 4] */
  yaml_gain* gain_ramp;
  yaml_gain* critical_gain;
  yaml_rate* rate_steps;
  yaml_sensors* sensors;   /* [issue 5] */
  yaml_identify* identify; /* [issue 5] */
} yaml_scenario;

#define STR_OPT(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, type, member, 0, CYAML_UNLIMITED)
#define STR_REQ(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER, type, member, 0, CYAML_UNLIMITED)

/* The params: mapping's keys are exactly the canonical names (X-macro). */
static const cyaml_schema_field_t k_params_fields[] = {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) STR_OPT(#name, yaml_params, name),
#include "mmc_params_list.h"
#undef MMC_PARAM
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_initial_fields[] = {
    STR_OPT("height_m", yaml_initial, height_m), STR_OPT("roll_deg", yaml_initial, roll_deg),
    STR_OPT("pitch_deg", yaml_initial, pitch_deg), STR_OPT("yaw_deg", yaml_initial, yaw_deg),
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_ref_fields[] = {
    STR_REQ("t_s", yaml_ref, t_s),           STR_OPT("roll_deg", yaml_ref, roll_deg),
    STR_OPT("pitch_deg", yaml_ref, pitch_deg), STR_OPT("yaw_deg", yaml_ref, yaw_deg),
    STR_OPT("height_m", yaml_ref, height_m),  CYAML_FIELD_END};

static const cyaml_schema_value_t k_ref_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, yaml_ref, k_ref_fields),
};

/* [issue 4: experiment blocks] */
static const cyaml_schema_value_t k_str_value = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, CYAML_UNLIMITED),
};
#define STR_SEQ(key, type, member) \
  CYAML_FIELD_SEQUENCE(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, type, member, &k_str_value, 1, EXP_LIST_MAX)

static const cyaml_schema_field_t k_freq_fields[] = {
    STR_OPT("axis", yaml_freq, axis),         STR_OPT("amplitude", yaml_freq, amplitude),
    STR_SEQ("w_rad_s", yaml_freq, w_rad_s),   STR_OPT("settle_s", yaml_freq, settle_s),
    STR_OPT("periods", yaml_freq, periods),   STR_OPT("refine", yaml_freq, refine),
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_gain_fields[] = {
    STR_OPT("axis", yaml_gain, axis),       STR_OPT("k_start", yaml_gain, k_start),
    STR_OPT("k_step", yaml_gain, k_step),   STR_OPT("period_s", yaml_gain, period_s),
    STR_OPT("ref_deg", yaml_gain, ref_deg), STR_OPT("k_lo", yaml_gain, k_lo),
    STR_OPT("k_hi", yaml_gain, k_hi),       STR_OPT("rel_tol", yaml_gain, rel_tol),
    STR_OPT("window_s", yaml_gain, window_s), CYAML_FIELD_END};

static const cyaml_schema_field_t k_rate_fields[] = {
    STR_OPT("axis", yaml_rate, axis), STR_OPT("Kp_rate", yaml_rate, Kp_rate),
    STR_OPT("rate_deg_s", yaml_rate, rate_deg_s), STR_SEQ("z_m", yaml_rate, z_m), CYAML_FIELD_END};
/* [/issue 4] */

/* [issue 5: gimbal blocks] */
static const cyaml_schema_field_t k_sensors_fields[] = {
    STR_OPT("gyro_noise_rad_s", yaml_sensors, gyro_noise_rad_s), STR_SEQ("gyro_bias_rad_s", yaml_sensors, gyro_bias_rad_s),
    STR_OPT("att_noise_rad", yaml_sensors, att_noise_rad),       STR_SEQ("att_bias_rad", yaml_sensors, att_bias_rad),
    STR_OPT("vib_gain", yaml_sensors, vib_gain),                 STR_OPT("vib_freq_hz", yaml_sensors, vib_freq_hz),
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_identify_fields[] = {
    STR_OPT("runs", yaml_identify, runs),         STR_OPT("hold_s", yaml_identify, hold_s),
    STR_OPT("window_s", yaml_identify, window_s), STR_OPT("step_m", yaml_identify, step_m),
    CYAML_FIELD_END};
/* [/issue 5] */

static const cyaml_schema_field_t k_top_fields[] = {
    STR_OPT("name", yaml_scenario, name),
    STR_REQ("kind", yaml_scenario, kind),
    STR_REQ("model", yaml_scenario, model),
    STR_REQ("duration_s", yaml_scenario, duration_s),
    STR_REQ("timestep_s", yaml_scenario, timestep_s),
    STR_REQ("controller", yaml_scenario, controller),
    STR_OPT("seed", yaml_scenario, seed),
    CYAML_FIELD_MAPPING_PTR("params", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, params,
                            k_params_fields),
    CYAML_FIELD_MAPPING_PTR("initial", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, initial,
                            k_initial_fields),
    CYAML_FIELD_SEQUENCE("schedule", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, schedule,
                         &k_ref_value, 0, SIM_SCHEDULE_MAX),
    /* [issue 4] per-kind blocks */
    CYAML_FIELD_MAPPING_PTR("frequency_response", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, freq,
                            k_freq_fields),
    CYAML_FIELD_MAPPING_PTR("gain_ramp", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, gain_ramp,
                            k_gain_fields),
    CYAML_FIELD_MAPPING_PTR("critical_gain", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario,
                            critical_gain, k_gain_fields),
    CYAML_FIELD_MAPPING_PTR("rate_steps", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, rate_steps,
                            k_rate_fields),
    /* [issue 5] */
    CYAML_FIELD_MAPPING_PTR("sensors", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, sensors,
                            k_sensors_fields),
    CYAML_FIELD_MAPPING_PTR("identify", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_scenario, identify,
                            k_identify_fields),
    CYAML_FIELD_END};

static const cyaml_schema_value_t k_top_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, yaml_scenario, k_top_fields),
};

/* ---- error context: the file's path and text (for lines), libcyaml's log (util/mmc_yaml.h) ---- */

typedef struct load_ctx {
  mmc_yaml_doc doc; /* doc.text: the file's contents, for locating keys */
  mmc_yaml_log log;
  char* text;
} load_ctx;

#define fail(c, line, err, errsz, ...) mmc_yaml_fail(&(c)->doc, line, err, errsz, __VA_ARGS__)
#define find_key_line mmc_yaml_key_line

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

static const num_rule* axis_rule(int axis) {
  return axis == SIM_AXIS_YAW ? &k_yaw : axis == SIM_AXIS_HEIGHT ? &k_height : &k_angle;
}

static const char* const k_axis_key[SIM_AXIS_COUNT] = {"roll_deg", "pitch_deg", "yaw_deg", "height_m"};

const char* sim_controller_name(sim_controller c) { return c == SIM_CTL_ROTOR ? "rotor" : "mmc"; }
/* The kind table: name in the YAML (and JSON), in enum order. */
static const char* const k_kind_names[SIM_KIND_COUNT] = {
    [SIM_KIND_FLIGHT] = "flight",
    [SIM_KIND_FREQUENCY_RESPONSE] = "frequency_response", /* [issue 4] */
    [SIM_KIND_GAIN_RAMP] = "gain_ramp",
    [SIM_KIND_CRITICAL_GAIN] = "critical_gain",
    [SIM_KIND_RATE_STEPS] = "rate_steps",
    [SIM_KIND_LINEARIZE] = "linearize",
    [SIM_KIND_GIMBAL_STEPS] = "gimbal_steps", /* [issue 5] */
    [SIM_KIND_IDENTIFY_INERTIA] = "identify_inertia",
    [SIM_KIND_IDENTIFY_SERVO] = "identify_servo",
};

const char* sim_kind_name(sim_kind k) {
  return (k >= 0 && k < SIM_KIND_COUNT && k_kind_names[k]) ? k_kind_names[k] : "?";
}

/* [issue 4: experiment blocks] defaults and conversion */
static int get_axis(const load_ctx* c, int line, const char* field, const char* text, int* axis, char* err,
                    size_t errsz) {
  if (!text) return 0;
  if (!strcmp(text, "roll")) *axis = SIM_AXIS_ROLL;
  else if (!strcmp(text, "pitch")) *axis = SIM_AXIS_PITCH;
  else return fail(c, line, err, errsz, "%s: '%s' is not an axis (allowed: roll, pitch)", field, text);
  return 0;
}

#define opt_number(c, ...) mmc_yaml_opt_number(&(c)->doc, __VA_ARGS__)
#define opt_list(c, ...) mmc_yaml_opt_list(&(c)->doc, __VA_ARGS__)

static void exp_defaults(sim_scenario* sc) {
  exp_freq_cfg* f = &sc->freq;
  f->axis = SIM_AXIS_PITCH;
  f->amplitude = sc->controller == SIM_CTL_ROTOR ? 5.0 : 0.005;
  f->n_w = 0;
  f->settle_s = 6.0;
  f->periods = 3;
  f->refine = 2;
  exp_gain_cfg* g = &sc->gain;
  g->axis = SIM_AXIS_PITCH;
  g->k_start = 1.4;
  g->k_step = 1.0;
  g->period_s = 10.0;
  g->ref_deg = 1.0;
  g->k_lo = 1.0;
  g->k_hi = 20.0;
  g->rel_tol = 0.01;
  g->window_s = 30.0;
  exp_rate_cfg* r = &sc->rate;
  r->axis = SIM_AXIS_PITCH;
  r->Kp_rate = 1.5;
  r->rate_deg_s = 5.0;
  r->n_z = 3;
  r->z_m[0] = -0.2;
  r->z_m[1] = 0.0;
  r->z_m[2] = 0.2;
}

static const num_rule k_pos = {0.0, 1.0e6, 1, 0, ""};
static const num_rule k_count = {1.0, 1000.0, 0, 0, ""};
static const num_rule k_small_count = {0.0, 20.0, 0, 0, ""};
static const num_rule k_zm = {-10.0, 10.0, 0, 0, "m"};
static const num_rule k_ref_small = {-80.0, 80.0, 1, 1, "deg"};

static int convert_experiments(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  exp_defaults(sc);
  if (y->freq) {
    const yaml_freq* f = y->freq;
    const char* b = "frequency_response";
    double periods = sc->freq.periods, refine = sc->freq.refine;
    if (get_axis(c, find_key_line(c->text, "axis", 0, find_key_line(c->text, b, 0, 1)), "frequency_response.axis",
                 f->axis, &sc->freq.axis, err, errsz) ||
        opt_number(c, b, "amplitude", f->amplitude, &k_pos, &sc->freq.amplitude, err, errsz) ||
        opt_list(c, b, "w_rad_s", f->w_rad_s, f->w_rad_s_count, &k_pos, sc->freq.w_rad_s, &sc->freq.n_w, err,
                 errsz) ||
        opt_number(c, b, "settle_s", f->settle_s, &k_pos, &sc->freq.settle_s, err, errsz) ||
        opt_number(c, b, "periods", f->periods, &k_count, &periods, err, errsz) ||
        opt_number(c, b, "refine", f->refine, &k_small_count, &refine, err, errsz))
      return -1;
    sc->freq.periods = (int)periods;
    sc->freq.refine = (int)refine;
  }
  const yaml_gain* gy = y->gain_ramp ? y->gain_ramp : y->critical_gain;
  if (gy) {
    const char* b = y->gain_ramp ? "gain_ramp" : "critical_gain";
    exp_gain_cfg* g = &sc->gain;
    char field[64];
    snprintf(field, sizeof field, "%s.axis", b);
    if (get_axis(c, find_key_line(c->text, "axis", 0, find_key_line(c->text, b, 0, 1)), field, gy->axis, &g->axis,
                 err, errsz) ||
        opt_number(c, b, "k_start", gy->k_start, &k_pos, &g->k_start, err, errsz) ||
        opt_number(c, b, "k_step", gy->k_step, &k_pos, &g->k_step, err, errsz) ||
        opt_number(c, b, "period_s", gy->period_s, &k_pos, &g->period_s, err, errsz) ||
        opt_number(c, b, "ref_deg", gy->ref_deg, &k_ref_small, &g->ref_deg, err, errsz) ||
        opt_number(c, b, "k_lo", gy->k_lo, &k_pos, &g->k_lo, err, errsz) ||
        opt_number(c, b, "k_hi", gy->k_hi, &k_pos, &g->k_hi, err, errsz) ||
        opt_number(c, b, "rel_tol", gy->rel_tol, &k_pos, &g->rel_tol, err, errsz) ||
        opt_number(c, b, "window_s", gy->window_s, &k_pos, &g->window_s, err, errsz))
      return -1;
    if (!(g->k_hi > g->k_lo))
      return fail(c, find_key_line(c->text, b, 0, 1), err, errsz, "%s: k_hi = %g must exceed k_lo = %g", b,
                  g->k_hi, g->k_lo);
  }
  if (y->rate_steps) {
    const yaml_rate* r = y->rate_steps;
    const char* b = "rate_steps";
    if (get_axis(c, find_key_line(c->text, "axis", 0, find_key_line(c->text, b, 0, 1)), "rate_steps.axis", r->axis,
                 &sc->rate.axis, err, errsz) ||
        opt_number(c, b, "Kp_rate", r->Kp_rate, &k_pos, &sc->rate.Kp_rate, err, errsz) ||
        opt_number(c, b, "rate_deg_s", r->rate_deg_s, &k_pos, &sc->rate.rate_deg_s, err, errsz) ||
        opt_list(c, b, "z_m", r->z_m, r->z_m_count, &k_zm, sc->rate.z_m, &sc->rate.n_z, err, errsz))
      return -1;
  }
  return 0;
}
/* [/issue 4] */

/* [issue 5: gimbal blocks] sensors: and identify:, with their defaults */
static const num_rule k_noise = {0.0, 10.0, 0, 0, "(rad, rad/s or (rad/s)/(m/s^2))"};
static const num_rule k_bias = {-1.0, 1.0, 0, 0, "(rad or rad/s)"};
static const num_rule k_runs = {1.0, 16.0 /* EXP_IDENT_RUNS_MAX */, 0, 0, ""};
static const num_rule k_step = {-1.0, 1.0, 0, 0, "m"};

static int convert_gimbal(load_ctx* c, const yaml_scenario* y, sim_scenario* sc, char* err, size_t errsz) {
  exp_ident_scn* id = &sc->ident;
  id->runs = 4;
  id->hold_s = 1.0;
  id->window_s = sc->kind == SIM_KIND_IDENTIFY_SERVO ? 1.0 : 0.8;
  id->step_m = 0.1;
  memset(&sc->sensors, 0, sizeof sc->sensors);
  sc->sensors.seed = sc->seed;
  sc->sensors_on = y->sensors != NULL;
  if (y->sensors) {
    const yaml_sensors* v = y->sensors;
    const char* b = "sensors";
    sim_sensors_cfg* o = &sc->sensors;
    int nb = 0, na = 0;
    if (opt_number(c, b, "gyro_noise_rad_s", v->gyro_noise_rad_s, &k_noise, &o->gyro_noise_rad_s, err, errsz) ||
        opt_list(c, b, "gyro_bias_rad_s", v->gyro_bias_rad_s, v->gyro_bias_rad_s_count, &k_bias, o->gyro_bias_rad_s,
                 &nb, err, errsz) ||
        opt_number(c, b, "att_noise_rad", v->att_noise_rad, &k_noise, &o->att_noise_rad, err, errsz) ||
        opt_list(c, b, "att_bias_rad", v->att_bias_rad, v->att_bias_rad_count, &k_bias, o->att_bias_rad, &na, err,
                 errsz) ||
        opt_number(c, b, "vib_gain", v->vib_gain, &k_noise, &o->vib_gain_rad_s_per_m_s2, err, errsz) ||
        opt_number(c, b, "vib_freq_hz", v->vib_freq_hz, &k_pos, &o->vib_freq_hz, err, errsz))
      return -1;
    if ((v->gyro_bias_rad_s && nb != 3) || (v->att_bias_rad && na != 3))
      return fail(c, find_key_line(c->text, b, 0, 1), err, errsz,
                  "sensors: gyro_bias_rad_s and att_bias_rad are lists of 3 (roll, pitch, yaw)");
  }
  if (y->identify) {
    const yaml_identify* v = y->identify;
    const char* b = "identify";
    double runs = id->runs;
    if (opt_number(c, b, "runs", v->runs, &k_runs, &runs, err, errsz) ||
        opt_number(c, b, "hold_s", v->hold_s, &k_pos, &id->hold_s, err, errsz) ||
        opt_number(c, b, "window_s", v->window_s, &k_pos, &id->window_s, err, errsz) ||
        opt_number(c, b, "step_m", v->step_m, &k_step, &id->step_m, err, errsz))
      return -1;
    id->runs = (int)runs;
  }
  return 0;
}
/* [/issue 5] */

static void resolve_model_path(const char* scenario_path, const char* model, char* out, size_t outsz) {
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

  {
    int k = 0;
    while (k < SIM_KIND_COUNT && strcmp(y->kind, k_kind_names[k]) != 0) k++;
    if (k == SIM_KIND_COUNT) {
      char allowed[512] = "";
      for (int i = 0; i < SIM_KIND_COUNT; i++)
        snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s%s", i ? ", " : "", k_kind_names[i]);
      return fail(c, find_key_line(c->text, "kind", 0, 1), err, errsz, "kind: '%s' is not a known kind (allowed: %s)",
                  y->kind, allowed);
    }
    sc->kind = (sim_kind)k;
  }

  if (!y->model[0]) return fail(c, find_key_line(c->text, "model", 0, 1), err, errsz, "model: empty path");
  resolve_model_path(c->doc.path, y->model, sc->model_path, sizeof sc->model_path);

  if (strcmp(y->controller, "mmc") == 0)
    sc->controller = SIM_CTL_MMC;
  else if (strcmp(y->controller, "rotor") == 0)
    sc->controller = SIM_CTL_ROTOR;
  else
    return fail(c, find_key_line(c->text, "controller", 0, 1), err, errsz,
                "controller: '%s' is not a known controller (allowed: mmc, rotor)", y->controller);

  if (get_number(c, find_key_line(c->text, "duration_s", 0, 1), "duration_s", y->duration_s, &k_duration,
                 &sc->duration_s, err, errsz))
    return -1;
  sc->timestep_line = find_key_line(c->text, "timestep_s", 0, 1);
  if (get_number(c, sc->timestep_line, "timestep_s", y->timestep_s, &k_timestep,
                 &sc->timestep_s, err, errsz))
    return -1;
  if (sc->timestep_s > sc->duration_s)
    return fail(c, find_key_line(c->text, "timestep_s", 0, 1), err, errsz,
                "timestep_s = %g is longer than duration_s = %g (allowed (0, duration_s] s)", sc->timestep_s,
                sc->duration_s);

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

  /* params: canonical names only (libcyaml rejects others), each range-checked. */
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
        return fail(c, find_key_line(c->text, t->name, 0, pline), err, errsz, "%s = %g is out of range", field, v);
      sc->param_set[i] = 1;
      sc->param_value[i] = v;
    }
  }

  /* initial state */
  sc->init_height_m = 0.0;
  sc->init_euler_deg[0] = sc->init_euler_deg[1] = sc->init_euler_deg[2] = 0.0;
  if (y->initial) {
    int iline = find_key_line(c->text, "initial", 0, 1);
    const char* txt[SIM_AXIS_COUNT] = {y->initial->roll_deg, y->initial->pitch_deg, y->initial->yaw_deg,
                                       y->initial->height_m};
    double* dst[SIM_AXIS_COUNT] = {&sc->init_euler_deg[0], &sc->init_euler_deg[1], &sc->init_euler_deg[2],
                                   &sc->init_height_m};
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
                                 sc->init_height_m};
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
    const char* txt[SIM_AXIS_COUNT] = {e->roll_deg, e->pitch_deg, e->yaw_deg, e->height_m};
    pt->set_mask = 0;
    for (int a = 0; a < SIM_AXIS_COUNT; a++) {
      pt->ref[a] = prev[a];
      if (!txt[a]) continue;
      snprintf(field, sizeof field, "schedule[%d].%s", i, k_axis_key[a]);
      if (get_number(c, line, field, txt[a], axis_rule(a), &pt->ref[a], err, errsz)) return -1;
      pt->set_mask |= 1u << a;
      prev[a] = pt->ref[a];
    }
  }
  if (convert_experiments(c, y, sc, err, errsz)) return -1; /* [issue 4] */
  return convert_gimbal(c, y, sc, err, errsz);               /* [issue 5] */
}

/* [issue 7] did-you-mean over every key a scenario may hold (its own keys, then
 * the canonical parameter names): util/mmc_suggest.h's distance, accepted when
 * at most 2 and less than half the key's length (MMC_SUGGEST_HALF). */
/* The closest key of the schema, walked through every mapping and sequence
 * (so keys added to the schema are suggested without a list to keep). */
static const char* suggest_key(const char* key) {
  mmc_suggester sg;
  mmc_suggest_init(&sg, key, 2, MMC_SUGGEST_HALF);
  mmc_yaml_suggest_walk(k_top_fields, 6, &sg);
  if (sg.best) return sg.best;
  static const char* const k_keys[] = {"name",      "kind",      "model",    "duration_s", "timestep_s",
                                       "controller", "seed",     "params",   "initial",    "schedule",
                                       "height_m",  "roll_deg",  "pitch_deg", "yaw_deg",   "t_s",
                                       "frequency_response", "gain_ramp", "critical_gain", "rate_steps",
                                       "sensors", "identify"}; /* [issue 5] */
  const char* hit = mmc_suggest(key, k_keys, sizeof k_keys / sizeof k_keys[0], 2, MMC_SUGGEST_HALF);
  return hit ? hit : mmc_param_suggest(key);
}
/* [/issue 7] */

int sim_scenario_load(const char* path, sim_scenario* sc, char* err, size_t errsz) {
  _Static_assert(sizeof(((sim_scenario*)0)->param_set) / sizeof(int) >= sizeof(yaml_params) / sizeof(char*),
                 "sim_scenario.param_set too small for the canonical parameter list");
  memset(sc, 0, sizeof *sc);
  load_ctx c;
  memset(&c, 0, sizeof c);
  c.doc.path = path;
  if (strlen(path) >= SIM_PATH_MAX) return fail(&c, 0, err, errsz, "path too long");
  snprintf(sc->path, sizeof sc->path, "%s", path);
  c.text = mmc_fs_read_text(path, NULL);
  c.doc.text = c.text;
  if (!c.text) {
    snprintf(err, errsz, "%s: cannot read the scenario file: %s", path, strerror(errno));
    return -1;
  }

  cyaml_config_t cfg = {
      .log_fn = mmc_yaml_log_fn,
      .log_ctx = &c.log,
      .mem_fn = cyaml_mem,
      .log_level = CYAML_LOG_WARNING,
      .flags = CYAML_CFG_NO_ALIAS,
  };
  yaml_scenario* y = NULL;
  cyaml_err_t e = cyaml_load_file(path, &cfg, &k_top_value, (cyaml_data_t**)&y, NULL);
  int rc = 0;
  if (e != CYAML_OK) {
    char msg[256];
    mmc_yaml_log_first_message(c.log.text, msg, sizeof msg);
    const char* unk = strstr(msg, "Unexpected key: ");
    if (unk) {
      const char* key = unk + strlen("Unexpected key: ");
      const char* hint = suggest_key(key); /* [issue 7] scenario keys too */
      int kl = find_key_line(c.text, key, 0, mmc_yaml_log_line(c.log.text));
      rc = fail(&c, kl ? kl : mmc_yaml_log_line(c.log.text), err, errsz, "unknown key '%s'%s%s%s (%s)", key, hint ? " (did you mean '" : "",
                hint ? hint : "", hint ? "'?)" : "",
                "allowed: name kind model duration_s timestep_s controller seed params initial schedule "
                "frequency_response gain_ramp critical_gain rate_steps sensors identify; "
                "params: the names of 'mmcsim params'; initial: height_m roll_deg pitch_deg yaw_deg; "
                "schedule entries: t_s roll_deg pitch_deg yaw_deg height_m");
    } else if (strstr(msg, "Missing required mapping field: ")) {
      /* [issue 7] name the missing key and its mapping (libcyaml's path ends at the last key seen) */
      const char* key = strstr(msg, "Missing required mapping field: ") + strlen("Missing required mapping field: ");
      char fpath[128];
      mmc_yaml_log_field_path(c.log.text, fpath, sizeof fpath);
      char* dot = strrchr(fpath, '.');
      char* br = strrchr(fpath, '[');
      if (dot && (!br || dot > br))
        *dot = '\0';
      else if (!br)
        fpath[0] = '\0';
      rc = fail(&c, mmc_yaml_log_line(c.log.text), err, errsz, "%s%sMissing required key '%s' (required: %s)", fpath,
                fpath[0] ? ": " : "", key,
                fpath[0] ? "t_s in every schedule entry" : "kind model duration_s timestep_s controller");
    } else {
      char fpath[128];
      mmc_yaml_log_field_path(c.log.text, fpath, sizeof fpath);
      rc = fail(&c, mmc_yaml_log_line(c.log.text), err, errsz, "%s%s%s (%s)", fpath[0] ? fpath : "", fpath[0] ? ": " : "",
                msg[0] ? msg : cyaml_strerror(e), cyaml_strerror(e));
    }
  } else if (!y) { /* [issue 7] an empty document loads as NULL */
    rc = fail(&c, 1, err, errsz, "empty scenario (required: kind model duration_s timestep_s controller)");
  } else {
    rc = convert(&c, y, sc, err, errsz);
  }
  if (y) cyaml_free(&cfg, &k_top_value, y, 0);
  free(c.text);
  return rc;
}

void sim_scenario_apply_params(const sim_scenario* sc, mmc_params* p) {
  for (int i = 0; i < mmc_param_count(); i++)
    if (sc->param_set[i]) mmc_param_set(p, i, sc->param_value[i]);
}

int sim_scenario_check_timing(const sim_scenario* sc, double T_s, char* err, size_t errsz) {
  double ratio = T_s / sc->timestep_s;
  double n = floor(ratio + 0.5);
  if (!(sc->timestep_s <= T_s * (1.0 + 1e-9)) || n < 1.0 || fabs(ratio - n) > 1e-9 * ratio) {
    snprintf(err, errsz,
             "%s:%d: timestep_s = %g must divide the controller period T_s = %g an integer number of times "
             "(allowed (0, T_s], T_s / timestep_s integer)",
             sc->path, sc->timestep_line, sc->timestep_s, T_s);
    return -1;
  }
  if (sc->duration_s < T_s) {
    int line = sim_scenario_key_line(sc, NULL, "duration_s"); /* [issue 7] */
    char where[SIM_PATH_MAX + 16];
    if (line > 0)
      snprintf(where, sizeof where, "%s:%d", sc->path, line);
    else
      snprintf(where, sizeof where, "%s", sc->path);
    snprintf(err, errsz, "%s: duration_s = %g is shorter than one controller period T_s = %g (allowed [T_s, 1e+06] s)",
             where, sc->duration_s, T_s);
    return -1;
  }
  return 0;
}

int sim_scenario_key_line(const sim_scenario* sc, const char* under, const char* key) { /* [issue 7] */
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
  for (int i = 0; i < sc->n_schedule && sc->schedule[i].t_s <= t_s + 1e-9; i++) /* tick times carry rounding */
    for (int a = 0; a < SIM_AXIS_COUNT; a++) ref[a] = sc->schedule[i].ref[a];
}
