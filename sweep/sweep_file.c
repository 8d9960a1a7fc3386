/* The sweep file: loading, validation, and the values of each case (sweep.h). */
#include "sweep.h"

#include <cyaml/cyaml.h>
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "exp.h"
#include "mmc_parse.h"
#include "mmc_rng.h"
#include "mmc_suggest.h"
#include "mmc_units.h"
#include "mmc_fs.h"
#include "mmc_yaml.h"

/* ------------------------------------------------------------------ loading */

typedef struct ysw_vary {
  char* param;
  char* field;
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

typedef struct ysw_envelope {
  char** columns;
  unsigned columns_count;
  char** quantiles;
  unsigned quantiles_count;
} ysw_envelope;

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
  ysw_envelope* envelope;
} ysw_top;

#define SW_STR_OPT MMC_YAML_STR_OPT
#define SW_STR_REQ MMC_YAML_STR_REQ
#define SW_SEQ_OPT(key, type, member) MMC_YAML_STR_LIST(key, CYAML_FLAG_FLOW, type, member, 0, CYAML_UNLIMITED)

static const cyaml_schema_field_t k_vary_fields[] = {
    SW_STR_OPT("param", ysw_vary, param),     SW_STR_OPT("field", ysw_vary, field),
    SW_SEQ_OPT("values", ysw_vary, values),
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
static const cyaml_schema_field_t k_envelope_fields[] = {
    MMC_YAML_STR_LIST("columns", CYAML_FLAG_FLOW, ysw_envelope, columns, 1, SWEEP_ENV_COLS_MAX),
    MMC_YAML_STR_LIST("quantiles", CYAML_FLAG_FLOW, ysw_envelope, quantiles, 0, SWEEP_ENV_QUANT_MAX),
    CYAML_FIELD_END};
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
    CYAML_FIELD_MAPPING_PTR("envelope", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, ysw_top, envelope,
                            k_envelope_fields),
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
    int from = sw_key_line(text, lists[k][0], 0, 1), nth = atoi(msg + l + 1);
    if (from && k == 0) { /* a vary entry starts with param: or field: */
      int lp = sw_key_line(text, "param", 0, from), lf = sw_key_line(text, "field", 0, from), np = 0, nf = 0;
      for (int n = 0; n <= nth && (lp || lf); n++) {
        int take_p = lp && (!lf || lp < lf);
        line = take_p ? lp : lf;
        if (take_p) lp = sw_key_line(text, "param", ++np, from);
        else lf = sw_key_line(text, "field", ++nf, from);
      }
    } else {
      line = from ? sw_key_line(text, lists[k][1], nth, from) : 0;
    }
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

/* A field entry's value v (its text t): the base scenario loaded with it, as a case would be.  0, or
 * -1 with err naming the sweep file, the entry, the value and the loader's message (the field's
 * range). */
static int check_field_value(const char* path, int i, const sweep_spec* sw, const sweep_vary* v, const char* t,
                             char* err, size_t errsz) {
  sim_field_set set = {.path = v->field, .value = t};
  static sim_scenario sc; /* large; the sweep file is loaded by one thread */
  mmc_err e;
  if (exp_scenario_load_set(sw->base.path, &set, 1, &sc, &e) == 0) {
    if (exp_kind_of(&sc) == sw->kind && !strcmp(sc.model_path, sw->base.model_path)) return 0;
    return sw_fail(path, err, errsz, "vary[%d].field %s: the kind and the model are the base's for every case", i,
                   v->field);
  }
  return sw_fail(path, err, errsz, "vary[%d] (field %s = %s): %s", i, v->field, t, e.msg);
}

/* A field entry: its path checked against the scenario loader's schema; values kept as written. */
static int load_vary_field(const char* path, int i, const ysw_vary* y, const sweep_spec* sw, sweep_vary* v, char* err,
                           size_t errsz) {
  char why[700];
  v->param = -1;
  if (strlen(y->field) >= sizeof v->field || strpbrk(y->field, ",\"\n"))
    return sw_fail(path, err, errsz, "vary[%d].field: '%.80s' too long or with , \" in it", i, y->field);
  snprintf(v->field, sizeof v->field, "%s", y->field);
  if (exp_scenario_field_check(v->field, why, sizeof why) != 0)
    return sw_fail(path, err, errsz, "vary[%d].%s (a scenario field: %s)", i, why,
                   "timestep_s, duration_s, controller, initial.height_m, schedule.N.pitch_deg, BLOCK.FIELD, ...");
  if (!strcmp(v->field, "kind") || !strcmp(v->field, "model"))
    return sw_fail(path, err, errsz, "vary[%d].field %s: the kind and the model are the base's for every case", i,
                   v->field);
  if (!y->values) return 0; /* numbers: checked after their forms (load_vary) */
  if (y->values_count < 1 || y->values_count > SWEEP_GRID_MAX)
    return sw_fail(path, err, errsz, "vary[%d].values: 1 to %d values", i, SWEEP_GRID_MAX);
  v->kind = SWEEP_VARY_GRID;
  v->n_values = (int)y->values_count;
  v->values = malloc(sizeof(double) * (size_t)v->n_values);
  v->texts = calloc((size_t)v->n_values, sizeof *v->texts);
  if (!v->values || !v->texts) return sw_fail(path, err, errsz, "out of memory");
  for (int k = 0; k < v->n_values; k++) {
    if (!y->values[k][0] || strpbrk(y->values[k], "\n\r") || !(v->texts[k] = strdup(y->values[k])))
      return sw_fail(path, err, errsz, "vary[%d].values[%d]: empty or several lines", i, k);
    if (mmc_parse_double(v->texts[k], &v->values[k]) != MMC_PARSE_OK) v->values[k] = NAN; /* a word */
    if (check_field_value(path, i, sw, v, v->texts[k], err, errsz) != 0) return -1;
  }
  return 0;
}

/* The numbers of a field entry (linspace, logspace, a distribution's bounds) through the loader. */
static int check_field_numbers(const char* path, int i, const sweep_spec* sw, const sweep_vary* v, char* err,
                               size_t errsz) {
  char t[40];
  if (v->kind == SWEEP_VARY_GRID) {
    for (int k = 0; k < v->n_values; k++) {
      snprintf(t, sizeof t, "%.17g", v->values[k]);
      if (check_field_value(path, i, sw, v, t, err, errsz) != 0) return -1;
    }
    return 0;
  }
  double ends[2] = {v->a, v->kind == SWEEP_VARY_UNIFORM ? v->b : v->a}; /* normal: its mean */
  for (int k = 0; k < 2; k++) {
    snprintf(t, sizeof t, "%.17g", ends[k]);
    if (check_field_value(path, i, sw, v, t, err, errsz) != 0) return -1;
  }
  return 0;
}

static int load_vary_numbers(const char* path, int i, const ysw_vary* y, sweep_vary* v, const char* range, char* err,
                             size_t errsz);

static int load_vary(const char* path, int i, const ysw_vary* y, const sweep_spec* sw, sweep_vary* v, char* err,
                     size_t errsz) {
  if (!y->param == !y->field)
    return sw_fail(path, err, errsz, "vary[%d]: give one of param (a canonical parameter) or field (a scenario field)",
                   i);
  int forms = (y->values != NULL) + (y->linspace != NULL) + (y->logspace != NULL) + (y->uniform != NULL) +
              (y->normal != NULL);
  if (forms != 1)
    return sw_fail(path, err, errsz, "vary[%d] (%s): give exactly one of values, linspace, logspace, uniform, normal",
                   i, y->param ? y->param : y->field);
  if (y->field) {
    if (load_vary_field(path, i, y, sw, v, err, errsz) != 0) return -1;
    if (y->values) return 0;
    if (load_vary_numbers(path, i, y, v, "", err, errsz) != 0) return -1;
    return check_field_numbers(path, i, sw, v, err, errsz);
  }
  v->param = mmc_param_find(y->param);
  if (v->param < 0) {
    const char* s = mmc_param_suggest(y->param);
    return sw_fail(path, err, errsz, "vary[%d].param: '%s' is not a canonical parameter%s%s%s (see 'mmcsim params')",
                   i, y->param, s ? " (did you mean '" : "", s ? s : "", s ? "'?)" : "");
  }
  char range[64];
  mmc_param_range_str(v->param, range, sizeof range);
  return load_vary_numbers(path, i, y, v, range, err, errsz);
}

/* The numeric forms of an entry (values, linspace, logspace, uniform, normal); a parameter's range
 * checked (range: its text; "" for a field, checked by the loader). */
static int load_vary_numbers(const char* path, int i, const ysw_vary* y, sweep_vary* v, const char* range, char* err,
                             size_t errsz) {
  const char* pname = v->param >= 0 ? mmc_param_table()[v->param].name : v->field;
  int forms = (y->values != NULL) + (y->linspace != NULL) + (y->logspace != NULL) + (y->uniform != NULL) +
              (y->normal != NULL);
  if (forms != 1)
    return sw_fail(path, err, errsz, "vary[%d] (%s): give exactly one of values, linspace, logspace, uniform, normal",
                   i, pname);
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
    if (v->param < 0) return 0; /* a field: its loader checks (check_field_numbers) */
    if (y->uniform && (!mmc_param_in_range(v->param, v->a) || !mmc_param_in_range(v->param, v->b)))
      return sw_fail(path, err, errsz, "vary[%d].uniform: [%g, %g] leaves %s's range %s", i, v->a, v->b, pname,
                     range);
    if (y->normal && !mmc_param_in_range(v->param, v->a))
      return sw_fail(path, err, errsz, "vary[%d].normal: mean %g outside %s's range %s", i, v->a, pname, range);
    return 0;
  }
  for (int k = 0; v->param >= 0 && k < v->n_values; k++)
    if (!mmc_param_in_range(v->param, v->values[k]))
      return sw_fail(path, err, errsz, "vary[%d] (%s): value %s is out of range (allowed %s)", i, pname,
                     mmc_num_str(v->values[k]).s, range);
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

/* libcyaml's failure as "FILE:LINE: ..." in err. */
static int load_failed(const char* path, cyaml_err_t ce, const mmc_yaml_log* lg, char* err, size_t errsz) {
  if (ce == CYAML_ERR_FILE_OPEN) { /* libcyaml keeps no reason: ask again */
    FILE* f = fopen(path, "rb");
    int why = f ? 0 : errno;
    if (f) fclose(f);
    return sw_fail(path, err, errsz, "cannot open the sweep file%s%s", why ? ": " : "", why ? mmc_err_reason(why) : "");
  }
  const char* msg = strncmp(lg->text, "Load: ", 6) ? lg->text : lg->text + 6;
  size_t n = strcspn(msg, "\n");
  int line = mmc_yaml_log_line(lg->text);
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
             "%s%s: unknown key '%s'%s%s%s (allowed: name base seed samples vary metrics compare envelope; vary entries: "
             "param or field, values linspace logspace uniform normal; metrics entries: column path; compare entries: a b)",
             path, lines, key, hint ? " (did you mean '" : "", hint ? hint : "", hint ? "'?)" : "");
    return -1;
  }
  char what[512];
  mmc_yaml_describe(lg->text, ce, what, sizeof what);
  snprintf(err, errsz, "%s%s: %s (fields: name base seed samples vary metrics compare)", path, lines, what);
  return -1;
}

