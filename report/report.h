/* report: `mmcsim report` as a library function.
 *
 * report_make runs the experiments the report needs, each as a child mmcsim process (the
 * executable o->self) writing into OUT/data: `mmcsim analyze --plot-data` and `--json`, then every
 * kind's report runs (exp_kind_at(i)->report[], in the kind table's order), `mmcsim run` of
 * SCENARIOS/<name>.yaml with frames where the run names a camera, and one's own scenarios (o->own).
 * It then draws the figures of
 * report_figs with gnuplot (pngcairo) into OUT/fig (their scripts in OUT/gp) and writes
 * OUT/index.html (report_html.h).
 *
 * The folder is claimed for this process first (util/mmc_outdir.h: a second report into it is
 * refused, MMC_ERR_IO, naming the first; the caller releases it with mmc_outdir_release_all, which
 * removes what the previous report wrote and this one did not); the previous report's data that
 * this one did not make are removed before the figures are drawn, so none is drawn from stale data.
 * Its folders below OUT must be real folders (a symbolic link there is refused).
 *
 * A failed experiment, a missing gnuplot or a figure that could not be drawn does not stop the
 * report: the page lists what worked and the outcome counts the failures.  report_make returns -1
 * only when no page could be written: a bad option (MMC_ERR_INPUT: an empty folder or executable,
 * an output folder that cannot be created), the page itself (MMC_ERR_IO), out of memory.
 *
 * It knows no argv, stdout or exit code: progress goes to o->progress, the command line shown on
 * the page is o->command. */
#ifndef REPORT_H
#define REPORT_H

#include <limits.h>
#include <stdio.h>

#include "mmc_err.h"

/* The frames of a run with a camera: --quick keeps CI fast (llvmpipe renders a 320x240 frame in
 * ~0.02 s) and makes no video. */
#define REPORT_QUICK_FPS "0.25"
#define REPORT_QUICK_SIZE "320x240"
#define REPORT_FULL_FPS "2"
#define REPORT_FULL_SIZE "640x480"

/* One's own scenarios a report runs besides its own (--scenario), at most this many. */
enum { REPORT_OWN_MAX = 8 };

typedef struct report_opts {
  const char* out_dir;       /* the report folder (created with its parents) */
  const char* scenarios_dir; /* where the kinds' report scenarios are (<name>.yaml) */
  int quick;                 /* 1: only the runs marked in_quick, fewer and smaller frames, no video */
  const char* command;       /* the command line shown on the page */
  const char* version;       /* mmcsim's version, shown on the page (NULL: "unknown") */
  const char* self;          /* the mmcsim executable the experiments run as */
  FILE* progress;            /* one line per step and per failure ("mmcsim report: ..."); NULL: none */
  int jobs;                  /* experiments run at once (child processes; < 1: one); the page is the same */
  const char* const* own;    /* one's own scenario files (--scenario), each run as `mmcsim run FILE --json`
                              * into OUT/data/own_<stem>/ with frames: its table, a figure of its log,
                              * its frames in a section of the page; checked (loaded) before any work */
  int n_own;                 /* at most REPORT_OWN_MAX */
} report_opts;

typedef struct report_outcome {
  int figs_drawn;         /* figures on the page */
  int figs_not_available; /* figures without their data (scenario absent, left out by --quick) */
  int figs_failed;        /* figures with data that could not be drawn */
  int frames;             /* frames in the strips */
  int failures;           /* experiments, tools and figures that failed (the page still lists what worked) */
  char index[PATH_MAX + 32]; /* OUT/index.html */
} report_outcome;

/* Make the report of o.  0 when the page was written (out->failures says whether anything failed),
 * or -1 and e.  out is filled in both cases (zeros where nothing was done). */
int report_make(const report_opts* o, report_outcome* out, mmc_err* e);

#endif
