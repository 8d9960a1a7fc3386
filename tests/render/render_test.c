/* Tests of render/: headless frames, PNG files, frame schedule, video.
 * One executable, one ctest per case: render_test CASE [args]. */
#include <dirent.h>
#include <errno.h>
#include <pthread.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mmc_frames.h"
#include "mmc_png.h"
#include "mmc_render.h"
#include "test_util.h"

#define SCENE MMC_SOURCE_DIR "/tests/render/render_scene.xml"
#define W 320
#define H 240

static char outdir[4096];

/* A fresh per-case output directory under the working directory (ctest runs
 * in the build tree). */
static void make_outdir(const char* name) {
  snprintf(outdir, sizeof outdir, "render_out/%s", name);
  mkdir("render_out", 0777);
  mkdir(outdir, 0777);
}

/* What a case renders: a model, its data and a renderer (each NULL until made). */
typedef struct scene {
  mjModel* m;
  mjData* d;
  mmc_renderer* r;
} scene;

/* The case's output directory render_out/<dir> (when dir is not NULL), the model at path (NULL: the
 * test scene) and its data, mj_forward'ed when forward; the model is CHECKed.  0, or -1 when it cannot
 * be loaded. */
static int scene_load(scene* s, const char* dir, const char* path, int forward) {
  char err[1000] = "";
  memset(s, 0, sizeof *s);
  if (dir) make_outdir(dir);
  s->m = mj_loadXML(path ? path : SCENE, NULL, err, sizeof err);
  if (!s->m) fprintf(stderr, "cannot load %s: %s\n", path ? path : SCENE, err);
  CHECK(s->m != NULL);
  if (!s->m) return -1;
  s->d = mj_makeData(s->m);
  if (forward) mj_forward(s->m, s->d);
  return 0;
}

static mmc_renderer* make_renderer(const mjModel* m, int w, int h) {
  char err[512] = "";
  mmc_renderer* r = mmc_render_create(m, w, h, err, sizeof err);
  if (!r) fprintf(stderr, "mmc_render_create: %s\n", err);
  return r;
}

/* A w x h renderer of s's model, CHECKed; 0, or -1 without one. */
static int scene_renderer(scene* s, int w, int h) {
  s->r = make_renderer(s->m, w, h);
  CHECK(s->r != NULL);
  return s->r ? 0 : -1;
}

/* The test scene (scene_load), then a W x H renderer; 0, or -1 without either. */
static int scene_open(scene* s, const char* dir, int forward) {
  return scene_load(s, dir, NULL, forward) == 0 ? scene_renderer(s, W, H) : -1;
}

/* Free what the scene holds. */
static void scene_free(scene* s) {
  mmc_render_free(s->r);
  if (s->d) mj_deleteData(s->d);
  if (s->m) mj_deleteModel(s->m);
}

/* The end of a case: scene_free, and the case's result. */
static int scene_close(scene* s) {
  scene_free(s);
  return TEST_SUMMARY();
}

/* ---- a frame is a valid, non-blank PNG ---------------------------------------
 * The scene shows sky (gradient from rgb (0.45,0.65,0.9) to (0.05,0.1,0.2): 2/3
 * and 1/8 of full scale, about 170 and 30 grey levels), a checkered ground
 * (levels 0.3 and 0.6: about 77 and 153) and a light grey vehicle.  A chase view
 * from above shows ground over at least a third of the frame; the checker alone
 * then gives a luminance variance of at least 1/3 * (153-77)^2 / 4 ~ 480 grey
 * levels^2 even if the rest were one flat colour.  A blank frame (glClear only,
 * or a failed readback of zeros) has variance 0; noise from dithering or
 * multisampling is below 1 level^2.  Threshold: 200, well between. */
#define MIN_VARIANCE 200.0

static int case_png(void) {
  scene s;
  if (scene_open(&s, "png", 1) != 0) return TEST_SUMMARY();
  const char* cams[] = {"chase", "side", "top"};
  for (int i = 0; i < 3; i++) {
    char path[4200], err[512] = "";
    snprintf(path, sizeof path, "%s/%s.png", outdir, cams[i]);
    unlink(path);
    int rc = mmc_render_png(s.r, s.m, s.d, cams[i], path, err, sizeof err);
    if (rc) fprintf(stderr, "%s: %s\n", cams[i], err);
    CHECK(rc == 0);
    unsigned char* rgb = NULL;
    int w = 0, h = 0;
    rc = mmc_png_read_rgb(path, &rgb, &w, &h, err, sizeof err);
    if (rc) fprintf(stderr, "read back %s: %s\n", path, err);
    CHECK(rc == 0);
    CHECK(w == W && h == H);
    if (rgb) {
      double var = mmc_png_luma_variance(rgb, w, h);
      printf("%s: luminance variance %.1f\n", cams[i], var);
      CHECK(var > MIN_VARIANCE);
      /* Row order: the side camera looks 10 deg down with a 45 deg field of view,
       * so its top row looks 12.5 deg above the horizon, at the sky, whose
       * gradient has blue above red by 0.15-0.45 of full scale (38-115 levels);
       * a missed flip would put the grey ground (|b - r| < 0.1) there. */
      if (strcmp(cams[i], "side") == 0) {
        const unsigned char* top = rgb + 3 * (size_t)(w / 2);
        CHECK(top[2] > top[0] + 20); /* sky: blue exceeds red by ~0.2-0.45 of full scale */
      }
      free(rgb);
    }
  }
  /* The written PNG holds exactly the frame's pixels, flipped to top-down. */
  {
    char path[4200], err[512] = "";
    snprintf(path, sizeof path, "%s/chase.png", outdir);
    unsigned char* frame = malloc(3u * W * H);
    CHECK(mmc_render_frame(s.r, s.m, s.d, "chase", frame) == 0);
    unsigned char* rgb = NULL;
    int w = 0, h = 0;
    CHECK(mmc_png_read_rgb(path, &rgb, &w, &h, err, sizeof err) == 0);
    if (rgb && w == W && h == H) {
      int same = 1;
      for (int y = 0; y < H && same; y++)
        same = memcmp(rgb + 3u * W * y, frame + 3u * W * (H - 1 - y), 3u * W) == 0;
      CHECK(same); /* rendering is deterministic for an unchanged state */
    }
    free(rgb);
    free(frame);
  }
  /* Projection: the chase camera tracks the vehicle's subtree centre of mass,
   * which MuJoCo puts at the centre of the view. */
  {
    double x = 0, y = 0;
    CHECK(mmc_render_frame(s.r, s.m, s.d, "chase", (unsigned char*)mmc_render_pixels(s.r)) == 0);
    int body = mj_name2id(s.m, mjOBJ_BODY, "vehicle");
    CHECK(mmc_render_project(s.r, s.d->subtree_com + 3 * body, &x, &y) == 0);
    CHECK_NEAR(x, W / 2.0, 1.0); /* float camera math: well under a pixel */
    CHECK_NEAR(y, H / 2.0, 1.0);
  }
  return scene_close(&s);
}

