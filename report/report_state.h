/* What report.c (the page, the figures) and report_jobs.c (the experiments' children) share inside
 * one report_make: its state and the helpers both use.  Internal to report/; report.h is the
 * interface. */
#ifndef MMC_REPORT_STATE_H
#define MMC_REPORT_STATE_H

#include <cjson/cJSON.h>
#include <limits.h>
#include <stddef.h>

#include "exp.h"
#include "mmc_params.h"
#include "report.h"
#include "report_figs.h"
#include "report_html.h"

enum { k_runs_max = 32 };

/* What one report_make works with (allocated: the document and the paths are large). */
typedef struct report_state {
  const report_opts* o;
  report_outcome* out;
  const char* fps;  /* frames of a run with a camera */
  const char* size;
  const char* const* child_env; /* put in each mmcsim child's environment (report_spawn_env) */
  char p_data[PATH_MAX], p_an[PATH_MAX], p_fig[PATH_MAX], p_gp[PATH_MAX], p_fr[PATH_MAX];
  report_doc doc;
  char an_txt[PATH_MAX + 32];
  cJSON* analyze;
  cJSON* exp_json[k_runs_max];
  char exp_txt[k_runs_max][PATH_MAX + 64];
  const char* skipped[k_runs_max]; /* the runs left out by --quick */
  int n_skipped;
  char gp_version[128];
  char too_long[96]; /* the start of a path that did not fit ("": none) */
  /* one's own scenarios (o->own): run as the kinds' report runs are, a figure of each log */
  exp_report_run own_run[REPORT_OWN_MAX];
  char own_name[REPORT_OWN_MAX][64], own_title[REPORT_OWN_MAX][160], own_data[REPORT_OWN_MAX][96];
  char own_caption[REPORT_OWN_MAX][PATH_MAX + 160], own_needs[REPORT_OWN_MAX][PATH_MAX + 32];
  char own_label[REPORT_OWN_MAX][16];
  report_fig own_fig[REPORT_OWN_MAX];
  mmc_params own_params[REPORT_OWN_MAX]; /* each run's own (its JSON's params) */
} report_state;

/* snprintf for paths and messages: truncation is acceptable here (a clipped message; paths are
 * PATH_MAX-bounded), and the wrapper keeps gcc's -Wformat-truncation quiet for it. */
void report_spf(char* buf, size_t n, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
/* A path: into buf when it fits in n and in MMC_FS_PATH_MAX (0), else -1, and the report fails with
 * "path too long" (report_make; check_opts refuses such a folder before anything is created, so this
 * is the guard behind it). */
int report_pth(report_state* st, char* buf, size_t n, const char* fmt, ...) __attribute__((format(printf, 4, 5)));
/* One progress line, "mmcsim report: ...", to o->progress (if any). */
void report_say(const report_state* st, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
/* The JSON document in the file at path (NULL: none, or not JSON). */
cJSON* report_read_json(const char* path);
/* The parameters named in the JSON object j (a run's or analyze's "params"; others 0). */
void report_params_from_json(const cJSON* j, mmc_params* p);

/* A queue of n child processes run width at a time: start(st, ctx, i, c) starts the i-th into c
 * (0, or -1 when it could not be started, said), whichever ends first is reaped; rc[i] gets each
 * one's exit code (-1: not started, or not waited for).  The results are the caller's to take in
 * its own order, so that nothing depends on the finishing order. */
typedef int (*report_pool_start_fn)(report_state* st, void* ctx, int i, report_child* c);
void report_pool_run(report_state* st, int n, int width, report_pool_start_fn start, void* ctx, int* rc);

/* 1 and 2. the linear analysis and the experiments on the simulation: the kinds' report runs
 * (exp/exp_kinds.c), then one's own scenarios, o->jobs children at a time, a run of a kind with
 * parts as a child per part and one that merges them; their results in the table's order. */
void report_step_experiments(report_state* st);

#endif
