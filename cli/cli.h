/* The subcommands of `mmcsim`; each returns the process exit code
 * (0 ok, 1 run-time failure such as divergence, 2 bad input or usage). */
#ifndef CLI_H
#define CLI_H

enum { CLI_EXIT_OK = 0, CLI_EXIT_FAIL = 1, CLI_EXIT_USAGE = 2 };

int cli_cmd_run(int argc, char** argv);     /* cli/cli_run.c */
int cli_cmd_analyze(int argc, char** argv); /* cli/cli_analyze.c */
int cli_cmd_bench(int argc, char** argv);   /* cli/cli_bench.c */
int cli_cmd_params(int argc, char** argv);  /* cli/mmcsim.c */
int cli_cmd_report(int argc, char** argv);  /* report/report.c [issue 6] */
int cli_cmd_sweep(int argc, char** argv);   /* cli/cli_sweep.c (issue 8) */
int cli_cmd_check_model(int argc, char** argv); /* sim/sim_check_model.c [issue 5] */

#endif
