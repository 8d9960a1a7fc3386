/* sweep_spec: parameter sweeps and Monte Carlo over a base scenario (see sweep_spec.h). */
#include "sweep.h"

#include <cjson/cJSON.h>
#include <cyaml/cyaml.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ana_vehicle.h"
#include "exp.h"
#include "mmc_parse.h"
#include "mmc_fs.h"
#include "mmc_rng.h"
#include "mmc_suggest.h"
#include "mmc_time.h"
#include "mmc_units.h"
#include "mmc_yaml.h"
#include "sim.h"
#include "sim_stop.h" /* stop requests: SIGINT / SIGTERM */

/* ------------------------------------------------------------------ loading */

typedef struct ysw_vary {
  char* param;
  char** values;
  unsigned values_count;
  char** linspace;
  unsigned linspace_count;
  char** logspace;
  unsigned logspace_count;
  char** uniform;
  unsigned uniform_count;
  char** normal;
  unsigned normal_count;
} ysw_vary;

typedef struct ysw_metric {
  char* column;
  char* path;
} ysw_metric;

typedef struct ysw_compare {
  char* a;
  char* b;
} ysw_compare;

typedef struct ysw_top {
  char* name;
  char* base;
  char* seed;
  char* samples;
  ysw_vary* vary;
  unsigned vary_count;
  ysw_metric* metrics;
  unsigned metrics_count;
  ysw_compare* compare;
  unsigned compare_count;
} ysw_top;

static const cyaml_schema_value_t k_str_value = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, CYAML_UNLIMITED),
};

#define SW_STR_OPT(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, type, member, 0, CYAML_UNLIMITED)
#define SW_STR_REQ(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER, type, member, 0, CYAML_UNLIMITED)
#define SW_SEQ_OPT(key, type, member)                                                                   \
  CYAML_FIELD_SEQUENCE(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL | CYAML_FLAG_FLOW, type, member, \
                       &k_str_value, 0, CYAML_UNLIMITED)

static const cyaml_schema_field_t k_vary_fields[] = {
    SW_STR_REQ("param", ysw_vary, param),     SW_SEQ_OPT("values", ysw_vary, values),
    SW_SEQ_OPT("linspace", ysw_vary, linspace), SW_SEQ_OPT("logspace", ysw_vary, logspace),
    SW_SEQ_OPT("uniform", ysw_vary, uniform), SW_SEQ_OPT("normal", ysw_vary, normal),
    CYAML_FIELD_END};
static const cyaml_schema_value_t k_vary_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, ysw_vary, k_vary_fields),
};
static const cyaml_schema_field_t k_metric_fields[] = {
    SW_STR_OPT("column", ysw_metric, column), SW_STR_REQ("path", ysw_metric, path), CYAML_FIELD_END};
static const cyaml_schema_value_t k_metric_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, ysw_metric, k_metric_fields),
};
static const cyaml_schema_field_t k_compare_fields[] = {
    SW_STR_REQ("a", ysw_compare, a), SW_STR_REQ("b", ysw_compare, b), CYAML_FIELD_END};
static const cyaml_schema_value_t k_compare_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, ysw_compare, k_compare_fields),
};
static const cyaml_schema_field_t k_top_fields[] = {
    SW_STR_OPT("name", ysw_top, name),
    SW_STR_REQ("base", ysw_top, base),
    SW_STR_OPT("seed", ysw_top, seed),
    SW_STR_OPT("samples", ysw_top, samples),
    CYAML_FIELD_SEQUENCE("vary", CYAML_FLAG_POINTER, ysw_top, vary, &k_vary_value, 1, SWEEP_VARY_MAX),
    CYAML_FIELD_SEQUENCE("metrics", CYAML_FLAG_POINTER, ysw_top, metrics, &k_metric_value, 1,
                         SWEEP_METRICS_MAX),
    CYAML_FIELD_SEQUENCE("compare", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, ysw_top, compare,
                         &k_compare_value, 0, SWEEP_COMPARE_MAX),
    CYAML_FIELD_END};
static const cyaml_schema_value_t k_top_value = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, ysw_top, k_top_fields),
};

#define sw_key_line mmc_yaml_key_line

/* The line a message is about, from its leading field: "vary[i]..." is the i-th
 * "param:" after "vary:", "metrics[i]" the i-th "path:" after "metrics:",
 * "compare[i]" the i-th "a:" after "compare:", "seed:" etc. that key. */

static int sw_msg_line(const char* path, const char* msg) {
  char* text = mmc_fs_read_text(path, NULL);
  if (!text) return 0;
  static const char* const lists[][2] = {{"vary", "param"}, {"metrics", "path"}, {"compare", "a"}};
  int line = 0;
  for (int k = 0; k < 3 && !line; k++) {
    size_t l = strlen(lists[k][0]);
    if (strncmp(msg, lists[k][0], l) || msg[l] != '[') continue;
    int from = sw_key_line(text, lists[k][0], 0, 1);
    line = from ? sw_key_line(text, lists[k][1], atoi(msg + l + 1), from) : 0;
  }
  static const char* const keys[] = {"seed", "samples", "base", "name"};
  for (int k = 0; k < 4 && !line; k++) {
    size_t l = strlen(keys[k]);
    if (!strncmp(msg, keys[k], l) && msg[l] == ':') line = sw_key_line(text, keys[k], 0, 1);
  }
  free(text);
  return line;
}

/* err = "FILE:LINE: message" (LINE when the message's field is found in the file). */
static int sw_fail(const char* path, char* err, size_t errsz, const char* fmt, ...) {
  char msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  int line = sw_msg_line(path, msg);
  if (line > 0)
    snprintf(err, errsz, "%s:%d: %s", path, line, msg);
  else
    snprintf(err, errsz, "%s: %s", path, msg);
  return -1;
}

static int sw_count(const char* s, long lo, long hi, long* out) {
  double v;
  if (mmc_parse_double(s, &v) != MMC_PARSE_OK || v != floor(v) || v < (double)lo || v > (double)hi) return -1;
  *out = (long)v;
  return 0;
}

/* Directory part of path (with the slash), "" if none. */
static void dir_of(const char* path, char* out, size_t outsz) {
  const char* slash = strrchr(path, '/');
  size_t n = slash ? (size_t)(slash - path + 1) : 0;
  if (n >= outsz) n = outsz - 1;
  memcpy(out, path, n);
  out[n] = '\0';
}

