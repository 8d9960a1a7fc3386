/* report_html: DIR/index.html of `mmcsim report`, self-contained (relative
 * links only; no script, style sheet or font from the network: the style is
 * inline).
 *
 * Sections: how it was made (command, versions, date); the parameter table;
 * the table of analysed quantities (paper, analytical, simulated, linearised,
 * differences), with the full `mmcsim analyze` table beneath; every figure of
 * report_figs with its caption, or "not yet available: needs <kind>";
 * strips of rendered frames; one's own scenarios (--scenario), each with its table, the figure of
 * its log and its frames. */
#ifndef REPORT_HTML_H
#define REPORT_HTML_H

#include <cjson/cJSON.h>
#include <stddef.h>
#include <stdio.h>

#include "mmc_err.h"
#include "mmc_params.h"
#include "report.h"
#include "report_figs.h"

enum { REPORT_STRIP_MAX = 12, REPORT_STRIPS_MAX = 4 + REPORT_OWN_MAX, REPORT_EXPS_MAX = 24 };

typedef enum { REPORT_FIG_DRAWN = 1, REPORT_FIG_NO_DATA = 0, REPORT_FIG_FAILED = -1 } report_fig_status;

typedef struct report_item {
  const report_fig* fig;
  report_fig_status status;
  char note[512]; /* why it failed, if it did */
} report_item;

typedef struct report_strip {
  char title[160];                  /* e.g. "flight_steps, chase camera" */
  char dir_rel[256];                /* frames folder relative to the report */
  char file[REPORT_STRIP_MAX][32];
  double t_s[REPORT_STRIP_MAX]; /* simulated time of each frame */
  int n;
  char missing[256];                /* when n == 0: what is needed */
  char video_rel[64];               /* its video relative to the report, "" if none */
  int own;                          /* 1: one's own scenario's, shown in its section */
} report_strip;

/* One's own scenario (report_opts.own): its run's table and JSON, the figure of its log, its frames. */
typedef struct report_own {
  const char* file;     /* the scenario file as given */
  const char* name;     /* own_<stem>: its folder below data/ and frames/ */
  const cJSON* json;    /* `mmcsim run FILE --json` (NULL: no result, note says why) */
  const char* txt;      /* its table (the run's stderr), a file path */
  report_item fig;      /* the figure of its log.csv (fig.fig NULL: the kind writes no log) */
  int strip;            /* its frame strip in strips[], -1: none */
  char note[256];       /* why there is no result */
} report_own;

/* A sweep the report runs (report.c: k_report_sweeps): its rows, as its cases.csv has them. */
enum { REPORT_SWEEPS_MAX = 2, REPORT_SWEEP_ROWS_MAX = 16 };
typedef struct report_sweep_row {
  char controller[16], status[16];
  double T_r_s, kp_sim, kp_ana, rel_diff; /* critical outer gain: simulated, analytical; (sim - ana) / ana */
} report_sweep_row;
typedef struct report_sweep {
  const char* name; /* scenarios/<name>.yaml, data/<name>/cases.csv */
  int ran;          /* 1: its rows are here */
  int n;
  report_sweep_row row[REPORT_SWEEP_ROWS_MAX];
  char note[256];   /* why not */
} report_sweep;

typedef struct report_doc {
  const char* command;     /* the command line that made the report */
  const char* version;     /* mmcsim's */
  int mujoco_version;      /* mj_version(): 222 = 2.2.2 */
  const char* gnuplot_version; /* `gnuplot --version` */
  char date_utc[32];
  int quick;
  mmc_params params;
  const cJSON* analyze;    /* `mmcsim analyze --json` */
  const char* analyze_txt; /* path (absolute or cwd-relative) of the analyze table text, or NULL */
  report_item figs[32];
  int n_figs;
  report_strip strips[REPORT_STRIPS_MAX];
  int n_strips;
  /* the experiments' `mmcsim run --json` outputs, by scenario name
   * ("flight_steps", "crossover_mmc", "gain_ramp", "identify_inertia", ...) */
  const char* exp_name[REPORT_EXPS_MAX];
  const cJSON* exp_json[REPORT_EXPS_MAX];
  const char* exp_txt[REPORT_EXPS_MAX]; /* its table (the run's stderr), a file path */
  int n_exps;
  report_own own[REPORT_OWN_MAX]; /* one's own scenarios, in the order given */
  int n_own;
  report_sweep sweep[REPORT_SWEEPS_MAX]; /* the sweeps the report runs */
  int n_sweeps;
} report_doc;

/* Write the page to `path` (temporary file renamed into place).  0, or -1 and e (MMC_ERR_IO). */
int report_html_write(const char* path, const report_doc* doc, mmc_err* e);

/* HTML-escape text into f. */
void report_html_escape(FILE* f, const char* text);

/* The quantity table of the page: one row per quantity (the paper's value, the analytical one from
 * the analyze JSON, the simulated and linearised ones from an experiment's JSON). */
enum { REPORT_SIM_NONE, REPORT_SIM_STEPS, REPORT_SIM_KEY };
enum { REPORT_NO_PAPER = -1, REPORT_LABEL_ARGS_MAX = 3 };
typedef struct report_quantity {
  const char* what;      /* its label; each %g in it shows the next paper value of what_args */
  const char* unit;
  int paper;             /* the mmc_paper_id of the paper's printed value, REPORT_NO_PAPER: none */
  const char* ana;       /* path in the analyze JSON, NULL: none */
  double ana_scale;
  int ana_is_model;      /* the "analytical" value is the model's parameter (no difference shown) */
  int sim;               /* REPORT_SIM_*: the mean over a run's steps, or one number of a JSON */
  const char* sim_doc;   /* experiment (scenario name) */
  const char* sim_key;   /* key of a step (REPORT_SIM_STEPS) or path in its JSON (REPORT_SIM_KEY) */
  const char* sim_needs; /* shown when the experiment is absent */
  const char* lin_doc;   /* experiment whose JSON has the linearised value, NULL: none */
  const char* lin_key;
  const char* lin_needs;
  int what_args[REPORT_LABEL_ARGS_MAX]; /* mmc_paper_ids of the label's %g, in order */
} report_quantity;

/* The rows, in the page's order. */
const report_quantity* report_quantities(int* n);
/* The number at a dotted path of a JSON document (NAN when absent): the page's own reader. */
double report_json_num(const cJSON* o, const char* path);

#endif
