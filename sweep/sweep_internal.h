/* sweep_internal: what the files of sweep/ share (not part of sweep.h). */
#ifndef SWEEP_INTERNAL_H
#define SWEEP_INTERNAL_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "exp.h"
#include "sweep.h"

typedef enum case_status { CASE_OK = 0, CASE_DIVERGED, CASE_FAILED } case_status;
extern const char* const sweep_status_name[3]; /* "ok", "diverged", "failed" */

typedef struct case_result {
  case_status status;
  char* row;       /* the CSV line without newline (owned) */
  double* metric;  /* n_metrics values, NaN when no number (owned) */
  int done;
} case_result;

/* Per-thread context: its own model copy and data; nothing shared is written. */
typedef struct sweep_worker {
  const sweep_spec* sw;
  const sim_model* model;   /* loaded once, read only */
  mjModel* m;               /* this thread's working copy, re-copied per case */
  mjData* d;                /* this thread's data */
  sim_scenario* sc;         /* this thread's case scenario when fields vary (else NULL: the base) */
  double setup_s, sim_s, post_s, case_s, steps;
} sweep_worker;

/* Run case idx into r (row text, metrics, status), its log into log_dir when not NULL (created):
 * sweep_case.c. */
void sweep_run_case(sweep_worker* w, long idx, const char* log_dir, case_result* r);
/* The hash of case idx that a sample of kept logs ranks (sweep_file.c). */
unsigned long long sweep_case_hash(const sweep_spec* sw, long idx);

/* The CSV header line of sw's rows (sweep_summary.c); the same as a string without the newline
 * (malloc'd; NULL: out of memory). */
void sweep_header_line(const sweep_spec* sw, FILE* f);
char* sweep_header_text(const sweep_spec* sw);

/* One data row of a sweep CSV whose header has n_cols cells, "status" the st_col-th (sweep_merge.c):
 * its case, status and the n_cols - st_col - 2 metrics after the status (NaN: no number).  0, or -1
 * when it is not such a row. */
int sweep_row_parse(const char* line, int n_cols, int st_col, long* idx, case_status* status, double* metric);

/* The summary over rows: counts, per-metric statistics, comparisons (sweep_summary.c). */
typedef struct sweep_table {
  long n_rows;
  long n_status[3];
  int n_metrics;
  const char* const* columns;  /* n_metrics names */
  const double* const* metric; /* per row: n_metrics values (NaN none) */
  const long* case_idx;
} sweep_table;

/* The summary JSON, and printed on out (NULL: not printed). */
cJSON* sweep_summary_build(const sweep_spec* sw, const sweep_table* t, const sweep_stats* st, int jobs,
                           const char* csv, FILE* out);
/* path written through a temporary: o's text and a newline.  0, or -1 with e (MMC_ERR_IO). */
int sweep_write_json(const char* path, const cJSON* o, mmc_err* e);

#endif