static int load_vary(const char* path, int i, const ysw_vary* y, sweep_vary* v, char* err, size_t errsz) {
  v->param = mmc_param_find(y->param);
  if (v->param < 0) {
    const char* s = mmc_param_suggest(y->param);
    return sw_fail(path, err, errsz, "vary[%d].param: '%s' is not a canonical parameter%s%s%s (see 'mmcsim params')",
                   i, y->param, s ? " (did you mean '" : "", s ? s : "", s ? "'?)" : "");
  }
  const char* pname = mmc_param_table()[v->param].name;
  int forms = (y->values != NULL) + (y->linspace != NULL) + (y->logspace != NULL) + (y->uniform != NULL) +
              (y->normal != NULL);
  if (forms != 1)
    return sw_fail(path, err, errsz, "vary[%d] (%s): give exactly one of values, linspace, logspace, uniform, normal",
                   i, pname);
  char range[64];
  mmc_param_range_str(v->param, range, sizeof range);
  if (y->values) {
    if (y->values_count < 1 || y->values_count > SWEEP_GRID_MAX)
      return sw_fail(path, err, errsz, "vary[%d].values: 1 to %d values", i, SWEEP_GRID_MAX);
    v->kind = SWEEP_VARY_GRID;
    v->n_values = (int)y->values_count;
    v->values = malloc(sizeof(double) * (size_t)v->n_values);
    if (!v->values) return sw_fail(path, err, errsz, "out of memory");
    for (int k = 0; k < v->n_values; k++)
      if (mmc_parse_double(y->values[k], &v->values[k]) != MMC_PARSE_OK)
        return sw_fail(path, err, errsz, "vary[%d].values[%d]: '%s' is not a finite number", i, k, y->values[k]);
  } else if (y->linspace || y->logspace) {
    char** a = y->linspace ? y->linspace : y->logspace;
    unsigned na = y->linspace ? y->linspace_count : y->logspace_count;
    const char* form = y->linspace ? "linspace" : "logspace";
    double lo, hi;
    long n;
    if (na != 3 || mmc_parse_double(a[0], &lo) != MMC_PARSE_OK || mmc_parse_double(a[1], &hi) != MMC_PARSE_OK ||
        sw_count(a[2], 1, SWEEP_GRID_MAX, &n) != 0)
      return sw_fail(path, err, errsz, "vary[%d].%s: expects [first, last, count] (count 1..%d)", i, form,
                     SWEEP_GRID_MAX);
    if (y->logspace && !(lo > 0 && hi > 0))
      return sw_fail(path, err, errsz, "vary[%d].logspace: first and last must be > 0", i);
    if (n == 1 && lo != hi)
      return sw_fail(path, err, errsz, "vary[%d].%s: count 1 needs first == last", i, form);
    v->kind = SWEEP_VARY_GRID;
    v->n_values = (int)n;
    v->values = malloc(sizeof(double) * (size_t)n);
    if (!v->values) return sw_fail(path, err, errsz, "out of memory");
    for (long k = 0; k < n; k++) {
      double f = n > 1 ? (double)k / (double)(n - 1) : 0.0;
      v->values[k] = y->linspace ? lo + f * (hi - lo) : lo * pow(hi / lo, f);
    }
    v->values[n - 1] = hi; /* exact end point */
  } else {
    char** a = y->uniform ? y->uniform : y->normal;
    unsigned na = y->uniform ? y->uniform_count : y->normal_count;
    const char* form = y->uniform ? "uniform" : "normal";
    if (na != 2 || mmc_parse_double(a[0], &v->a) != MMC_PARSE_OK || mmc_parse_double(a[1], &v->b) != MMC_PARSE_OK)
      return sw_fail(path, err, errsz, "vary[%d].%s: expects [%s]", i, form, y->uniform ? "lo, hi" : "mean, sd");
    if (y->uniform && !(v->b >= v->a))
      return sw_fail(path, err, errsz, "vary[%d].uniform: lo %g > hi %g", i, v->a, v->b);
    if (y->normal && !(v->b >= 0))
      return sw_fail(path, err, errsz, "vary[%d].normal: sd %g < 0", i, v->b);
    v->kind = y->uniform ? SWEEP_VARY_UNIFORM : SWEEP_VARY_NORMAL;
    if (y->uniform && (!mmc_param_in_range(v->param, v->a) || !mmc_param_in_range(v->param, v->b)))
      return sw_fail(path, err, errsz, "vary[%d].uniform: [%g, %g] leaves %s's range %s", i, v->a, v->b, pname,
                     range);
    if (y->normal && !mmc_param_in_range(v->param, v->a))
      return sw_fail(path, err, errsz, "vary[%d].normal: mean %g outside %s's range %s", i, v->a, pname, range);
    return 0;
  }
  for (int k = 0; k < v->n_values; k++)
    if (!mmc_param_in_range(v->param, v->values[k]))
      return sw_fail(path, err, errsz, "vary[%d] (%s): value %g is out of range (allowed %s)", i, pname,
                     v->values[k], range);
  return 0;
}

/* Did-you-mean for a key libcyaml rejected: the closest key of the sweep's
 * schema, walked through its mappings and sequences (keys added to the schema
 * are suggested without a list to keep), with util/mmc_suggest.h's rule of the
 * scenario files: at most 2 edits and fewer than half the key's length. */
static const char* sw_suggest_key(const char* key) {
  mmc_suggester sg;
  mmc_suggest_init(&sg, key, 2, MMC_SUGGEST_HALF);
  mmc_yaml_suggest_walk(k_top_fields, 4, &sg);
  return sg.best;
}

int sweep_load(const char* path, sweep_spec* sw, char* err, size_t errsz) {
  memset(sw, 0, sizeof *sw);
  snprintf(sw->path, sizeof sw->path, "%s", path);
  mmc_yaml_log lg;
  memset(&lg, 0, sizeof lg);
  cyaml_config_t cfg = {.log_fn = mmc_yaml_log_fn,
                        .log_ctx = &lg,
                        .mem_fn = cyaml_mem,
                        .log_level = CYAML_LOG_ERROR,
                        .flags = CYAML_CFG_DEFAULT};
  ysw_top* y = NULL;
  cyaml_err_t e = cyaml_load_file(path, &cfg, &k_top_value, (cyaml_data_t**)&y, NULL);
  if (e != CYAML_OK) {
    size_t n = strcspn(lg.text, "\n");
    if (e == CYAML_ERR_FILE_OPEN)
      return sw_fail(path, err, errsz, "cannot open the sweep file");
    const char* msg = strncmp(lg.text, "Load: ", 6) ? lg.text : lg.text + 6;
    n = strcspn(msg, "\n");
    const char* lp = strstr(lg.text, "(line: ");
    int line = lp ? atoi(lp + 7) : 0;
    char lines[32] = "";
    if (line > 0) snprintf(lines, sizeof lines, ":%d", line);
    const char* unk = strstr(msg, "Unexpected key: ");
    if (unk && (size_t)(unk - msg) < n) { /* as the scenario files: the key, the closest one, what is allowed */
      char key[64];
      unk += strlen("Unexpected key: ");
      snprintf(key, sizeof key, "%.*s", (int)strcspn(unk, " \n"), unk);
      const char* hint = sw_suggest_key(key);
      char* text = mmc_fs_read_text(path, NULL); /* libcyaml's line can be the mapping's: the key's own, from there on */
      int kl = text ? sw_key_line(text, key, 0, line > 0 ? line : 1) : 0;
      free(text);
      if (kl > 0) snprintf(lines, sizeof lines, ":%d", kl);
      snprintf(err, errsz,
               "%s%s: unknown key '%s'%s%s%s (allowed: name base seed samples vary metrics compare; vary entries: "
               "param values linspace logspace uniform normal; metrics entries: column path; compare entries: a b)",
               path, lines, key, hint ? " (did you mean '" : "", hint ? hint : "", hint ? "'?)" : "");
      return -1;
    }
    snprintf(err, errsz, "%s%s: %s%s%.*s (fields: name base seed samples vary metrics compare)", path, lines,
             cyaml_strerror(e), n ? ": " : "", (int)n, msg);
    return -1;
  }
  int rc = -1;
  char dir[SIM_PATH_MAX], base[SIM_PATH_MAX * 2];
  dir_of(path, dir, sizeof dir);
  if (y->base[0] == '/')
    snprintf(base, sizeof base, "%s", y->base);
  else
    snprintf(base, sizeof base, "%s%s", dir, y->base);
  char berr[1024];
  if (sim_scenario_load(base, &sw->base, berr, sizeof berr) != 0) {
    sw_fail(path, err, errsz, "base: %s", berr);
    goto done;
  }
  if (sw->base.kind != SIM_KIND_FLIGHT && !exp_is_kind(sw->base.kind)) {
    sw_fail(path, err, errsz,
            "base: kind '%s' is not supported by sweep (allowed: flight, frequency_response, gain_ramp, "
            "critical_gain, rate_steps, linearize)",
            sim_kind_name(sw->base.kind));
    goto done;
  }
  if (y->name) {
    snprintf(sw->name, sizeof sw->name, "%s", y->name);
  } else {
    const char* b = strrchr(path, '/');
    snprintf(sw->name, sizeof sw->name, "%s", b ? b + 1 : path);
    char* dot = strstr(sw->name, ".yaml");
    if (dot) *dot = '\0';
  }
  if (y->seed) {
    double v;
    if (mmc_parse_double(y->seed, &v) != MMC_PARSE_OK || v < 0 || v != floor(v) || v > 9.007199254740992e15) {
      sw_fail(path, err, errsz, "seed: '%s' is not an integer in [0, 2^53]", y->seed);
      goto done;
    }
    sw->seed = (unsigned long long)v;
  }
  long samples = 1;
  if (y->samples && sw_count(y->samples, 1, SWEEP_CASES_MAX, &samples) != 0) {
    sw_fail(path, err, errsz, "samples: '%s' is not an integer in [1, %d]", y->samples, SWEEP_CASES_MAX);
    goto done;
  }
  sw->samples = (int)samples;
  sw->n_vary = (int)y->vary_count;
  int n_dist = 0;
  double cases = 1.0;
  for (int i = 0; i < sw->n_vary; i++) {
    if (load_vary(path, i, &y->vary[i], &sw->vary[i], err, errsz) != 0) goto done;
    for (int j = 0; j < i; j++)
      if (sw->vary[j].param == sw->vary[i].param) {
        sw_fail(path, err, errsz, "vary[%d]: %s is already varied by vary[%d]", i,
                mmc_param_table()[sw->vary[i].param].name, j);
        goto done;
      }
    if (sw->vary[i].kind == SWEEP_VARY_GRID)
      cases *= sw->vary[i].n_values;
    else
      n_dist++;
  }
  if (y->samples && !n_dist) {
    sw_fail(path, err, errsz, "samples: given, but no vary entry is a distribution (uniform, normal)");
    goto done;
  }
  cases *= sw->samples;
  if (cases > SWEEP_CASES_MAX) {
    sw_fail(path, err, errsz, "%.0f cases: more than %d", cases, SWEEP_CASES_MAX);
    goto done;
  }
  sw->n_cases = (long)cases;
  sw->n_metrics = (int)y->metrics_count;
  for (int i = 0; i < sw->n_metrics; i++) {
    sweep_metric* m = &sw->metrics[i];
    const char* col = y->metrics[i].column ? y->metrics[i].column : y->metrics[i].path;
    if (strlen(y->metrics[i].path) >= sizeof m->path || strlen(col) >= sizeof m->column || !*col ||
        strpbrk(col, ",\"\n")) {
      sw_fail(path, err, errsz, "metrics[%d]: column '%s' / path '%s' too long, empty or with , \" in it", i, col,
              y->metrics[i].path);
      goto done;
    }
    snprintf(m->path, sizeof m->path, "%s", y->metrics[i].path);
    snprintf(m->column, sizeof m->column, "%s", col);
    if (!strncmp(m->path, "analysis.", 9)) sw->needs_analysis = 1;
    for (int j = 0; j < i; j++)
      if (!strcmp(sw->metrics[j].column, m->column)) {
        sw_fail(path, err, errsz, "metrics[%d]: column '%s' twice", i, m->column);
        goto done;
      }
  }
  sw->n_compare = (int)y->compare_count;
  for (int i = 0; i < sw->n_compare; i++) {
    const char* ab[2] = {y->compare[i].a, y->compare[i].b};
    int idx[2] = {-1, -1};
    for (int k = 0; k < 2; k++)
      for (int j = 0; j < sw->n_metrics; j++)
        if (!strcmp(sw->metrics[j].column, ab[k])) idx[k] = j;
    if (idx[0] < 0 || idx[1] < 0) {
      sw_fail(path, err, errsz, "compare[%d]: '%s' is not a metrics column", i, idx[0] < 0 ? ab[0] : ab[1]);
      goto done;
    }
    sw->compare[i].a = idx[0];
    sw->compare[i].b = idx[1];
  }
  rc = 0;
done:
  cyaml_free(&cfg, &k_top_value, y, 0);
  if (rc != 0) sweep_free(sw);
  return rc;
}

