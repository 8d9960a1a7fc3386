/* mmcsim run --frames (sim/sim_frames.c): rendering does not change the
 * simulation, the frame schedule, and frames show the vehicle moving.
 *
 * A 2 s flight: hover in its exact equilibrium until a 10 deg pitch step at
 * t = 1 s.  Checked:
 *  - the log written with frames equals, byte for byte, the log without;
 *  - frames are due at k / fps, k = 0.. while k / fps <= duration: 2 s at 10 fps
 *    gives 21 frames, the index lists their times;
 *  - every frame is a valid, non-blank PNG of the requested size;
 *  - before the step the vehicle hovers still (the runner's acceptance test
 *    shows zero deviation), so frames at t = 0 and 0.9 s are identical; after
 *    the step the masses moved (the log says by how much) and the frame at
 *    t = 1.5 s differs from the one at t = 0.9 s over a visible area. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmc_png.h"
#include "sim_frames.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;
static sim_summary sum;

static long file_size(const char* path, char** data) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  *data = malloc((size_t)n + 1);
  if (fread(*data, 1, (size_t)n, f) != (size_t)n) n = -1;
  fclose(f);
  return n;
}

static unsigned char* load_frame(const char* dir, int k, int* w, int* h) {
  char path[600], err[512];
  unsigned char* rgb = NULL;
  snprintf(path, sizeof path, "%s/frame_%05d.png", dir, k);
  if (mmc_png_read_rgb(path, &rgb, w, h, err, sizeof err) != 0) {
    fprintf(stderr, "%s\n", err);
    return NULL;
  }
  return rgb;
}

/* Fraction of pixels whose largest channel difference exceeds 24 grey levels
 * (well above llvmpipe's anti-aliasing noise, which is 0 here: the renderer is
 * deterministic on one machine). */
static double changed_fraction(const unsigned char* a, const unsigned char* b, int w, int h) {
  long n = 0;
  for (long i = 0; i < (long)w * h; i++) {
    int dmax = 0;
    for (int c = 0; c < 3; c++) {
      int d = abs((int)a[3 * i + c] - (int)b[3 * i + c]);
      if (d > dmax) dmax = d;
    }
    if (dmax > 24) n++;
  }
  return (double)n / ((double)w * h);
}

