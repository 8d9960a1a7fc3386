#include "mmc_frames.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/socket.h>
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
  if (!(fps_hz >= MMC_FRAMES_MIN_FPS && fps_hz <= MMC_FRAMES_MAX_FPS)) {
    mmc_err_text(err, errsz, "frames: fps %g out of range [%g, %g]", fps_hz, MMC_FRAMES_MIN_FPS,
                 MMC_FRAMES_MAX_FPS);
    return -1;
  }
  c->fps_hz = fps_hz;
  c->t0_s = t0_s;
  if (!dir) return 0; /* frames for a video only: no files */
  if (!dir[0]) {
    mmc_err_text(err, errsz, "frames: empty output directory");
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
                    const char* camera, mmc_video* video, char* err, size_t errsz) {
  if (!mmc_frames_due(c, d->time)) return 0;
  if (c->dir[0]) {
    char path[sizeof c->dir + 32];
    if (mmc_frames_path(c, path, sizeof path) != 0) {
      mmc_err_text(err, errsz, "frames: path of frame %ld too long", c->count);
      return -1;
    }
    if (mmc_render_png(r, m, d, camera, path, err, errsz) != 0) return -1;
  } else if (mmc_render_frame(r, m, d, camera, NULL) != 0) {
    mmc_err_text(err, errsz, "%s", mmc_render_error(r));
    return -1;
  }
  if (video && video->open && mmc_video_write(video, mmc_render_pixels(r), err, errsz) != 0) return -1;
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

int mmc_video_available(void) {
  char path[4096];
  return find_on_path("ffmpeg", path, sizeof path) == 0;
}

int mmc_video_open(mmc_video* v, const char* out_mp4, int width_px, int height_px, double fps, char* err,
                   size_t errsz) {
  memset(v, 0, sizeof *v);
  v->fd = -1;
  if (!out_mp4 || !out_mp4[0]) {
    mmc_err_text(err, errsz, "video: empty output path");
    return MMC_VIDEO_ERROR;
  }
  if (!(fps >= MMC_FRAMES_MIN_FPS && fps <= MMC_FRAMES_MAX_FPS) || width_px < 1 || height_px < 1) {
    mmc_err_text(err, errsz, "video: %dx%d at %g fps: bad size or frame rate", width_px, height_px, fps);
    return MMC_VIDEO_ERROR;
  }
  char ffmpeg[4096];
  if (find_on_path("ffmpeg", ffmpeg, sizeof ffmpeg) != 0) {
    mmc_err_text(err, errsz,
                 "video: ffmpeg not found on PATH, so no video %s (Debian: apt-get install ffmpeg; "
                 "scripts/deps.sh installs it)",
                 out_mp4);
    return MMC_VIDEO_NO_FFMPEG;
  }
  /* Temporary output beside the target, named as incomplete (util/mmc_fs.h: DIR/.NAME.incomplete-PID,
   * here with mkstemp's unique suffix; O_EXCL, so never through a planted link); "./" keeps a name
   * starting with '-' from being read as an option. */
  const char* slash = strrchr(out_mp4, '/');
  int dlen = slash ? (int)(slash - out_mp4 + 1) : 0;
  if (snprintf(v->path, sizeof v->path, "%s", out_mp4) >= (int)sizeof v->path ||
      mmc_fs_path(v->tmp, MMC_FS_PATH_MAX,
                  "%s%.*s.%s.incomplete-%ld-XXXXXX", out_mp4[0] == '-' ? "./" : "", dlen, out_mp4,
                  slash ? slash + 1 : out_mp4, (long)getpid()) != 0) {
    mmc_err_text(err, errsz, "video: output path '%.64s...' too long (at most %d bytes with its temporary)", out_mp4,
                 MMC_FS_PATH_MAX - 1);
    return MMC_VIDEO_ERROR;
  }
  int fd = mkstemp(v->tmp);
  if (fd < 0) {
    mmc_err_text(err, errsz, "video: cannot create %s: %s", out_mp4, strerror(errno));
    return MMC_VIDEO_ERROR;
  }
  close(fd);
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    unlink(v->tmp);
    mmc_err_text(err, errsz, "video: socketpair: %s", strerror(errno));
    return MMC_VIDEO_ERROR;
  }
  char fps_s[32], size_s[32];
  snprintf(fps_s, sizeof fps_s, "%.9g", fps);
  snprintf(size_s, sizeof size_s, "%dx%d", width_px, height_px);
  /* the rows arrive bottom first (OpenGL's order): vflip; yuv420p needs even sizes: pad */
  char* argv[] = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
                  "-video_size", size_s, "-framerate", fps_s, "-i", "pipe:0", "-vf",
                  "vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-f", "mp4", v->tmp, NULL};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 0);
  pid_t pid;
  int rc = posix_spawn(&pid, ffmpeg, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  close(sv[1]);
  if (rc != 0) {
    close(sv[0]);
    unlink(v->tmp);
    mmc_err_text(err, errsz, "video: cannot start %s: %s", ffmpeg, strerror(rc));
    return MMC_VIDEO_ERROR;
  }
  v->fd = sv[0];
  v->pid = (int)pid;
  v->width_px = width_px;
  v->height_px = height_px;
  v->open = 1;
  return MMC_VIDEO_OK;
}