/* base, name, seed, samples. */
static int load_head(const char* path, const ysw_top* y, sweep_spec* sw, char* err, size_t errsz) {
  char dir[SIM_PATH_MAX], base[SIM_PATH_MAX * 2];
  dir_of(path, dir, sizeof dir);
  if (y->base[0] == '/')
    snprintf(base, sizeof base, "%s", y->base);
  else
    snprintf(base, sizeof base, "%s%s", dir, y->base);
  mmc_err be;
  if (exp_scenario_load(base, &sw->base, &be) != 0) return sw_fail(path, err, errsz, "base: %s", be.msg);
  sw->kind = exp_kind_of(&sw->base);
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
      return -1;
    }
    sw->seed = (unsigned long long)v;
  }
  long samples = 1;
  if (y->samples && sw_count(y->samples, 1, SWEEP_CASES_MAX, &samples) != 0) {
    sw_fail(path, err, errsz, "samples: '%s' is not an integer in [1, %d]", y->samples, SWEEP_CASES_MAX);
    return -1;
  }
  sw->samples = (int)samples;
  return 0;
}

/* vary: the entries, and the number of cases. */
static int load_vary_all(const char* path, const ysw_top* y, sweep_spec* sw, char* err, size_t errsz) {
  sw->n_vary = (int)y->vary_count;
  int n_dist = 0;
  double cases = 1.0;
  for (int i = 0; i < sw->n_vary; i++) {
    if (load_vary(path, i, &y->vary[i], sw, &sw->vary[i], err, errsz) != 0) return -1;
    for (int j = 0; j < i; j++)
      if (!strcmp(sweep_vary_name(sw, j), sweep_vary_name(sw, i))) {
        sw_fail(path, err, errsz, "vary[%d]: %s is already varied by vary[%d]", i, sweep_vary_name(sw, i), j);
        return -1;
      }
    if (sw->vary[i].kind == SWEEP_VARY_GRID)
      cases *= sw->vary[i].n_values;
    else
      n_dist++;
  }
  if (y->samples && !n_dist) {
    sw_fail(path, err, errsz, "samples: given, but no vary entry is a distribution (uniform, normal)");
    return -1;
  }
  cases *= sw->samples;
  if (cases > SWEEP_CASES_MAX) {
    sw_fail(path, err, errsz, "%.0f cases: more than %d", cases, SWEEP_CASES_MAX);
    return -1;
  }
  sw->n_cases = (long)cases;
  return 0;
}