/* ---- the masses visibly move -------------------------------------------------
 * Mass 2 (on the +y arm) at -dl, then +dl (dl = 0.25 m), nothing else changed.
 * Pixels near the mass's two projected positions must change; pixels far from
 * the vehicle must not. */
/* The pixels of the window [x0, x1) x [y0, y1), clipped to the w x h frames a and b, whose RGB
 * differences sum to more than level (0: any difference). */
static int window_changed(const unsigned char* a, const unsigned char* b, int w, int h, int x0, int y0, int x1,
                          int y1, int level) {
  int changed = 0;
  if (x0 < 0) x0 = 0;
  if (y0 < 0) y0 = 0;
  if (x1 > w) x1 = w;
  if (y1 > h) y1 = h;
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++) {
      size_t i = 3u * ((size_t)y * w + x);
      int dsum = abs(a[i] - b[i]) + abs(a[i + 1] - b[i + 1]) + abs(a[i + 2] - b[i + 2]);
      changed += dsum > level;
    }
  return changed;
}

static int render_to(mmc_renderer* r, const mjModel* m, mjData* d, const char* cam, const char* name,
                     unsigned char** rgb) {
  char path[4200], err[512] = "";
  snprintf(path, sizeof path, "%s/%s.png", outdir, name);
  int rc = mmc_render_png(r, m, d, cam, path, err, sizeof err);
  if (rc) fprintf(stderr, "%s\n", err);
  int w, h;
  if (rc == 0) rc = mmc_png_read_rgb(path, rgb, &w, &h, err, sizeof err);
  return rc;
}

static int case_masses(void) {
  scene s;
  if (scene_open(&s, "masses", 0) != 0) return TEST_SUMMARY();
  mmc_render_set_overlay(s.r, 0);
  /* chase (azimuth 30 deg) and top see mass 2 (+y arm) move across the view;
   * side looks along +y, so it watches mass 1 (+x arm) instead. */
  const char* cams[] = {"chase", "side", "top"};
  const char* masses[] = {"mass2", "mass1", "mass2"};
  for (int c = 0; c < 3; c++) {
    int jnt = mj_name2id(s.m, mjOBJ_JOINT, masses[c]);
    int body = mj_name2id(s.m, mjOBJ_BODY, masses[c]);
    CHECK(jnt >= 0 && body >= 0);
    if (jnt < 0 || body < 0) continue;
    const double dl_m = s.m->jnt_range[2 * jnt + 1]; /* +dl from the joint's range */
    CHECK_NEAR(dl_m, 0.25, 1e-12);                 /* the scene's travel, as MODEL.md's dl */
    mj_resetData(s.m, s.d);
    unsigned char *a = NULL, *b = NULL;
    double pa[2], pb[2];
    char name[64];
    s.d->qpos[s.m->jnt_qposadr[jnt]] = -dl_m;
    mj_forward(s.m, s.d);
    snprintf(name, sizeof name, "%s_minus", cams[c]);
    CHECK(render_to(s.r, s.m, s.d, cams[c], name, &a) == 0);
    CHECK(mmc_render_project(s.r, s.d->xpos + 3 * body, &pa[0], &pa[1]) == 0);
    s.d->qpos[s.m->jnt_qposadr[jnt]] = +dl_m;
    mj_forward(s.m, s.d);
    snprintf(name, sizeof name, "%s_plus", cams[c]);
    CHECK(render_to(s.r, s.m, s.d, cams[c], name, &b) == 0);
    CHECK(mmc_render_project(s.r, s.d->xpos + 3 * body, &pb[0], &pb[1]) == 0);
    if (!a || !b) {
      free(a);
      free(b);
      continue;
    }
    /* Expected size of the mass (a 0.12 m cube) on screen: 0.12 f / z pixels,
     * with f = (H/2) / tan(fovy/2) the focal length in pixels and z its depth
     * along the view axis (distance from the camera is within a few % of it). */
    double cam_pos[3];
    CHECK(mmc_render_camera_pos(s.r, cam_pos) == 0);
    double rel[3] = {s.d->xpos[3 * body] - cam_pos[0], s.d->xpos[3 * body + 1] - cam_pos[1],
                     s.d->xpos[3 * body + 2] - cam_pos[2]};
    double fovy_deg = strcmp(cams[c], "top") == 0 ? s.m->cam_fovy[mj_name2id(s.m, mjOBJ_CAMERA, "top")]
                                                  : s.m->vis.global.fovy;
    double f_px = 0.5 * H / tan(0.5 * fovy_deg * mjPI / 180.0);
    double side_px = 0.12 * f_px / sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
    double area_px = side_px * side_px;
    /* 2 dl = 0.5 m of travel is 4 cube sizes: the projections must be apart by
     * more than the cube itself (less if the travel is partly along the view). */
    double move_px = hypot(pb[0] - pa[0], pb[1] - pa[1]);
    printf("%s: %s at (%.0f, %.0f) -> (%.0f, %.0f) px, moved %.0f px, cube %.1f px\n", cams[c],
           masses[c], pa[0], pa[1], pb[0], pb[1], move_px, side_px);
    CHECK(move_px > 1.5 * side_px);
    /* Windows of +-12 px around each projected position hold the cube (at most
     * ~9 px here).  In each, at least half the cube's projected area must change
     * by more than 30 summed RGB levels: the red mass against the grey ground,
     * blue sky or grey arm differs by more than 100, still more than 40 seen
     * through a semi-transparent (alpha 0.6) rotor disk; part of the cube may
     * hide behind the hub. */
    for (int k = 0; k < 2; k++) {
      const double* p = k ? pb : pa;
      int changed = window_changed(a, b, W, H, (int)p[0] - 12, (int)p[1] - 12, (int)p[0] + 13, (int)p[1] + 13, 30);
      printf("  window at (%.0f, %.0f): %d pixels changed (cube area %.0f px)\n", p[0], p[1], changed,
             area_px);
      CHECK(changed >= 0.5 * area_px);
    }
    /* Far from the vehicle the frames are identical: only the mass moved.  The
     * chase camera tracks the subtree centre of mass, which moves with the mass
     * (by m 2 dl / M_total = 1.6 cm, about a pixel), so its whole view shifts:
     * no far check there.  The side and top cameras do not move: their corners
     * (ground 1.5 m or more from the vehicle, beyond its shadow which the light
     * at (-0.3, 0.3, -1) casts within 0.5 m) and, for side, the sky strip at
     * the top, must not change at all. */
    if (c > 0) {
      int c1 = window_changed(a, b, W, H, 0, H - 40, 40, H, 30);
      int c2 = window_changed(a, b, W, H, W - 40, H - 40, W, H, 30);
      int c3 = c == 1 ? window_changed(a, b, W, H, 0, 0, W, 20, 30) : 0;
      CHECK(c1 + c2 + c3 == 0);
    }
    free(a);
    free(b);
  }
  return scene_close(&s);
}

