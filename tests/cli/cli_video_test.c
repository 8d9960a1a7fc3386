/* mmcsim run --video and --hud (sim/sim_frames.c, render/mmc_frames.c), as a user runs them, on
 * the short roll step (tests/data/short_step.yaml, 5 s):
 *  - --video alone (no --frames): an MP4 ('ftyp' box) of 51 frames at 10 fps (frames are due at
 *    k / fps from t = 0 to the end, 5 s: k = 0..50; counted by ffprobe), of the size asked for,
 *    and a log byte for byte that of the run without video;
 *  - --hud: the frames (640x480) differ from those without it only in the bottom-left corner where
 *    the HUD is drawn (mjr_overlay's grid cell), the rest of the picture is the same pixel for pixel;
 *  - no ffmpeg on PATH: exit 1 with a message naming it, and nothing written.
 * usage: cli_video_test MMCSIM */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_png.h"
#include "test_cli.h"

static char g_out[16384];

static int run(const char* exe, const char* dir, const char* args) {
  return test_cli_run(exe, dir, args, g_out, sizeof g_out, 1);
}

/* ffprobe's one-line answer for the video stream of path ("" when it cannot run). */
static void probe(const char* dir, const char* path, const char* entries, char* out, size_t n) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           "cd '%s' && ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=%s -of csv=p=0 '%s'",
           dir, entries, path);
  FILE* p = popen(cmd, "r");
  out[0] = '\0';
  if (p && !fgets(out, (int)n, p)) out[0] = '\0';
  if (p) pclose(p);
  out[strcspn(out, "\n")] = '\0';
}

int main(int argc, char** argv) {
  char dir[] = "/tmp/mmc_video_test_XXXXXX";
  int rc = test_cli_begin(argc, argv, dir);
  if (rc) return rc;
  const char* exe = argv[1];
  char args[2048], p[1200];
  const char* scen = MMC_SOURCE_DIR "/tests/data/short_step.yaml";

  snprintf(args, sizeof args, "run '%s' --out plain", scen);
  CHECK(run(exe, dir, args) == 0);
  snprintf(args, sizeof args, "run '%s' --out vid --video v.mp4 --fps 10 --size 160x120 --hud", scen);
  CHECK(run(exe, dir, args) == 0);
  snprintf(args, sizeof args, "cmp '%s/plain/log.csv' '%s/vid/log.csv'", dir, dir);
  CHECK(test_cli_system(args) == 0); /* rendering and encoding only read the simulation */
  snprintf(p, sizeof p, "%s/v.mp4", dir);
  char* mp4 = test_slurp(p);
  CHECK(mp4 && !memcmp(mp4 + 4, "ftyp", 4));
  free(mp4);
  char got[256];
  probe(dir, "v.mp4", "nb_read_frames", got, sizeof got);
  CHECK(!strcmp(got, "51"));
  probe(dir, "v.mp4", "width,height", got, sizeof got);
  CHECK(!strcmp(got, "160,120"));

  /* the HUD in its corner only */
  snprintf(args, sizeof args, "run '%s' --out a --frames fa --fps 1", scen);
  CHECK(run(exe, dir, args) == 0);
  snprintf(args, sizeof args, "run '%s' --out b --frames fb --fps 1 --hud", scen);
  CHECK(run(exe, dir, args) == 0);
  unsigned char *a = NULL, *b = NULL;
  int w = 0, h = 0, w2 = 0, h2 = 0;
  char err[512];
  snprintf(p, sizeof p, "%s/fa/frame_00002.png", dir);
  CHECK(mmc_png_read_rgb(p, &a, &w, &h, err, sizeof err) == 0);
  snprintf(p, sizeof p, "%s/fb/frame_00002.png", dir);
  CHECK(mmc_png_read_rgb(p, &b, &w2, &h2, err, sizeof err) == 0);
  CHECK(w == 640 && h == 480 && w2 == w && h2 == h); /* the default size: the HUD's eleven lines fit its corner */
  long inside = 0, outside = 0;
  for (int y = 0; a && b && y < h; y++)
    for (int x = 0; x < w; x++) {
      size_t i = 3u * ((size_t)y * w + x);
      int differs = memcmp(a + i, b + i, 3) != 0;
      /* the bottom-left grid cell (top-down rows): left half, below the top third */
      if (x < w / 2 && y > h / 3) inside += differs;
      else outside += differs;
    }
  printf("HUD: %ld pixels differ in the bottom-left corner, %ld elsewhere\n", inside, outside);
  CHECK(inside > 1000 && outside == 0); /* eleven lines of text on a shaded box */
  free(a);
  free(b);

  /* no ffmpeg: said, nothing made */
  snprintf(args, sizeof args, "sh -c \"PATH=/nonexistent '%s' run '%s' --out none --video none.mp4\" 2>&1", exe, scen);
  char cmd[4096];
  snprintf(cmd, sizeof cmd, "cd '%s' && %s", dir, args);
  FILE* f = popen(cmd, "r");
  size_t n = f ? fread(g_out, 1, sizeof g_out - 1, f) : 0;
  g_out[n] = '\0';
  int st = f ? pclose(f) : -1;
  CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 1);
  CHECK(strstr(g_out, "ffmpeg") != NULL);
  snprintf(p, sizeof p, "%s/none", dir);
  CHECK(!mmc_fs_exists(p));

  if (test_failures == 0) test_cli_remove(dir);
  else fprintf(stderr, "left %s; last output:\n%s\n", dir, g_out);
  return TEST_SUMMARY();
}