/* metrics: columns and paths. */
static int load_metrics(const char* path, const ysw_top* y, sweep_spec* sw, char* err, size_t errsz) {
  sw->n_metrics = (int)y->metrics_count;
  for (int i = 0; i < sw->n_metrics; i++) {
    sweep_metric* m = &sw->metrics[i];
    const char* col = y->metrics[i].column ? y->metrics[i].column : y->metrics[i].path;
    if (strlen(y->metrics[i].path) >= sizeof m->path || strlen(col) >= sizeof m->column || !*col ||
        strpbrk(col, ",\"\n")) {
      sw_fail(path, err, errsz, "metrics[%d]: column '%s' / path '%s' too long, empty or with , \" in it", i, col,
              y->metrics[i].path);
      return -1;
    }
    snprintf(m->path, sizeof m->path, "%s", y->metrics[i].path);
    snprintf(m->column, sizeof m->column, "%s", col);
    if (!strncmp(m->path, "analysis.", 9)) sw->needs_analysis = 1;
    for (int j = 0; j < i; j++)
      if (!strcmp(sw->metrics[j].column, m->column)) {
        sw_fail(path, err, errsz, "metrics[%d]: column '%s' twice", i, m->column);
        return -1;
      }
  }
  return 0;
}

/* envelope: the log columns and quantiles of the kept logs' band. */
static int load_envelope(const char* path, const ysw_top* y, sweep_spec* sw, char* err, size_t errsz) {
  if (!y->envelope) return 0;
  const ysw_envelope* v = y->envelope;
  if (!v->columns) return sw_fail(path, err, errsz, "envelope: columns: the log columns of the band (e.g. [pitch_deg])");
  sw->n_env_cols = (int)v->columns_count;
  for (int i = 0; i < sw->n_env_cols; i++) {
    if (!v->columns[i][0] || strlen(v->columns[i]) >= SWEEP_COLUMN_MAX || strpbrk(v->columns[i], ",\"\n") ||
        !strcmp(v->columns[i], "t_s"))
      return sw_fail(path, err, errsz, "envelope: columns[%d]: '%s' is not a log column name", i, v->columns[i]);
    snprintf(sw->env_cols[i], sizeof sw->env_cols[i], "%s", v->columns[i]);
  }
  sw->n_env_quant = (int)v->quantiles_count;
  for (int i = 0; i < sw->n_env_quant; i++) {
    double q;
    if (mmc_parse_double(v->quantiles[i], &q) != MMC_PARSE_OK || !(q >= 0 && q <= 1))
      return sw_fail(path, err, errsz, "envelope: quantiles[%d]: '%s' is not a probability (allowed [0, 1])", i,
                     v->quantiles[i]);
    if (i > 0 && !(q > sw->env_quant[i - 1]))
      return sw_fail(path, err, errsz, "envelope: quantiles: increasing, each once (%s after %s)", v->quantiles[i],
                     v->quantiles[i - 1]);
    sw->env_quant[i] = q;
  }
  return 0;
}