/* ---- rendering leaves the simulation untouched ------------------------------ */
static int case_state(void) {
  scene s;
  if (scene_load(&s, "state", NULL, 0) != 0) return TEST_SUMMARY();
  /* A state with motion: masses displaced, a velocity, a few steps taken, so
   * qvel, act-free derived fields and contacts are non-trivial. */
  for (int i = 1; i <= 4; i++) {
    char name[8];
    snprintf(name, sizeof name, "mass%d", i);
    int j = mj_name2id(s.m, mjOBJ_JOINT, name);
    s.d->qpos[s.m->jnt_qposadr[j]] = 0.05 * i;
  }
  s.d->qvel[0] = 0.3;
  s.d->qvel[5] = 0.2;
  for (int i = 0; i < 20; i++) mj_step(s.m, s.d);

  size_t nqpos = sizeof(mjtNum) * s.m->nq, nqvel = sizeof(mjtNum) * s.m->nv;
  size_t nact = sizeof(mjtNum) * s.m->na;
  mjtNum* qpos = malloc(nqpos + 1);
  mjtNum* qvel = malloc(nqvel + 1);
  mjtNum* act = malloc(nact + 1);
  void* buffer = malloc((size_t)s.d->nbuffer);
  void* stack = malloc(sizeof(mjtNum) * (size_t)s.d->nstack);
  mjData before;
  memcpy(qpos, s.d->qpos, nqpos);
  memcpy(qvel, s.d->qvel, nqvel);
  if (nact) memcpy(act, s.d->act, nact);
  memcpy(buffer, s.d->buffer, (size_t)s.d->nbuffer);
  memcpy(stack, s.d->stack, sizeof(mjtNum) * (size_t)s.d->nstack);
  memcpy(&before, s.d, sizeof before);
  mjtNum time = s.d->time;

  if (scene_renderer(&s, W, H) == 0) {
    const char* cams[] = {"chase", "side", "top"};
    for (int i = 0; i < 3; i++) {
      char path[4200], err[512];
      snprintf(path, sizeof path, "%s/%s.png", outdir, cams[i]);
      CHECK(mmc_render_png(s.r, s.m, s.d, cams[i], path, err, sizeof err) == 0);
    }
  }
  /* Bit-identical: no tolerance, rendering must not write. */
  CHECK(memcmp(qpos, s.d->qpos, nqpos) == 0);
  CHECK(memcmp(qvel, s.d->qvel, nqvel) == 0);
  CHECK(nact == 0 || memcmp(act, s.d->act, nact) == 0);
  CHECK(memcmp(&time, &s.d->time, sizeof time) == 0);
  /* Stronger: every array of mjData (the main buffer), the scratch stack and
   * every scalar field (warnings, timers, stack pointer). */
  CHECK(memcmp(buffer, s.d->buffer, (size_t)s.d->nbuffer) == 0);
  CHECK(memcmp(stack, s.d->stack, sizeof(mjtNum) * (size_t)s.d->nstack) == 0);
  CHECK(memcmp(&before, s.d, sizeof before) == 0);
  free(qpos);
  free(qvel);
  free(act);
  free(buffer);
  free(stack);
  return scene_close(&s);
}

