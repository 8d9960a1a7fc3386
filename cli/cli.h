/* cli: the command line, the only layer that knows argv, stdout and exit codes.
 *
 * Each subcommand returns the process exit code.  Exit codes come from the kind of error alone
 * (util/mmc_err.h), never from a message's words:
 *   0    ok
 *   1    a run-time failure: diverged, I/O, out of memory, a tool, an internal error
 *   2    bad input or usage: scenario, sweep or model file, parameter, option
 *   128 + signal  stopped by SIGINT (130) / SIGTERM (143); the log is kept
 */
#ifndef CLI_H
#define CLI_H

#include "mmc_err.h"

enum { CLI_EXIT_OK = 0, CLI_EXIT_FAIL = 1, CLI_EXIT_USAGE = 2 };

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

#endif