void sweep_free(sweep_spec* sw) {
  for (int i = 0; i < SWEEP_VARY_MAX; i++) {
    free(sw->vary[i].values);
    sw->vary[i].values = NULL;
  }
}

/* ------------------------------------------------------------ case values */

void sweep_case_values(const sweep_spec* sw, long idx, double* vals) {
  long g = idx / sw->samples;
  for (int j = sw->n_vary - 1; j >= 0; j--) {
    const sweep_vary* v = &sw->vary[j];
    if (v->kind != SWEEP_VARY_GRID) continue;
    vals[j] = v->values[g % v->n_values];
    g /= v->n_values;
  }
  for (int j = 0; j < sw->n_vary; j++) {
    const sweep_vary* v = &sw->vary[j];
    if (v->kind == SWEEP_VARY_GRID) continue;
    /* a stream of its own per (seed, case, vary entry) */
    uint64_t h = mmc_rng_hash(mmc_rng_hash((uint64_t)sw->seed) ^ mmc_rng_hash((uint64_t)idx * 2654435761ull + 1) ^
                            mmc_rng_hash(0x5EED0000ull + (uint64_t)j));
    uint64_t r1 = mmc_rng_hash(h), r2 = mmc_rng_hash(r1);
    if (v->kind == SWEEP_VARY_UNIFORM) {
      vals[j] = v->a + (v->b - v->a) * mmc_rng_u01(r1);
    } else {
      double a = 1.0 - mmc_rng_u01(r1), b = mmc_rng_u01(r2); /* a in (0, 1] */
      vals[j] = v->a + v->b * sqrt(-2.0 * log(a)) * cos(MMC_TWO_PI * b);
    }
  }
}

/* ------------------------------------------------------------ one case */

typedef enum case_status { CASE_OK = 0, CASE_DIVERGED, CASE_FAILED } case_status;
static const char* const k_status_name[] = {"ok", "diverged", "failed"};

typedef struct case_result {
  case_status status;
  char* row;       /* the CSV line without newline (owned) */
  double* metric;  /* n_metrics values, NaN when no number (owned) */
  int done;
} case_result;

/* Per-thread context: its own model copy and data; nothing shared is written. */
typedef struct sweep_worker {
  const sweep_spec* sw;
  const mjModel* pristine;  /* loaded once, read only */
  mmc_params model_params;  /* the pristine model's numerics */
  mmc_vehicle v;            /* element ids: checked once that kind flight has its free joint */
  mjModel* m;               /* this thread's working copy, re-copied per case */
  mjData* d;                /* this thread's data */
  sim_summary* sum;         /* scratch (large) */
  double setup_s, sim_s, post_s, case_s, steps;
} sweep_worker;


/* Open case vals on the worker's model and data: the parameters are the model's,
 * the base scenario's params:, then the case's values (each in its range), then
 * sim_open_on (the one setup path of every run) on a fresh copy of the
 * pristine model.  0, or -1 with err. */
static int case_open(sweep_worker* w, sim* s, const double* vals, char* err, size_t errsz) {
  const sweep_spec* sw = w->sw;
  const sim_scenario* sc = &sw->base;
  memset(s, 0, sizeof *s);
  mmc_params p = w->model_params;
  sim_scenario_apply_params(sc, &p);
  for (int j = 0; j < sw->n_vary; j++) {
    int pi = sw->vary[j].param;
    if (!mmc_param_in_range(pi, vals[j])) {
      char range[64];
      snprintf(err, errsz, "%s = %.9g is out of range (allowed %s)", mmc_param_table()[pi].name, vals[j],
               mmc_param_range_str(pi, range, sizeof range));
      return -1;
    }
    mmc_param_set(&p, pi, vals[j]);
  }
  char lerr[512];
  if (mmc_params_validate(&p, lerr, sizeof lerr) != 0) {
    snprintf(err, errsz, "%s", lerr);
    return -1;
  }
  mj_copyModel(w->m, w->pristine);
  return sim_open_on(s, sc, w->m, w->d, &p, err, errsz);
}

static cJSON* jnum(double v) { return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull(); }

static double row_axis(const sim_log_row* r, int axis) {
  switch (axis) {
    case SIM_AXIS_ROLL: return r->roll_deg;
    case SIM_AXIS_PITCH: return r->pitch_deg;
    case SIM_AXIS_YAW: return r->yaw_deg;
    default: return r->pos_z_m;
  }
}

/* response.*: the stability verdict of the last reference step (sweep_spec.h). */
static void add_response(cJSON* doc, const sim_summary* sum, const sim_result* res) {
  cJSON* o = cJSON_AddObjectToObject(doc, "response");
  if (!o) return;
  double mid = NAN, late = NAN, ratio = NAN;
  int stable = !sum->diverged;
  if (sum->n_steps > 0) {
    const sim_step_metrics* st = &sum->steps[sum->n_steps - 1];
    double t0 = st->t_step_s, t1 = st->t_end_s, W = t1 - t0;
    double a = fabs(st->ref_to - st->ref_from);
    mid = late = 0.0;
    int n_mid = 0, n_late = 0;
    for (size_t i = 0; i < res->n_rows; i++) {
      double t = res->rows[i].t_s;
      if (t < t0 + 0.5 * W || t > t1) continue;
      double e = fabs(row_axis(&res->rows[i], st->axis) - st->ref_to);
      if (t < t0 + 0.75 * W) {
        if (e > mid) mid = e;
        n_mid++;
      } else {
        if (e > late) late = e;
        n_late++;
      }
    }
    if (n_mid && n_late) {
      ratio = mid > 0 ? late / mid : (late > 0 ? INFINITY : 0.0);
      stable = stable && (ratio < 0.95 || late < 1e-3 * a);
    } else {
      mid = late = NAN;
      stable = 0; /* the window is too short to judge */
    }
  }
  cJSON_AddStringToObject(o, "axis", sum->n_steps > 0 ? sim_axis_name(sum->steps[sum->n_steps - 1].axis) : "none");
  cJSON_AddItemToObject(o, "err_mid", jnum(mid));
  cJSON_AddItemToObject(o, "err_late", jnum(late));
  cJSON_AddItemToObject(o, "decay_ratio", jnum(ratio));
  cJSON_AddBoolToObject(o, "stable", stable);
}