/* ---- unknown camera ------------------------------------------------------------ */
static int case_camera(void) {
  scene s;
  if (scene_open(&s, "camera", 1) != 0) return TEST_SUMMARY();
  char err[512] = "", path[4200];
  snprintf(path, sizeof path, "%s/nope.png", outdir);
  unlink(path);
  CHECK(mmc_render_png(s.r, s.m, s.d, "nope", path, err, sizeof err) != 0);
  printf("error: %s\n", err);
  CHECK(strstr(err, "nope") != NULL);
  CHECK(strstr(err, "chase") != NULL);
  CHECK(strstr(err, "side") != NULL);
  CHECK(strstr(err, "top") != NULL); /* the MJCF's own camera */
  CHECK(access(path, F_OK) != 0);     /* nothing written */
  err[0] = '\0';
  CHECK(mmc_render_camera_check(s.r, s.m, "top", err, sizeof err) == 0);
  CHECK(mmc_render_camera_check(s.r, s.m, NULL, err, sizeof err) == 0); /* default: chase */
  CHECK(mmc_render_camera_check(s.r, s.m, "Chase", err, sizeof err) != 0); /* names are exact */
  /* A model without body "vehicle" has no chase/side camera: the list says so. */
  mjModel* bare = mj_loadXML(MMC_SOURCE_DIR "/tests/render/render_bare.xml", NULL, err, sizeof err);
  CHECK(bare != NULL);
  if (bare) {
    char list[256];
    mmc_render_camera_list(bare, list, sizeof list);
    CHECK(strstr(list, "chase") == NULL && strstr(list, "side") == NULL);
    CHECK(mmc_render_camera_check(NULL, bare, "chase", err, sizeof err) != 0);
    CHECK(strstr(err, "none") != NULL);
    mj_deleteModel(bare);
  }
  return scene_close(&s);
}

/* ---- unwritable output, bad sizes, bad PNGs ------------------------------------ */
static int case_errors(void) {
  scene s;
  if (scene_load(&s, "errors", NULL, 1) != 0) return TEST_SUMMARY();
  char err[512] = "";
  /* frame size out of range: named with the allowed range */
  CHECK(mmc_render_create(s.m, 0, 100, err, sizeof err) == NULL);
  CHECK(strstr(err, "0x100") != NULL && strstr(err, "8192") != NULL);
  CHECK(mmc_render_create(s.m, 100, 100000, err, sizeof err) == NULL);

  if (scene_renderer(&s, W, H) != 0) return TEST_SUMMARY();
  const char* bad = "render_out/errors/no/such/dir/frame.png";
  err[0] = '\0';
  CHECK(mmc_render_png(s.r, s.m, s.d, "chase", bad, err, sizeof err) != 0);
  printf("error: %s\n", err);
  CHECK(strstr(err, bad) != NULL);
  CHECK(strstr(err, strerror(ENOENT)) != NULL);
  /* a directory in place of the file: the rename fails, and no temporary file
   * is left behind */
  mkdir("render_out/errors/adir.png", 0777);
  err[0] = '\0';
  CHECK(mmc_render_png(s.r, s.m, s.d, "chase", "render_out/errors/adir.png", err, sizeof err) != 0);
  printf("error: %s\n", err);
  CHECK(strstr(err, "render_out/errors/adir.png") != NULL);
  {
    FILE* ls = popen("ls render_out/errors | grep -c tmp", "r");
    int n = -1;
    if (ls) {
      if (fscanf(ls, "%d", &n) != 1) n = -1;
      pclose(ls);
    }
    CHECK(n == 0);
  }
  /* reading: a missing file and a non-PNG */
  unsigned char* rgb = NULL;
  int w, h;
  CHECK(mmc_png_read_rgb("render_out/errors/missing.png", &rgb, &w, &h, err, sizeof err) != 0);
  CHECK(strstr(err, "missing.png") != NULL);
  FILE* f = fopen("render_out/errors/fake.png", "wb");
  if (f) {
    fputs("not a png at all", f);
    fclose(f);
  }
  CHECK(mmc_png_read_rgb("render_out/errors/fake.png", &rgb, &w, &h, err, sizeof err) != 0);
  CHECK(strstr(err, "not a PNG") != NULL);
  /* a truncated PNG: the first half of a valid one */
  {
    unsigned char px[3 * 64 * 64];
    for (size_t i = 0; i < sizeof px; i++) px[i] = (unsigned char)(i * 7);
    CHECK(mmc_png_write_rgb("render_out/errors/full.png", px, 64, 64, 0, err, sizeof err) == 0);
    FILE* in = fopen("render_out/errors/full.png", "rb");
    FILE* out = fopen("render_out/errors/half.png", "wb");
    if (in && out) {
      unsigned char buf[65536];
      size_t n = fread(buf, 1, sizeof buf, in);
      fwrite(buf, 1, n / 2, out);
    }
    if (in) fclose(in);
    if (out) fclose(out);
    CHECK(mmc_png_read_rgb("render_out/errors/half.png", &rgb, &w, &h, err, sizeof err) != 0);
    /* and the full one reads back bit-exact (PNG is lossless) */
    CHECK(mmc_png_read_rgb("render_out/errors/full.png", &rgb, &w, &h, err, sizeof err) == 0);
    CHECK(w == 64 && h == 64 && rgb && memcmp(rgb, px, sizeof px) == 0);
    CHECK(mmc_png_luma_variance(px, 1, 1) == 0.0); /* one pixel: no spread */
    free(rgb);
  }
  return scene_close(&s);
}

