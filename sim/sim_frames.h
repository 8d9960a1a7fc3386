/* sim_frames: rendered frames (and optional video) of a `mmcsim run`, the glue
 * between the simulation loop (sim's per-tick hook) and render/.
 *
 * The hook runs right after mj_step1 of each controller tick, so the frame shows
 * the state at the tick's time (render/README.md: rendering after a plain mj_step
 * would lag one step).  Rendering only reads mjData, so a run with frames logs
 * exactly what the same run without frames logs (tests/sim/sim_frames_test.c
 * compares the two log files byte for byte).
 *
 * Frames are due every 1/fps of simulated time from t = 0 (render/mmc_frames.h);
 * with fps above 1/T_s a frame is written at every tick.  Files:
 * DIR/frame_%05d.png, and DIR/frames.csv with one line per frame
 * ("file,t_s,camera"), for captions and the report's frame strip.  A video gets the same frames
 * (rate, size, camera) piped to ffmpeg as they are rendered, with or without the PNG files.
 *
 * The renderer is created at the first tick (it needs the compiled, edited
 * model) and released by sim_frames_free. */
#ifndef SIM_FRAMES_H
#define SIM_FRAMES_H

#include <stddef.h>
#include <stdio.h>

#include "mmc_frames.h"
#include "mmc_fs.h"
#include "mmc_render.h"
#include "sim.h"

/* Defaults of `mmcsim run --frames`. */
#define SIM_FRAMES_DEFAULT_FPS 30.0
enum { SIM_FRAMES_DEFAULT_W = 640, SIM_FRAMES_DEFAULT_H = 480 };

typedef struct sim_frames_cfg {
  const char* dir;    /* output directory (created with its parents); NULL: no PNG files (a video only) */
  double fps_hz;      /* frames per simulated second */
  int width_px;       /* frame size */
  int height_px;
  const char* camera; /* "chase" (NULL/""), "side", or an MJCF camera name */
  const char* video;  /* NULL: none; else an .mp4 path, the frames piped to ffmpeg as they are rendered */
  int overlay;        /* 1: time stamp and camera name drawn in the corner */
  int hud;            /* 1: the head-up display (sim_hud.h) drawn in the bottom-left corner */
} sim_frames_cfg;

typedef struct sim_frames {
  sim_frames_cfg cfg;
  mmc_renderer* r;    /* created at the first tick */
  mmc_frame_clock fc; /* schedule and file numbering */
  mmc_fs_file index;  /* DIR/frames.csv, written as DIR/.frames.csv.incomplete-PID until sim_frames_finish */
  mmc_video video;    /* ffmpeg, started by sim_frames_init when cfg.video */
  long n_frames;      /* frames written */
} sim_frames;

/* Defaults: fps 30, 640x480, chase camera, no video, overlay on, no HUD. */
void sim_frames_cfg_default(sim_frames_cfg* c, const char* dir);

/* Check the configuration, create the directory and the index file, start ffmpeg for the video.
 * Returns 0, or -1 and err (fps or size out of range, directory not creatable: MMC_ERR_INPUT; no
 * ffmpeg: MMC_ERR_TOOL). */
int sim_frames_init(sim_frames* f, const sim_frames_cfg* cfg, mmc_err* e);

/* The hook that renders a frame when one is due (an after-kinematics hook, sim.h; ctx = f).  Its
 * errors: an unknown camera (MMC_ERR_INPUT), OSMesa failing (MMC_ERR_TOOL), a frame not written
 * (MMC_ERR_IO). */
sim_hooks sim_frames_hooks(sim_frames* f);

/* After the run: close the index; the video's end (ffmpeg finishes, the file renamed into place).
 * Returns 0 (note: "" or what is worth saying, no frames for the video), or -1 and err. */
int sim_frames_finish(sim_frames* f, char* note, size_t notesz, mmc_err* e);

/* Release the renderer and the index (safe after a failure, and twice); an index not
 * finished is removed (a failed run leaves no half-written frames.csv), so is a video not finished. */
void sim_frames_free(sim_frames* f);

#endif