/* analysis.*: the exact sampled cascade for the same parameters (sweep_spec.h). */
static void add_analysis(cJSON* doc, const mmc_params* p0, int axis) {
  cJSON* o = cJSON_AddObjectToObject(doc, "analysis");
  if (!o) return;
  mmc_params p = *p0;
  if (axis == SIM_AXIS_ROLL) p.I_yy = p.I_xx; /* (38) for roll: the same with I_xx */
  ana_tf g;
  ana_ss cl;
  double rho = NAN, kc = NAN;
  if (ana_g_mm(&p, 0, &g) == 0) {
    if (ana_cascade_exact(&g, p.T_s, p.Kp_in, p.Kp_out, &cl) == 0)
      rho = ana_spectral_radius(cl.n, (const double(*)[ANA_SS_CAP])cl.A);
    if (ana_cascade_exact_critical_gain(&g, p.T_s, p.Kp_in, &kc) != 0) kc = NAN;
  }
  cJSON_AddItemToObject(o, "kp_out_crit", isinf(kc) ? cJSON_CreateString("inf") : jnum(kc));
  cJSON_AddItemToObject(o, "spectral_radius", jnum(rho));
  if (isnan(rho))
    cJSON_AddNullToObject(o, "stable");
  else
    cJSON_AddBoolToObject(o, "stable", rho < 1.0);
}

/* Resolve a dotted path in doc (sweep_spec.h), NULL when absent. */
static const cJSON* json_path(const cJSON* doc, const char* path) {
  const cJSON* cur = doc;
  char seg[SWEEP_PATHLEN_MAX];
  const char* p = path;
  while (cur && *p) {
    size_t n = strcspn(p, ".");
    if (n >= sizeof seg) return NULL;
    memcpy(seg, p, n);
    seg[n] = '\0';
    p += n;
    if (*p == '.') p++;
    char* eq = strchr(seg, '=');
    if (cJSON_IsArray(cur) && eq) {
      *eq = '\0';
      const char* want = eq + 1;
      const cJSON* found = NULL;
      const cJSON* el;
      cJSON_ArrayForEach(el, cur) {
        const cJSON* f = cJSON_GetObjectItemCaseSensitive(el, seg);
        if (!f) continue;
        if (cJSON_IsString(f) && !strcmp(f->valuestring, want)) found = el;
        double wv;
        if (cJSON_IsNumber(f) && mmc_parse_double(want, &wv) == MMC_PARSE_OK && f->valuedouble == wv) found = el;
        if (found) break;
      }
      cur = found;
    } else if (cJSON_IsArray(cur)) {
      char* end;
      long k = strtol(seg, &end, 10);
      if (*end || end == seg) return NULL;
      int size = cJSON_GetArraySize(cur);
      if (k < 0) k += size;
      cur = (k >= 0 && k < size) ? cJSON_GetArrayItem(cur, (int)k) : NULL;
    } else if (cJSON_IsObject(cur)) {
      cur = cJSON_GetObjectItemCaseSensitive(cur, seg);
    } else {
      return NULL;
    }
  }
  return cur;
}

/* A growable text buffer for one row (allocated per case, outside any step loop). */
typedef struct sbuf {
  char* s;
  size_t len, cap;
} sbuf;

static void sb_add(sbuf* b, const char* fmt, ...) {
  va_list ap;
  for (;;) {
    size_t room = b->cap - b->len;
    va_start(ap, fmt);
    int n = b->s ? vsnprintf(b->s + b->len, room, fmt, ap) : -2;
    va_end(ap);
    if (n >= 0 && (size_t)n < room) {
      b->len += (size_t)n;
      return;
    }
    if (n == -1) return;
    size_t nc = b->cap ? 2 * b->cap : 256;
    while (n > 0 && nc < b->len + (size_t)n + 1) nc *= 2;
    char* t = realloc(b->s, nc);
    if (!t) return;
    b->s = t;
    b->cap = nc;
  }
}

/* A CSV cell: quoted when it holds a comma or quote; newlines become spaces. */
static void sb_cell(sbuf* b, const char* text) {
  if (!strpbrk(text, ",\"\n\r")) {
    sb_add(b, ",%s", text);
    return;
  }
  sb_add(b, ",\"");
  for (const char* c = text; *c; c++) {
    if (*c == '"')
      sb_add(b, "\"\"");
    else if (*c == '\n' || *c == '\r')
      sb_add(b, " ");
    else
      sb_add(b, "%c", *c);
  }
  sb_add(b, "\"");
}

static void fmt_num(char* buf, size_t n, double v) {
  if (isnan(v))
    buf[0] = '\0';
  else
    snprintf(buf, n, "%.9g", v);
}

/* The case document of an experiment kind (run_exp.h): the kind's own JSON, the
 * case's values passed as --set assignments (each experiment opens its own runs).
 * NULL with err on failure. */
static cJSON* exp_case_doc(const sim_scenario* sc, const char* const* sets, int n, char* err, size_t errsz) {
  cJSON* doc = NULL;
  switch (sc->kind) {
    case SIM_KIND_FREQUENCY_RESPONSE: {
      exp_freq_result* r = calloc(1, sizeof *r);
      if (r && exp_freq(sc, sets, n, r, err, errsz) == 0) doc = exp_freq_json(r);
      free(r);
      break;
    }
    case SIM_KIND_GAIN_RAMP:
    case SIM_KIND_CRITICAL_GAIN: {
      exp_gain_result* r = calloc(1, sizeof *r);
      if (r && exp_gain(sc, sets, n, NULL, r, err, errsz) == 0) doc = exp_gain_json(r);
      free(r);
      break;
    }
    case SIM_KIND_RATE_STEPS: {
      exp_rate_result* r = calloc(1, sizeof *r);
      if (r && exp_rate(sc, sets, n, NULL, r, err, errsz) == 0) doc = exp_rate_json(r);
      free(r);
      break;
    }
    case SIM_KIND_LINEARIZE: {
      exp_lin_result* r = calloc(1, sizeof *r);
      if (r && exp_lin(sc, sets, n, r, err, errsz) == 0) doc = exp_lin_json(r);
      free(r);
      break;
    }
    default:
      snprintf(err, errsz, "kind %s: not an experiment kind", sim_kind_name(sc->kind));
  }
  if (!doc && !err[0]) snprintf(err, errsz, "out of memory");
  return doc;
}

