/* sweep_spec: parameter sweeps and Monte Carlo over a base scenario, in threads.
 *
 * Sweep file (YAML; every number parsed with full strtod checks):
 *
 *   name: stability_map            # optional; default: the file name without .yaml
 *   base: sweep_base_pitch1.yaml   # the scenario every case starts from (relative to this file)
 *   seed: 7                        # Monte Carlo seed (default 0)
 *   samples: 50                    # Monte Carlo draws per grid point (default 1; needs a distribution)
 *   vary:                          # canonical parameters ('mmcsim params') or scenario fields, at most SWEEP_VARY_MAX
 *     - {param: Kp_in, values: [0.5, 0.7, 1.0]}     # a list
 *     - {param: Kp_out, linspace: [1, 15, 15]}      # first, last, count
 *     - {param: I_yy, logspace: [4, 9, 5]}          # first, last, count (geometric)
 *     - {param: z_m, uniform: [-0.1, 0.1]}          # Monte Carlo: uniform on [lo, hi]
 *     - {param: I_yy, normal: [6.5, 0.5]}           # Monte Carlo: mean, standard deviation
 *     - {field: timestep_s, values: [0.001, 0.0005]} # any scenario field, by its dotted path
 *     - {field: controller, values: [mmc, rotor]}    #   (words too); schedule.1.pitch_deg, ...
 *   metrics:                       # columns: a dotted path into the case's JSON document
 *     - {column: rise_s, path: steps.0.rise_time_s}
 *     - {path: response.stable}                     # column defaults to the path
 *   compare:                       # optional: boolean columns whose agreement the summary counts
 *     - {a: stable, b: analysis.stable}
 *   envelope:                      # optional: the band of the logs kept (--keep-logs)
 *     columns: [pitch_deg]         #   log columns; per time: n, min, max, mean and
 *     quantiles: [0.05, 0.5, 0.95] #   these quantiles (GSL, linear between order statistics)
 *
 * Cases: the grid entries' cartesian product in file order (the first `vary`
 * entry varies slowest), times `samples` draws (innermost).  A draw depends only
 * on (seed, case index, vary index) (splitmix64 + Box-Muller), so the rows do not
 * depend on threads, shards or scheduling: same seed, same rows.
 *
 * Base kinds: flight, and the experiment kinds of run_exp.h (frequency_response,
 * gain_ramp, critical_gain, rate_steps, linearize), whose case document is the
 * kind's own JSON (`mmcsim run --json` of it), the case's values passed as --set
 * (each experiment opens and runs its own simulations).
 *
 * The case document (what a metric path addresses) of kind flight is
 * sim_summary_json of the run (scenario, status, diverged, params.*, steps[i].*,
 * hold.* (the step transients left out), tracking.* (the whole run)) plus two objects of ours:
 *   response.*  of the last reference step (the stability verdict): err_mid, err_late
 *               = peak |y - ref| of the stepped axis in the third and fourth quarter
 *               of its window; decay_ratio = err_late / err_mid; stable = not diverged
 *               and (decay_ratio < 0.95 or err_late < 1e-3 |step|).  A stable loop's
 *               error envelope shrinks from one quarter to the next; a loop beyond its
 *               critical gain grows until the masses saturate and then holds a limit
 *               cycle (ratio ~1), so the 5 % margin separates the two.
 *   analysis.*  the linear prediction for the same parameters (computed only when a
 *               metric asks for it): kp_out_crit = critical Kp_out of the exact sampled
 *               cascade (ana_cascade_exact_critical_gain) at the case's Kp_in, its
 *               spectral_radius at (Kp_in, Kp_out) and stable = spectral_radius < 1.
 * Path segments: an object key, an array index (negative counts from the end), or
 * KEY=VALUE (the first array element whose KEY is that string or number), e.g.
 * steps.axis=pitch.overshoot_pct.  true/false become 1/0 in the CSV, null and a
 * missing field an empty cell.
 *
 * Output in DIR: cases.csv (or cases.shard-I-of-N.csv), one row per case in case
 * order: case, the varied parameters, status (ok | diverged | failed), the metrics,
 * message (the divergence or failure text).  Written to a temp file and renamed.
 * summary.json and the printed summary: counts, per-metric n/min/mean/max over the
 * rows with a number, the comparisons, wall time and per-case cost.
 *
 * The journal, DIR/.cases.journal (.cases.shard-I-of-N.journal): every finished row as it
 * finishes, in completion order, one write(2) per row, after a first line
 * "# mmcsim sweep journal: inputs HASH" (sweep_spec.inputs_hash) and the CSV header.  It outlives a
 * SIGKILL (a row cut short by it is its unfinished last line, ignored) and is removed once the whole
 * cases.csv is committed.  A resume (sweep_opts.resume) keeps the journal's rows, or those of a
 * whole cases.csv whose summary.json has the same inputs_hash, and runs only the other cases: its
 * cases.csv is byte for byte the one of an uninterrupted run.  Other inputs (the sweep file, the
 * base scenario or its model changed): refused (MMC_ERR_INPUT), nothing touched.
 */
