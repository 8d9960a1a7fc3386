/* A kind's run in independent parts (exp.h, exp_parts): one after the other, in threads, or one part
 * as a run of its own, and a part as JSON for the process that merges them. */
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp.h"
#include "mmc_fs.h"
#include "mmc_time.h"

/* The threads' shared queue: the parts in the order they start, the next to take, a failure seen. */
typedef struct parts_pool {
  const exp_parts* ps;
  const exp_ctx* c; /* each thread's copy has no working model (its simulations copy the loaded one) */
  exp_part* out;
  int* order;
  int n, next, failed;
  int* rc;       /* per part: 0 done, -1 failed, 1 not run */
  mmc_err* errs; /* per part */
  pthread_mutex_t lock;
} parts_pool;

/* Part k into out with its wall time: 0, or -1 with e. */
static int part_one(const exp_parts* ps, const exp_ctx* c, int k, exp_part* out, mmc_err* e) {
  double t0 = mmc_now_s();
  memset(out, 0, sizeof *out);
  int rc = ps->run(c, k, out, e) == 0 ? 0 : -1;
  out->wall_s = mmc_now_s() - t0;
  return rc;
}

static void* parts_worker(void* arg) {
  parts_pool* P = arg;
  exp_ctx c = *P->c;
  c.m_work = NULL;
  c.d_work = NULL;
  for (;;) {
    pthread_mutex_lock(&P->lock);
    int k = P->failed || P->next >= P->n ? -1 : P->order[P->next++];
    pthread_mutex_unlock(&P->lock);
    if (k < 0) return NULL;
    P->rc[k] = part_one(P->ps, &c, k, &P->out[k], &P->errs[k]);
    if (P->rc[k] != 0) {
      pthread_mutex_lock(&P->lock);
      P->failed = 1;
      pthread_mutex_unlock(&P->lock);
    }
  }
}

/* The parts in the order they start: the costliest first (ties: their own order). */
static int start_order(parts_pool* P) {
  double* cost = malloc((size_t)P->n * sizeof *cost);
  if (!cost) return -1;
  for (int k = 0; k < P->n; k++) cost[k] = P->ps->cost_s ? P->ps->cost_s(P->c, k) : 0.0;
  /* insertion sort (qsort has no context: parts may run in a sweep's threads too) */
  for (int k = 0; k < P->n; k++) {
    int x = P->order[k], j = k;
    for (; j > 0 && (cost[P->order[j - 1]] < cost[x] ||
                     (cost[P->order[j - 1]] == cost[x] && P->order[j - 1] > x)); j--)
      P->order[j] = P->order[j - 1];
    P->order[j] = x;
  }
  free(cost);
  return 0;
}

int exp_parts_run(const exp_parts* ps, const exp_ctx* c, void* result, mmc_err* e) {
  int n = ps->count(c, e);
  if (n < 0) return -1;
  if (n < 1 || n > EXP_PARTS_MAX)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: %d parts (allowed: 1 .. %d)", c->sc->path, n, EXP_PARTS_MAX);
  parts_pool P = {.ps = ps, .c = c, .n = n};
  P.out = calloc((size_t)n, sizeof *P.out);
  P.order = calloc((size_t)n, sizeof *P.order);
  P.rc = calloc((size_t)n, sizeof *P.rc);
  P.errs = calloc((size_t)n, sizeof *P.errs);
  int jobs = c->jobs > n ? n : c->jobs;
  pthread_t* th = jobs > 1 ? calloc((size_t)jobs, sizeof *th) : NULL;
  int rc = 0;
  if (!P.out || !P.order || !P.rc || !P.errs || (jobs > 1 && !th))
    rc = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %d parts", n);
  for (int k = 0; rc == 0 && k < n; k++) P.order[k] = k, P.rc[k] = 1;
  if (rc == 0 && jobs > 1 && start_order(&P) != 0) rc = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  if (rc == 0 && jobs > 1) {
    pthread_mutex_init(&P.lock, NULL);
    int started = 0;
    for (; started < jobs; started++)
      if (pthread_create(&th[started], NULL, parts_worker, &P) != 0) break;
    if (started == 0) parts_worker(&P); /* no thread could start: this one does it all */
    for (int j = 0; j < started; j++) pthread_join(th[j], NULL);
    pthread_mutex_destroy(&P.lock);
  } else {
    for (int k = 0; rc == 0 && k < n && !P.failed; k++) {
      P.rc[k] = part_one(ps, c, k, &P.out[k], &P.errs[k]);
      P.failed = P.rc[k] != 0;
    }
  }
  for (int k = 0; rc == 0 && k < n; k++)
    if (P.rc[k] < 0) {
      *e = P.errs[k];
      rc = -1;
    }
  if (rc == 0) rc = ps->merge(c, P.out, n, result, e);
  free(th);
  free(P.out);
  free(P.order);
  free(P.rc);
  free(P.errs);
  return rc;
}

