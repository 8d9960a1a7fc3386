/* mmcsim report --quick (report/report.c), run as the user runs it:
 *  - exit 0, DIR/index.html written (DIR given relative to the working directory);
 *  - the page is self-contained: no network reference (http:, https:, //),
 *    no script, every src/href relative and pointing at an existing file;
 *  - every image it shows is a valid PNG that is not blank (luminance variance
 *    above 200 grey levels^2, the threshold of tests/render: a one-colour image
 *    is 0, a plot with axes only is below 200);
 *  - every figure of the table (report_figs) is drawn and shown as fig/<id>.png, but for the ones
 *    --quick leaves out (k_quick_skips below: the convergence figure), which the page must list as "left out by
 *    --quick"; the identification runs' fit.csv are whole (their header, no temporary left beside
 *    them);
 *  - the quantity table is the JSON it came from: every paper, analytical and simulated cell equals
 *    the value of params/mmc_paper.h, DIR/data/analyze.json and DIR/data/<experiment>.json, printed
 *    as the page prints it (%.5g; a run's steps as their mean, %.4g);
 *  - a strip of rendered flight frames, the parameter table, the versions and
 *    the command are on the page.
 *  - every figure also as SVG and PDF, its number not in the picture (the caption has it); the
 *    twin axes of Figs. 15, 16, 22-23 with their zeros at one height;
 *  - --jobs 2 and --jobs 1 give the same page but for the command and the timings.
 *  - the section "Engine dynamics" (check_engine): its figures in it, its tables as their data have them.
 *  - a kind with parts (--scenario OWN_PARTS, kind convergence: 8 parts) runs as a child per part and
 *    one that merges them: its convergence.csv byte for byte that of `mmcsim run` on its own, the
 *    parts' JSON in data/<name>.parts/, each child's wall and CPU time in the report's log.
 *  - report_spawn_env puts its NAME=VALUE pairs in the child's environment, but not over the caller's
 *    own (check_child_env: what the report's --jobs 2 children get, LP_NUM_THREADS=1);
 *  - in headless chromium (tests/report/browser_check.sh) every image of the page loads and the
 *    console stays empty; the screenshot is kept (SCREENSHOT.png, in the build folder).
 * usage: run_report_test MMCSIM SCREENSHOT.png */
#define _GNU_SOURCE /* memmem */
#define OWN MMC_SOURCE_DIR "/tests/data/short_step.yaml"
#define OWN_PARTS MMC_SOURCE_DIR "/tests/data/convergence_quick.yaml" /* a kind with parts: 8 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cjson/cJSON.h>
#include <math.h>

#include "mmc_paper.h"
#include "mmc_png.h"
#include "report_figs.h"
#include "report_html.h"
#include "test_util.h"

static int count(const char* hay, const char* needle) {
  int n = 0;
  for (const char* p = hay; (p = strstr(p, needle)); p += strlen(needle)) n++;
  return n;
}

/* Check every attr="..." link of the page; returns the number of PNG images. */
static int check_links(const char* html, const char* dir, const char* attr) {
  int pngs = 0;
  char key[16];
  snprintf(key, sizeof key, "%s=\"", attr);
  for (const char* p = html; (p = strstr(p, key)); p++) {
    p += strlen(key);
    const char* e = strchr(p, '"');
    if (!e) break;
    char rel[512];
    size_t n = (size_t)(e - p);
    if (n >= sizeof rel) n = sizeof rel - 1;
    memcpy(rel, p, n);
    rel[n] = '\0';
    if (rel[0] == '#') continue; /* in-page anchor */
    int relative = rel[0] != '/' && !strstr(rel, "://") && strncmp(rel, "//", 2) != 0 && !strchr(rel, ':');
    if (!relative) fprintf(stderr, "not a relative link: %s\n", rel);
    CHECK(relative);
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    struct stat st;
    int ok = stat(path, &st) == 0 && st.st_size > 0;
    if (!ok) fprintf(stderr, "missing: %s\n", path);
    CHECK(ok);
    size_t len = strlen(rel);
    if (len > 4 && !strcmp(rel + len - 4, ".png")) {
      double var = 0;
      int good = report_png_ok(path, 200.0, &var);
      if (!good) fprintf(stderr, "bad or blank PNG %s (variance %.1f)\n", path, var);
      CHECK(good);
      pngs++;
    }
  }
  return pngs;
}