/* Run case idx into r (row text, metrics, status). */
static void run_case(sweep_worker* w, long idx, case_result* r) {
  const sweep_spec* sw = w->sw;
  double vals[SWEEP_VARY_MAX];
  sweep_case_values(sw, idx, vals);
  r->metric = malloc(sizeof(double) * (size_t)(sw->n_metrics ? sw->n_metrics : 1));
  for (int i = 0; r->metric && i < sw->n_metrics; i++) r->metric[i] = NAN;
  char msg[1024] = "";
  cJSON* doc = NULL;

  double t0 = mmc_now_s();
  sim s;
  memset(&s, 0, sizeof s);
  int open_rc = -1;
  if (sw->base.kind != SIM_KIND_FLIGHT) {
    /* experiment kinds: their own runs; the whole call counts as simulation */
    char set_text[SWEEP_VARY_MAX][96];
    const char* sets[SWEEP_VARY_MAX];
    for (int j = 0; j < sw->n_vary; j++) {
      snprintf(set_text[j], sizeof set_text[j], "%s=%.17g", mmc_param_table()[sw->vary[j].param].name, vals[j]);
      sets[j] = set_text[j];
    }
    doc = exp_case_doc(&sw->base, sets, sw->n_vary, msg, sizeof msg);
    const cJSON* dv = doc ? cJSON_GetObjectItemCaseSensitive(doc, "diverged") : NULL;
    r->status = !doc ? CASE_FAILED : cJSON_IsTrue(dv) ? CASE_DIVERGED : CASE_OK;
    w->sim_s += mmc_now_s() - t0;
    open_rc = 1; /* handled */
  } else {
    open_rc = case_open(w, &s, vals, msg, sizeof msg);
  }
  double t_post = mmc_now_s();
  if (sw->base.kind == SIM_KIND_FLIGHT) w->setup_s += t_post - t0;
  if (open_rc == 1) {
    /* the experiment's document is ready */
  } else if (open_rc != 0) {
    r->status = CASE_FAILED; /* sim_open_on released what it opened */
  } else {
    sim_result res;
    if (sim_run(&s, NULL, &res, msg, sizeof msg) != 0) {
      r->status = CASE_FAILED;
    } else {
      w->sim_s += res.wall_s;
      w->steps += (double)res.physics_steps;
      t_post = mmc_now_s();
      sim_summary* sum = w->sum;
      sim_summary_from_result(sum, &sw->base, &s.p, &res, NULL); /* as sim_fly */
      doc = sim_summary_json(sum);
      if (doc) {
        cJSON_DeleteItemFromObjectCaseSensitive(doc, "performance"); /* wall times: not reproducible */
        add_response(doc, sum, &res);
        if (sw->needs_analysis)
          add_analysis(doc, &s.p, sum->n_steps > 0 ? sum->steps[sum->n_steps - 1].axis : SIM_AXIS_PITCH);
      }
      r->status = res.diverged ? CASE_DIVERGED : CASE_OK;
      if (res.diverged) snprintf(msg, sizeof msg, "%s", res.status);
      sim_result_free(&res);
    }
    sim_close(&s); /* borrowed model and data: only the plugin */
  }
  sbuf b = {0};
  sb_add(&b, "%ld", idx);
  char cell[64];
  for (int j = 0; j < sw->n_vary; j++) {
    fmt_num(cell, sizeof cell, vals[j]);
    sb_add(&b, ",%s", cell);
  }
  sb_add(&b, ",%s", k_status_name[r->status]);
  for (int i = 0; i < sw->n_metrics; i++) {
    const cJSON* it = doc ? json_path(doc, sw->metrics[i].path) : NULL;
    if (cJSON_IsNumber(it)) {
      r->metric[i] = it->valuedouble;
      fmt_num(cell, sizeof cell, it->valuedouble);
      sb_add(&b, ",%s", cell);
    } else if (cJSON_IsBool(it)) {
      r->metric[i] = cJSON_IsTrue(it) ? 1.0 : 0.0;
      sb_add(&b, ",%d", cJSON_IsTrue(it) ? 1 : 0);
    } else if (cJSON_IsString(it)) {
      double v;
      if (mmc_parse_double(it->valuestring, &v) == MMC_PARSE_OK) r->metric[i] = v;
      sb_cell(&b, it->valuestring);
    } else {
      sb_add(&b, ",");
    }
  }
  sb_cell(&b, msg);
  cJSON_Delete(doc);
  r->row = b.s;
  double t_end = mmc_now_s();
  w->post_s += t_end - t_post;
  w->case_s += t_end - t0;
}

/* ------------------------------------------------------------ threads */

typedef struct sweep_shared {
  const sweep_spec* sw;
  long n_local;           /* cases of this shard */
  int shard_i, shard_n;
  case_result* res;       /* n_local slots, in case order */
  long next;              /* next local index to take (under lock) */
  long n_done;
  int n_running;          /* workers not yet returned (under lock) */
  pthread_mutex_t lock;
  pthread_cond_t cond;
} sweep_shared;

typedef struct worker_arg {
  sweep_shared* sh;
  sweep_worker w;
  int ok;
  char err[512];
} worker_arg;

static void* worker_main(void* varg) {
  worker_arg* a = varg;
  sweep_shared* sh = a->sh;
  for (;;) {
    pthread_mutex_lock(&sh->lock);
    long k = sh->next < sh->n_local && !sim_stop_requested() ? sh->next++ : -1; /* stop: take no more */
    pthread_mutex_unlock(&sh->lock);
    if (k < 0) break;
    case_result r;
    memset(&r, 0, sizeof r);
    run_case(&a->w, sh->shard_i + k * (long)sh->shard_n, &r);
    if (sim_stop_requested()) { /* the case ran while the stop came: its loop may have been cut short */
      free(r.row);
      free(r.metric);
      break;
    }
    pthread_mutex_lock(&sh->lock);
    sh->res[k] = r;
    sh->res[k].done = 1;
    sh->n_done++;
    pthread_cond_signal(&sh->cond);
    pthread_mutex_unlock(&sh->lock);
  }
  pthread_mutex_lock(&sh->lock);
  sh->n_running--;
  pthread_cond_signal(&sh->cond);
  pthread_mutex_unlock(&sh->lock);
  return NULL;
}

static int worker_init(sweep_worker* w, const sweep_spec* sw, const mjModel* pristine, char* err, size_t errsz) {
  memset(w, 0, sizeof *w);
  w->sw = sw;
  w->pristine = pristine;
  char lerr[512];
  if (mmc_params_from_model(pristine, &w->model_params, lerr, sizeof lerr) != 0) {
    snprintf(err, errsz, "%s: %s", sw->base.model_path, lerr);
    return -1;
  }
  if (mmc_vehicle_find(pristine, &w->v, lerr, sizeof lerr) != 0 || w->v.jnt_free < 0) {
    snprintf(err, errsz, "%s: %s", sw->base.model_path, w->v.jnt_free < 0 ? "kind flight needs a free joint" : lerr);
    return -1;
  }
  w->m = mj_copyModel(NULL, pristine);
  w->d = w->m ? mj_makeData(w->m) : NULL;
  w->sum = malloc(sizeof *w->sum);
  if (!w->m || !w->d || !w->sum) {
    snprintf(err, errsz, "out of memory for a worker's model and data");
    return -1;
  }
  return 0;
}

static void worker_free(sweep_worker* w) {
  if (w->d) mj_deleteData(w->d);
  if (w->m) mj_deleteModel(w->m);
  free(w->sum);
  w->d = NULL;
  w->m = NULL;
  w->sum = NULL;
}

static void progress(FILE* f, long done, long n, double elapsed_s) {
  const int width = 30;
  int fill = n > 0 ? (int)((double)width * (double)done / (double)n) : width;
  char bar[64];
  for (int i = 0; i < width; i++) bar[i] = i < fill ? '#' : '.';
  bar[width] = '\0';
  double rate = elapsed_s > 0 ? (double)done / elapsed_s : 0.0;
  double left = rate > 0 ? (double)(n - done) / rate : NAN;
  char eta[32];
  if (isnan(left))
    snprintf(eta, sizeof eta, "--");
  else if (left >= 3600)
    snprintf(eta, sizeof eta, "%.1f h", left / 3600);
  else if (left >= 60)
    snprintf(eta, sizeof eta, "%.0f min", left / 60);
  else
    snprintf(eta, sizeof eta, "%.0f s", left);
  fprintf(f, "\r[%s] %ld/%ld cases  %.2f cases/s  %s left   ", bar, done, n, rate, eta);
  fflush(f);
}

/* ------------------------------------------------------------ output */

static void header_line(const sweep_spec* sw, FILE* f) {
  fprintf(f, "case");
  for (int j = 0; j < sw->n_vary; j++) fprintf(f, ",%s", mmc_param_table()[sw->vary[j].param].name);
  fprintf(f, ",status");
  for (int i = 0; i < sw->n_metrics; i++) fprintf(f, ",%s", sw->metrics[i].column);
  fprintf(f, ",message\n");
}

/* The summary over rows: counts, per-metric statistics, comparisons. */
typedef struct sweep_table {
  long n_rows;
  long n_status[3];
  int n_metrics;
  const char* const* columns; /* n_metrics names */
  const double* const* metric; /* per row: n_metrics values (NaN none) */
  const long* case_idx;
} sweep_table;

