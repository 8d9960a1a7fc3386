/* mmcsim plot LOG.csv [LOG2.csv ...] --y COL[,COL...] [--x COL] [--t0 S --t1 S] [--out FIG.png|.svg|.pdf]
 *
 * The command line of report_plot_make (report/report_plot.h): its options, --help, the line it
 * prints and its exit code. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "mmc_parse.h"
#include "report_plot.h"

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim plot LOG.csv [LOG2.csv ...] --y COL[,COL...] [--x COL] [--t0 S] [--t1 S]\n"
          "                   [--out FIG.png|FIG.svg|FIG.pdf]\n"
          "\n"
          "Overlays columns of one or more logs of `mmcsim run` in one figure (gnuplot): e.g. MMC against\n"
          "rotor control, or z_m = -0.1 against the nominal vehicle:\n"
          "  mmcsim plot out/a/log.csv out/b/log.csv --y pitch_deg,pitch_ref_deg --t0 18 --t1 26\n"
          "\n"
          "  --y COL[,COL...]  the columns drawn (every log must have them; `mmcsim run --help` lists them)\n"
          "  --x COL           the abscissa (default t_s)\n"
          "  --t0 S, --t1 S    the abscissa's range (default: the data's)\n"
          "  --out FIG         the figure; its format is its extension: .png, .svg or .pdf (default plot.png);\n"
          "                    the gnuplot script is kept beside it (FIG.gp)\n"
          "  -h, --help        this text\n"
          "\n"
          "The legend names each run by the scenario and the --set options of the summary.json beside\n"
          "its log; axis units come from the column names (_deg, _m, _rad_s, ...).  Columns of one unit\n"
          "share the left axis, a second unit goes on the right axis (zeros aligned); at most two units.\n"
          "Needs gnuplot (Debian: gnuplot-nox).\n"
          "exit codes: 0 ok, 1 gnuplot failed or a file could not be written, 2 usage (an unknown column:\n"
          "the message lists the log's columns).\n");
}

static int bad(const char* fmt, const char* a) {
  fprintf(stderr, "mmcsim plot: ");
  fprintf(stderr, fmt, a);
  fprintf(stderr, " (see mmcsim plot --help)\n");
  return CLI_EXIT_USAGE;
}

int cli_cmd_plot(int argc, char** argv) {
  const char* logs[REPORT_PLOT_LOGS_MAX];
  report_plot_opts o = {.logs = logs, .x = NULL, .t0 = NAN, .t1 = NAN, .out = "plot.png"};
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return CLI_EXIT_OK;
    }
    if (!strcmp(a, "--y") || !strcmp(a, "--x") || !strcmp(a, "--t0") || !strcmp(a, "--t1") || !strcmp(a, "--out")) {
      if (i + 1 >= argc) return bad("%s needs a value", a);
      const char* v = argv[++i];
      if (!strcmp(a, "--y")) o.y = v;
      else if (!strcmp(a, "--x")) o.x = v;
      else if (!strcmp(a, "--out")) o.out = v;
      else if (mmc_parse_double(v, a[3] == '0' ? &o.t0 : &o.t1) != MMC_PARSE_OK)
        return bad(a[3] == '0' ? "--t0 '%s': expected a number" : "--t1 '%s': expected a number", v);
    } else if (a[0] == '-' && a[1]) {
      return bad("unknown option '%s'", a);
    } else if (o.n_logs == REPORT_PLOT_LOGS_MAX) {
      return bad("too many logs (at most 16; '%s')", a);
    } else {
      logs[o.n_logs++] = a;
    }
  }
  mmc_err e;
  mmc_err_clear(&e);
  if (report_plot_make(&o, &e) != 0) return cli_fail("plot", &e);
  printf("%s\n", o.out);
  return CLI_EXIT_OK;
}