/* The figures `report --quick` does not draw (their experiments are the full report's only), each
 * named: none today (the quick report runs every experiment a figure needs). */
static const char* const k_quick_skips[] = {"convergence", NULL}; /* minutes of runs: the full report only */

static int quick_skip(const char* id) {
  for (int i = 0; k_quick_skips[i]; i++)
    if (!strcmp(k_quick_skips[i], id)) return 1;
  return 0;
}

static cJSON* read_json(const char* dir, const char* name) {
  char p[800];
  snprintf(p, sizeof p, "%s/data/%s.json", dir, name);
  char* t = test_slurp(p);
  cJSON* o = t ? cJSON_Parse(t) : NULL;
  free(t);
  return o;
}

/* The text of cell k (0-based) of a table row "<tr><td>..</td>...</tr>", tags removed, into out. */
static void cell_text(const char* row, int k, char* out, size_t n) {
  const char* p = row;
  out[0] = '\0';
  for (int i = 0; i <= k; i++) {
    p = strstr(p, "<td");
    if (!p) return;
    p = strchr(p, '>') + 1;
  }
  size_t m = 0;
  for (int in_tag = 0; *p && strncmp(p, "</td>", 5) && m + 1 < n; p++) {
    if (*p == '<') {
      in_tag = 1;
      out[m++] = ' '; /* a tag separates words (the <br> before a step cell's range) */
    } else if (*p == '>') {
      in_tag = 0;
    }
    else if (!in_tag) out[m++] = *p;
  }
  out[m] = '\0';
}

/* The mean over the steps of a run's summary of one step metric, as the page computes it. */
static double steps_mean(const cJSON* doc, const char* key) {
  const cJSON* steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
  double sum = 0.0;
  int n = 0;
  const cJSON* st;
  cJSON_ArrayForEach(st, steps) {
    double v = report_json_num(st, key);
    if (!isfinite(v)) continue;
    sum += v;
    n++;
  }
  return n ? sum / n : NAN;
}

static void expect_cell(const char* row, int k, const char* fmt, double v, const char* what) {
  char want[64], got[256];
  if (isnan(v)) return; /* a cell without a value says why (checked by the links and placeholders) */
  snprintf(want, sizeof want, fmt, v);
  cell_text(row, k, got, sizeof got);
  size_t wl = strlen(want); /* the number, then the end of the cell or its note (a step cell's range) */
  int ok = strncmp(got, want, wl) == 0 && !strchr("0123456789.e+-", got[wl] ? got[wl] : 'x');
  if (!ok) fprintf(stderr, "quantity '%s': cell %d is '%s', the JSON says %s\n", what, k, got, want);
  CHECK(ok);
}

/* The quantity table against params/mmc_paper.h, data/analyze.json and the experiments' JSON. */
static void check_quantities(const char* html, const char* dir) {
  const char* t = strstr(html, "<th>quantity</th>");
  CHECK(t != NULL);
  if (!t) return;
  cJSON* an = read_json(dir, "analyze");
  CHECK(an != NULL);
  int n = 0, checked = 0;
  const report_quantity* q = report_quantities(&n);
  const char* row = t;
  for (int i = 0; i < n; i++) {
    row = strstr(row + 1, "<tr><td>");
    CHECK(row != NULL);
    if (!row) break;
    if (q[i].paper != REPORT_NO_PAPER) expect_cell(row, 2, "%.5g", mmc_paper((mmc_paper_id)q[i].paper), q[i].what);
    if (q[i].ana) expect_cell(row, 3, "%.5g", report_json_num(an, q[i].ana) * q[i].ana_scale, q[i].what);
    cJSON* sd = q[i].sim != REPORT_SIM_NONE ? read_json(dir, q[i].sim_doc) : NULL;
    if (sd && q[i].sim == REPORT_SIM_KEY) expect_cell(row, 4, "%.5g", report_json_num(sd, q[i].sim_key), q[i].what);
    if (sd && q[i].sim == REPORT_SIM_STEPS) expect_cell(row, 4, "%.4g", steps_mean(sd, q[i].sim_key), q[i].what);
    cJSON_Delete(sd);
    checked++;
  }
  CHECK(checked == n && n > 10); /* every row of the table was found on the page */
  cJSON_Delete(an);
}

