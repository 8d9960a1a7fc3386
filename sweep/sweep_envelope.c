/* The envelope of a sweep's kept logs: per time, n, min, max, mean and quantiles of chosen columns
 * (sweep.h: sweep_envelope).  Quantiles: GSL's gsl_stats_quantile_from_sorted_data (linear between
 * the order statistics, as R's type 7). */
#include <dirent.h>
#include <errno.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "sweep_internal.h"

/* One log: its rows of (t_s, the chosen columns). */
typedef struct env_log {
  double* v;  /* n_rows x (1 + n_cols) */
  long n_rows;
} env_log;

static int cmp_str(const void* a, const void* b) { return strcmp(*(char* const*)a, *(char* const*)b); }

/* The names "case-*" below DIR/logs, sorted (the same sums whatever the directory's order). */
static char** list_cases(const char* logs, long* n) {
  *n = 0;
  DIR* d = opendir(logs);
  if (!d) return NULL;
  char** names = NULL;
  long cap = 0;
  struct dirent* de;
  while ((de = readdir(d)) != NULL) {
    if (strncmp(de->d_name, "case-", 5)) continue;
    if (*n == cap) {
      cap = cap ? 2 * cap : 64;
      char** t = realloc(names, sizeof *names * (size_t)cap);
      if (!t) break;
      names = t;
    }
    if (!(names[*n] = strdup(de->d_name))) break;
    (*n)++;
  }
  closedir(d);
  if (names) qsort(names, (size_t)*n, sizeof *names, cmp_str);
  return names;
}

/* Read one log: the columns' indices from its header, then its rows.  0, or -1 with e. */
static int read_log(const sweep_spec* sw, const char* path, env_log* L, mmc_err* e) {
  char* text = mmc_fs_read_text(path, NULL);
  if (!text) return mmc_err_set(e, MMC_ERR_INPUT, "cannot read '%s': %s", path, mmc_err_reason(errno));
  int nc = sw->n_env_cols, idx[1 + SWEEP_ENV_COLS_MAX];
  for (int k = 0; k <= nc; k++) idx[k] = -1;
  char* p = text;
  char* nl = strchr(p, '\n');
  if (nl) *nl = '\0';
  int col = 0;
  for (char* c = strtok(p, ","); c; c = strtok(NULL, ","), col++) {
    if (!strcmp(c, "t_s")) idx[0] = col;
    for (int k = 0; k < nc; k++)
      if (!strcmp(c, sw->env_cols[k])) idx[1 + k] = col;
  }
  for (int k = 0; k <= nc; k++)
    if (idx[k] < 0) {
      free(text);
      return mmc_err_set(e, MMC_ERR_INPUT, "%s: no column '%s' (envelope: columns of %s)", path,
                         k ? sw->env_cols[k - 1] : "t_s", sw->path);
    }
  long cap = 0;
  L->n_rows = 0;
  for (p = nl ? nl + 1 : p + strlen(p); *p; ) {
    char* end = strchr(p, '\n');
    if (!end) break; /* an unfinished last line */
    *end = '\0';
    if (*p && *p != '#') {
      if (L->n_rows == cap) {
        cap = cap ? 2 * cap : 1024;
        double* t = realloc(L->v, sizeof *t * (size_t)cap * (size_t)(1 + nc));
        if (!t) {
          free(text);
          return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory reading '%s'", path);
        }
        L->v = t;
      }
      double* row = L->v + L->n_rows * (1 + nc);
      for (int k = 0; k <= nc; k++) row[k] = NAN;
      col = 0;
      for (char* c = p; c; col++) {
        char* comma = strchr(c, ',');
        for (int k = 0; k <= nc; k++)
          if (idx[k] == col) row[k] = strtod(c, NULL);
        c = comma ? comma + 1 : NULL;
      }
      L->n_rows++;
    }
    p = end + 1;
  }
  free(text);
  return 0;
}

/* The header of envelope.csv. */
static void env_header(const sweep_spec* sw, FILE* f) {
  fprintf(f, "t_s,n");
  for (int k = 0; k < sw->n_env_cols; k++) {
    fprintf(f, ",%s_min,%s_max,%s_mean", sw->env_cols[k], sw->env_cols[k], sw->env_cols[k]);
    for (int q = 0; q < sw->n_env_quant; q++) fprintf(f, ",%s_q%g", sw->env_cols[k], 100.0 * sw->env_quant[q]);
  }
  fprintf(f, "\n");
}