static cJSON* summary_build(const sweep_spec* sw, const sweep_table* t, const sweep_stats* st, int jobs,
                            const char* csv, FILE* out) {
  cJSON* o = cJSON_CreateObject();
  if (!o) return NULL;
  if (sw) {
    cJSON_AddStringToObject(o, "sweep", sw->name);
    cJSON_AddStringToObject(o, "file", sw->path);
    cJSON_AddStringToObject(o, "base", sw->base.path);
    cJSON_AddNumberToObject(o, "n_cases", (double)sw->n_cases);
    cJSON_AddNumberToObject(o, "seed", (double)sw->seed);
  }
  cJSON_AddNumberToObject(o, "rows", (double)t->n_rows);
  cJSON_AddNumberToObject(o, "ok", (double)t->n_status[CASE_OK]);
  cJSON_AddNumberToObject(o, "diverged", (double)t->n_status[CASE_DIVERGED]);
  cJSON_AddNumberToObject(o, "failed", (double)t->n_status[CASE_FAILED]);
  cJSON_AddStringToObject(o, "csv", csv);
  if (out)
    fprintf(out, "sweep %s: %ld rows: %ld ok, %ld diverged, %ld failed\n", sw ? sw->name : "(merged)", t->n_rows,
            t->n_status[CASE_OK], t->n_status[CASE_DIVERGED], t->n_status[CASE_FAILED]);
  if (st && st->n_run > 0) {
    cJSON* perf = cJSON_AddObjectToObject(o, "performance");
    double n = (double)st->n_run;
    cJSON_AddNumberToObject(perf, "jobs", jobs);
    cJSON_AddNumberToObject(perf, "wall_s", st->wall_s);
    cJSON_AddNumberToObject(perf, "cases_per_s", n / st->wall_s);
    cJSON_AddNumberToObject(perf, "setup_s_per_case", st->setup_s / n);
    cJSON_AddNumberToObject(perf, "sim_s_per_case", st->sim_s / n);
    cJSON_AddNumberToObject(perf, "post_s_per_case", st->post_s / n);
    cJSON_AddItemToObject(perf, "case_s_per_case", jnum(st->case_s / n));
    cJSON_AddItemToObject(perf, "overhead_setup", jnum(st->sim_s > 0 ? st->setup_s / st->sim_s : NAN));
    cJSON_AddItemToObject(perf, "overhead_total", jnum(st->sim_s > 0 ? (st->case_s - st->sim_s) / st->sim_s : NAN));
    cJSON_AddItemToObject(perf, "physics_steps_per_s", jnum(st->physics_steps / st->wall_s));
    if (out && !(st->physics_steps > 0))
      fprintf(out, "  wall %.2f s, %d jobs: %.2f cases/s; per case: %.1f ms (the experiment's own runs)\n", st->wall_s,
              jobs, n / st->wall_s, 1e3 * st->sim_s / n);
    else if (out)
      fprintf(out,
              "  wall %.2f s, %d jobs: %.2f cases/s, %.0f physics steps/s; per case: model copy + edit + "
              "attach %.2f ms, simulation loop %.1f ms, metrics and row %.2f ms, whole case %.1f ms: "
              "overhead (all but the loop: reset, log rows, setup, metrics) %.2f %% of the loop (setup alone "
              "%.2f %%)\n",
              st->wall_s, jobs, n / st->wall_s, st->physics_steps / st->wall_s, 1e3 * st->setup_s / n,
              1e3 * st->sim_s / n, 1e3 * st->post_s / n, 1e3 * st->case_s / n,
              st->sim_s > 0 ? 100.0 * (st->case_s - st->sim_s) / st->sim_s : NAN,
              st->sim_s > 0 ? 100.0 * st->setup_s / st->sim_s : NAN);
  }
  cJSON* ms = cJSON_AddArrayToObject(o, "metrics");
  if (out) fprintf(out, "  %-28s %6s %12s %12s %12s\n", "metric", "n", "min", "mean", "max");
  for (int i = 0; i < t->n_metrics; i++) {
    long n = 0;
    double lo = INFINITY, hi = -INFINITY, sum = 0.0;
    for (long r = 0; r < t->n_rows; r++) {
      double v = t->metric[r][i];
      if (!isfinite(v)) continue;
      n++;
      sum += v;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    double mean = n ? sum / (double)n : NAN;
    if (!n) lo = hi = NAN;
    cJSON* e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "column", t->columns[i]);
    cJSON_AddNumberToObject(e, "n", (double)n);
    cJSON_AddItemToObject(e, "min", jnum(lo));
    cJSON_AddItemToObject(e, "mean", jnum(mean));
    cJSON_AddItemToObject(e, "max", jnum(hi));
    cJSON_AddItemToArray(ms, e);
    if (out) {
      if (n)
        fprintf(out, "  %-28s %6ld %12.6g %12.6g %12.6g\n", t->columns[i], n, lo, mean, hi);
      else
        fprintf(out, "  %-28s %6ld %12s %12s %12s   (no row has a number here: check the path)\n", t->columns[i],
                n, "-", "-", "-");
    }
  }
  if (sw && sw->n_compare) {
    cJSON* cs = cJSON_AddArrayToObject(o, "compare");
    for (int c = 0; c < sw->n_compare; c++) {
      int a = sw->compare[c].a, b = sw->compare[c].b;
      long both = 0, agree = 0;
      cJSON* e = cJSON_CreateObject();
      cJSON* dis = cJSON_CreateArray();
      for (long r = 0; r < t->n_rows; r++) {
        double va = t->metric[r][a], vb = t->metric[r][b];
        if (isnan(va) || isnan(vb)) continue;
        both++;
        if ((va != 0) == (vb != 0))
          agree++;
        else
          cJSON_AddItemToArray(dis, cJSON_CreateNumber((double)t->case_idx[r]));
      }
      cJSON_AddStringToObject(e, "a", sw->metrics[a].column);
      cJSON_AddStringToObject(e, "b", sw->metrics[b].column);
      cJSON_AddNumberToObject(e, "rows", (double)both);
      cJSON_AddNumberToObject(e, "agree", (double)agree);
      cJSON_AddItemToObject(e, "disagree_cases", dis);
      cJSON_AddItemToArray(cs, e);
      if (out) {
        fprintf(out, "  compare %s vs %s: %ld of %ld rows agree", sw->metrics[a].column, sw->metrics[b].column,
                agree, both);
        int k = 0;
        const cJSON* it;
        cJSON_ArrayForEach(it, dis) {
          fprintf(out, "%s%d", k ? ", " : "; disagree: cases ", (int)it->valuedouble);
          if (++k == 20) {
            fprintf(out, ", ...");
            break;
          }
        }
        fprintf(out, "\n");
      }
    }
  }
  if (out) fprintf(out, "  csv: %s\n", csv);
  return o;
}

static int write_json(const char* path, const cJSON* o, char* err, size_t errsz) {
  char* text = cJSON_Print(o);
  if (!text) {
    snprintf(err, errsz, "cannot write '%s': out of memory", path);
    return -1;
  }
  /* through path.tmp and a rename (util/mmc_fs): whole or absent; text + "\n" */
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, err, errsz);
  int rc = f ? 0 : -1;
  if (f && fprintf(f, "%s\n", text) < 0) {
    snprintf(err, errsz, "cannot write '%s'", path);
    mmc_fs_abort(&a);
    rc = -1;
  } else if (f) {
    rc = mmc_fs_commit(&a, err, errsz);
  }
  free(text);
  return rc;
}

