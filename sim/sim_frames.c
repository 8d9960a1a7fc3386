#include "sim_frames.h"

#include <string.h>

#include "sim_hud.h"

void sim_frames_cfg_default(sim_frames_cfg* c, const char* dir) {
  memset(c, 0, sizeof *c);
  c->dir = dir;
  c->fps_hz = SIM_FRAMES_DEFAULT_FPS;
  c->width_px = SIM_FRAMES_DEFAULT_W;
  c->height_px = SIM_FRAMES_DEFAULT_H;
  c->camera = "chase";
  c->overlay = 1;
}

int sim_frames_init(sim_frames* f, const sim_frames_cfg* cfg, mmc_err* e) {
  memset(f, 0, sizeof *f);
  f->cfg = *cfg;
  if (!f->cfg.camera || !f->cfg.camera[0]) f->cfg.camera = "chase";
  if ((!cfg->dir && !cfg->video) || (cfg->dir && !cfg->dir[0]))
    return mmc_err_set(e, MMC_ERR_INPUT, "frames: no output directory");
  if (cfg->width_px < MMC_RENDER_MIN_PX || cfg->width_px > MMC_RENDER_MAX_PX || cfg->height_px < MMC_RENDER_MIN_PX ||
      cfg->height_px > MMC_RENDER_MAX_PX)
    return mmc_err_set(e, MMC_ERR_INPUT, "frames: size %dx%d out of range (each side %d to %d pixels)", cfg->width_px,
                       cfg->height_px, MMC_RENDER_MIN_PX, MMC_RENDER_MAX_PX);
  char err[2400];
  /* mmc_frames_init checks fps and creates the directory */
  if (mmc_frames_init(&f->fc, cfg->dir, cfg->fps_hz, 0.0, err, sizeof err) != 0) /* the option's value */
    return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (cfg->video) { /* before the run: a missing ffmpeg is said before any work */
    int rc = mmc_video_open(&f->video, cfg->video, cfg->width_px, cfg->height_px, cfg->fps_hz, err, sizeof err);
    if (rc != MMC_VIDEO_OK) return mmc_err_set(e, MMC_ERR_TOOL, "%s", err);
  }
  if (!cfg->dir) return 0;
  char path[MMC_FS_PATH_MAX];
  if (mmc_fs_path(path, sizeof path, "%s/frames.csv", cfg->dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "frames: output directory '%.64s...': path too long", cfg->dir);
  if (!mmc_fs_open(&f->index, path, err, sizeof err)) return mmc_err_set(e, MMC_ERR_IO, "frames: %s", err);
  fprintf(f->index.f, "file,t_s,camera\n");
  return 0;
}

/* After the kinematics of each tick (so the frame shows the state at the tick's time). */
static int frames_after_kinematics(void* ctx, const sim* s, double t_s, mmc_err* e) {
  sim_frames* f = ctx;
  char err[1024];
  (void)t_s; /* the clock reads d->time, which is t_s up to rounding */
  if (!f->r) {
    if (!mmc_frames_due(&f->fc, s->d->time)) return 0;
    f->r = mmc_render_create(s->m, f->cfg.width_px, f->cfg.height_px, err, sizeof err);
    if (!f->r) return mmc_err_set(e, MMC_ERR_TOOL, "%s", err);
    if (mmc_render_camera_check(f->r, s->m, f->cfg.camera, err, sizeof err) != 0)
      return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
    mmc_render_set_overlay(f->r, f->cfg.overlay);
  }
  if (!mmc_frames_due(&f->fc, s->d->time)) return 0;
  char path[MMC_FS_PATH_MAX];
  if (f->cfg.dir && mmc_frames_path(&f->fc, path, sizeof path) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "frames: path too long in '%s'", f->cfg.dir);
  if (f->cfg.hud) {
    sim_hud h;
    sim_hud_make(&h, s, NULL);
    mmc_render_set_hud(f->r, h.labels, h.values);
  }
  int rc = mmc_frames_step(&f->fc, f->r, s->m, s->d, f->cfg.camera, &f->video, err, sizeof err);
  if (rc < 0) return mmc_err_set(e, f->video.open || !f->cfg.video ? MMC_ERR_IO : MMC_ERR_TOOL, "%s", err);
  if (rc == 1 && !f->cfg.dir) f->n_frames++;
  else if (rc == 1) {
    const char* base = strrchr(path, '/');
    fprintf(f->index.f, "%s,%.6f,%s\n", base ? base + 1 : path, s->d->time, f->cfg.camera);
    f->n_frames++;
  }
  return 0;
}

sim_hooks sim_frames_hooks(sim_frames* f) {
  sim_hooks h = {.name = "frames", .ctx = f, .after_kinematics = frames_after_kinematics};
  return h;
}

int sim_frames_finish(sim_frames* f, char* note, size_t notesz, mmc_err* e) {
  char err[2400];
  if (notesz) note[0] = '\0';
  if (f->index.f && mmc_fs_commit(&f->index, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "frames: %s", err);
  if (f->cfg.video && f->video.frames == 0) {
    mmc_video_abort(&f->video);
    snprintf(note, notesz, "no frames were rendered, so no video %s", f->cfg.video);
    return 0;
  }
  if (mmc_video_close(&f->video, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_TOOL, "%s", err);
  return 0;
}

void sim_frames_free(sim_frames* f) {
  mmc_fs_abort(&f->index); /* nothing after finish; else the unfinished index goes */
  mmc_video_abort(&f->video); /* likewise the video */
  mmc_render_free(f->r);
  f->r = NULL;
}
