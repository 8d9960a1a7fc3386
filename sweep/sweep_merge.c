/* Joining shard CSVs into one (sweep.h). */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#include "mmc_fs.h"
#include "mmc_parse.h"
#include "sweep_internal.h"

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

enum { k_cells_max = 2 + SWEEP_VARY_MAX + SWEEP_METRICS_MAX + 2 };

/* The rows of the shards being merged. */
typedef struct merge_set {
  char* header;             /* the first file's header line */
  char* cols_text;          /* its cells (split in place) */
  char* cols[k_cells_max];
  int n_cols, st_col;       /* columns, index of "status" */
  merge_row* rows;
  long n_rows, cap;
} merge_set;

/* The header of a file: the first one's becomes the set's, the others must equal it. */
static int merge_header(merge_set* m, const char* file, const char* first_file, const char* line, mmc_err* e) {
  if (m->header)
    return strcmp(m->header, line) == 0
               ? 0
               : mmc_err_set(e, MMC_ERR_INPUT, "%s: its header differs from %s's (shards of different sweeps?)", file,
                             first_file);
  m->header = strdup(line);
  m->cols_text = strdup(line);
  m->n_cols = m->cols_text ? csv_split(m->cols_text, m->cols, k_cells_max) : -1;
  m->st_col = -1;
  for (int c = 0; c < m->n_cols; c++)
    if (!strcmp(m->cols[c], "status")) m->st_col = c;
  if (m->n_cols < 3 || strcmp(m->cols[0], "case") || m->st_col < 0 || strcmp(m->cols[m->n_cols - 1], "message"))
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: not a sweep CSV (header '%.200s')", file, line);
  return 0;
}

int sweep_row_parse(const char* line, int n_cols, int st_col, long* idx, case_status* status, double* metric) {
  char* work = strdup(line);
  char* cells[k_cells_max];
  int nc = work ? csv_split(work, cells, k_cells_max) : -1;
  char* end = NULL;
  *idx = nc > 0 && cells[0][0] ? strtol(cells[0], &end, 10) : -1;
  if (nc != n_cols || !end || *end || *idx < 0) {
    free(work);
    return -1;
  }
  *status = CASE_FAILED;
  for (int k = 0; k < 3; k++)
    if (!strcmp(cells[st_col], sweep_status_name[k])) *status = (case_status)k;
  for (int k = 0; k < n_cols - st_col - 2; k++) {
    double v;
    metric[k] = mmc_parse_double(cells[st_col + 1 + k], &v) == MMC_PARSE_OK ? v : NAN;
  }
  free(work);
  return 0;
}

/* One data row of a file. */
static int merge_line(merge_set* m, const char* file, const char* line, mmc_err* e) {
  if (m->n_rows == m->cap) {
    m->cap = m->cap ? 2 * m->cap : 256;
    merge_row* t = realloc(m->rows, sizeof *m->rows * (size_t)m->cap);
    if (!t) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
    m->rows = t;
  }
  merge_row* r = &m->rows[m->n_rows];
  int nm = m->n_cols - m->st_col - 2;
  r->line = strdup(line);
  r->metric = malloc(sizeof(double) * (size_t)(nm > 0 ? nm : 1));
  if (!r->line || !r->metric || sweep_row_parse(line, m->n_cols, m->st_col, &r->idx, &r->status, r->metric) != 0) {
    free(r->line);
    free(r->metric);
    return mmc_err_set(e, r->line && r->metric ? MMC_ERR_INPUT : MMC_ERR_NOMEM, "%s: malformed row %ld ('%.120s')",
                       file, m->n_rows + 1, line);
  }
  m->n_rows++;
  return 0;
}