int sweep_execute(const sweep_spec* sw, const sweep_opts* o, sweep_stats* st, char* err,
                      size_t errsz) {
  memset(st, 0, sizeof *st);
  if (o->shard_n < 1 || o->shard_i < 0 || o->shard_i >= o->shard_n || o->jobs < 1) {
    snprintf(err, errsz, "bad shard %d/%d or jobs %d", o->shard_i, o->shard_n, o->jobs);
    return -1;
  }
  if (mmc_fs_mkdir_p(o->out_dir) != 0) {
    snprintf(err, errsz, "cannot create the output directory '%s': %s", o->out_dir, strerror(errno));
    return -1;
  }
  char csv[SIM_PATH_MAX + 64], sjson[SIM_PATH_MAX + 64];
  mmc_fs_file csv_file; /* cases*.csv through a temporary: whole or absent */
  memset(&csv_file, 0, sizeof csv_file);
  if (o->shard_n > 1) {
    snprintf(csv, sizeof csv, "%s/cases.shard-%d-of-%d.csv", o->out_dir, o->shard_i, o->shard_n);
    snprintf(sjson, sizeof sjson, "%s/summary.shard-%d-of-%d.json", o->out_dir, o->shard_i, o->shard_n);
  } else {
    snprintf(csv, sizeof csv, "%s/cases.csv", o->out_dir);
    snprintf(sjson, sizeof sjson, "%s/summary.json", o->out_dir);
  }
  snprintf(st->csv_path, sizeof st->csv_path, "%s", csv);

  char lerr[1024];
  mjModel* pristine = sim_load_model(sw->base.model_path, lerr, sizeof lerr);
  if (!pristine) {
    snprintf(err, errsz, "%s: model: %s", sw->base.path, lerr);
    return -1;
  }
  sweep_shared sh;
  memset(&sh, 0, sizeof sh);
  sh.sw = sw;
  sh.shard_i = o->shard_i;
  sh.shard_n = o->shard_n;
  sh.n_local = sw->n_cases > o->shard_i ? (sw->n_cases - o->shard_i + o->shard_n - 1) / o->shard_n : 0;
  sh.res = calloc((size_t)(sh.n_local ? sh.n_local : 1), sizeof *sh.res);
  int jobs = o->jobs;
  if (jobs > sh.n_local && sh.n_local > 0) jobs = (int)sh.n_local;
  worker_arg* args = calloc((size_t)jobs, sizeof *args);
  pthread_t* th = calloc((size_t)jobs, sizeof *th);
  FILE* f = NULL;
  int rc = -1, started = 0;
  if (!sh.res || !args || !th) {
    snprintf(err, errsz, "out of memory for %ld cases", sh.n_local);
    goto done;
  }
  for (int j = 0; j < jobs; j++) {
    args[j].sh = &sh;
    if (worker_init(&args[j].w, sw, pristine, err, errsz) != 0) goto done;
  }
  f = mmc_fs_open(&csv_file, csv, err, errsz);
  if (!f) goto done;
  header_line(sw, f);
  pthread_mutex_init(&sh.lock, NULL);
  pthread_cond_init(&sh.cond, NULL);
  double t0 = mmc_now_s();
  for (int j = 0; j < jobs; j++) {
    pthread_mutex_lock(&sh.lock);
    sh.n_running++;
    pthread_mutex_unlock(&sh.lock);
    if (pthread_create(&th[j], NULL, worker_main, &args[j]) != 0) {
      pthread_mutex_lock(&sh.lock);
      sh.n_running--;
      pthread_mutex_unlock(&sh.lock);
      snprintf(err, errsz, "cannot start thread %d", j);
      break;
    }
    started++;
  }
  /* The main thread writes rows in case order as they complete and draws the
   * bar; on a stop request it waits for the workers to return, then writes the
   * finished rows that follow a gap (cases dropped by the stop). */
  long written = 0, n_written = 0;
  double last_bar = -1.0;
  int io_err = 0, stopped = 0;
  while (written < sh.n_local && started > 0 && !stopped) {
    pthread_mutex_lock(&sh.lock);
    while (!sh.res[written].done) {
      if (sh.n_running == 0 && sim_stop_requested()) {
        stopped = 1;
        break;
      }
      struct timespec ts;
      clock_gettime(CLOCK_REALTIME, &ts);
      ts.tv_nsec += 200000000L;
      if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec++;
        ts.tv_nsec -= 1000000000L;
      }
      pthread_cond_timedwait(&sh.cond, &sh.lock, &ts);
      if (o->progress && mmc_now_s() - last_bar > 0.2) {
        long d = sh.n_done;
        pthread_mutex_unlock(&sh.lock);
        progress(stderr, d, sh.n_local, mmc_now_s() - t0);
        last_bar = mmc_now_s();
        pthread_mutex_lock(&sh.lock);
      }
    }
    long upto = written;
    while (upto < sh.n_local && sh.res[upto].done) upto++;
    long d = sh.n_done;
    pthread_mutex_unlock(&sh.lock);
    for (; written < upto; written++) {
      const char* row = sh.res[written].row ? sh.res[written].row : "";
      if (fprintf(f, "%s\n", row) < 0) io_err = 1;
      free(sh.res[written].row); /* written: only the metrics stay, for the summary */
      sh.res[written].row = NULL;
      n_written++;
    }
    fflush(f); /* rows reach the temporary as cases finish (one write per batch: what a watcher sees) */
    if (o->progress) {
      progress(stderr, d, sh.n_local, mmc_now_s() - t0);
      last_bar = mmc_now_s();
    }
  }
  for (int j = 0; j < started; j++) pthread_join(th[j], NULL);
  st->wall_s = mmc_now_s() - t0;
  if (o->progress) fprintf(stderr, "\n");
  pthread_mutex_destroy(&sh.lock);
  pthread_cond_destroy(&sh.cond);
  if (written < sh.n_local && sim_stop_requested()) { /* interrupted: the rest of the finished rows, then why */
    st->stop_signal = sim_stop_requested();
    st->stop_case = o->shard_i + written * (long)o->shard_n;
    for (long k = written; k < sh.n_local; k++) {
      if (!sh.res[k].done) continue;
      if (fprintf(f, "%s\n", sh.res[k].row ? sh.res[k].row : "") < 0) io_err = 1;
      free(sh.res[k].row);
      sh.res[k].row = NULL;
      n_written++;
    }
    if (fprintf(f, "# status: interrupted by %s at case %ld (%ld of %ld rows)\n", sim_signal_name(st->stop_signal),
                st->stop_case, n_written, sh.n_local) < 0)
      io_err = 1;
  } else if (started < jobs && written < sh.n_local) {
    goto done;
  }
  st->n_written = n_written;
  f = NULL;
  if (io_err) {
    mmc_fs_abort(&csv_file);
    snprintf(err, errsz, "cannot write '%s'", csv);
    goto done;
  }
  if (mmc_fs_commit(&csv_file, err, errsz) != 0) goto done;
  for (int j = 0; j < jobs; j++) {
    st->setup_s += args[j].w.setup_s;
    st->sim_s += args[j].w.sim_s;
    st->post_s += args[j].w.post_s;
    st->case_s += args[j].w.case_s;
    st->physics_steps += args[j].w.steps;
  }
  st->n_run = n_written;
  {
    const char** cols = malloc(sizeof(char*) * (size_t)(sw->n_metrics + 1));
    const double** met = malloc(sizeof(double*) * (size_t)(sh.n_local + 1));
    long* cidx = malloc(sizeof(long) * (size_t)(sh.n_local + 1));
    if (!cols || !met || !cidx) {
      free(cols), free(met), free(cidx);
      snprintf(err, errsz, "out of memory");
      goto done;
    }
    static const double k_none[SWEEP_METRICS_MAX] = {0};
    sweep_table t = {.n_rows = n_written, .n_metrics = sw->n_metrics, .columns = cols, .metric = met,
                     .case_idx = cidx};
    for (int i = 0; i < sw->n_metrics; i++) cols[i] = sw->metrics[i].column;
    for (long k = 0, r = 0; k < sh.n_local; k++) { /* the rows written (all of them unless interrupted) */
      if (!sh.res[k].done) continue;
      t.n_status[sh.res[k].status]++;
      met[r] = sh.res[k].metric ? sh.res[k].metric : k_none;
      cidx[r++] = o->shard_i + k * (long)o->shard_n;
    }
    st->n_ok = t.n_status[CASE_OK];
    st->n_diverged = t.n_status[CASE_DIVERGED];
    st->n_failed = t.n_status[CASE_FAILED];
    cJSON* js = summary_build(sw, &t, st, jobs, csv, o->quiet ? NULL : stdout);
    if (js) {
      cJSON_AddNumberToObject(js, "shard", o->shard_i);
      cJSON_AddNumberToObject(js, "shards", o->shard_n);
      if (st->stop_signal) {
        char why[128];
        snprintf(why, sizeof why, "interrupted by %s at case %ld (%ld of %ld rows)", sim_signal_name(st->stop_signal),
                 st->stop_case, n_written, sh.n_local);
        cJSON_AddStringToObject(js, "interrupted", why);
        if (!o->quiet) printf("  %s\n", why);
      }
    }
    rc = js ? write_json(sjson, js, err, errsz) : -1;
    cJSON_Delete(js);
    free(cols), free(met), free(cidx);
  }
done:
  if (f) mmc_fs_abort(&csv_file);
  for (int j = 0; args && j < jobs; j++) worker_free(&args[j].w);
  for (long k = 0; sh.res && k < sh.n_local; k++) {
    free(sh.res[k].row);
    free(sh.res[k].metric);
  }
  free(sh.res);
  free(args);
  free(th);
  mj_deleteModel(pristine);
  return rc;
}