/* compare: pairs of metric columns. */
static int load_compare(const char* path, const ysw_top* y, sweep_spec* sw, char* err, size_t errsz) {
  sw->n_compare = (int)y->compare_count;
  for (int i = 0; i < sw->n_compare; i++) {
    const char* ab[2] = {y->compare[i].a, y->compare[i].b};
    int idx[2] = {-1, -1};
    for (int k = 0; k < 2; k++)
      for (int j = 0; j < sw->n_metrics; j++)
        if (!strcmp(sw->metrics[j].column, ab[k])) idx[k] = j;
    if (idx[0] < 0 || idx[1] < 0) {
      sw_fail(path, err, errsz, "compare[%d]: '%s' is not a metrics column", i, idx[0] < 0 ? ab[0] : ab[1]);
      return -1;
    }
    sw->compare[i].a = idx[0];
    sw->compare[i].b = idx[1];
  }
  return 0;
}

/* FNV-1a 64 of the bytes of a file, continued from h (a file that cannot be read: its name's bytes
 * and a marker, so that a missing file differs from an empty one). */
static uint64_t hash_file(uint64_t h, const char* path) {
  size_t n = 0;
  char* text = mmc_fs_read_text(path, &n);
  const unsigned char* p = (const unsigned char*)(text ? text : path);
  if (!text) n = strlen(path);
  for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3ull;
  h = (h ^ (text ? 0x1fu : 0x2fu)) * 0x100000001b3ull; /* end of one file */
  free(text);
  return h;
}