/* Every file's rows ('#' lines, the status of a stopped shard, skipped). */
static int merge_read(merge_set* m, const char* const* files, int n_files, mmc_err* e) {
  char* line = NULL;
  size_t lcap = 0;
  int rc = 0;
  for (int fi = 0; fi < n_files && rc == 0; fi++) {
    FILE* f = fopen(files[fi], "r");
    if (!f) {
      rc = mmc_err_set(e, MMC_ERR_INPUT, "cannot open '%s': %s", files[fi], strerror(errno));
      break;
    }
    ssize_t len;
    int first = 1;
    while (rc == 0 && (len = getline(&line, &lcap, f)) >= 0) {
      while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
      if (first) {
        first = 0;
        rc = merge_header(m, files[fi], files[0], line, e);
      } else if (len > 0 && line[0] != '#') {
        rc = merge_line(m, files[fi], line, e);
      }
    }
    fclose(f);
    if (rc == 0 && first) rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: empty", files[fi]);
  }
  free(line);
  if (rc == 0 && !m->header) rc = mmc_err_set(e, MMC_ERR_INPUT, "no shard files given");
  return rc;
}

/* The shard a file's name says it is (cases.shard-I-of-N.csv): 0 with *i, *n, else -1. */
static int shard_of_name(const char* file, long* i, long* n) {
  const char* b = strrchr(file, '/');
  b = b ? b + 1 : file;
  int used = 0;
  if (sscanf(b, "cases.shard-%ld-of-%ld.csv%n", i, n, &used) != 2 || b[used] != '\0' || *n < 1 || *i < 0 || *i >= *n)
    return -1;
  return 0;
}

/* Up to k_list_max of the cases idx = i (mod step) missing among the sorted rows, as "a, b, c, ..."
 * appended to buf; their count. */
enum { k_list_max = 12 };
static long missing_list(const merge_set* m, long n_cases, long i, long step, char* buf, size_t n) {
  long count = 0, r = 0;
  for (long idx = i; idx < n_cases; idx += step) {
    while (r < m->n_rows && m->rows[r].idx < idx) r++;
    if (r < m->n_rows && m->rows[r].idx == idx) continue;
    size_t len = strlen(buf);
    if (count < k_list_max) snprintf(buf + len, n - len, "%s%ld", count ? ", " : "", idx);
    else if (count == k_list_max) snprintf(buf + len, n - len, ", ...");
    count++;
  }
  return count;
}

/* Which cases are missing, into buf: by shard when every file is a shard of the same N (the
 * command that reruns a shard alone), else the cases themselves. */
static void missing_text(const merge_set* m, const sweep_spec* sw, const char* const* files, int n_files, char* buf,
                         size_t n) {
  long si, sn = 0, n_shards = -1;
  for (int f = 0; f < n_files; f++) {
    if (shard_of_name(files[f], &si, &sn) != 0 || (n_shards >= 0 && sn != n_shards)) {
      n_shards = 0;
      break;
    }
    n_shards = sn;
  }
  buf[0] = '\0';
  if (n_shards <= 0) {
    snprintf(buf, n, "; missing: cases ");
    missing_list(m, sw->n_cases, 0, 1, buf, n);
    return;
  }
  for (long i = 0; i < n_shards; i++) {
    char list[256] = "";
    long k = missing_list(m, sw->n_cases, i, n_shards, list, sizeof list);
    if (!k) continue;
    int given = 0;
    for (int f = 0; f < n_files; f++) given |= shard_of_name(files[f], &si, &sn) == 0 && si == i;
    size_t len = strlen(buf);
    snprintf(buf + len, n - len, "; shard %ld of %ld (%s): %ld case%s missing (%s): rerun it alone with --shard %ld/%ld "
             "--resume",
             i, n_shards, given ? "incomplete" : "not given", k, k == 1 ? "" : "s", list, i, n_shards);
  }
}

/* In case order, each case once, and (given the sweep) every case and its columns. */
static int merge_check(merge_set* m, const sweep_spec* sw, const char* const* files, int n_files, mmc_err* e) {
  qsort(m->rows, (size_t)m->n_rows, sizeof *m->rows, cmp_row);
  for (long k = 1; k < m->n_rows; k++)
    if (m->rows[k].idx == m->rows[k - 1].idx)
      return mmc_err_set(e, MMC_ERR_INPUT, "case %ld appears twice (the same shard given twice?)", m->rows[k].idx);
  if (!sw) return 0;
  if (m->n_rows != sw->n_cases || (m->n_rows && m->rows[m->n_rows - 1].idx != sw->n_cases - 1)) {
    long miss = 0;
    for (long k = 0; k < m->n_rows && m->rows[k].idx == miss; k++) miss++;
    char which[MMC_ERR_MSG_MAX];
    missing_text(m, sw, files, n_files, which, sizeof which);
    return mmc_err_set(e, MMC_ERR_INPUT, "%ld of %ld cases present (first missing: case %ld)%s", m->n_rows,
                       sw->n_cases, miss, which);
  }
  char* expect = sweep_header_text(sw);
  int same = expect && !strcmp(expect, m->header);
  free(expect);
  return same ? 0 : mmc_err_set(e, MMC_ERR_INPUT, "the shards' columns are not those of %s", sw->path);
}

