/* mmcsim report [--out DIR] [--quick] [--scenarios DIR]
 *
 * The command line of report_make (report/report.h): its options, --help, the line it prints and
 * its exit code.  The experiments run as child processes of this executable (/proc/self/exe). */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "mmc_parse.h"
#include "report.h"

#ifndef MMC_VERSION
#define MMC_VERSION "unknown"
#endif

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim report [--out DIR] [--quick] [--scenarios DIR] [--jobs N] [--scenario FILE.yaml]...\n"
          "\n"
          "Runs the experiments (mmcsim analyze --plot-data, mmcsim run of scenarios/flight_steps.yaml with\n"
          "rendered frames), draws the paper's figures with gnuplot (pngcairo) and writes DIR/index.html:\n"
          "parameters, paper-vs-ours quantities, every figure with a caption (or what it still needs),\n"
          "strips of frames, versions and this command.  Self-contained: relative links only.\n"
          "\n"
          "  --out DIR        output folder (default out/report); DIR/data has every CSV, DIR/gp every\n"
          "                   gnuplot script (cd DIR && gnuplot gp/fig4.gp redraws fig/fig4.png)\n"
          "  --quick          fewer and smaller frames (%s fps, %s) and no video, for CI\n"
          "  --scenarios DIR  where flight_steps.yaml is (default %s/scenarios)\n"
          "  --jobs N         experiments run at once (default, and at most: the online CPUs); the\n"
          "                   page is the same whatever N (but for the timings it shows)\n"
          "  --scenario FILE  one's own scenario, run as well (repeatable, at most %d): its table, a\n"
          "                   figure of its log (attitude and references, masses and stops) and its\n"
          "                   frames in the page's section 'your scenarios', data in DIR/data/own_NAME/;\n"
          "                   each file is loaded first (a bad one: exit 2, nothing written)\n"
          "  -h, --help       this text\n"
          "\n"
          "Needs gnuplot with the pngcairo terminal (Debian: gnuplot-nox, installed by scripts/deps.sh).\n"
          "DIR belongs to one report at a time (DIR/.mmcsim.lock); what the previous report wrote there\n"
          "and this one does not is removed (DIR/.mmcsim.manifest), its data before any figure is drawn.\n"
          "exit codes: 0 ok, 1 an experiment or figure failed (the page still lists what worked) or DIR\n"
          "is in use by another process, 2 usage (a DIR path too long, a link where a folder of the report\n"
          "goes).\n",
          REPORT_QUICK_FPS, REPORT_QUICK_SIZE, MMC_SOURCE_DIR, REPORT_OWN_MAX);
}

/* The options into o (own: the --scenario files); -1 (exit code in *rc: ok for --help, usage) when the
 * command is done. */
static int parse(int argc, char** argv, report_opts* o, const char** own, int* rc) {
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      *rc = CLI_EXIT_OK;
      return -1;
    } else if (!strcmp(a, "--quick")) {
      o->quick = 1;
    } else if (!strcmp(a, "--jobs")) {
      long j = 0;
      if (i + 1 >= argc || mmc_parse_long(argv[i + 1], 1, 1024, &j) != 0) {
        fprintf(stderr, "mmcsim report: --jobs expects 1..1024, got '%s'\n", i + 1 < argc ? argv[i + 1] : "");
        *rc = CLI_EXIT_USAGE;
        return -1;
      }
      o->jobs = (int)cli_jobs_online("report", j, "at once");
      i++;
    } else if (!strcmp(a, "--scenario")) {
      if (i + 1 >= argc || !argv[i + 1][0] || o->n_own >= REPORT_OWN_MAX) {
        fprintf(stderr, "mmcsim report: --scenario needs a file (at most %d of them)\n", REPORT_OWN_MAX);
        *rc = CLI_EXIT_USAGE;
        return -1;
      }
      own[o->n_own++] = argv[++i];
    } else if (!strcmp(a, "--out") || !strcmp(a, "--scenarios")) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        fprintf(stderr, "mmcsim report: %s needs a value (see mmcsim report --help)\n", a);
        *rc = CLI_EXIT_USAGE;
        return -1;
      }
      if (a[2] == 'o') o->out_dir = argv[++i];
      else o->scenarios_dir = argv[++i];
    } else {
      fprintf(stderr, "mmcsim report: unknown argument '%s' (see mmcsim report --help)\n", a);
      *rc = CLI_EXIT_USAGE;
      return -1;
    }
  }
  return 0;
}

int cli_cmd_report(int argc, char** argv) {
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  report_opts o = {.out_dir = "out/report", .scenarios_dir = MMC_SOURCE_DIR "/scenarios", .version = MMC_VERSION,
                   .progress = stderr, .jobs = cpus >= 1 ? (int)cpus : 1};
  int rc = CLI_EXIT_OK;
  const char* own[REPORT_OWN_MAX];
  o.own = own;
  if (parse(argc, argv, &o, own, &rc) != 0) return rc;
  char self[PATH_MAX];
  ssize_t sn = readlink("/proc/self/exe", self, sizeof self - 1);
  if (sn <= 0) {
    fprintf(stderr, "mmcsim report: cannot find this executable (/proc/self/exe): %s\n", strerror(errno));
    return CLI_EXIT_FAIL;
  }
  self[sn] = '\0';
  o.self = self;
  char cmdline[2048];
  cli_command_line(cmdline, sizeof cmdline, argc, argv);
  o.command = cmdline;
  report_outcome out;
  mmc_err e;
  mmc_err_clear(&e);
  if (report_make(&o, &out, &e) != 0) return cli_outputs_end(cli_fail("report", &e), 0);
  printf("%s: %d figures drawn, %d not yet available, %d frames in the strips%s\n", out.index, out.figs_drawn,
         out.figs_not_available, out.frames, out.failures ? " (with failures, see above)" : "");
  return cli_outputs_end(out.failures ? CLI_EXIT_FAIL : CLI_EXIT_OK, 1); /* the page is written */
}