int sweep_load(const char* path, sweep_spec* sw, mmc_err* e) {
  memset(sw, 0, sizeof *sw);
  snprintf(sw->path, sizeof sw->path, "%s", path);
  mmc_yaml_log lg;
  memset(&lg, 0, sizeof lg);
  cyaml_config_t cfg = {.log_fn = mmc_yaml_log_fn,
                        .log_ctx = &lg,
                        .mem_fn = cyaml_mem,
                        .log_level = CYAML_LOG_ERROR,
                        .flags = CYAML_CFG_NO_ALIAS}; /* as the scenarios: no alias bombs */
  ysw_top* y = NULL;
  char err[1024];
  cyaml_err_t ce = cyaml_load_file(path, &cfg, &k_top_value, (cyaml_data_t**)&y, NULL);
  if (ce != CYAML_OK) {
    load_failed(path, ce, &lg, err, sizeof err);
    return mmc_err_set(e, ce == CYAML_ERR_OOM ? MMC_ERR_NOMEM : MMC_ERR_INPUT, "%s", err);
  }
  int rc = load_head(path, y, sw, err, sizeof err) || load_vary_all(path, y, sw, err, sizeof err) ||
                   load_metrics(path, y, sw, err, sizeof err) || load_compare(path, y, sw, err, sizeof err) ||
                   load_envelope(path, y, sw, err, sizeof err)
               ? -1
               : 0;
  cyaml_free(&cfg, &k_top_value, y, 0);
  if (rc == 0)
    sw->inputs_hash = hash_file(hash_file(hash_file(0xcbf29ce484222325ull, path), sw->base.path), sw->base.model_path);
  if (rc != 0) {
    sweep_free(sw);
    mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  }
  return rc;
}

void sweep_free(sweep_spec* sw) {
  for (int i = 0; i < SWEEP_VARY_MAX; i++) {
    for (int k = 0; sw->vary[i].texts && k < sw->vary[i].n_values; k++) free(sw->vary[i].texts[k]);
    free(sw->vary[i].texts);
    free(sw->vary[i].values);
    sw->vary[i].texts = NULL;
    sw->vary[i].values = NULL;
  }
}

unsigned long long sweep_case_hash(const sweep_spec* sw, long idx) {
  return mmc_rng_hash(mmc_rng_hash((uint64_t)sw->seed ^ 0x4C0651A3ull) ^ mmc_rng_hash((uint64_t)idx));
}

static int cmp_u64(const void* a, const void* b) {
  uint64_t x = *(const uint64_t*)a, y = *(const uint64_t*)b;
  return (x > y) - (x < y);
}

unsigned long long sweep_keep_threshold(const sweep_spec* sw, long keep_logs) {
  if (keep_logs <= 0 || keep_logs >= sw->n_cases) return 0;
  uint64_t* h = malloc(sizeof *h * (size_t)sw->n_cases);
  if (!h) return 0; /* out of memory: keep every log rather than a wrong sample */
  for (long k = 0; k < sw->n_cases; k++) h[k] = sweep_case_hash(sw, k);
  qsort(h, (size_t)sw->n_cases, sizeof *h, cmp_u64);
  uint64_t t = h[keep_logs - 1];
  free(h);
  return t ? t : 1;
}

int sweep_keep_log(const sweep_spec* sw, long keep_logs, long idx) {
  if (keep_logs == 0) return 0;
  unsigned long long t = sweep_keep_threshold(sw, keep_logs);
  return t == 0 || sweep_case_hash(sw, idx) <= t;
}

const char* sweep_vary_name(const sweep_spec* sw, int j) {
  return sw->vary[j].param >= 0 ? mmc_param_table()[sw->vary[j].param].name : sw->vary[j].field;
}

void sweep_case_text(const sweep_spec* sw, long idx, int j, const double* vals, char* buf, size_t n) {
  const sweep_vary* v = &sw->vary[j];
  if (v->texts) { /* the grid index of entry j in case idx, as sweep_case_values walks it */
    long g = idx / sw->samples;
    for (int k = sw->n_vary - 1; k > j; k--)
      if (sw->vary[k].kind == SWEEP_VARY_GRID) g /= sw->vary[k].n_values;
    snprintf(buf, n, "%s", v->texts[g % v->n_values]);
  } else {
    snprintf(buf, n, "%.17g", vals[j]);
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

