/* mmcsim: simulator and design toolkit for moving-mass-controlled multirotors. */
#include <cjson/cJSON.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "mmc_json.h"
#include "mmc_outdir.h"
#include "mmc_params.h"
#include "cli.h"
#include "sim_stop.h"

int cli_exit_code(mmc_status code, int signal) {
  switch (code) {
    case MMC_OK: return CLI_EXIT_OK;
    case MMC_ERR_INPUT: return CLI_EXIT_USAGE;
    case MMC_ERR_INTERRUPTED: return sim_signal_exit_code(signal);
    default: return CLI_EXIT_FAIL;
  }
}

long cli_jobs_online(const char* cmd, long jobs, const char* what) {
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpus < 1 || jobs <= cpus) return jobs;
  fprintf(stderr, "mmcsim %s: --jobs %ld is more than the %ld online CPUs: running %ld %s\n", cmd, jobs, cpus, cpus, what);
  return cpus;
}

void cli_command_line(char* buf, size_t n, int argc, char** argv) {
  if (!n) return;
  size_t used = (size_t)snprintf(buf, n, "mmcsim");
  for (int i = 0; i < argc && used < n; i++) {
    int plain = argv[i][0] && strspn(argv[i], "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=,:") ==
                                  strlen(argv[i]);
    used += (size_t)snprintf(buf + used, n - used, plain ? " %s" : " '%s'", argv[i]);
  }
}

int cli_outputs_end(int rc, int ok) {
  mmc_outdir_release_all(ok);
  return rc;
}

int cli_write_summary(cJSON* o, const char* const* sets, int n_sets, const char* out_dir, int json, mmc_err* e) {
  mmc_json_stamp(o, "mmcsim.run");
  cJSON* set = o ? cJSON_AddArrayToObject(o, "sets") : NULL; /* the --set options, as given (a legend of plot) */
  for (int i = 0; set && i < n_sets; i++) cJSON_AddItemToArray(set, cJSON_CreateString(sets[i]));
  char* text = o ? cJSON_Print(o) : NULL;
  if (!text) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the JSON summary");
  char path[MMC_FS_PATH_MAX], err[1200];
  if (mmc_fs_path(path, sizeof path, "%s/summary.json", out_dir) != 0) {
    free(text);
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
  }
  size_t tl = strlen(text);
  text[tl] = '\n'; /* cJSON's text has no final newline; its buffer ends in the NUL replaced here */
  int rc = mmc_fs_write_file(path, text, tl + 1, err, sizeof err);
  text[tl] = '\0';
  if (json) printf("%s\n", text);
  free(text);
  return rc == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "%s", err);
}

int cli_fail(const char* cmd, const mmc_err* e) {
  fprintf(stderr, "mmcsim %s: %s\n", cmd, e->msg[0] ? e->msg : mmc_status_name(e->code));
  return cli_exit_code(e->code, e->signal);
}

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim COMMAND [options]\n"
          "\n"
          "Simulator and design toolkit, built on MuJoCo, for multirotors whose roll and pitch\n"
          "are controlled by moving masses (the MORUS vehicle of Haus, Orsag, Bogdan, 2017).\n"
          "\n"
          "commands:\n"
          "  run SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--json]\n"
          "                      simulate a scenario headless; CSV log (DIR/log.csv, default\n"
          "                      out/<scenario name>) and a summary per reference step\n"
          "  analyze             the paper's linear analysis (transfer functions, margins, gains)\n"
          "  bench [SCENARIO]    speed of the full pipeline against bare mj_step (steps/s, ratio,\n"
          "                      real-time factor; default scenarios/flight_steps.yaml)\n"
          "  sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] | --merge SHARD.csv...\n"
          "                      parameter sweep / Monte Carlo in threads: one CSV row per case\n"
          "  params              list the canonical parameters, units and allowed ranges\n"
          "  check-model MODEL.xml [--set NAME=VALUE]... [--json]\n"
          "                      what the plugin needs, mass properties vs Table 1, usable mass\n"
          "                      travel against the hub, stops, engines, gimbal frame (libccd)\n"
          "  plot LOG.csv [LOG2.csv ...] --y COL[,COL...] [--x COL] [--t0 S --t1 S] [--out FIG]\n"
          "                      overlay columns of runs' logs in one figure (gnuplot: PNG, SVG, PDF)\n"
          "  view SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--screenshot PNG --quit-after S]\n"
          "                      fly a scenario in a window, plugin and controller live, real time:\n"
          "                      pause, single tick, speed, reference keys, cameras, mouse pulls, HUD\n"
          "  report [--out DIR] [--quick] [--jobs N] [--scenario FILE.yaml]...\n"
          "                      run the experiments, draw the paper's figures (gnuplot), write\n"
          "                      DIR/index.html with tables, figures and rendered frames\n"
          "\n"
          "'mmcsim COMMAND --help' explains each command.\n");
}

int cli_cmd_params(int argc, char** argv) {
  (void)argv;
  if (argc > 1) {
    fprintf(stderr, "usage: mmcsim params\n");
    return CLI_EXIT_USAGE;
  }
  const mmc_param_info* t = mmc_param_table();
  char range[64];
  printf("%-18s %-18s %-22s %s\n", "name", "unit", "allowed", "meaning");
  for (int i = 0; i < mmc_param_count(); i++) {
    printf("%-18s %-18s %-22s %s\n", t[i].name, t[i].unit, mmc_param_range_str(i, range, sizeof(range)),
           t[i].desc);
  }
  return CLI_EXIT_OK;
}

/* MuJoCo's default warning handler also appends to MUJOCO_LOG.TXT in the
 * current directory: a file nobody asked for.  Warnings go to stderr only; the
 * runs see them anyway through d->warning and stop with a message. */
static void warning_to_stderr(const char* msg) { fprintf(stderr, "mmcsim: MuJoCo warning: %s\n", msg); }

int main(int argc, char** argv) {
  mju_user_warning = warning_to_stderr;
  if (argc < 2) {
    usage(stderr);
    return CLI_EXIT_USAGE;
  }
  const char* cmd = argv[1];
  if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
    usage(stdout);
    return CLI_EXIT_OK;
  }
  if (!strcmp(cmd, "--version")) {
    printf("mmcsim %s\n", MMC_VERSION);
    return CLI_EXIT_OK;
  }
  if (!strcmp(cmd, "run")) return cli_cmd_run(argc - 1, argv + 1);
  if (!strcmp(cmd, "analyze")) return cli_cmd_analyze(argc - 1, argv + 1);
  if (!strcmp(cmd, "bench")) return cli_cmd_bench(argc - 1, argv + 1);
  if (!strcmp(cmd, "sweep")) return cli_cmd_sweep(argc - 1, argv + 1);
  if (!strcmp(cmd, "params")) return cli_cmd_params(argc - 1, argv + 1);
  if (!strcmp(cmd, "report")) return cli_cmd_report(argc - 1, argv + 1);
  if (!strcmp(cmd, "check-model")) return cli_cmd_check_model(argc - 1, argv + 1);
  if (!strcmp(cmd, "plot")) return cli_cmd_plot(argc - 1, argv + 1);
  if (!strcmp(cmd, "view")) return cli_cmd_view(argc - 1, argv + 1);
  fprintf(stderr, "mmcsim: unknown command '%s'\n\n", cmd);
  usage(stderr);
  return CLI_EXIT_USAGE;
}