int main(void) {
  char dir[] = "/tmp/mmc_frames_test_XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char yaml[600], out_a[600], out_b[600], fdir[600];
  mmc_err err;
  snprintf(yaml, sizeof yaml, "%s/step.yaml", dir);
  snprintf(out_a, sizeof out_a, "%s/plain", dir);
  snprintf(out_b, sizeof out_b, "%s/framed", dir);
  snprintf(fdir, sizeof fdir, "%s/frames", dir);
  FILE* f = fopen(yaml, "w");
  if (!f) return 1;
  fprintf(f,
          "name: frames_step\nkind: flight\nmodel: %s/models/mmc_quad.xml\nduration_s: 2\ntimestep_s: 0.001\n"
          "controller: mmc\ninitial: {height_m: 5}\nschedule:\n  - {t_s: 1, pitch_deg: 10}\n",
          MMC_SOURCE_DIR);
  fclose(f);
  if (test_scenario(yaml, &sc) != 0) return 1;

  CHECK(exp_fly(&sc, NULL, 0, out_a, &sum, &err) == 0);
  CHECK(!sum.diverged);

  enum { W = 200, H = 150 };
  sim_frames fr;
  sim_frames_cfg cfg;
  sim_frames_cfg_default(&cfg, fdir);
  cfg.fps_hz = 10.0;
  cfg.width_px = W;
  cfg.height_px = H;
  cfg.overlay = 0; /* the time stamp would make every frame differ */
  CHECK(sim_frames_init(&fr, &cfg, &err) == 0);
  sim_hooks fh = sim_frames_hooks(&fr);
  int rc = test_fly_hooked(&sc, NULL, 0, out_b, &fh, 1, &sum, &err);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0);
  char note[256];
  CHECK(sim_frames_finish(&fr, note, sizeof note, &err) == 0);
  sim_frames_free(&fr);
  CHECK(fr.n_frames == 21); /* k / 10 <= 2 s for k = 0..20 */

  /* same log, byte for byte */
  char pa[700], pb[700];
  snprintf(pa, sizeof pa, "%s/log.csv", out_a);
  snprintf(pb, sizeof pb, "%s/log.csv", out_b);
  char *da = NULL, *db = NULL;
  long na = file_size(pa, &da), nb = file_size(pb, &db);
  CHECK(na > 1000 && na == nb);
  CHECK(na == nb && na > 0 && memcmp(da, db, (size_t)na) == 0);

  /* index: 21 lines after the header, times k / 10 */
  char pi[700];
  snprintf(pi, sizeof pi, "%s/frames.csv", fdir);
  FILE* fi = fopen(pi, "r");
  CHECK(fi != NULL);
  int lines = 0;
  if (fi) {
    char line[256];
    CHECK(fgets(line, sizeof line, fi) && !strcmp(line, "file,t_s,camera\n"));
    while (fgets(line, sizeof line, fi)) {
      char name[64];
      double t = -1;
      CHECK(sscanf(line, "%63[^,],%lf", name, &t) == 2);
      char want[64];
      snprintf(want, sizeof want, "frame_%05d.png", lines);
      CHECK(!strcmp(name, want));
      CHECK_NEAR(t, 0.1 * lines, 1e-6); /* due at k / fps; ticks of 10 ms hit each exactly (rounding only) */
      lines++;
    }
    fclose(fi);
  }
  CHECK(lines == 21);

  /* every frame: right size, not blank (variance threshold of tests/render: 200) */
  for (int k = 0; k < 21; k++) {
    int w = 0, h = 0;
    unsigned char* rgb = load_frame(fdir, k, &w, &h);
    CHECK(rgb && w == W && h == H);
    if (rgb) CHECK(mmc_png_luma_variance(rgb, w, h) > 200.0);
    free(rgb);
  }

  /* mass 1 at t = 0.9 s and 1.5 s, from the log rows of the framed run */
  sim sim;
  test_ctx t;
  double x09 = NAN, x15 = NAN;
  int open_rc = test_sim_open(&sim, &sc, NULL, 0, &t);
  if (open_rc) fprintf(stderr, "%s\n", t.e.msg);
  CHECK(open_rc == 0);
  if (open_rc == 0) {
    sim_result res;
    int run_rc = sim_run_for(&sim, 0, 1, &res, &err); /* rows kept */
    CHECK(run_rc == 0);
    if (run_rc == 0) {
      x09 = res.rows[90].mass1_m;
      x15 = res.rows[150].mass1_m;
      sim_result_free(&res);
    }
    sim_close(&sim);
    test_ctx_close(&t);
  }
  printf("mass 1: %.4f m at 0.9 s, %.4f m at 1.5 s\n", x09, x15);
  CHECK_NEAR(x09, 0.0, 1e-9); /* exact hover: the masses rest at mid-arm */
  /* the cascade commands Kp_in Kp_out 10 deg = 0.7 * 1.4 * 0.1745 = 0.17 m at the
   * step; the servo (17 rad/s) follows within ~0.3 s, and the angle error then shrinks:
   * half a second later the mass must still be well away from mid-arm (>= 2 cm). */
  CHECK(fabs(x15) > 0.02);

  int w, h;
  unsigned char* f0 = load_frame(fdir, 0, &w, &h);
  unsigned char* f9 = load_frame(fdir, 9, &w, &h);
  unsigned char* f15 = load_frame(fdir, 15, &w, &h);
  CHECK(f0 && f9 && f15);
  if (f0 && f9 && f15) {
    double still = changed_fraction(f0, f9, W, H), moved = changed_fraction(f9, f15, W, H);
    printf("changed pixels: %.4f (0 -> 0.9 s, hover), %.4f (0.9 -> 1.5 s, after the step)\n", still, moved);
    CHECK(still == 0.0);
    /* a 1 kg mass body is ~10 px across here; two masses moving by > 2 cm and the
     * body pitching shift well over 0.5 % of the frame */
    CHECK(moved > 0.005);
  }
  free(f0);
  free(f9);
  free(f15);
  free(da);
  free(db);

  /* a camera the model lacks: the run stops with the list of valid names */
  sim_frames_cfg bad = cfg;
  char fdir2[700];
  snprintf(fdir2, sizeof fdir2, "%s/frames_bad", dir);
  bad.dir = fdir2;
  bad.camera = "nosuchcam";
  CHECK(sim_frames_init(&fr, &bad, &err) == 0);
  fh = sim_frames_hooks(&fr);
  CHECK(test_fly_hooked(&sc, NULL, 0, NULL, &fh, 1, &sum, &err) != 0);
  CHECK(strstr(err.msg, "nosuchcam") && strstr(err.msg, "chase") && strstr(err.msg, "side"));
  sim_frames_free(&fr);

  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return TEST_SUMMARY();
}