/* ---- frame schedule ----------------------------------------------------------- */
static int case_clock(void) {
  make_outdir("clock");
  char err[512] = "";
  mmc_frame_clock c;
  CHECK(mmc_frames_init(&c, "render_out/clock/a/b", 0.0, 0.0, err, sizeof err) != 0);
  CHECK(strstr(err, "fps") != NULL);
  /* 30 fps, physics dt = 2 ms, over [0, 1] s: frames due at k/30, k = 0..30, so
   * 31 frames, each at the first step at or after k/30. */
  CHECK(mmc_frames_init(&c, "render_out/clock/a/b", 30.0, 0.0, err, sizeof err) == 0);
  struct stat st;
  CHECK(stat("render_out/clock/a/b", &st) == 0 && S_ISDIR(st.st_mode)); /* parents created */
  const double dt = 0.002;
  int frames = 0, late = 0;
  double t = 0.0;
  for (int i = 0; i <= 500; i++) {
    if (mmc_frames_due(&c, t)) {
      double due = c.slot / 30.0;
      if (t < due - 1e-9 || t >= due + dt) late++; /* must be the first step at/after due */
      mmc_frames_advance(&c, t);
      frames++;
    }
    t += dt; /* accumulated like d->time */
  }
  CHECK(frames == 31);
  CHECK(late == 0);
  CHECK(c.count == 31);
  char path[4200];
  CHECK(mmc_frames_path(&c, path, sizeof path) == 0);
  CHECK(strcmp(path, "render_out/clock/a/b/frame_00031.png") == 0);
  char tiny[8];
  CHECK(mmc_frames_path(&c, tiny, sizeof tiny) != 0);
  /* dt (0.1 s) longer than the frame period (1/30 s): one frame per step, file
   * numbers consecutive, 11 frames over [0, 1] s. */
  mmc_frames_reset(&c, 0.0);
  frames = 0;
  for (int i = 0; i <= 10; i++)
    if (mmc_frames_due(&c, i * 0.1)) {
      mmc_frames_advance(&c, i * 0.1);
      frames++;
    }
  CHECK(frames == 11);
  CHECK(c.count == 11);
  /* t0 offset: frames at 5 + k/10 */
  mmc_frames_reset(&c, 5.0);
  c.fps_hz = 10.0;
  CHECK(!mmc_frames_due(&c, 4.99));
  CHECK(mmc_frames_due(&c, 5.0));
  mmc_frames_advance(&c, 5.0);
  CHECK(!mmc_frames_due(&c, 5.05));
  CHECK(mmc_frames_due(&c, 5.1));

  /* mmc_frames_step with a real renderer and simulation: 10 fps over 0.35 s of
   * the scene's 2 ms steps gives frames at 0, 0.1, 0.2, 0.3: four files. */
  scene s;
  if (scene_load(&s, NULL, NULL, 1) == 0) {
    scene_renderer(&s, 64, 48);
    CHECK(mmc_frames_init(&c, "render_out/clock/sim", 10.0, s.d->time, err, sizeof err) == 0);
    int written = 0;
    while (s.r && s.d->time < 0.35) {
      int rc = mmc_frames_step(&c, s.r, s.m, s.d, "chase", NULL, err, sizeof err);
      CHECK(rc >= 0);
      written += rc == 1;
      mj_step(s.m, s.d);
    }
    CHECK(written == 4);
    CHECK(access("render_out/clock/sim/frame_00003.png", R_OK) == 0);
    CHECK(access("render_out/clock/sim/frame_00004.png", F_OK) != 0);
    scene_free(&s);
  }
  /* a file where the directory should be */
  FILE* f = fopen("render_out/clock/file", "w");
  if (f) fclose(f);
  CHECK(mmc_frames_init(&c, "render_out/clock/file", 30.0, 0.0, err, sizeof err) != 0);
  CHECK(strstr(err, "render_out/clock/file") != NULL);
  return TEST_SUMMARY();
}

/* ---- video -------------------------------------------------------------------- */
static int write_file(const char* path, const char* text, int exec) {
  FILE* f = fopen(path, "w");
  if (!f) return -1;
  fputs(text, f);
  fclose(f);
  return exec ? chmod(path, 0755) : 0;
}

/* No temporary of a video left in dir (render/mmc_frames.h: .NAME.incomplete-PID-XXXXXX). */
static int no_video_temporary(const char* dir) {
  DIR* d = opendir(dir);
  int none = d != NULL;
  for (struct dirent* de; d && (de = readdir(d));) none &= strstr(de->d_name, ".incomplete-") == NULL;
  if (d) closedir(d);
  return none;
}

/* Three frames of 17x15 (odd sizes: yuv420p needs even ones, which the encoder's pad filter makes)
 * into out; the mmc_video_open code, and the close's when it opened. */
static int video_three_frames(const char* out, char* err, size_t errsz, int* close_rc) {
  unsigned char px[3 * 17 * 15];
  mmc_video v;
  int rc = mmc_video_open(&v, out, 17, 15, 25.0, err, errsz);
  *close_rc = -2;
  if (rc != MMC_VIDEO_OK) return rc;
  int wrc = 0;
  for (int k = 0; k < 3 && wrc == 0; k++) {
    memset(px, 40 * k, sizeof px);
    wrc = mmc_video_write(&v, px, err, errsz);
  }
  *close_rc = wrc != 0 ? wrc : mmc_video_close(&v, err, errsz);
  mmc_video_abort(&v);
  return rc;
}

