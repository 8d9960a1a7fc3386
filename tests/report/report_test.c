/* mmcsim report --quick (report/report.c), run as the user runs it:
 *  - exit 0, DIR/index.html written (DIR given relative to the working directory);
 *  - the page is self-contained: no network reference (http:, https:, //),
 *    no script, every src/href relative and pointing at an existing file;
 *  - every image it shows is a valid PNG that is not blank (luminance variance
 *    above 200 grey levels^2, the threshold of tests/render: a one-colour image
 *    is 0, a plot with axes only is below 200);
 *  - every figure of the table (report_figs) is either shown as fig/<id>.png
 *    or listed with the reason ("not yet available: needs ...", or left out
 *    by --quick); the figures whose data the
 *    report makes itself (analyze --plot-data: 4, 5, 7, 8, 9, 10-12, 13, 14;
 *    the flight run: 15, 16; the identification runs' fit.csv: 20, 21) are shown, and those two CSVs
 *    are whole (their header, no temporary left beside them);
 *  - a strip of rendered flight frames, the parameter table, the versions and
 *    the command are on the page.
 * usage: run_report_test MMCSIM */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "report_figs.h"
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

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: run_report_test MMCSIM\n");
    return 2;
  }
  char dir[] = "/tmp/mmc_report_test_XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char out[600], cmd[2048];
  snprintf(out, sizeof out, "%s/report", dir);
  /* a relative --out, as a user types it: the children (gnuplot runs inside the
   * report folder) must resolve it from the caller's directory */
  snprintf(cmd, sizeof cmd, "cd '%s' && '%s' report --quick --out report > stdout.txt 2> stderr.txt", dir, argv[1]);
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

  /* the figure table: shown or a placeholder, never both */
  int nf = 0, shown = 0;
  const report_fig* figs = report_figs(&nf);
  for (int i = 0; i < nf; i++) {
    char src[128], li[256];
    snprintf(src, sizeof src, "src=\"fig/%s.png\"", figs[i].id);
    snprintf(li, sizeof li, "<li class=missing><b>%s</b>", figs[i].label);
    int has_img = strstr(html, src) != NULL, has_li = strstr(html, li) != NULL;
    if (has_img == has_li) fprintf(stderr, "%s: shown %d, placeholder %d\n", figs[i].id, has_img, has_li);
    CHECK(has_img != has_li);
    shown += has_img;
  }
  const char* own[] = {"fig4", "fig5", "fig7", "fig8", "fig9", "fig10_12", "fig13", "fig14", "fig15", "fig16", "fig20", "fig21"};
  for (size_t i = 0; i < sizeof own / sizeof own[0]; i++) {
    char src[128];
    snprintf(src, sizeof src, "src=\"fig/%s.png\"", own[i]);
    if (!strstr(html, src)) fprintf(stderr, "figure %s not shown\n", own[i]);
    CHECK(strstr(html, src) != NULL);
  }
  CHECK(count(html, "<li class=missing>") + shown == nf);
  const char* ident[][2] = {{"identify_inertia", "axis,run,sign,t_s,"}, {"identify_servo", "mass,t_s,"}};
  for (int i = 0; i < 2; i++) {
    char p[800];
    snprintf(p, sizeof p, "%s/data/%s/fit.csv", out, ident[i][0]);
    char* csv = test_slurp(p);
    CHECK(csv != NULL && strncmp(csv, ident[i][1], strlen(ident[i][1])) == 0);
    free(csv);
    snprintf(p, sizeof p, "%s/data/%s/fit.csv.tmp", out, ident[i][0]);
    CHECK(access(p, F_OK) != 0);
  }
  printf("figures shown %d of %d, images on the page %d\n", shown, nf, imgs);

  /* frames: the --quick flight (68 s at 0.25 fps = 18 frames) gives a strip of 8 */
  int frames = count(html, "src=\"frames/flight_steps/frame_");
  CHECK(frames == 8);

  /* tables and provenance */
  CHECK(strstr(html, "<code>I_yy</code></td><td class=n>6.5</td>") != NULL); /* Table 1 of the paper */
  CHECK(strstr(html, "<th>MuJoCo</th><td>2.2.2</td>") != NULL);             /* the Debian package's version */
  CHECK(strstr(html, "mmcsim report --quick --out report") != NULL);
  CHECK(strstr(html, "<th>paper</th><th>analytical</th><th>simulated</th><th>linearised</th>") != NULL);

  free(html);
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return TEST_SUMMARY();
}