/* Every figure also as SVG and PDF, without its number in the picture (that is the caption's). */
static void check_vectors(const char* dir, const report_fig* figs, int nf) {
  for (int i = 0; i < nf; i++) {
    if (quick_skip(figs[i].id)) continue;
    char p[800];
    snprintf(p, sizeof p, "%s/fig/%s.svg", dir, figs[i].id);
    char* svg = test_slurp(p);
    CHECK(svg && strstr(svg, "<svg"));
    int numbered = svg && (strstr(svg, "Fig. ") || strstr(svg, "Figs. "));
    if (numbered) fprintf(stderr, "%s: the figure's number is in the picture\n", p);
    CHECK(!numbered);
    free(svg);
    snprintf(p, sizeof p, "%s/fig/%s.pdf", dir, figs[i].id);
    char* pdf = test_slurp(p);
    CHECK(pdf && !strncmp(pdf, "%PDF", 4));
    free(pdf);
  }
}

/* A twin-axis figure: its script drawn again prints the ranges gnuplot drew and the data ranges its
 * stats found (y1lo, y1hi, y2lo, y2hi, each with 0 in it); the fraction of each axis below zero is
 * the same (zeros aligned; gnuplot prints 6 significant digits), and where that zero is off the
 * clamped edges (0.05, 0.95) the data of both axes fill the same share of their height, the largest
 * both can have (REPORT_GP_ALIGN_ZERO: neither axis squeezed to keep the other's shape). */
static void check_aligned(const char* dir, const char* id) {
  char cmd[1200];
  snprintf(cmd, sizeof cmd,
           "cd '%s' && gnuplot -e \"fmt='png'\" -e \"set output '/dev/null'\" gp/%s.gp -e 'print GPVAL_Y_MIN, "
           "GPVAL_Y_MAX, GPVAL_Y2_MIN, GPVAL_Y2_MAX, y1lo, y1hi, y2lo, y2hi' 2>&1 | tail -1",
           dir, id);
  FILE* gp = popen(cmd, "r");
  double y[8] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
  CHECK(gp && fscanf(gp, "%lf %lf %lf %lf %lf %lf %lf %lf", &y[0], &y[1], &y[2], &y[3], &y[4], &y[5], &y[6],
                     &y[7]) == 8);
  if (gp) pclose(gp);
  double f1 = -y[0] / (y[1] - y[0]), f2 = -y[2] / (y[3] - y[2]);
  double fill1 = (y[5] - y[4]) / (y[1] - y[0]), fill2 = (y[7] - y[6]) / (y[3] - y[2]);
  printf("%s: zero at %.6f of the left axis, %.6f of the right; the data fill %.4f and %.4f of them\n", id, f1, f2,
         fill1, fill2);
  CHECK(fabs(f1 - f2) < 1e-5);
  CHECK(y[4] >= y[0] && y[5] <= y[1] && y[6] >= y[2] && y[7] <= y[3]); /* the data inside */
  if (f1 > 0.0501 && f1 < 0.9499) CHECK(fabs(fill1 - fill2) < 1e-4); /* 6 printed digits of 4 ranges */
}

/* The plot area (pixels, top row 0) of figure id's script drawn again into gp/<id>.key<k>.png, the
 * key as it is (k 0) or unset (k 1); its last panel's.  0, or -1. */
static int draw_keyed(const char* dir, const char* id, int k, double area[4]) {
  char cmd[1600];
  snprintf(cmd, sizeof cmd,
           "cd '%s' && sed -e \"s|^set output .*|set output 'gp/%s.key%d.png'|\" %s gp/%s.gp > gp/%s.key%d.gp && "
           "gnuplot gp/%s.key%d.gp -e 'print GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX' "
           "2>&1 | tail -1",
           dir, id, k, k ? "-e 's/^set key .*/unset key/'" : "", id, id, k, id, k);
  FILE* gp = popen(cmd, "r");
  int n = gp ? fscanf(gp, "%lf %lf %lf %lf", &area[0], &area[1], &area[2], &area[3]) : 0;
  if (gp) pclose(gp);
  return n == 4 ? 0 : -1;
}

/* A figure whose key stands outside the plot: drawn with its key and without it, the plot area (its
 * last panel's) is the same (the margins fixed) and not one pixel inside it differs, 2 px in from the
 * border (the antialiased edge); outside it they do differ (the key is drawn, so the check can fail). */