static int case_video(void) {
  make_outdir("video");
  char err[1024] = "";
  const char* old_path = getenv("PATH");
  char saved[8192];
  snprintf(saved, sizeof saved, "%s", old_path ? old_path : "/usr/bin:/bin");
  /* a directory whose name has a space, a quote, a semicolon and a '%': passed as one argument,
   * never through a shell */
  const char* dir = "render_out/video/we ird;'$x%d";
  mkdir(dir, 0777);
  char out[4200];
  int crc = 0;
  /* no ffmpeg on PATH: the distinct code and a message, no output */
  mkdir("render_out/video/emptybin", 0777);
  setenv("PATH", "render_out/video/emptybin", 1);
  snprintf(out, sizeof out, "%s/none.mp4", dir);
  int rc = video_three_frames(out, err, sizeof err, &crc);
  CHECK(rc == MMC_VIDEO_NO_FFMPEG);
  CHECK(strstr(err, "ffmpeg") != NULL);
  CHECK(access(out, F_OK) != 0 && no_video_temporary(dir));

  /* a stand-in ffmpeg that records its arguments one per line and copies its standard input to
   * the output file (its last argument): the frames arrive whole, in order */
  char cwd[4096];
  CHECK(getcwd(cwd, sizeof cwd) != NULL);
  mkdir("render_out/video/fakebin", 0777);
  char script[8192];
  snprintf(script, sizeof script,
           "#!/bin/sh\nfor a in \"$@\"; do printf '%%s\\n' \"$a\"; done > '%s/render_out/video/args.txt'\n"
           "for a in \"$@\"; do last=\"$a\"; done\nexec /bin/cat > \"$last\"\n",
           cwd);
  CHECK(write_file("render_out/video/fakebin/ffmpeg", script, 1) == 0);
  setenv("PATH", "render_out/video/emptybin:render_out/video/fakebin", 1);
  snprintf(out, sizeof out, "%s/out.mp4", dir);
  rc = video_three_frames(out, err, sizeof err, &crc);
  if (rc || crc) fprintf(stderr, "%s\n", err);
  CHECK(rc == MMC_VIDEO_OK && crc == 0);
  struct stat st;
  CHECK(stat(out, &st) == 0 && st.st_size == 3 * 3 * 17 * 15);
  CHECK(no_video_temporary(dir));
  FILE* f = fopen("render_out/video/args.txt", "r");
  CHECK(f != NULL);
  if (f) {
    char line[4200];
    int found_size = 0, found_fps = 0, found_in = 0, nargs = 0;
    char prev[4200] = "";
    while (fgets(line, sizeof line, f)) {
      line[strcspn(line, "\n")] = '\0';
      nargs++;
      if (strcmp(prev, "-video_size") == 0) found_size = strcmp(line, "17x15") == 0;
      if (strcmp(prev, "-framerate") == 0) found_fps = strcmp(line, "25") == 0;
      if (strcmp(prev, "-i") == 0) found_in = strcmp(line, "pipe:0") == 0;
      snprintf(prev, sizeof prev, "%s", line);
    }
    fclose(f);
    CHECK(found_size && found_fps && found_in);
    CHECK(strstr(prev, "we ird;'$x%d/.out.mp4.incomplete-") != NULL); /* the directory intact, a temporary */
    CHECK(nargs == 21); /* exactly the argument vector (less argv[0]), nothing split */
  }
  /* a failing ffmpeg: an error, not "unavailable", no output, no temporary */
  CHECK(write_file("render_out/video/fakebin/ffmpeg", "#!/bin/sh\nexit 3\n", 1) == 0);
  snprintf(out, sizeof out, "%s/fail.mp4", dir);
  rc = video_three_frames(out, err, sizeof err, &crc);
  CHECK(rc == MMC_VIDEO_OK && crc != 0);
  CHECK(strstr(err, "exit status 3") != NULL);
  CHECK(access(out, F_OK) != 0 && no_video_temporary(dir));
  setenv("PATH", saved, 1);

  /* the real ffmpeg, when the machine has it: an MP4 starts with an 'ftyp' box */
  char real[4096];
  FILE* which = popen("command -v ffmpeg", "r");
  int have = which && fgets(real, sizeof real, which) != NULL;
  if (which) pclose(which);
  if (have) {
    snprintf(out, sizeof out, "%s/real.mp4", dir);
    rc = video_three_frames(out, err, sizeof err, &crc);
    if (rc || crc) fprintf(stderr, "%s\n", err);
    CHECK(rc == MMC_VIDEO_OK && crc == 0);
    unsigned char head[12] = {0};
    FILE* mp4 = fopen(out, "rb");
    CHECK(mp4 && fread(head, 1, 12, mp4) == 12);
    if (mp4) fclose(mp4);
    CHECK(memcmp(head + 4, "ftyp", 4) == 0);
  } else {
    printf("ffmpeg not on PATH: real encoding not exercised\n");
  }
  return TEST_SUMMARY();
}

/* ---- two renderers in two threads ----------------------------------------------
 * OSMesa contexts are per thread: two threads, each creating its own renderer
 * at the same time and rendering the same (read-only) state, must both succeed
 * and produce the very frame the main thread renders (llvmpipe is
 * deterministic for the same commands). */
typedef struct thread_job {
  const mjModel* m;
  mjData* d;
  unsigned char* rgb;
  int rc;
} thread_job;

static void* thread_render(void* arg) {
  thread_job* job = arg;
  mmc_renderer* r = make_renderer(job->m, W, H);
  job->rc = -1;
  if (r) {
    for (int i = 0; i < 3 && (i == 0 || job->rc == 0); i++)
      job->rc = mmc_render_frame(r, job->m, job->d, "chase", job->rgb);
    mmc_render_free(r);
  }
  return NULL;
}

static int case_threads(void) {
  scene s;
  if (scene_load(&s, NULL, NULL, 1) != 0) return TEST_SUMMARY();
  thread_job jobs[2];
  pthread_t th[2];
  for (int i = 0; i < 2; i++) {
    jobs[i].m = s.m;
    jobs[i].d = s.d;
    jobs[i].rgb = calloc(3u * W * H, 1);
    jobs[i].rc = -1;
    CHECK(pthread_create(&th[i], NULL, thread_render, &jobs[i]) == 0);
  }
  for (int i = 0; i < 2; i++) pthread_join(th[i], NULL);
  unsigned char* mine = malloc(3u * W * H);
  scene_renderer(&s, W, H);
  CHECK(s.r && mmc_render_frame(s.r, s.m, s.d, "chase", mine) == 0);
  for (int i = 0; i < 2; i++) {
    CHECK(jobs[i].rc == 0);
    CHECK(memcmp(jobs[i].rgb, mine, 3u * W * H) == 0);
    CHECK(mmc_png_luma_variance(jobs[i].rgb, W, H) > MIN_VARIANCE); /* not two blank frames */
    free(jobs[i].rgb);
  }
  free(mine);
  return scene_close(&s);
}

