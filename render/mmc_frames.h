/* mmc_frames: when a frame is due at a given frame rate, where it goes
 * (DIR/frame_%05d.png), and optional video encoding of the frames with ffmpeg.
 *
 * Frame k is due at t0 + k / fps (k = 0, 1, ...); the simulation renders at the
 * first step whose time reaches it.  Due times are computed from k, never
 * accumulated, so they do not drift.  When one step jumps over several due
 * times (dt > 1/fps), one frame is written and the schedule moves past t: file
 * numbers stay consecutive (frame_00000, frame_00001, ...), as ffmpeg's image
 * sequence input needs. */
#ifndef MMC_FRAMES_H
#define MMC_FRAMES_H

#include <mujoco/mujoco.h>
#include <stddef.h>

#include "mmc_render.h"

/* Frame rate limits, frames per simulated second. */
#define MMC_FRAMES_MIN_FPS 0.01
#define MMC_FRAMES_MAX_FPS 10000.0

typedef struct mmc_frame_clock {
  char dir[4096];  /* output directory */
  double fps_hz;   /* frames per simulated second */
  double t0_s;     /* simulation time of frame 0 */
  long slot;       /* index k of the next due time, t0 + k / fps */
  long count;      /* frames written so far = number of the next file */
} mmc_frame_clock;

/* Set up the schedule and create `dir` (and its parents) if missing; dir NULL: frames for a video
 * only, no files.
 * Returns 0, or -1 and err (fps out of range, dir not creatable / not a dir). */
int mmc_frames_init(mmc_frame_clock* c, const char* dir, double fps_hz, double t0_s, char* err,
                    size_t errsz);

/* Back to frame 0 at time t0_s (keeps dir and fps). */
void mmc_frames_reset(mmc_frame_clock* c, double t0_s);

/* 1 if a frame is due at simulation time t_s, else 0. */
int mmc_frames_due(const mmc_frame_clock* c, double t_s);

/* Path of the next frame file, DIR/frame_%05d.png; -1 if it does not fit in n. */
int mmc_frames_path(const mmc_frame_clock* c, char* buf, size_t n);

/* Record that a frame was written at time t_s: the next file number, and the
 * next due time strictly after t_s. */
void mmc_frames_advance(mmc_frame_clock* c, double t_s);

/* If a frame is due at d->time: render it with r from `camera`, to the next path when the clock
 * has a directory, to video when it is open (NULL: none), and advance.  Returns 1 written, 0 not
 * due, -1 error (err). */
typedef struct mmc_video mmc_video;
int mmc_frames_step(mmc_frame_clock* c, mmc_renderer* r, const mjModel* m, mjData* d,
                    const char* camera, mmc_video* video, char* err, size_t errsz);

/* Video: frames piped straight to ffmpeg as they are rendered (raw RGB8 on its standard input, a
 * socket so that an ffmpeg that died gives an error, never SIGPIPE), encoded at the frame rate of
 * the frames (H.264 when ffmpeg has it, yuv420p so common players open it, odd sizes padded to even
 * ones) into a temporary beside out_mp4 (DIR/.NAME.incomplete-PID-XXXXXX) renamed into place when
 * ffmpeg has finished.  ffmpeg is found on PATH and started with posix_spawn and an argument vector
 * (no shell). */
enum {
  MMC_VIDEO_OK = 0,
  MMC_VIDEO_ERROR = -1,      /* ffmpeg failed, or bad arguments */
  MMC_VIDEO_NO_FFMPEG = 1    /* ffmpeg is not on PATH */
};

struct mmc_video {
  int open;                  /* 1 from mmc_video_open to close / abort */
  int fd;                    /* ffmpeg's standard input */
  int pid;                   /* ffmpeg's process */
  int width_px, height_px;   /* the frames' size */
  long frames;               /* frames written */
  char path[4096];           /* out_mp4 */
  char tmp[4200];            /* the temporary ffmpeg writes */
};

/* 1 when ffmpeg is on PATH. */
int mmc_video_available(void);

/* Start ffmpeg for frames of width x height at fps frames per second into out_mp4.  MMC_VIDEO_OK,
 * MMC_VIDEO_NO_FFMPEG (err says so and how to install it), or MMC_VIDEO_ERROR (err). */
int mmc_video_open(mmc_video* v, const char* out_mp4, int width_px, int height_px, double fps, char* err,
                   size_t errsz);

/* One frame, RGB8, 3 width height bytes, bottom row first (mmc_render_frame's order).  0, or -1 with
 * err (ffmpeg ended: its exit status). */
int mmc_video_write(mmc_video* v, const unsigned char* rgb, char* err, size_t errsz);

/* The end of the input: ffmpeg waited for, the video renamed into place.  0, or -1 with err (no
 * video left).  Nothing when not open. */
int mmc_video_close(mmc_video* v, char* err, size_t errsz);

/* Stop ffmpeg and remove its temporary (a failed run; safe when not open, and twice). */
void mmc_video_abort(mmc_video* v);

#endif