#ifndef SWEEP_H
#define SWEEP_H

#include <stddef.h>
#include <stdio.h>

#include "mmc_err.h"
#include "sim_scenario.h"

enum {
  SWEEP_VARY_MAX = 8,
  SWEEP_METRICS_MAX = 32,
  SWEEP_COMPARE_MAX = 8,
  SWEEP_COLUMN_MAX = 64,
  SWEEP_PATHLEN_MAX = 160,
  SWEEP_GRID_MAX = 100000, /* values of one grid entry */
  SWEEP_CASES_MAX = 10000000,
  SWEEP_ENV_COLS_MAX = 8,   /* envelope: log columns */
  SWEEP_ENV_QUANT_MAX = 8   /* envelope: quantiles */
};

typedef enum sweep_vary_kind { SWEEP_VARY_GRID = 0, SWEEP_VARY_UNIFORM, SWEEP_VARY_NORMAL } sweep_vary_kind;

typedef struct sweep_vary {
  int param;          /* index into mmc_param_table(), or -1: a scenario field */
  char field[SWEEP_PATHLEN_MAX]; /* the scenario field's dotted path (sim_field_set), "" for a parameter */
  char** texts;       /* a field's values: list: the values as written (owned; numbers or words) */
  sweep_vary_kind kind;
  int n_values;       /* grid: number of values */
  double* values;     /* grid: the values (owned) */
  double a, b;        /* uniform: [a, b]; normal: mean a, standard deviation b */
} sweep_vary;

typedef struct sweep_metric {
  char column[SWEEP_COLUMN_MAX]; /* CSV column name */
  char path[SWEEP_PATHLEN_MAX];  /* dotted path into the case document */
} sweep_metric;

typedef struct sweep_compare {
  int a, b; /* metric indices */
} sweep_compare;

typedef struct sweep_spec {
  char path[SIM_PATH_MAX];   /* the sweep file as given */
  char name[SIM_NAME_MAX];
  sim_scenario base;         /* the base scenario, loaded and validated */
  unsigned long long seed;
  int samples;               /* draws per grid point (1 without distributions) */
  int n_vary;
  sweep_vary vary[SWEEP_VARY_MAX];
  int n_metrics;
  sweep_metric metrics[SWEEP_METRICS_MAX];
  int n_compare;
  sweep_compare compare[SWEEP_COMPARE_MAX];
  long n_cases;              /* grid product times samples */
  int needs_analysis;        /* a metric path starts with "analysis." */
  const struct exp_kind* kind; /* the base scenario's kind (exp/exp.h) */
  /* FNV-1a 64 of the bytes of the sweep file, its base scenario and the base's model file: what a
   * resume checks (the rows kept were computed from these inputs). */
  unsigned long long inputs_hash;
  /* envelope: (optional) the band of the kept logs (sweep_envelope): these log columns, per time
   * n, min, max, mean and these quantiles (increasing, in [0, 1]) */
  int n_env_cols;
  char env_cols[SWEEP_ENV_COLS_MAX][SWEEP_COLUMN_MAX];
  int n_env_quant;
  double env_quant[SWEEP_ENV_QUANT_MAX];
} sweep_spec;

/* Load and validate a sweep file and its base scenario.  Returns 0, or -1 with e (MMC_ERR_INPUT: a
 * message naming the file, the line and the field).  Free with sweep_free. */
int sweep_load(const char* path, sweep_spec* sw, mmc_err* e);
void sweep_free(sweep_spec* sw);

/* The varied parameters' values of case idx (0 <= idx < n_cases), vals[n_vary] (a field's word: NaN). */
void sweep_case_values(const sweep_spec* sw, long idx, double* vals);
/* The text of vary entry j's value in case idx (vals from sweep_case_values): a field's value as
 * written in the list, else the number with the digits that read back (%.17g). */
void sweep_case_text(const sweep_spec* sw, long idx, int j, const double* vals, char* buf, size_t n);
/* The column (header) name of vary entry j: the parameter's name or the field's path. */
const char* sweep_vary_name(const sweep_spec* sw, int j);

