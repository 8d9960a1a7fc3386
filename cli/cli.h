/* cli: the command line, the only layer that knows argv, stdout and exit codes.
 *
 * Each subcommand returns the process exit code.  Exit codes come from the kind of error alone
 * (util/mmc_err.h), never from a message's words:
 *   0    ok
 *   1    a run-time failure: diverged, I/O (disk full: the message names the file, the reason and
 *        the bytes written; nothing partial is left), out of memory, a tool, an internal error, and
 *        an output directory in use by another mmcsim process (its lock, util/mmc_outdir.h: the
 *        message names that process and its command; run it again when that one has ended)
 *   2    bad input or usage: scenario, sweep or model file, parameter, option, an output path too
 *        long (refused before anything is created)
 *   128 + signal  stopped by a termination signal (sim/sim_stop.h: SIGINT 130, SIGTERM 143, SIGHUP
 *        129, SIGQUIT 131, SIGPIPE 141, SIGXCPU 152, ...); the log is kept whole, summary.json says
 *        which signal and when ("stopped"), however many signals arrive
 *
 * Outputs: every command that writes into a directory claims it first (mmc_outdir_claim: one
 * process at a time) and releases it at its end (cli_outputs_end), which removes what the previous
 * command wrote there and this one did not (the manifest; README "Outputs").
 */
#ifndef CLI_H
#define CLI_H

#include "mmc_err.h"

enum { CLI_EXIT_OK = 0, CLI_EXIT_FAIL = 1, CLI_EXIT_USAGE = 2 };

/* The command line as a lock file and a page show it: "mmcsim CMD ARGS...", an argument quoted
 * unless plain (argv[0] is the subcommand's name). */
void cli_command_line(char* buf, size_t n, int argc, char** argv);

/* The end of a command's outputs: every claimed directory released; ok (every output written,
 * whatever the run's result): the previous command's files not written again are removed.
 * Returns rc, the exit code. */
int cli_outputs_end(int rc, int ok);

/* Progress of a long simulation on stderr (cli_progress.c): an after_control hook that prints
 * nothing for the first seconds of wall time, then on a terminal a bar redrawn in place (from 1 s,
 * every 0.25 s), elsewhere a line every CLI_PROGRESS_LINE_S (from then on).  It only reads. */
#define CLI_PROGRESS_LINE_S 5.0
typedef struct cli_progress {
  const char* cmd; /* "run" */
  int tty;
  double t0_s, last_s;
  int drawn;       /* a bar is on the terminal's line */
} cli_progress;
struct sim_hooks;
void cli_progress_hooks(cli_progress* p, const char* cmd, struct sim_hooks* h);

/* A run's summary o (cJSON) stamped "mmcsim.run" with the --set options as given ("sets"), written
 * whole to DIR/summary.json (temp file + rename) and, with json, on stdout.  0, or -1 with e. */
struct cJSON;
int cli_write_summary(struct cJSON* o, const char* const* sets, int n_sets, const char* out_dir, int json, mmc_err* e);

/* A kind's result res as `mmcsim run` gives it (cli/cli_run.c; `mmcsim view` too, for its flight):
 * the kind's table on stdout (stderr with json), its files (kind->write into out_dir), its summary
 * with "stopped" when a stop signal came (*stop: that signal, 0 for none) through cli_write_summary.
 * res stays the caller's.  0, or -1 with e. */
struct exp_kind;
int cli_kind_outputs(const struct exp_kind* kind, void* res, const char* out_dir, const char* const* sets, int n_sets,
                     int json, int* stop, mmc_err* e);

/* --jobs N of command cmd, at most the online CPUs: above them, "mmcsim CMD: --jobs N is more than the C
 * online CPUs: running C WHAT" on stderr and C. */
long cli_jobs_online(const char* cmd, long jobs, const char* what);

/* The exit code of an error kind (signal: the signal of MMC_ERR_INTERRUPTED). */
int cli_exit_code(mmc_status code, int signal);
/* Print "mmcsim CMD: MESSAGE" on stderr and return the exit code of e. */
int cli_fail(const char* cmd, const mmc_err* e);

int cli_cmd_run(int argc, char** argv);         /* cli/cli_run.c */
int cli_cmd_analyze(int argc, char** argv);     /* cli/cli_analyze.c */
int cli_cmd_bench(int argc, char** argv);       /* cli/cli_bench.c */
int cli_cmd_params(int argc, char** argv);      /* cli/mmcsim.c */
int cli_cmd_report(int argc, char** argv);      /* cli/cli_report.c */
int cli_cmd_sweep(int argc, char** argv);       /* cli/cli_sweep.c */
int cli_cmd_check_model(int argc, char** argv); /* cli/cli_check_model.c */
int cli_cmd_plot(int argc, char** argv);        /* cli/cli_plot.c */
int cli_cmd_view(int argc, char** argv);        /* cli/cli_view.c */

#endif
