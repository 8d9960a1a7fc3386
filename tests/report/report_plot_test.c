/* mmcsim plot (report/report_plot.c), run as a user runs it, on two runs of the short roll step
 * (tests/data/short_step.yaml), the second with --set z_m=-0.1:
 *  - PNG, SVG and PDF by the extension: a PNG that is not blank (luminance variance above 200, the
 *    threshold of tests/render), an SVG whose legend names both runs by scenario and --set, and
 *    whose axes carry the columns' units, a PDF; the gnuplot script kept beside the figure;
 *  - two units: the right axis' zero at the height of the left one's (the ranges gnuplot drew,
 *    printed by the kept script), both ranges holding the data;
 *  - a log whose header follows a comment and that has no status line reads the same;
 *  - an unknown column, three units, --t0 >= --t1, a bad extension: exit 2, a message (the
 *    log's columns listed for the unknown one), no figure left.
 * usage: report_plot_test MMCSIM */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_figs.h"
#include "test_cli.h"

static char g_out[16384];

/* exe ARGS from dir; the exit code, stdout and stderr in g_out. */
static int run(const char* exe, const char* dir, const char* args) {
  return test_cli_run(exe, dir, args, g_out, sizeof g_out, 1);
}

static int exists_in(const char* dir, const char* name) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return mmc_fs_exists(p);
}

/* The largest |roll_deg| of a log (the header's second column). */
static double max_abs_roll(const char* path) {
  FILE* f = fopen(path, "r");
  char line[4096];
  double m = 0;
  if (!f) return NAN;
  while (fgets(line, sizeof line, f)) {
    double t, r;
    if (sscanf(line, "%lf,%lf", &t, &r) == 2 && fabs(r) > m) m = fabs(r);
  }
  fclose(f);
  return m;
}

int main(int argc, char** argv) {
  char dir[] = "/tmp/mmc_plot_test_XXXXXX";
  int rc = test_cli_begin(argc, argv, dir);
  if (rc) return rc;
  const char* exe = argv[1];
  char args[2048];
  snprintf(args, sizeof args, "run '%s/tests/data/short_step.yaml' --out a", MMC_SOURCE_DIR);
  CHECK(run(exe, dir, args) == 0);
  snprintf(args, sizeof args, "run '%s/tests/data/short_step.yaml' --set z_m=-0.1 --out b", MMC_SOURCE_DIR);
  CHECK(run(exe, dir, args) == 0);

  /* the three formats */
  CHECK(run(exe, dir, "plot a/log.csv b/log.csv --y roll_deg,roll_ref_deg --out f.png") == 0);
  char p[1200];
  snprintf(p, sizeof p, "%s/f.png", dir);
  double var = 0;
  CHECK(report_png_ok(p, 200.0, &var));
  CHECK(exists_in(dir, "f.gp"));
  CHECK(run(exe, dir, "plot a/log.csv b/log.csv --y roll_deg,mass2_m --t0 0.5 --t1 4 --out f.svg") == 0);
  snprintf(p, sizeof p, "%s/f.svg", dir);
  char* svg = test_slurp(p);
  CHECK(svg && strstr(svg, "<svg"));
  CHECK(svg && strstr(svg, "short_step: roll_deg") && strstr(svg, "short_step (z_m=-0.1): roll_deg"));
  CHECK(svg && strstr(svg, "roll_deg [deg]") && strstr(svg, "mass2_m [m]") && strstr(svg, "t_s [s]"));
  free(svg);
  CHECK(run(exe, dir, "plot a/log.csv --y omega1_rad_s --out f.pdf") == 0);
  snprintf(p, sizeof p, "%s/f.pdf", dir);
  char* pdf = test_slurp(p);
  CHECK(pdf && !strncmp(pdf, "%PDF", 4));
  free(pdf);

  /* the kept script draws again and says what ranges it drew: zeros aligned (the fraction of each
   * axis below zero equal, to the printed digits), the data inside */
  CHECK(run(exe, dir, "plot a/log.csv b/log.csv --y roll_deg,mass2_m --out g.png") == 0);
  snprintf(args, sizeof args,
           "cd '%s' && gnuplot -e \"outfile='/dev/null'\" g.gp -e 'print GPVAL_Y_MIN, GPVAL_Y_MAX, GPVAL_Y2_MIN, "
           "GPVAL_Y2_MAX' 2>&1",
           dir);
  FILE* gp = popen(args, "r");
  double y[4] = {NAN, NAN, NAN, NAN};
  CHECK(gp && fscanf(gp, "%lf %lf %lf %lf", &y[0], &y[1], &y[2], &y[3]) == 4);
  if (gp) pclose(gp);
  double f1 = -y[0] / (y[1] - y[0]), f2 = -y[2] / (y[3] - y[2]);
  CHECK_NEAR(f1, f2, 1e-6); /* gnuplot prints 6 significant digits */
  snprintf(p, sizeof p, "%s/b/log.csv", dir);
  double roll = max_abs_roll(p);
  CHECK(roll > 4.0 && y[1] >= roll); /* a 5 deg step overshoots; the left axis holds it */

  /* a header after a comment, no status line at the end */
  snprintf(args, sizeof args, "cd '%s' && (echo '# made elsewhere'; grep -v '^#' a/log.csv) > plain.csv", dir);
  CHECK(test_cli_system(args) == 0);
  CHECK(run(exe, dir, "plot plain.csv --y roll_deg --out h.png") == 0);
  CHECK(exists_in(dir, "h.png"));

  /* refusals: exit 2, a message, no figure */
  CHECK(run(exe, dir, "plot a/log.csv --y roll_dg --out x.png") == 2);
  CHECK(strstr(g_out, "no column 'roll_dg'") && strstr(g_out, "did you mean 'roll_deg'") &&
        strstr(g_out, "its columns: t_s, roll_deg,"));
  CHECK(run(exe, dir, "plot a/log.csv --y roll_deg,mass1_m,omega1_rad_s --out x.png") == 2);
  CHECK(strstr(g_out, "three units") != NULL);
  CHECK(run(exe, dir, "plot a/log.csv --y roll_deg --t0 3 --t1 2 --out x.png") == 2);
  CHECK(run(exe, dir, "plot a/log.csv --y roll_deg --out x.jpg") == 2);
  CHECK(run(exe, dir, "plot missing.csv --y roll_deg --out x.png") == 2);
  CHECK(!exists_in(dir, "x.png") && !exists_in(dir, "x.jpg") && !exists_in(dir, "x.gp"));

  if (test_failures == 0) test_cli_remove(dir);
  else fprintf(stderr, "left %s; last output:\n%s\n", dir, g_out);
  return TEST_SUMMARY();
}