/* Whether case idx keeps its log under keep_logs (sweep_opts): every case (-1), none (0), or one
 * of the N cases of the sweep whose hash of (seed, case) is smallest: a sample drawn by the sweep's
 * seed, the same whatever the shards and threads. */
int sweep_keep_log(const sweep_spec* sw, long keep_logs, long idx);
/* The sample's threshold (the N-th smallest hash): sweep_keep_log compares with it (0: keep all). */
unsigned long long sweep_keep_threshold(const sweep_spec* sw, long keep_logs);

/* Seconds between two progress lines when o->progress is not a terminal (then the first line comes
 * after that long too: a short sweep prints none). */
#define SWEEP_PROGRESS_LINE_S 5.0

typedef struct sweep_opts {
  int jobs;            /* threads (>= 1) */
  int shard_i, shard_n; /* run the cases idx with idx % shard_n == shard_i (0 <= i < n) */
  const char* out_dir; /* created if missing */
  int resume;          /* keep the rows of an earlier run of the same sweep into out_dir; run the rest */
  long keep_logs;      /* time series kept: 0 none, -1 every case, N > 0 a seeded sample of N cases
                        * (sweep_keep_log), each case's log in out_dir/logs/case-IDX/log.csv */
  FILE* progress;      /* NULL, or where progress goes: a bar on a terminal, else lines */
  FILE* out;           /* NULL, or where the summary is printed */
} sweep_opts;

typedef struct sweep_stats {
  long n_run, n_ok, n_diverged, n_failed;
  double wall_s;        /* whole sweep, threads running */
  double setup_s;       /* sum over cases: model copy + edit + attach + controller init */
  double sim_s;         /* sum over cases: the simulation loop itself */
  double post_s;        /* sum over cases: metrics, JSON document, row text */
  double case_s;        /* sum over cases: everything a case costs (setup, log rows, loop, post) */
  double physics_steps; /* sum over cases */
  char csv_path[SIM_PATH_MAX + 64];
  /* Stop request (SIGINT / SIGTERM, run_stop.h): the signal (0: none), the
   * first case of the shard with no row, the rows written. */
  int stop_signal;
  long stop_case;
  long n_written;
  /* Resume: the rows taken from the earlier run (not simulated now), and from where. */
  long n_resumed;
  char resumed_from[SIM_PATH_MAX + 64]; /* "" when nothing was resumed */
} sweep_stats;

/* Run the (shard's) cases in o->jobs threads, write the CSV and summary.json,
 * print the summary on o->out.  A failed or diverging case is a row, not an
 * error.  Returns 0, or -1 with e on an I/O or setup failure.
 * On a stop request (sim_stop_requested(), with the handlers of
 * sim_stop_on_signals) the workers take no further case; a case running then
 * is dropped (its loop stops at the next tick, so it is not whole); the rows of
 * the cases finished are kept, in case order, and the CSV is still committed,
 * its last line "# status: interrupted by SIG... at case K (N of M rows)", K the
 * first case without a row; summary.json covers the rows written and says the
 * same ("interrupted"); st->stop_signal tells the caller (exit 128 + sig).
 * Returns 0 then too. */
int sweep_execute(const sweep_spec* sw, const sweep_opts* o, sweep_stats* st, mmc_err* e);

/* Join shard CSVs (same header) into DIR/cases.csv in case order and write
 * DIR/summary.json and the printed summary.  sw (may be NULL): the sweep they
 * came from, to check that every case is there exactly once and the columns
 * match, and for its comparisons.  Returns 0, or -1 with err (different
 * headers, a case twice or missing: MMC_ERR_INPUT; I/O: MMC_ERR_IO).  The summary is printed on
 * out (NULL: not printed). */
/* The envelope of the logs kept in out_dir/logs/case-IDX/log.csv (sw->env_cols, sw->env_quant) into
 * out_dir/envelope.csv: t_s, n (the logs that reach that time), then per column COL_min, COL_max,
 * COL_mean and COL_qP (P = 100 q, %g) per row of the logs' common time grid (the first log's t_s;
 * a log whose time at a row differs by more than 1e-9 s is another grid: refused).  Nothing to do
 * without columns.  *n_logs: the logs read.  0, or -1 with e (no kept log, a column missing:
 * MMC_ERR_INPUT; I/O). */
int sweep_envelope(const sweep_spec* sw, const char* out_dir, long* n_logs, mmc_err* e);

int sweep_merge(const sweep_spec* sw, const char* const* files, int n_files, const char* out_dir, FILE* out,
                mmc_err* e);

#endif
