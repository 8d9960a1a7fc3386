/* mmcsim view in a window, under a virtual X server (xvfb-run; skipped, exit 77, with a message
 * when it is not installed: CI installs it, scripts/deps.sh).  On tests/data/short_step.yaml (level
 * hover, a 5 deg roll step at 1 s, rise ~0.9 s):
 *  - screenshots at t = 0.5 s and t = 3 s (--quit-after: the simulated time, so the pictures do
 *    not depend on the machine's speed), HUD off: each is not blank (luminance variance above 200,
 *    the frames' test of render/), and the roll step shows: at the chase distance (5 m, 45 deg
 *    field of view, 640x480: about 116 px per metre) the 0.84 m arms tilted 5 deg move their tips
 *    by ~8 px, so hundreds of pixels change; a second screenshot at 0.5 s is the same picture
 *    within 1 % of its pixels (the same state, the camera placed on the vehicle every frame);
 *  - with the HUD, the picture differs from the one without (the text is drawn);
 *  - nobody touching the keys: the log of `view --out DIR --quit-after 100` (past the 5 s end) is
 *    byte for byte the log of `mmcsim run` (cmp), and its summary.json is run's but for the wall
 *    times (`performance`) and the log's path (`log`): the same steps, hold, status, parameters;
 *    the same on tests/data/adaptive_compare.yaml (controller adaptive, a compare: run with mmc):
 *    DIR/compare/log.csv byte for byte too, the summary's adaptive and compare objects equal;
 *  - a bad option (--quit-after -1) is refused with exit 2 before any window opens.
 * Under ASan the window's process runs without the leak check (XVFB below).
 * usage: view_window_test MMCSIM */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "mmc_png.h"
#include "test_util.h"

#define SCEN MMC_SOURCE_DIR "/tests/data/short_step.yaml"
/* In ASan builds the window's process is not leak-checked: Mesa's GLX driver (swrast_dri, LLVM) keeps
 * ~240 bytes it never frees, reported at exit from a driver already unloaded (no module to suppress
 * by name).  view_keys checks the viewer's own code (keys, the pull hook) under LeakSanitizer. */
#define XVFB "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" xvfb-run -a -s '-screen 0 1280x1024x24' "

static const char* g_mmcsim;
static char g_dir[] = "/tmp/mmc_view_test_XXXXXX";

static int sh(const char* cmd) {
  int rc = system(cmd);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* A screenshot at simulated time t_s into DIR/name; 0 on success. */
static int shot(const char* name, double t_s, const char* extra) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           XVFB "'%s' view '%s' --size 640x480 --screenshot '%s/%s' --quit-after %g %s 2> '%s/%s.err'", g_mmcsim,
           SCEN, g_dir, name, t_s, extra, g_dir, name);
  int rc = sh(cmd);
  if (rc != 0) {
    snprintf(cmd, sizeof cmd, "cat '%s/%s.err' >&2", g_dir, name);
    if (sh(cmd) != 0) fprintf(stderr, "(no stderr)\n");
  }
  return rc;
}

typedef struct img {
  unsigned char* rgb;
  int w, h;
} img;