/* ------------------------------------------------------------ merge */

typedef struct merge_row {
  long idx;
  case_status status;
  char* line;
  double* metric;
} merge_row;

/* Split one CSV line into cells (quotes with "" escapes) in place; returns the count. */
static int csv_split(char* line, char** cells, int max) {
  int n = 0;
  char* p = line;
  for (;;) {
    if (n == max) return -1;
    if (*p == '"') {
      char* w = ++p;
      cells[n++] = w;
      for (;;) {
        if (*p == '\0') return -1;
        if (*p == '"' && p[1] == '"') {
          *w++ = '"';
          p += 2;
        } else if (*p == '"') {
          p++;
          break;
        } else {
          *w++ = *p++;
        }
      }
      *w = '\0';
      if (*p == ',') {
        p++;
        continue;
      }
      return *p == '\0' ? n : -1;
    }
    cells[n++] = p;
    char* c = strchr(p, ',');
    if (!c) return n;
    *c = '\0';
    p = c + 1;
  }
}

static int cmp_row(const void* a, const void* b) {
  long x = ((const merge_row*)a)->idx, y = ((const merge_row*)b)->idx;
  return (x > y) - (x < y);
}

int sweep_merge(const sweep_spec* sw, const char* const* files, int n_files, const char* out_dir, int quiet,
                    char* err, size_t errsz) {
  enum { k_cells_max = 2 + SWEEP_VARY_MAX + SWEEP_METRICS_MAX + 2 };
  char* header = NULL;
  merge_row* rows = NULL;
  long n_rows = 0, cap = 0;
  int rc = -1, st_col = -1, n_cols = 0;
  char* cols_text = NULL;
  char* cols[k_cells_max];
  char* line = NULL;
  size_t lcap = 0;
  for (int fi = 0; fi < n_files; fi++) {
    FILE* f = fopen(files[fi], "r");
    if (!f) {
      snprintf(err, errsz, "cannot open '%s': %s", files[fi], strerror(errno));
      goto done;
    }
    ssize_t len;
    int first = 1;
    while ((len = getline(&line, &lcap, f)) >= 0) {
      while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
      if (first) {
        first = 0;
        if (!header) {
          header = strdup(line);
          cols_text = strdup(line);
          n_cols = cols_text ? csv_split(cols_text, cols, k_cells_max) : -1;
          for (int c = 0; c < n_cols; c++)
            if (!strcmp(cols[c], "status")) st_col = c;
          if (n_cols < 3 || strcmp(cols[0], "case") || st_col < 0 || strcmp(cols[n_cols - 1], "message")) {
            snprintf(err, errsz, "%s: not a sweep CSV (header '%.200s')", files[fi], line);
            fclose(f);
            goto done;
          }
        } else if (strcmp(header, line)) {
          snprintf(err, errsz, "%s: its header differs from %s's (shards of different sweeps?)", files[fi],
                   files[0]);
          fclose(f);
          goto done;
        }
        continue;
      }
      if (len == 0 || line[0] == '#') continue; /* "# status: interrupted ..." of a stopped shard */
      if (n_rows == cap) {
        cap = cap ? 2 * cap : 256;
        merge_row* t = realloc(rows, sizeof *rows * (size_t)cap);
        if (!t) {
          fclose(f);
          snprintf(err, errsz, "out of memory");
          goto done;
        }
        rows = t;
      }
      merge_row* r = &rows[n_rows];
      r->line = strdup(line);
      char* work = strdup(line);
      char* cells[k_cells_max];
      int nc = work ? csv_split(work, cells, k_cells_max) : -1;
      char* end = NULL;
      r->idx = nc > 0 ? strtol(cells[0], &end, 10) : -1;
      if (nc != n_cols || !end || *end || r->idx < 0 || !r->line) {
        snprintf(err, errsz, "%s: malformed row %ld ('%.120s')", files[fi], n_rows + 1, line);
        free(work);
        free(r->line);
        fclose(f);
        goto done;
      }
      r->status = CASE_FAILED;
      for (int k = 0; k < 3; k++)
        if (!strcmp(cells[st_col], k_status_name[k])) r->status = (case_status)k;
      int nm = n_cols - st_col - 2;
      r->metric = malloc(sizeof(double) * (size_t)(nm > 0 ? nm : 1));
      for (int k = 0; r->metric && k < nm; k++) {
        double v;
        r->metric[k] = mmc_parse_double(cells[st_col + 1 + k], &v) == MMC_PARSE_OK ? v : NAN;
      }
      free(work);
      n_rows++;
    }
    fclose(f);
    if (first) {
      snprintf(err, errsz, "%s: empty", files[fi]);
      goto done;
    }
  }
  if (!header) {
    snprintf(err, errsz, "no shard files given");
    goto done;
  }
  qsort(rows, (size_t)n_rows, sizeof *rows, cmp_row);
  for (long k = 1; k < n_rows; k++)
    if (rows[k].idx == rows[k - 1].idx) {
      snprintf(err, errsz, "case %ld appears twice (the same shard given twice?)", rows[k].idx);
      goto done;
    }
  if (sw) {
    if (n_rows != sw->n_cases || (n_rows && rows[n_rows - 1].idx != sw->n_cases - 1)) {
      long miss = 0;
      for (long k = 0; k < n_rows && rows[k].idx == miss; k++) miss++;
      snprintf(err, errsz, "%ld of %ld cases present (first missing: case %ld); give every shard", n_rows,
               sw->n_cases, miss);
      goto done;
    }
    char expect[4096];
    FILE* mf = fmemopen(expect, sizeof expect, "w");
    if (mf) {
      header_line(sw, mf);
      fclose(mf);
      expect[strcspn(expect, "\n")] = '\0';
      if (strcmp(expect, header)) {
        snprintf(err, errsz, "the shards' columns are not those of %s", sw->path);
        goto done;
      }
    }
  }
  if (mmc_fs_mkdir_p(out_dir) != 0) {
    snprintf(err, errsz, "cannot create the output directory '%s': %s", out_dir, strerror(errno));
    goto done;
  }
  char csv[SIM_PATH_MAX + 64], sjson[SIM_PATH_MAX + 64];
  snprintf(csv, sizeof csv, "%s/cases.csv", out_dir);
  snprintf(sjson, sizeof sjson, "%s/summary.json", out_dir);
  mmc_fs_file csv_file; /* through a temporary: whole or absent */
  FILE* f = mmc_fs_open(&csv_file, csv, err, errsz);
  if (!f) goto done;
  {
    int io = fprintf(f, "%s\n", header) < 0 ? -1 : 0;
    for (long k = 0; k < n_rows; k++)
      if (fprintf(f, "%s\n", rows[k].line) < 0) io = -1;
    if (io) {
      mmc_fs_abort(&csv_file);
      snprintf(err, errsz, "cannot write '%s'", csv);
      goto done;
    }
    if (mmc_fs_commit(&csv_file, err, errsz) != 0) goto done;
  }
  {
    int nm = n_cols - st_col - 2;
    const double** met = malloc(sizeof(double*) * (size_t)(n_rows + 1));
    long* cidx = malloc(sizeof(long) * (size_t)(n_rows + 1));
    if (!met || !cidx) {
      free(met), free(cidx);
      snprintf(err, errsz, "out of memory");
      goto done;
    }
    sweep_table t = {.n_rows = n_rows, .n_metrics = nm, .columns = (const char* const*)(cols + st_col + 1),
                     .metric = met, .case_idx = cidx};
    static const double k_none[SWEEP_METRICS_MAX] = {0};
    for (long k = 0; k < n_rows; k++) {
      t.n_status[rows[k].status]++;
      met[k] = rows[k].metric ? rows[k].metric : k_none;
      cidx[k] = rows[k].idx;
    }
    cJSON* js = summary_build(sw, &t, NULL, 0, csv, quiet ? NULL : stdout);
    if (js) cJSON_AddNumberToObject(js, "merged_files", n_files);
    rc = js ? write_json(sjson, js, err, errsz) : -1;
    cJSON_Delete(js);
    free(met), free(cidx);
  }
done:
  for (long k = 0; k < n_rows; k++) {
    free(rows[k].line);
    free(rows[k].metric);
  }
  free(rows);
  free(header);
  free(cols_text);
  free(line);
  return rc;
}
