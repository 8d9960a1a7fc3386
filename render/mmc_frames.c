#include "mmc_frames.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mmc_err.h"
#include "mmc_fs.h"

extern char** environ;

/* Simulation time accumulates rounding (t += dt, about 1e-16 relative per
 * step); a due time reached within this margin counts as reached, so a frame
 * due at exactly t = 1 s is not pushed one step late by t = 0.9999999999999. */
#define DUE_TOL_S 1e-9

int mmc_frames_init(mmc_frame_clock* c, const char* dir, double fps_hz, double t0_s, char* err,
                    size_t errsz) {
  memset(c, 0, sizeof *c);
  if (!dir || !dir[0]) {
    mmc_err_text(err, errsz, "frames: empty output directory");
    return -1;
  }
  if (!(fps_hz >= MMC_FRAMES_MIN_FPS && fps_hz <= MMC_FRAMES_MAX_FPS)) {
    mmc_err_text(err, errsz, "frames: fps %g out of range [%g, %g]", fps_hz, MMC_FRAMES_MIN_FPS,
                 MMC_FRAMES_MAX_FPS);
    return -1;
  }
  /* room for "/frame_%05d.png" with up to 10 digits and its temporary (util/mmc_fs.h) */
  char ferr[600];
  if (mmc_fs_dir_fits(dir, 0, "frames: output directory", ferr, sizeof ferr) != 0) {
    mmc_err_text(err, errsz, "%s", ferr);
    return -1;
  }
  if (mmc_fs_mkdir_p(dir) != 0) {
    mmc_err_text(err, errsz, "frames: cannot create directory %s: %s", dir, strerror(errno));
    return -1;
  }
  snprintf(c->dir, sizeof c->dir, "%s", dir);
  c->fps_hz = fps_hz;
  c->t0_s = t0_s;
  return 0;
}

void mmc_frames_reset(mmc_frame_clock* c, double t0_s) {
  c->t0_s = t0_s;
  c->slot = 0;
  c->count = 0;
}

int mmc_frames_due(const mmc_frame_clock* c, double t_s) {
  double due_s = c->t0_s + (double)c->slot / c->fps_hz;
  return t_s + DUE_TOL_S >= due_s;
}

int mmc_frames_path(const mmc_frame_clock* c, char* buf, size_t n) {
  return mmc_fs_path(buf, n, "%s/frame_%05ld.png", c->dir, c->count);
}

void mmc_frames_advance(mmc_frame_clock* c, double t_s) {
  c->count++;
  /* smallest k with t0 + k/fps > t_s (within the tolerance) */
  double k = floor((t_s - c->t0_s + DUE_TOL_S) * c->fps_hz) + 1.0;
  long next = k > (double)c->slot ? (long)k : c->slot + 1;
  c->slot = next;
}

int mmc_frames_step(mmc_frame_clock* c, mmc_renderer* r, const mjModel* m, mjData* d,
                    const char* camera, char* err, size_t errsz) {
  if (!mmc_frames_due(c, d->time)) return 0;
  char path[sizeof c->dir + 32];
  if (mmc_frames_path(c, path, sizeof path) != 0) {
    mmc_err_text(err, errsz, "frames: path of frame %ld too long", c->count);
    return -1;
  }
  if (mmc_render_png(r, m, d, camera, path, err, errsz) != 0) return -1;
  mmc_frames_advance(c, d->time);
  return 1;
}

/* ---- video ---------------------------------------------------------------- */

/* Full path of an executable `name` on PATH, or -1. */
static int find_on_path(const char* name, char* out, size_t n) {
  const char* path = getenv("PATH");
  if (!path) return -1;
  const char* p = path;
  while (1) {
    const char* end = strchr(p, ':');
    size_t len = end ? (size_t)(end - p) : strlen(p);
    /* an empty PATH entry means the current directory */
    int k = len ? snprintf(out, n, "%.*s/%s", (int)len, p, name) : snprintf(out, n, "./%s", name);
    if (k > 0 && (size_t)k < n) {
      struct stat st;
      if (stat(out, &st) == 0 && S_ISREG(st.st_mode) && access(out, X_OK) == 0) return 0;
    }
    if (!end) break;
    p = end + 1;
  }
  return -1;
}