static void check_key_outside(const char* dir, const char* id) {
  double a[2][4];
  CHECK(draw_keyed(dir, id, 0, a[0]) == 0 && draw_keyed(dir, id, 1, a[1]) == 0);
  for (int i = 0; i < 4; i++) CHECK(fabs(a[0][i] - a[1][i]) < 1e-9);
  unsigned char* rgb[2] = {NULL, NULL};
  int w[2] = {0, 0}, h[2] = {0, 0};
  char p[1200], err[512];
  for (int k = 0; k < 2; k++) {
    snprintf(p, sizeof p, "%s/gp/%s.key%d.png", dir, id, k);
    CHECK(mmc_png_read_rgb(p, &rgb[k], &w[k], &h[k], err, sizeof err) == 0);
  }
  long inside = 0, outside = 0;
  if (rgb[0] && rgb[1] && w[0] == w[1] && h[0] == h[1]) {
    int x0 = (int)a[0][0] + 2, x1 = (int)a[0][1] - 2, r0 = h[0] - (int)a[0][3] + 2, r1 = h[0] - (int)a[0][2] - 2;
    for (int r = 0; r < h[0]; r++)
      for (int x = 0; x < w[0]; x++) {
        size_t o = 3 * ((size_t)r * (size_t)w[0] + (size_t)x);
        if (!memcmp(rgb[0] + o, rgb[1] + o, 3)) continue;
        if (x >= x0 && x <= x1 && r >= r0 && r <= r1) inside++;
        else outside++;
      }
  }
  printf("%s: the key changes %ld pixels outside the plot area, %ld inside\n", id, outside, inside);
  CHECK(w[0] == w[1] && h[0] == h[1] && inside == 0 && outside > 0);
  free(rgb[0]);
  free(rgb[1]);
}

/* One's own scenario (--scenario OWN, a 5 s flight with a 5 deg roll step at 1 s): its section with
 * how it ended, its step table, the figure of its log (PNG not blank, SVG, PDF; the stops of its own
 * run, dl = 0.25 m in models/mmc_quad.xml) and its frames (5 s at 0.25 fps: 2 frames, t = 0 and 4 s). */
static void check_own(const char* html, const char* dir) {
  char want[1200];
  snprintf(want, sizeof want, "<h3 id=\"own_short_step\"><code>%s</code></h3>\n<p>status: <b>ok</b>", OWN);
  const char* sec = strstr(html, want);
  CHECK(sec != NULL && strstr(html, "<h2 id=own>") < sec);
  if (!sec) return;
  CHECK(strstr(sec, "0 -&gt; 5 deg") != NULL); /* the step's row of its table (the run's stderr) */
  CHECK(strstr(sec, "<img src=\"fig/own_short_step.png\"") != NULL);
  CHECK(strstr(sec, "<b>Fig. S1.</b>") != NULL);
  CHECK(count(sec, "src=\"frames/own_short_step/frame_") == 2);
  CHECK(strstr(html, "src=\"frames/own_short_step/") > sec); /* in its section, not in the kinds' strips */
  char p[800];
  double var = 0;
  snprintf(p, sizeof p, "%s/fig/own_short_step.png", dir);
  CHECK(report_png_ok(p, 200.0, &var));
  const char* ext[] = {"svg", "pdf"};
  for (int i = 0; i < 2; i++) {
    snprintf(p, sizeof p, "%s/fig/own_short_step.%s", dir, ext[i]);
    char* t = test_slurp(p);
    CHECK(t && (strstr(t, "<svg") || !strncmp(t, "%PDF", 4)));
    free(t);
  }
  snprintf(p, sizeof p, "%s/gp/own_short_step.gp", dir);
  char* gp = test_slurp(p);
  CHECK(gp && strstr(gp, "\ndl_m = 0.25\n") && strstr(gp, "f = 'data/own_short_step/log.csv'"));
  free(gp);
}

/* The section "Engine dynamics": its three figures inside it (between its heading and the frames'), the
 * sweep's table as its cases.csv has it (%.5g), the simulated critical gains within the bisection's
 * bracket of the analysis, the step table as the runs' JSON has it, and what the physics says of it. */