/* Row r of the band (the logs reaching it agree on its time): one CSV line.  0, or -1 with e. */
static int env_row(const sweep_spec* sw, const env_log* logs, long n_logs, long r, double* buf, FILE* f,
                   mmc_err* e) {
  int nc = sw->n_env_cols;
  double t = NAN;
  long n = 0;
  for (long i = 0; i < n_logs; i++) {
    if (logs[i].n_rows <= r) continue;
    double ti = logs[i].v[r * (1 + nc)];
    if (n == 0) t = ti;
    else if (!(fabs(ti - t) <= 1e-9))
      return mmc_err_set(e, MMC_ERR_INPUT, "the kept logs' times differ at row %ld (%.9g s and %.9g s): no common "
                         "time grid for an envelope", r + 1, t, ti);
    n++;
  }
  fprintf(f, "%.9g,%ld", t, n);
  for (int k = 0; k < nc; k++) {
    size_t m = 0;
    for (long i = 0; i < n_logs; i++) {
      if (logs[i].n_rows <= r) continue;
      double v = logs[i].v[r * (1 + nc) + 1 + k];
      if (isfinite(v)) buf[m++] = v;
    }
    if (m == 0) {
      fprintf(f, ",,,");
      for (int q = 0; q < sw->n_env_quant; q++) fprintf(f, ",");
      continue;
    }
    gsl_sort(buf, 1, m);
    fprintf(f, ",%.9g,%.9g,%.9g", buf[0], buf[m - 1], gsl_stats_mean(buf, 1, m));
    for (int q = 0; q < sw->n_env_quant; q++)
      fprintf(f, ",%.9g", gsl_stats_quantile_from_sorted_data(buf, 1, m, sw->env_quant[q]));
  }
  fprintf(f, "\n");
  return 0;
}

int sweep_envelope(const sweep_spec* sw, const char* out_dir, long* n_logs, mmc_err* e) {
  *n_logs = 0;
  if (sw->n_env_cols == 0) return 0;
  char logs_dir[MMC_FS_PATH_MAX], path[MMC_FS_PATH_MAX], err[1200];
  if (mmc_fs_path(logs_dir, sizeof logs_dir, "%s/logs", out_dir) != 0 ||
      mmc_fs_path(path, sizeof path, "%s/envelope.csv", out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
  long n = 0;
  char** names = list_cases(logs_dir, &n);
  env_log* logs = calloc((size_t)(n ? n : 1), sizeof *logs);
  int rc = 0;
  if (n == 0) rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: no kept log for the envelope (run with --keep-logs)", logs_dir);
  else if (!logs) rc = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  long max_rows = 0, n_read = 0;
  for (long i = 0; rc == 0 && i < n; i++) {
    char lp[MMC_FS_PATH_MAX];
    if (mmc_fs_path(lp, sizeof lp, "%s/%s/log.csv", logs_dir, names[i]) != 0)
      rc = mmc_err_set(e, MMC_ERR_INPUT, "%s/%s: path too long", logs_dir, names[i]);
    else if (!mmc_fs_exists(lp))
      continue; /* a failed case (refused at open): no log */
    else
      rc = read_log(sw, lp, &logs[i], e);
    n_read++;
    if (rc == 0 && logs[i].n_rows > max_rows) max_rows = logs[i].n_rows;
  }
  if (rc == 0 && n_read == 0)
    rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: no kept log for the envelope (every case kept failed)", logs_dir);
  double* buf = rc == 0 ? malloc(sizeof *buf * (size_t)n) : NULL;
  if (rc == 0 && !buf) rc = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  mmc_fs_file file;
  FILE* f = rc == 0 ? mmc_fs_open(&file, path, err, sizeof err) : NULL;
  if (rc == 0 && !f) rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
  if (f) {
    env_header(sw, f);
    for (long r = 0; rc == 0 && r < max_rows; r++) rc = env_row(sw, logs, n, r, buf, f, e);
    if (rc != 0) {
      mmc_fs_abort(&file);
    } else if (mmc_fs_commit(&file, err, sizeof err) != 0) {
      rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
    }
  }
  if (rc == 0) *n_logs = n_read;
  free(buf);
  for (long i = 0; i < n; i++) {
    free(logs ? logs[i].v : NULL);
    free(names[i]);
  }
  free(logs);
  free(names);
  return rc;
}
