/* mmc_render: headless (OSMesa) rendering of a MuJoCo 2.2.2 model to RGB8 and PNG.
 *
 * One renderer = one OSMesa context + one MuJoCo GL context (mjrContext) + one
 * abstract scene (mjvScene), all sized once at creation; rendering a frame then
 * allocates nothing.
 *
 * Rendering never writes to the simulation's state: mjv_updateScene only reads
 * mjData (its arguments are non-const for historical reasons); the camera
 * structs it updates are the renderer's own.  tests/render/ checks that the
 * whole of mjData's main buffer (qpos, qvel, act, ... every derived quantity) and
 * d->time are bit-identical before and after a frame.
 *
 * Threads: an OSMesa context is current per thread.  A renderer may be used by
 * one thread at a time (each call makes its context current on the calling
 * thread, and leaves it current); two renderers in two threads are independent
 * (tests/render checks two threads creating and rendering at once).
 *
 * Cost (llvmpipe, 2 cores, models/mmc_quad.xml): about 0.1 s per 640x480 frame
 * with the model's 4x multisampling and 4096 shadow map, 0.05 s without
 * multisampling (visual/quality/offsamples = 0 in the model).
 *
 * Cameras, by name (NULL or "" means "chase"):
 *   a camera the MJCF defines (<camera name=...>): rendered as mjCAMERA_FIXED;
 *     a model camera named "chase" or "side" takes precedence over the built-in.
 *   "chase": mjCAMERA_TRACKING on body "vehicle", from behind (-x) and above,
 *     slightly to the side so the masses on both pairs of arms are seen.
 *   "side":  mjCAMERA_FREE, looking along +y at the vehicle's position in the
 *     first "chase" or "side" frame rendered after create or
 *     mmc_render_reset_cameras (the start position), never moving after that.
 *   Both are placed at multiples of the vehicle's bounding radius, measured in
 *   that same first frame.
 *   "chase" and "side" exist only when the model has a body "vehicle".
 */
#ifndef MMC_RENDER_H
#define MMC_RENDER_H

#include <mujoco/mujoco.h>
#include <stddef.h>

/* Frame size limits, pixels: OSMesa/llvmpipe's maximum renderbuffer size is
 * 8192 on Mesa 22; a frame of that size is 192 MiB of RGB already. */
enum { MMC_RENDER_MIN_PX = 16, MMC_RENDER_MAX_PX = 8192 };

typedef struct mmc_renderer mmc_renderer;

/* Parse a frame size "WIDTHxHEIGHT" (e.g. "640x480"; 'x' or 'X'), each in
 * [MMC_RENDER_MIN_PX, MMC_RENDER_MAX_PX].  Returns 0, or -1 and an error naming
 * the text and the allowed form and range. */
int mmc_render_parse_size(const char* text, int* width, int* height, char* err, size_t errsz);

/* Create an OSMesa context (RGBA, 24-bit depth, 8-bit stencil), make it current
 * on this thread, and build MuJoCo's GL context for model m with an offscreen
 * framebuffer of at least width x height (the model's own
 * visual/global/offwidth/offheight are raised to that on a private shallow copy
 * of the mjModel struct; m itself is not modified).  Returns NULL and fills err
 * on any failure (bad size, OSMesa unavailable, offscreen buffer not complete). */
mmc_renderer* mmc_render_create(const mjModel* m, int width, int height, char* err, size_t errsz);

/* Release the MuJoCo GL context, the scene and the OSMesa context. NULL is ok. */
void mmc_render_free(mmc_renderer* r);

int mmc_render_width(const mmc_renderer* r);  /* pixels */
int mmc_render_height(const mmc_renderer* r); /* pixels */

/* Draw the time stamp "t = 1.23 s" and the camera name in the top-left corner
 * (default on). */
void mmc_render_set_overlay(mmc_renderer* r, int on);

/* A head-up display in the bottom-left corner: labels and values, one line each ("\n"), as
 * mjr_overlay draws them (copied; NULL or "": none, the default). */
void mmc_render_set_hud(mmc_renderer* r, const char* labels, const char* values);

/* Radius of the markers of the moving masses, m: an 8 cm mass cube is a few pixels at the chase
 * camera's distance (about 4 m), a 12 cm sphere around it is seen. */
#define MMC_RENDER_MASS_MARK_M 0.06

/* The alpha of translucent geoms (the rotor discs) is scaled by this in the frames, so that the
 * markers of the masses under them keep their colour. */
#define MMC_RENDER_TRANSLUCENT_SCALE 0.4f

/* Add to scn (after mjv_updateScene) an orange sphere at each body "mass1".."mass4" of m, so the
 * masses are seen at the default camera distance (decorations: the simulation is not touched), and
 * make its translucent geoms fainter (MMC_RENDER_TRANSLUCENT_SCALE).
 * Every frame of the renderer has them; a viewer calls it on its own scene. */
void mmc_render_mark_masses(const mjModel* m, const mjData* d, mjvScene* scn);

/* Forget the "side" camera's look-at point and the vehicle size, so the next
 * frame captures them again (call when the simulation is reset). */
void mmc_render_reset_cameras(mmc_renderer* r);

/* 0 if `camera` names a camera this renderer can show for model m, else -1 and
 * an error that lists every valid camera name. */
int mmc_render_camera_check(const mmc_renderer* r, const mjModel* m, const char* camera, char* err,
                            size_t errsz);

/* Comma-separated list of valid camera names for m ("chase, side, top");
 * returns the length written (truncated to n-1). */
size_t mmc_render_camera_list(const mjModel* m, char* buf, size_t n);

/* Render the current state of d (positions as left by mj_forward / mj_step) from
 * `camera` into rgb_out (3 * width * height bytes, RGB8, OpenGL row order: the
 * BOTTOM row first, as mjr_readPixels gives it; NULL: the renderer's own buffer, mmc_render_pixels).  m must be the model the
 * renderer was created for (sizes are checked).  Returns 0, or -1 with the
 * reason in mmc_render_error(r). */
int mmc_render_frame(mmc_renderer* r, const mjModel* m, mjData* d, const char* camera,
                     unsigned char* rgb_out);

/* mmc_render_frame into the renderer's own buffer, then mmc_png_write_rgb to
 * `path` (temporary file renamed into place).  Returns 0, or -1 and err. */
int mmc_render_png(mmc_renderer* r, const mjModel* m, mjData* d, const char* camera,
                   const char* path, char* err, size_t errsz);

/* Project a world point into the last frame rendered by r: pixel coordinates
 * with the origin at the TOP-left corner (PNG order), x to the right, y down.
 * Returns 0, or -1 if the point is behind the camera or nothing was rendered. */
int mmc_render_project(const mmc_renderer* r, const double pos_w_m[3], double* x_px, double* y_px);

/* World position of the camera of the last frame rendered (the average of the
 * two stereo eyes).  Returns 0, or -1 if nothing was rendered yet. */
int mmc_render_camera_pos(const mmc_renderer* r, double pos_w_m[3]);

/* The message of the last failed call on r ("" if none). */
const char* mmc_render_error(const mmc_renderer* r);

/* The renderer's frame buffer (3 * width * height, bottom row first), as left by
 * the last mmc_render_png or mmc_render_frame into it. */
const unsigned char* mmc_render_pixels(const mmc_renderer* r);

#endif