int mmc_video_encode(const char* frames_dir, int fps, const char* out_mp4, char* err, size_t errsz) {
  if (!frames_dir || !frames_dir[0] || !out_mp4 || !out_mp4[0]) {
    mmc_err_text(err, errsz, "video: empty frames directory or output path");
    return MMC_VIDEO_ERROR;
  }
  if (fps < 1 || fps > 1000) {
    mmc_err_text(err, errsz, "video: fps %d out of range [1, 1000]", fps);
    return MMC_VIDEO_ERROR;
  }
  char ffmpeg[4096];
  if (find_on_path("ffmpeg", ffmpeg, sizeof ffmpeg) != 0) {
    mmc_err_text(err, errsz,
                 "video: ffmpeg not found on PATH; frames are in %s, no video written to %s "
                 "(install ffmpeg to get one)",
                 frames_dir, out_mp4);
    return MMC_VIDEO_NO_FFMPEG;
  }
  char first[MMC_FS_PATH_MAX];
  if (mmc_fs_path(first, sizeof first, "%s/frame_00000.png", frames_dir) != 0) {
    mmc_err_text(err, errsz, "video: frames directory '%.64s...': path too long", frames_dir);
    return MMC_VIDEO_ERROR;
  }
  if (access(first, R_OK) != 0) {
    mmc_err_text(err, errsz, "video: no frames to encode: %s: %s", first, strerror(errno));
    return MMC_VIDEO_ERROR;
  }
  /* ffmpeg's image-sequence pattern treats '%' specially: escape it in the
   * directory part. */
  char pattern[8400];
  size_t j = 0;
  for (const char* s = frames_dir; *s && j + 3 < sizeof pattern; s++) {
    if (*s == '%') pattern[j++] = '%';
    pattern[j++] = *s;
  }
  pattern[j] = '\0';
  if (j + 20 >= sizeof pattern) {
    mmc_err_text(err, errsz, "video: frames directory name too long");
    return MMC_VIDEO_ERROR;
  }
  strcat(pattern, "/frame_%05d.png");

  /* Temporary output beside the target, named as incomplete (util/mmc_fs.h: DIR/.NAME.incomplete-PID,
   * here with mkstemp's unique suffix; O_EXCL, so never through a planted link); "./" keeps a name
   * starting with '-' from being read as an option. */
  char tmp[MMC_FS_PATH_MAX];
  const char* slash = strrchr(out_mp4, '/');
  int dlen = slash ? (int)(slash - out_mp4 + 1) : 0;
  if (mmc_fs_path(tmp, sizeof tmp, "%s%.*s.%s.incomplete-%ld-XXXXXX", out_mp4[0] == '-' ? "./" : "", dlen, out_mp4,
                  slash ? slash + 1 : out_mp4, (long)getpid()) != 0) {
    mmc_err_text(err, errsz, "video: output path '%.64s...' too long (at most %d bytes with its temporary)", out_mp4,
                 MMC_FS_PATH_MAX - 1);
    return MMC_VIDEO_ERROR;
  }
  int fd = mkstemp(tmp);
  if (fd < 0) {
    mmc_err_text(err, errsz, "video: cannot create %s: %s", out_mp4, strerror(errno));
    return MMC_VIDEO_ERROR;
  }
  close(fd);

  char fps_s[16];
  snprintf(fps_s, sizeof fps_s, "%d", fps);
  /* pad to even sizes: yuv420p needs them */
  char* argv[] = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", fps_s,
                  "-i", pattern, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
                  "-f", "mp4", tmp, NULL};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid;
  int rc = posix_spawn(&pid, ffmpeg, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    unlink(tmp);
    mmc_err_text(err, errsz, "video: cannot start %s: %s", ffmpeg, strerror(rc));
    return MMC_VIDEO_ERROR;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      unlink(tmp);
      mmc_err_text(err, errsz, "video: waiting for ffmpeg: %s", strerror(errno));
      return MMC_VIDEO_ERROR;
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    unlink(tmp);
    if (WIFEXITED(status))
      mmc_err_text(err, errsz, "video: ffmpeg failed (exit status %d) encoding %s into %s",
                   WEXITSTATUS(status), pattern, out_mp4);
    else
      mmc_err_text(err, errsz, "video: ffmpeg killed by signal %d encoding into %s", WTERMSIG(status),
                   out_mp4);
    return MMC_VIDEO_ERROR;
  }
  struct stat st;
  if (stat(tmp, &st) != 0 || st.st_size == 0) {
    unlink(tmp);
    mmc_err_text(err, errsz, "video: ffmpeg wrote no output for %s", out_mp4);
    return MMC_VIDEO_ERROR;
  }
  (void)chmod(tmp, 0644);
  if (rename(tmp, out_mp4) != 0) {
    int e = errno;
    unlink(tmp);
    mmc_err_text(err, errsz, "video: cannot rename the temporary file onto %s: %s", out_mp4, strerror(e));
    return MMC_VIDEO_ERROR;
  }
  return MMC_VIDEO_OK;
}