/* ---- --size parsing ----------------------------------------------------------- */
static int case_size(void) {
  int w = 0, h = 0;
  char err[256] = "";
  CHECK(mmc_render_parse_size("640x480", &w, &h, err, sizeof err) == 0 && w == 640 && h == 480);
  CHECK(mmc_render_parse_size("1920X1080", &w, &h, err, sizeof err) == 0 && w == 1920 && h == 1080);
  const char* bad[] = {"", "640", "640x", "x480", "640x480x3", "640 x480", "-640x480", "640x-480",
                       "15x480", "640x8193", "6.4x480", "640x480 ", "99999999999999999999x480"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    w = h = -7;
    err[0] = '\0';
    int rc = mmc_render_parse_size(bad[i], &w, &h, err, sizeof err);
    if (rc == 0) fprintf(stderr, "accepted \"%s\"\n", bad[i]);
    CHECK(rc != 0);
    CHECK(w == -7 && h == -7); /* outputs untouched on error */
    CHECK(strstr(err, "WIDTHxHEIGHT") != NULL && strstr(err, "8192") != NULL);
  }
  CHECK(mmc_render_parse_size("16x8192", &w, &h, err, sizeof err) == 0); /* both limits included */
  return TEST_SUMMARY();
}

/* ---- the project's vehicle: the pitch masses visibly move ----------------------
 * models/mmc_quad.xml, 640x480: masses 1 and 3 (both on the x arms, the pitch
 * pair) at -dl, then at +dl, as a full pitch command.  Around each mass's two
 * projected positions at least half its projected area must change (same
 * argument as render_masses).  In the fixed "side" view (looking along +y, so
 * the x travel is across the image) the landing feet, which do not move and
 * are 0.5 m below the mass plane, keep their pixels: the change is the masses',
 * not a shift of the whole view (the chase camera, tracking the centre of mass,
 * does shift: 2 m 2 dl / M = 2.9 cm, so it gets the mass check only). */
/* Pixels of the masses' markers (render/mmc_render.h: orange, 1 0.45 0, lit and emissive) in the
 * window of half-width half around (x, y), top-down rows: red well above blue, green between. */
static int window_orange(const unsigned char* a, int w, int h, double x, double y, int half) {
  int n = 0;
  for (int yy = (int)y - half; yy <= (int)y + half; yy++)
    for (int xx = (int)x - half; xx <= (int)x + half; xx++) {
      if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
      const unsigned char* p = a + 3u * ((size_t)yy * w + xx);
      n += p[0] > 120 && p[0] > 2 * p[2] + 40 && p[1] > p[2] && p[1] < p[0];
    }
  return n;
}

static int vehicle_view(const char* camera) {
  char err[1000] = "";
  scene s;
  const int w = 640, h = 480;
  if (scene_load(&s, NULL, MMC_SOURCE_DIR "/models/mmc_quad.xml", 0) != 0 || scene_renderer(&s, w, h) != 0)
    return TEST_SUMMARY();
  mmc_render_set_overlay(s.r, 0);
  const char* names[2] = {"mass1", "mass3"};
  int jnt[2], body[2], geom[2];
  for (int i = 0; i < 2; i++) {
    jnt[i] = mj_name2id(s.m, mjOBJ_JOINT, names[i]);
    body[i] = mj_name2id(s.m, mjOBJ_BODY, names[i]);
    geom[i] = body[i] >= 0 ? s.m->body_geomadr[body[i]] : -1;
    CHECK(jnt[i] >= 0 && body[i] >= 0 && geom[i] >= 0);
  }
  if (jnt[0] < 0 || jnt[1] < 0 || geom[0] < 0 || geom[1] < 0) return TEST_SUMMARY();
  unsigned char* frame[2] = {malloc(3u * w * h), malloc(3u * w * h)};
  double px[2][2][2]; /* [position][mass][x, y] */
  double side_px[2] = {0, 0};
  double foot_px[4][2];
  int nfeet = 0;
  for (int k = 0; k < 2; k++) {
    mj_resetData(s.m, s.d);
    for (int i = 0; i < 2; i++) {
      double dl_m = s.m->jnt_range[2 * jnt[i] + 1];
      s.d->qpos[s.m->jnt_qposadr[jnt[i]]] = k ? dl_m : -dl_m;
    }
    mj_forward(s.m, s.d);
    char path[4200];
    snprintf(path, sizeof path, "%s/%s_%s.png", outdir, camera, k ? "plus" : "minus");
    CHECK(mmc_render_png(s.r, s.m, s.d, camera, path, err, sizeof err) == 0);
    memcpy(frame[k], mmc_render_pixels(s.r), 3u * w * h);
    double cam[3];
    CHECK(mmc_render_camera_pos(s.r, cam) == 0);
    for (int g = 0; g < s.m->ngeom && k == 0 && nfeet < 4; g++) {
      const char* gname = s.m->names + s.m->name_geomadr[g];
      if (strncmp(gname, "foot", 4) == 0 &&
          mmc_render_project(s.r, s.d->geom_xpos + 3 * g, &foot_px[nfeet][0], &foot_px[nfeet][1]) == 0)
        nfeet++;
    }
    for (int i = 0; i < 2; i++) {
      CHECK(mmc_render_project(s.r, s.d->xpos + 3 * body[i], &px[k][i][0], &px[k][i][1]) == 0);
      double rel[3];
      mju_sub3(rel, s.d->xpos + 3 * body[i], cam);
      /* cube edge 2 * geom half-size, times focal length (H/2)/tan(fovy/2), over distance */
      double f_px = 0.5 * h / tan(0.5 * s.m->vis.global.fovy * mjPI / 180.0);
      double s_px = 2.0 * s.m->geom_size[3 * geom[i]] * f_px / mju_norm3(rel);
      if (s_px > side_px[i]) side_px[i] = s_px;
    }
  }
  /* pixel rows/cols compared in the PNG's top-down order */
  for (int k = 0; k < 2; k++) {
    unsigned char* flip = malloc(3u * w * h);
    for (int y = 0; y < h; y++) memcpy(flip + 3u * w * y, frame[k] + 3u * w * (h - 1 - y), 3u * w);
    free(frame[k]);
    frame[k] = flip;
  }
  for (int i = 0; i < 2; i++) {
    for (int k = 0; k < 2; k++) {
      const double* p = px[k][i];
      int half = (int)ceil(side_px[i]) + 4;
      int changed = window_changed(frame[0], frame[1], w, h, (int)p[0] - half, (int)p[1] - half,
                                   (int)p[0] + half + 1, (int)p[1] + half + 1, 30);
      printf("%s %s at (%.0f, %.0f): %d pixels changed, cube %.1f px\n", camera, names[i], p[0], p[1],
             changed, side_px[i]);
      CHECK(changed >= 0.5 * side_px[i] * side_px[i]);
    }
  }
  if (strcmp(camera, "side") == 0) {
    CHECK(nfeet == 4); /* the model's four landing feet, "foot1".."foot4" */
    for (int f = 0; f < nfeet; f++) {
      int fx = (int)foot_px[f][0], fy = (int)foot_px[f][1];
      int changed = window_changed(frame[0], frame[1], w, h, fx - 6, fy - 6, fx + 7, fy + 7, 0);
      printf("side foot at (%.0f, %.0f): %d pixels changed\n", foot_px[f][0], foot_px[f][1], changed);
      CHECK(changed == 0);
    }
  }
  free(frame[0]);
  free(frame[1]);
  return scene_close(&s);
}