static void check_engine(const char* html, const char* dir) {
  const char* sec = strstr(html, "<h2 id=engine>Engine dynamics</h2>");
  const char* end = strstr(html, "<h2 id=frames>");
  CHECK(sec && end && sec < end && strstr(html, "<a href=\"#engine\">"));
  if (!sec || !end) return;
  const char* ids[] = {"engine_margins", "engine_critical", "engine_steps"};
  for (int i = 0; i < 3; i++) {
    char src[96];
    snprintf(src, sizeof src, "<img src=\"fig/%s.png\"", ids[i]);
    const char* at = strstr(html, src);
    CHECK(at && at > sec && at < end); /* in its section, not among the other figures */
  }
  /* the sweep's rows: controller, T_r, simulated, analytical */
  char p[800], line[1024];
  snprintf(p, sizeof p, "%s/data/sweep_engine_lag_report/cases.csv", dir);
  FILE* f = fopen(p, "r");
  CHECK(f && fgets(line, sizeof line, f) && !strncmp(line, "case,controller,T_r,status,kp_crit_sim,", 39));
  const char* row = strstr(sec, "<th>simulated vs analytical</th>");
  CHECK(row != NULL);
  int n = 0;
  double mmc_lo = INFINITY, mmc_hi = -INFINITY;
  while (f && row && fgets(line, sizeof line, f)) {
    char ctl[16], status[16];
    double T_r, sim, ana, rel;
    int k;
    CHECK(sscanf(line, "%d,%15[^,],%lf,%15[^,],%lf,%lf,%lf", &k, ctl, &T_r, status, &sim, &ana, &rel) == 7);
    row = strstr(row + 1, "<tr><td>");
    CHECK(row && row < end);
    if (!row) break;
    char cell[64];
    cell_text(row, 0, cell, sizeof cell);
    CHECK(!strcmp(cell, ctl));
    expect_cell(row, 1, "%.5g", T_r, "engine sweep: T_r");
    expect_cell(row, 3, "%.5g", sim, "engine sweep: simulated");
    expect_cell(row, 4, "%.5g", ana, "engine sweep: analytical");
    CHECK(!strcmp(status, "ok"));
    /* bisected to rel_tol 1 % (the case's bracket), plus 0.5 % for the integration step and the
     * near-hover linearisation of the analysis (measured: within 0.3 %): within 1.5 % of it */
    CHECK(fabs(sim - ana) < 0.015 * ana && fabs(rel - (sim - ana) / ana) < 1e-6);
    if (!strcmp(ctl, "mmc")) mmc_lo = fmin(mmc_lo, sim), mmc_hi = fmax(mmc_hi, sim);
    n++;
  }
  if (f) fclose(f);
  CHECK(n == 6);
  CHECK(mmc_hi - mmc_lo <= 0.01 * mmc_lo); /* the mass loop (38) contains no T_r: one bracket at every T_r */
  /* the steps: each run's (mmc) and its compare's (rotor) rows, as the JSON has them */
  const char* runs[] = {"engine_step", "engine_step_lag", "engine_step_combustion"};
  double rise[3][2], settle[3][2];
  row = strstr(sec, "<th>wrong-way start [% of step]</th>");
  CHECK(row != NULL);
  for (int r = 0; r < 3 && row; r++) {
    cJSON* doc = read_json(dir, runs[r]);
    CHECK(doc != NULL);
    for (int c = 0; c < 2 && doc; c++) {
      cJSON* x = c ? cJSON_GetObjectItemCaseSensitive(doc, "compare") : doc;
      cJSON* ctl = cJSON_GetObjectItemCaseSensitive(x, "controller");
      CHECK(cJSON_IsString(ctl) && !strcmp(ctl->valuestring, c ? "rotor" : "mmc"));
      cJSON* steps = cJSON_GetObjectItemCaseSensitive(x, "steps");
      CHECK(cJSON_GetArraySize(steps) == 2);
      cJSON* st;
      int i = 0;
      cJSON_ArrayForEach(st, steps) {
        row = strstr(row + 1, "<tr><td>");
        CHECK(row && row < end);
        if (!row) break;
        char cell[64];
        cell_text(row, 1, cell, sizeof cell);
        CHECK(!strcmp(cell, c ? "rotor" : "mmc"));
        expect_cell(row, 3, "%.5g", report_json_num(st, "rise_time_s"), "engine steps: rise");
        expect_cell(row, 4, "%.5g", report_json_num(st, "overshoot_pct"), "engine steps: overshoot");
        expect_cell(row, 5, "%.5g", report_json_num(st, "settling_time_s"), "engine steps: settling");
        expect_cell(row, 6, "%.5g", report_json_num(st, "ss_error"), "engine steps: steady error");
        if (i++ == 0) {
          rise[r][c] = report_json_num(st, "rise_time_s");
          settle[r][c] = report_json_num(st, "settling_time_s");
        }
      }
    }
    cJSON_Delete(doc);
  }
  /* the masses do not see the engine's lags (their loop has no rotor): the same rise within 0.1 % (the
   * height loop's coupling through the rotors moved it by 8e-5, measured); the rotors' settling is longer with them */
  CHECK(fabs(rise[1][0] - rise[0][0]) < 1e-3 * rise[0][0]);
  CHECK(settle[1][1] > settle[0][1]);
  printf("engine steps: masses rise %.4f / %.4f s, rotors settle %.3f / %.3f s (paper engine / lags)\n", rise[0][0],
         rise[1][0], settle[0][1], settle[1][1]);
}