static int load(img* im, const char* name) {
  char p[700], err[600];
  snprintf(p, sizeof p, "%s/%s", g_dir, name);
  im->rgb = NULL;
  if (mmc_png_read_rgb(p, &im->rgb, &im->w, &im->h, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return -1;
  }
  return 0;
}

/* Pixels whose colour differs by more than 30 grey levels in a channel (not the encoder's noise). */
static long differing(const img* a, const img* b) {
  if (a->w != b->w || a->h != b->h) return -1;
  long n = 0;
  for (long i = 0; i < (long)a->w * a->h; i++)
    for (int c = 0; c < 3; c++)
      if (abs((int)a->rgb[3 * i + c] - (int)b->rgb[3 * i + c]) > 30) {
        n++;
        break;
      }
  return n;
}

/* Nobody at the keys: `view SCENARIO --out DIR/NAME_view --quit-after 100` (past the end) writes
 * what `run SCENARIO --out DIR/NAME_run` writes: log.csv byte for byte (cmp), compare/log.csv too
 * when the scenario has a compare: run, summary.json the same but for the wall times
 * (`performance`) and the logs' paths (`log`, compare.log), with n_steps steps; with
 * adaptive_compare, run's summary has the adaptive and compare objects and the tables run prints
 * for them (the adaptive controller's, the comparison's) are in the viewer's output too. */
static void same_as_run(const char* scen, const char* name, int n_steps, int adaptive_compare) {
  char cmd[4096];
  snprintf(cmd, sizeof cmd,
           XVFB "'%s' view '%s' --size 320x240 --out '%s/%s_view' --quit-after 100 > '%s/%s_view.out' 2> "
                "'%s/%s_view.err' && '%s' run '%s' --out '%s/%s_run' > '%s/%s_run.out' 2>&1 && cmp '%s/%s_view/log.csv' "
                "'%s/%s_run/log.csv'",
           g_mmcsim, scen, g_dir, name, g_dir, name, g_dir, name, g_mmcsim, scen, g_dir, name, g_dir, name, g_dir,
           name, g_dir, name);
  int rc = sh(cmd);
  if (rc != 0) {
    snprintf(cmd, sizeof cmd, "cat '%s/%s_view.err' >&2", g_dir, name);
    if (sh(cmd) != 0) fprintf(stderr, "(no stderr)\n");
  }
  CHECK(rc == 0);
  snprintf(cmd, sizeof cmd, "grep -q 'mmcsim view: ok' '%s/%s_view.err'", g_dir, name);
  CHECK(sh(cmd) == 0);
  cJSON* js[2] = {NULL, NULL};
  const char* sub[2] = {"view", "run"};
  for (int i = 0; i < 2; i++) {
    char p[700];
    snprintf(p, sizeof p, "%s/%s_%s/summary.json", g_dir, name, sub[i]);
    char* t = test_slurp(p);
    js[i] = t ? cJSON_Parse(t) : NULL;
    free(t);
    CHECK(js[i] != NULL);
    cJSON_DeleteItemFromObjectCaseSensitive(js[i], "performance"); /* wall times */
    cJSON_DeleteItemFromObjectCaseSensitive(js[i], "log");         /* DIR/NAME_view/log.csv, DIR/NAME_run/log.csv */
    cJSON_DeleteItemFromObjectCaseSensitive(cJSON_GetObjectItemCaseSensitive(js[i], "compare"), "log");
  }
  CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(js[0], "steps")) == n_steps);
  int compared = cJSON_GetObjectItemCaseSensitive(js[1], "compare") != NULL;
  int adaptive = cJSON_GetObjectItemCaseSensitive(js[1], "adaptive") != NULL;
  CHECK(compared == adaptive_compare && adaptive == adaptive_compare);
  if (compared) { /* the compare: run's log, flown headless after the window */
    snprintf(cmd, sizeof cmd, "cmp '%s/%s_view/compare/log.csv' '%s/%s_run/compare/log.csv'", g_dir, name, g_dir, name);
    CHECK(sh(cmd) == 0);
  }
  if (adaptive) {
    snprintf(cmd, sizeof cmd, "grep -q '^adaptive: ' '%s/%s_view.out'", g_dir, name);
    CHECK(sh(cmd) == 0);
  }
  if (compared) {
    snprintf(cmd, sizeof cmd, "grep -q '^compare: ' '%s/%s_view.out'", g_dir, name);
    CHECK(sh(cmd) == 0);
  }
  int same = js[0] && js[1] && cJSON_Compare(js[0], js[1], 1);
  if (!same) fprintf(stderr, "%s: the summary.json of view and of run differ beyond performance and log\n", name);
  CHECK(same);
  printf("%s: view --out writes run's log%s and summary%s\n", name, compared ? ", compare/log.csv" : "",
         compared ? " (with its compare and adaptive objects)" : "");
  cJSON_Delete(js[0]);
  cJSON_Delete(js[1]);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: view_window_test MMCSIM\n");
    return 2;
  }
  g_mmcsim = argv[1];
  if (sh("command -v xvfb-run > /dev/null") != 0) {
    fprintf(stderr, "view_window_test: SKIPPED: xvfb-run is not installed (Debian: xvfb; scripts/deps.sh installs it)\n");
    return 77;
  }
  if (!mkdtemp(g_dir)) return 1;
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "'%s' view '%s' --quit-after -1 2> /dev/null", g_mmcsim, SCEN);
  CHECK(sh(cmd) == 2);

  CHECK(shot("a.png", 0.5, "--no-hud") == 0);
  CHECK(shot("a2.png", 0.5, "--no-hud") == 0);
  CHECK(shot("b.png", 3.0, "--no-hud") == 0);
  CHECK(shot("b_hud.png", 3.0, "") == 0);
  img a, a2, b, bh;
  if (load(&a, "a.png") || load(&a2, "a2.png") || load(&b, "b.png") || load(&bh, "b_hud.png")) {
    CHECK(0);
    return TEST_SUMMARY();
  }
  double va = mmc_png_luma_variance(a.rgb, a.w, a.h), vb = mmc_png_luma_variance(b.rgb, b.w, b.h);
  long d_step = differing(&a, &b), d_same = differing(&a, &a2), d_hud = differing(&b, &bh);
  long n_px = (long)a.w * a.h;
  printf("luminance variance %.1f at 0.5 s, %.1f at 3 s; pixels changed: over the step %ld, same time %ld, HUD %ld "
         "(of %ld)\n",
         va, vb, d_step, d_same, d_hud, n_px);
  CHECK(a.w == 640 && a.h == 480);
  CHECK(va > 200.0 && vb > 200.0);
  CHECK(d_step > 200);
  CHECK(d_same >= 0 && d_same < n_px / 100);
  CHECK(d_hud > 1000); /* eleven lines of text */
  free(a.rgb), free(a2.rgb), free(b.rgb), free(bh.rgb);

  /* nobody at the keys: what mmcsim run writes */
  same_as_run(SCEN, "plain", 1, 0);
  same_as_run(MMC_SOURCE_DIR "/tests/data/adaptive_compare.yaml", "adapt", 1, 1);

  snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
  if (sh(cmd) != 0) fprintf(stderr, "could not remove %s\n", g_dir);
  return TEST_SUMMARY();
}