/* The masses at mid-arm (hover trim), the chase camera at its default distance: each mass's
 * marker (a sphere 1.5 times the 8 cm cube's edge, render/mmc_render.h) covers at least the cube's
 * projected area in orange around the mass's projected centre, where the bare cube is a few pixels
 * across (the rotor discs, translucent, are further out on the arms). */
static int vehicle_markers(void) {
  scene s;
  const int w = 640, h = 480;
  if (scene_load(&s, NULL, MMC_SOURCE_DIR "/models/mmc_quad.xml", 0) != 0 || scene_renderer(&s, w, h) != 0)
    return TEST_SUMMARY();
  mmc_render_set_overlay(s.r, 0);
  mj_resetData(s.m, s.d);
  mj_forward(s.m, s.d);
  unsigned char* rgb = malloc(3u * w * h);
  unsigned char* top = malloc(3u * w * h);
  CHECK(rgb && top && mmc_render_frame(s.r, s.m, s.d, "chase", rgb) == 0);
  for (int y = 0; rgb && top && y < h; y++) memcpy(top + 3u * w * y, rgb + 3u * w * (h - 1 - y), 3u * w);
  double cam[3];
  CHECK(mmc_render_camera_pos(s.r, cam) == 0);
  double f_px = 0.5 * h / tan(0.5 * s.m->vis.global.fovy * mjPI / 180.0);
  for (int j = 1; j <= 4 && top; j++) {
    char name[16];
    snprintf(name, sizeof name, "mass%d", j);
    int b = mj_name2id(s.m, mjOBJ_BODY, name);
    CHECK(b >= 0);
    if (b < 0) continue;
    double x, y, rel[3];
    CHECK(mmc_render_project(s.r, s.d->xpos + 3 * b, &x, &y) == 0);
    mju_sub3(rel, s.d->xpos + 3 * b, cam);
    double cube_px = 2.0 * s.m->geom_size[3 * s.m->body_geomadr[b]] * f_px / mju_norm3(rel);
    int orange = window_orange(top, w, h, x, y, (int)ceil(cube_px));
    const unsigned char* c = top + 3u * ((size_t)y * w + (size_t)x);
    printf("chase %s at (%.0f, %.0f): cube %.1f px, %d orange pixels, centre %d %d %d\n", name, x, y, cube_px, orange,
           c[0], c[1], c[2]);
    CHECK(orange >= cube_px * cube_px);
  }
  free(rgb);
  free(top);
  return scene_close(&s);
}

static int case_vehicle(void) {
  make_outdir("vehicle");
  int rc = vehicle_markers();
  rc |= vehicle_view("chase");
  return vehicle_view("side") | rc;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: render_test png|masses|state|camera|errors|clock|video|threads|size|vehicle\n");
    return 2;
  }
  static const struct {
    const char* name;
    int (*run)(void);
  } k_cases[] = {{"png", case_png},     {"masses", case_masses},   {"state", case_state}, {"camera", case_camera},
                 {"errors", case_errors}, {"clock", case_clock},   {"video", case_video}, {"threads", case_threads},
                 {"size", case_size},   {"vehicle", case_vehicle}};
  const char* c = argv[1];
  for (size_t i = 0; i < sizeof k_cases / sizeof k_cases[0]; i++)
    if (!strcmp(c, k_cases[i].name)) return k_cases[i].run();
  fprintf(stderr, "unknown case %s\n", c);
  return 2;
}
