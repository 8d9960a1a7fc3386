/* One case of a sweep: the kind's run on the worker's model and data, its case document, the row. */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "mmc_parse.h"
#include "mmc_time.h"
#include "sim_setup.h"
#include "sweep_internal.h"

const char* const sweep_status_name[3] = {"ok", "diverged", "failed"};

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

/* Run case idx into r (row text, metrics, status): the kind's run on the worker's model and data,
 * the case's values as typed overrides after the base scenario's params:, then its case document. */
void sweep_run_case(sweep_worker* w, long idx, const char* log_dir, case_result* r) {
  const sweep_spec* sw = w->sw;
  const exp_kind* kind = sw->kind;
  double vals[SWEEP_VARY_MAX];
  sweep_case_values(sw, idx, vals);
  r->metric = malloc(sizeof(double) * (size_t)(sw->n_metrics ? sw->n_metrics : 1));
  for (int i = 0; r->metric && i < sw->n_metrics; i++) r->metric[i] = NAN;
  char msg[1024] = "";
  cJSON* doc = NULL;

  double t0 = mmc_now_s();
  mmc_err e;
  mmc_err_clear(&e);
  sim_overrides ov;
  sim_overrides_clear(&ov);
  void* res = NULL;
  int ok = 1;
  sim_field_set sets[SWEEP_VARY_MAX];
  char texts[SWEEP_VARY_MAX][SWEEP_PATHLEN_MAX];
  int n_sets = 0;
  for (int j = 0; ok && j < sw->n_vary; j++) {
    if (sw->vary[j].param >= 0) {
      ok = sim_overrides_add(&ov, sw->vary[j].param, vals[j], &e) == 0;
      continue;
    }
    sweep_case_text(sw, idx, j, vals, texts[n_sets], sizeof texts[n_sets]);
    sets[n_sets] = (sim_field_set){.path = sw->vary[j].field, .value = texts[n_sets]};
    n_sets++;
  }
  const sim_scenario* sc = &sw->base; /* the case's scenario: the base with its fields set */
  if (ok && n_sets) {
    ok = w->sc && exp_scenario_load_set(sw->base.path, sets, n_sets, w->sc, &e) == 0;
    if (!w->sc) mmc_err_set(&e, MMC_ERR_NOMEM, "out of memory for the case's scenario");
    sc = w->sc;
  }
  if (ok && log_dir && mmc_fs_mkdir_p(log_dir) != 0)
    ok = mmc_err_set(&e, MMC_ERR_IO, "cannot create '%s' for the case's log: %s", log_dir, mmc_err_reason(errno)) == 0;
  if (ok) {
    exp_ctx c = {.sc = sc, .model = w->model, .ov = &ov, .m_work = w->m, .d_work = w->d, .out_dir = log_dir};
    res = exp_result_run(kind, &c, &e);
  }
  double t_post = mmc_now_s(), loop_s = t_post - t0, steps = 0.0;
  if (res && kind->cost) kind->cost(res, &loop_s, &steps);
  w->sim_s += loop_s;
  w->setup_s += (t_post - t0) - loop_s;
  w->steps += steps;
  if (res) {
    doc = kind->sweep_doc ? kind->sweep_doc(res, sw->needs_analysis) : kind->json(res);
    int sig = 0;
    const char* why = NULL;
    mmc_status end = kind->ended ? kind->ended(res, &sig, &why) : MMC_OK;
    const cJSON* dv = doc ? cJSON_GetObjectItemCaseSensitive(doc, "diverged") : NULL;
    r->status = !doc ? CASE_FAILED : cJSON_IsTrue(dv) ? CASE_DIVERGED : CASE_OK;
    if (!doc) snprintf(msg, sizeof msg, "out of memory");
    else if (r->status == CASE_DIVERGED && end != MMC_OK && why) snprintf(msg, sizeof msg, "%s", why);
    exp_result_free(kind, res);
  } else {
    r->status = CASE_FAILED;
    snprintf(msg, sizeof msg, "%s", e.msg);
  }
  sbuf b = {0};
  sb_add(&b, "%ld", idx);
  char cell[64];
  for (int j = 0; j < sw->n_vary; j++) {
    if (sw->vary[j].texts) { /* a field's value as written */
      char t[SWEEP_PATHLEN_MAX];
      sweep_case_text(sw, idx, j, vals, t, sizeof t);
      sb_cell(&b, t);
      continue;
    }
    fmt_num(cell, sizeof cell, vals[j]);
    sb_add(&b, ",%s", cell);
  }
  sb_add(&b, ",%s", sweep_status_name[r->status]);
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