/* The kind with parts: its 8 parts' files, their lines in the log (stderr.txt of the report, in the
 * folder above dir), its CSV the same as one `mmcsim run` of the file writes. */
static void check_parts(const char* mmcsim, const char* dir) {
  char p[900], cmd[2400];
  for (int k = 0; k < 8; k++) {
    snprintf(p, sizeof p, "%s/data/own_convergence_quick.parts/part_%d.json", dir, k);
    char* t = test_slurp(p);
    CHECK(t && strstr(t, "\"kind\":\t\"convergence\""));
    free(t);
  }
  snprintf(p, sizeof p, "%s/../stderr.txt", dir);
  char* log = test_slurp(p);
  CHECK(log && strstr(log, "done own_convergence_quick part 0 of 8: exit 0, ") &&
        strstr(log, " s CPU\n") && strstr(log, "done own_convergence_quick: its 8 parts merged: exit 0"));
  free(log);
  snprintf(cmd, sizeof cmd, "'%s' run '%s' --jobs 1 --out '%s/../whole' > /dev/null 2>&1 && cmp '%s/../whole/convergence.csv' "
           "'%s/data/own_convergence_quick/convergence.csv'", mmcsim, OWN_PARTS, dir, dir, dir);
  CHECK(system(cmd) == 0);
}

/* Bad --scenario files: refused before anything is made (exit 2, no report folder). */
static void check_own_refused(const char* mmcsim, const char* dir) {
  const char* bad[] = {"--scenario /nonexistent/none.yaml", "--scenario '" OWN "' --scenario '" OWN "'",
                       "--scenario '" MMC_SOURCE_DIR "/tests/report/report_test.c'"};
  for (int i = 0; i < 3; i++) {
    char cmd[2400], out[700];
    snprintf(out, sizeof out, "%s/refused%d", dir, i);
    snprintf(cmd, sizeof cmd, "'%s' report --quick %s --out '%s' 2> '%s.txt'", mmcsim, bad[i], out, out);
    int rc = system(cmd);
    CHECK(WIFEXITED(rc) && WEXITSTATUS(rc) == 2);
    struct stat sb;
    CHECK(stat(out, &sb) != 0); /* nothing made */
    snprintf(cmd, sizeof cmd, "%s.txt", out);
    char* msg = test_slurp(cmd);
    CHECK(msg && (strstr(msg, "none.yaml") || strstr(msg, "both would be") || strstr(msg, "report_test.c")));
    free(msg);
  }
}

/* text without what differs from one run to the next: the lines with a wall time (the
 * experiments' tables and their progress lines), the date and the command of the page, the last
 * column of a convergence table's rows (each run's wall time), in place. */
/* A child's environment through report_spawn_env: "LP_NUM_THREADS=1" when the caller has none, the
 * caller's own value when it has one; no pairs, the variable as the caller has it (unset). */
static void check_child_env(const char* dir) {
  static const char* const one[] = {"LP_NUM_THREADS=1", NULL};
  char* argv[] = {"sh", "-c", "printf '[%s]' \"${LP_NUM_THREADS-unset}\"", NULL};
  const char* cases[][3] = {{NULL, "1", "[1]"}, {"3", "1", "[3]"}, {NULL, NULL, "[unset]"}};
  char path[700];
  snprintf(path, sizeof path, "%s/child_env.txt", dir);
  for (int k = 0; k < 3; k++) {
    if (cases[k][0]) setenv("LP_NUM_THREADS", cases[k][0], 1);
    else unsetenv("LP_NUM_THREADS");
    report_child c;
    mmc_err e;
    mmc_err_clear(&e);
    CHECK(report_spawn_env(&c, argv, cases[k][1] ? one : NULL, NULL, path, NULL, &e) == 0);
    CHECK(report_wait(&c, &e) == 0);
    char* got = test_slurp(path);
    CHECK(got && !strcmp(got, cases[k][2]));
    printf("child env: caller %s, pairs %s: the child has %s\n", cases[k][0] ? cases[k][0] : "unset",
           cases[k][1] ? "LP_NUM_THREADS=1" : "none", got ? got : "(nothing)");
    free(got);
  }
  unsetenv("LP_NUM_THREADS");
}