/* DIR/cases.csv and DIR/summary.json. */
static int merge_write(merge_set* m, const sweep_spec* sw, int n_files, const char* out_dir, FILE* out, mmc_err* e) {
  if (mmc_fs_mkdir_p(out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_IO, "cannot create the output directory '%s': %s", out_dir, strerror(errno));
  char csv[MMC_FS_PATH_MAX], sjson[MMC_FS_PATH_MAX], err[1200];
  if (mmc_fs_path(csv, sizeof csv, "%s/cases.csv", out_dir) != 0 ||
      mmc_fs_path(sjson, sizeof sjson, "%s/summary.json", out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
  mmc_fs_file csv_file; /* through a temporary: whole or absent */
  FILE* f = mmc_fs_open(&csv_file, csv, err, sizeof err);
  if (!f) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  int io = fprintf(f, "%s\n", m->header) < 0 ? -1 : 0;
  for (long k = 0; k < m->n_rows; k++)
    if (fprintf(f, "%s\n", m->rows[k].line) < 0) io = -1;
  if (io) {
    mmc_fs_abort(&csv_file);
    mmc_fs_write_error(&csv_file, err, sizeof err); /* the reason (disk full) and the bytes written */
    return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  }
  if (mmc_fs_commit(&csv_file, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  int nm = m->n_cols - m->st_col - 2;
  const double** met = malloc(sizeof(double*) * (size_t)(m->n_rows + 1));
  long* cidx = malloc(sizeof(long) * (size_t)(m->n_rows + 1));
  int rc = -1;
  if (met && cidx) {
    sweep_table t = {.n_rows = m->n_rows, .n_metrics = nm, .columns = (const char* const*)(m->cols + m->st_col + 1),
                     .metric = met, .case_idx = cidx};
    static const double k_none[SWEEP_METRICS_MAX] = {0};
    for (long k = 0; k < m->n_rows; k++) {
      t.n_status[m->rows[k].status]++;
      met[k] = m->rows[k].metric ? m->rows[k].metric : k_none;
      cidx[k] = m->rows[k].idx;
    }
    cJSON* js = sweep_summary_build(sw, &t, NULL, 0, csv, out);
    if (js) cJSON_AddNumberToObject(js, "merged_files", n_files);
    rc = js ? sweep_write_json(sjson, js, e) : mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
    cJSON_Delete(js);
  } else {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  free(met), free(cidx);
  return rc;
}

int sweep_merge(const sweep_spec* sw, const char* const* files, int n_files, const char* out_dir, FILE* out,
                mmc_err* e) {
  merge_set m;
  memset(&m, 0, sizeof m);
  int rc = merge_read(&m, files, n_files, e);
  if (rc == 0) rc = merge_check(&m, sw, files, n_files, e);
  if (rc == 0) rc = merge_write(&m, sw, n_files, out_dir, out, e);
  char logs[MMC_FS_PATH_MAX]; /* the shards' kept logs: their band */
  if (rc == 0 && sw && sw->n_env_cols && mmc_fs_path(logs, sizeof logs, "%s/logs", out_dir) == 0 &&
      mmc_fs_is_real_dir(logs)) {
    long n_logs = 0;
    rc = sweep_envelope(sw, out_dir, &n_logs, e);
    if (rc == 0 && out) fprintf(out, "  envelope of %ld logs: %s/envelope.csv\n", n_logs, out_dir);
  }
  for (long k = 0; k < m.n_rows; k++) {
    free(m.rows[k].line);
    free(m.rows[k].metric);
  }
  free(m.rows);
  free(m.header);
  free(m.cols_text);
  return rc;
}