/* ffmpeg's end: its status, -1 when it was killed (status in *st). */
static int video_wait(mmc_video* v, int* st) {
  while (waitpid((pid_t)v->pid, st, 0) < 0)
    if (errno != EINTR) return -1;
  return 0;
}

/* The message of ffmpeg's end in err; the temporary removed; closed. */
static int video_failed(mmc_video* v, int status, char* err, size_t errsz) {
  if (WIFEXITED(status))
    mmc_err_text(err, errsz, "video: ffmpeg failed (exit status %d) encoding %s", WEXITSTATUS(status), v->path);
  else
    mmc_err_text(err, errsz, "video: ffmpeg killed by signal %d encoding %s", WIFSIGNALED(status) ? WTERMSIG(status) : 0,
                 v->path);
  unlink(v->tmp);
  v->open = 0;
  return -1;
}

int mmc_video_write(mmc_video* v, const unsigned char* rgb, char* err, size_t errsz) {
  size_t n = 3u * (size_t)v->width_px * (size_t)v->height_px, done = 0;
  while (done < n) {
    ssize_t k = send(v->fd, rgb + done, n - done, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) { /* ffmpeg has gone: why */
      int e = errno, st = 0;
      close(v->fd);
      v->fd = -1;
      if (video_wait(v, &st) == 0) return video_failed(v, st, err, errsz);
      unlink(v->tmp);
      v->open = 0;
      mmc_err_text(err, errsz, "video: writing to ffmpeg: %s", strerror(e));
      return -1;
    }
    done += (size_t)k;
  }
  v->frames++;
  return 0;
}

int mmc_video_close(mmc_video* v, char* err, size_t errsz) {
  if (!v->open) return 0;
  close(v->fd);
  v->fd = -1;
  int st = 0;
  if (video_wait(v, &st) != 0) {
    unlink(v->tmp);
    v->open = 0;
    mmc_err_text(err, errsz, "video: waiting for ffmpeg: %s", strerror(errno));
    return -1;
  }
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) return video_failed(v, st, err, errsz);
  v->open = 0;
  struct stat sb;
  if (stat(v->tmp, &sb) != 0 || sb.st_size == 0) {
    unlink(v->tmp);
    mmc_err_text(err, errsz, "video: ffmpeg wrote no output for %s", v->path);
    return -1;
  }
  (void)chmod(v->tmp, 0644);
  if (rename(v->tmp, v->path) != 0) {
    int e = errno;
    unlink(v->tmp);
    mmc_err_text(err, errsz, "video: cannot rename the temporary file onto %s: %s", v->path, strerror(e));
    return -1;
  }
  return 0;
}

void mmc_video_abort(mmc_video* v) {
  if (!v->open) return;
  if (v->fd >= 0) close(v->fd);
  v->fd = -1;
  kill((pid_t)v->pid, SIGTERM);
  int st = 0;
  video_wait(v, &st);
  unlink(v->tmp);
  v->open = 0;
}