int exp_part_run(const exp_parts* ps, const exp_ctx* c, int k, int* n_parts, exp_part* out, mmc_err* e) {
  memset(out, 0, sizeof *out);
  int n = ps->count(c, e);
  if (n < 0) return -1;
  *n_parts = n;
  if (k < 0 || k >= n)
    return mmc_err_set(e, MMC_ERR_INPUT, "--part %d: %s has %d parts (allowed: 0 .. %d)", k, c->sc->path, n, n - 1);
  return part_one(ps, c, k, out, e);
}

cJSON* exp_part_json(const char* kind, int k, int n_parts, const exp_part* pt) {
  cJSON* o = exp_json_doc(kind);
  if (!o) return NULL;
  cJSON_AddNumberToObject(o, "part", k);
  cJSON_AddNumberToObject(o, "parts", n_parts);
  cJSON* v = cJSON_AddArrayToObject(o, "values"); /* as text of 17 digits: read back exactly */
  for (int i = 0; v && i < EXP_PART_VALUES; i++) {
    char t[40];
    snprintf(t, sizeof t, "%.17g", pt->v[i]);
    cJSON_AddItemToArray(v, cJSON_CreateString(t));
  }
  mmc_json_add(o, "wall_s", pt->wall_s);
  return o;
}

int exp_part_from_json(const cJSON* o, const char* kind, int k, int n_parts, exp_part* pt, const char* file,
                       mmc_err* e) {
  memset(pt, 0, sizeof *pt);
  const cJSON* jk = cJSON_GetObjectItemCaseSensitive(o, "kind");
  const cJSON* jp = cJSON_GetObjectItemCaseSensitive(o, "part");
  const cJSON* jn = cJSON_GetObjectItemCaseSensitive(o, "parts");
  const cJSON* jv = cJSON_GetObjectItemCaseSensitive(o, "values");
  if (!cJSON_IsString(jk) || strcmp(jk->valuestring, kind))
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: not a part of kind %s (\"kind\": %s)", file, kind,
                       cJSON_IsString(jk) ? jk->valuestring : "missing");
  if (!cJSON_IsNumber(jp) || jp->valueint != k || !cJSON_IsNumber(jn) || jn->valueint != n_parts)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: expected part %d of %d (\"part\", \"parts\": %d of %d)", file, k,
                       n_parts, cJSON_IsNumber(jp) ? jp->valueint : -1, cJSON_IsNumber(jn) ? jn->valueint : -1);
  if (!cJSON_IsArray(jv) || cJSON_GetArraySize(jv) != EXP_PART_VALUES)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: \"values\": expected %d numbers as text", file, EXP_PART_VALUES);
  for (int i = 0; i < EXP_PART_VALUES; i++) {
    const cJSON* x = cJSON_GetArrayItem(jv, i);
    char* end = NULL;
    pt->v[i] = cJSON_IsString(x) ? strtod(x->valuestring, &end) : 0.0;
    if (!end || end == x->valuestring || *end)
      return mmc_err_set(e, MMC_ERR_INPUT, "%s: \"values\"[%d]: not a number", file, i);
  }
  const cJSON* w = cJSON_GetObjectItemCaseSensitive(o, "wall_s");
  pt->wall_s = cJSON_IsNumber(w) ? w->valuedouble : 0.0;
  return 0;
}

void* exp_parts_merge_dir(const exp_kind* k, const exp_ctx* c, const char* dir, mmc_err* e) {
  if (!k->parts) {
    mmc_err_set(e, MMC_ERR_INPUT, "%s: kind %s is one run, not parts", c->sc->path, k->decl.name);
    return NULL;
  }
  int n = k->parts->count(c, e);
  if (n < 0) return NULL;
  exp_part* parts = calloc((size_t)(n > 0 ? n : 1), sizeof *parts);
  void* r = calloc(1, k->result_size);
  int rc = parts && r ? 0 : mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %d parts", n);
  for (int i = 0; rc == 0 && i < n; i++) {
    char path[MMC_FS_PATH_MAX], name[32];
    snprintf(name, sizeof name, EXP_PART_FILE, i);
    if (mmc_fs_path(path, sizeof path, "%s/%s", dir, name) != 0) {
      rc = mmc_err_set(e, MMC_ERR_INPUT, "--parts-from '%.64s...': path too long", dir);
      break;
    }
    char* text = mmc_fs_read_text(path, NULL);
    cJSON* o = text ? cJSON_Parse(text) : NULL;
    if (!text)
      rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: part %d of %d cannot be read: %s", path, i, n, mmc_err_reason(errno));
    else if (!o)
      rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: part %d of %d is not JSON", path, i, n);
    else
      rc = exp_part_from_json(o, k->decl.name, i, n, &parts[i], path, e);
    cJSON_Delete(o);
    free(text);
  }
  if (rc == 0) rc = k->parts->merge(c, parts, n, r, e);
  free(parts);
  if (rc != 0) {
    exp_result_free(k, r);
    return NULL;
  }
  return r;
}