static void untimed(char* text) {
  char* w = text;
  for (char* r = text; *r;) {
    char* nl = strchr(r, '\n');
    size_t n = nl ? (size_t)(nl - r + 1) : strlen(r);
    int timed = (memmem(r, n, " wall", 5) || memmem(r, n, "<th>date (UTC)</th>", 19) ||
                 memmem(r, n, "<th>command</th>", 16) || memmem(r, n, "wall_s", 6));
    if (!timed) {
      memmove(w, r, n);
      /* a convergence table's row ends with its run's wall time: cut */
      size_t k = n;
      if (!strncmp(w, "  euler ", 8) || !strncmp(w, "  rk4 ", 6)) {
        size_t e = k > 0 && w[k - 1] == '\n' ? k - 1 : k, b = e;
        while (b > 0 && (w[b - 1] == '.' || (w[b - 1] >= '0' && w[b - 1] <= '9'))) b--;
        if (b < e && b > 0 && w[b - 1] == ' ') {
          while (b > 0 && w[b - 1] == ' ') b--; /* and its padding (%8.2f: the number's width varies) */
          memmove(w + b, w + e, k - e);
          k = b + (k - e);
        }
      }
      w += k;
    }
    r += n;
  }
  *w = '\0';
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: run_report_test MMCSIM SCREENSHOT.png\n");
    return 2;
  }
  char dir[] = "/tmp/mmc_report_test_XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char out[600], cmd[2048];
  snprintf(out, sizeof out, "%s/report", dir);
  /* a relative --out, as a user types it: the children (gnuplot runs inside the
   * report folder) must resolve it from the caller's directory */
  snprintf(cmd, sizeof cmd,
           "cd '%s' && '%s' report --quick --jobs 2 --scenario '%s' --scenario '%s' --out report > stdout.txt 2> stderr.txt",
           dir, argv[1], OWN, OWN_PARTS);
  int rc = system(cmd);
  if (rc != 0) {
    snprintf(cmd, sizeof cmd, "cat '%s/stderr.txt' >&2", dir);
    if (system(cmd) != 0) fprintf(stderr, "(no stderr)\n");
  }
  CHECK(rc == 0);

  char index[700];
  snprintf(index, sizeof index, "%s/index.html", out);
  char* html = test_slurp(index);
  CHECK(html != NULL);
  if (!html) return TEST_SUMMARY();

  /* self-contained */
  CHECK(!strstr(html, "http:") && !strstr(html, "https:"));
  CHECK(!strstr(html, "<script") && !strstr(html, "@import") && !strstr(html, "url("));
  CHECK(strstr(html, "<!DOCTYPE html>") == html && strstr(html, "</html>"));

  int imgs = check_links(html, out, "src");
  check_links(html, out, "href");
  CHECK(imgs == count(html, "<img "));

  /* the figure table: every figure drawn, but for the named --quick skips, which the page lists */
  int nf = 0, shown = 0;
  const report_fig* figs = report_figs(&nf);
  for (int i = 0; i < nf; i++) {
    char src[128], li[256];
    snprintf(src, sizeof src, "src=\"fig/%s.png\"", figs[i].id);
    snprintf(li, sizeof li, "<li class=missing><b>%s</b>", figs[i].label);
    int has_img = strstr(html, src) != NULL, has_li = strstr(html, li) != NULL;
    if (quick_skip(figs[i].id)) {
      const char* at = strstr(html, li);
      CHECK(!has_img && at && strstr(at, "left out by --quick") && strstr(at, "left out by --quick") < strstr(at, "</li>"));
    } else {
      if (!has_img || has_li) fprintf(stderr, "%s: shown %d, placeholder %d\n", figs[i].id, has_img, has_li);
      CHECK(has_img && !has_li);
    }
    shown += has_img;
  }
  CHECK(count(html, "<li class=missing>") + shown == nf);
  check_quantities(html, out);
  const char* ident[][2] = {{"identify_inertia", "axis,run,sign,t_s,"}, {"identify_servo", "mass,t_s,"}};
  for (int i = 0; i < 2; i++) {
    char p[800];
    snprintf(p, sizeof p, "%s/data/%s/fit.csv", out, ident[i][0]);
    char* csv = test_slurp(p);
    CHECK(csv != NULL && strncmp(csv, ident[i][1], strlen(ident[i][1])) == 0);
    free(csv);
    snprintf(p, sizeof p, "%s/data/%s", out, ident[i][0]); /* no temporary left (util/mmc_fs.h's names) */
    DIR* d = opendir(p);
    CHECK(d != NULL);
    for (struct dirent* de; d && (de = readdir(d));) CHECK(strstr(de->d_name, ".incomplete-") == NULL);
    if (d) closedir(d);
  }
  printf("figures shown %d of %d, images on the page %d\n", shown, nf, imgs);

  /* frames: the --quick flight (68 s at 0.25 fps = 18 frames) gives a strip of 8 */
  int frames = count(html, "src=\"frames/flight_steps/frame_");
  CHECK(frames == 8);

  /* tables and provenance */
  CHECK(strstr(html, "<code>I_yy</code></td><td class=n>6.5</td>") != NULL); /* Table 1 of the paper */
  CHECK(strstr(html, "<th>MuJoCo</th><td>2.2.2</td>") != NULL);             /* the Debian package's version */
  CHECK(strstr(html, "mmcsim report --quick --jobs 2 --scenario") != NULL);
  check_own(html, out);
  check_engine(html, out);
  check_parts(argv[1], out);
  check_own_refused(argv[1], dir);
  check_child_env(dir);
  CHECK(strstr(html, "<th>paper</th><th>analytical</th><th>simulated</th><th>linearised</th>") != NULL);

  /* in a real browser: every image loads, nothing on the console; the screenshot kept */
  remove(argv[2]);
  snprintf(cmd, sizeof cmd, "'%s/tests/report/browser_check.sh' '%s' '%s'", MMC_SOURCE_DIR, out, argv[2]);
  CHECK(system(cmd) == 0);
  double shot_var = 0;
  CHECK(report_png_ok(argv[2], 200.0, &shot_var)); /* the page's top: headings, tables, text */
  check_vectors(out, figs, nf);
  check_aligned(out, "fig15");
  check_aligned(out, "fig16");
  check_aligned(out, "fig22_23"); /* its last panel, pitch */
  check_aligned(out, "hybrid");   /* the masses' mean all below zero, the pitch and rotors around it */
  check_aligned(out, "adaptive");
  /* the figures whose keys covered curves inside the plot (the last panel of a multiplot: fig7's
   * crossover, fig17_18's masses against their stops, fig20's residuals, fig22_23's pitch) */
  const char* outside[] = {"fig7",     "fig8",   "fig15",    "fig16",        "fig17_18",      "fig20",
                           "fig22_23", "hybrid", "adaptive", "engine_steps", "own_short_step"};
  for (size_t i = 0; i < sizeof outside / sizeof outside[0]; i++) check_key_outside(out, outside[i]);

  /* one experiment at a time: the same page, but for the command and the timings */
  snprintf(cmd, sizeof cmd,
           "mkdir '%s/serial' && cd '%s/serial' && '%s' report --quick --jobs 1 --scenario '%s' --scenario '%s' --out report "
           "> stdout.txt 2> stderr.txt",
           dir, dir, argv[1], OWN, OWN_PARTS);
  CHECK(system(cmd) == 0);
  snprintf(index, sizeof index, "%s/serial/report/index.html", dir);
  char* html1 = test_slurp(index);
  CHECK(html1 != NULL);
  if (html1) {
    /* a long run's progress lines (one every 5 s of wall time) are the stderr file's, not the page's */
    CHECK(strstr(html, " s simulated (") == NULL && strstr(html1, " s simulated (") == NULL);
    untimed(html);
    untimed(html1);
    int same = !strcmp(html, html1);
    if (!same) {
      size_t k = 0;
      while (html[k] && html[k] == html1[k]) k++;
      while (k > 0 && html[k - 1] != '\n') k--;
      fprintf(stderr, "index.html with --jobs 1 and --jobs 2 differ beyond the timings, from:\n%.300s\n-- and --\n%.300s\n",
              html + k, html1 + k);
    }
    CHECK(same);
  }
  free(html1);
  free(html);
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return TEST_SUMMARY();
}
