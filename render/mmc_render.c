#include "mmc_render.h"

#include <GL/osmesa.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_err.h"
#include "mmc_png.h"

/* ---- camera placement (degrees, multiples of the vehicle's radius) ----------
 * MuJoCo's free/tracking camera sits at lookat - distance * forward, with
 * forward = (cos(el) cos(az), cos(el) sin(az), sin(el)): azimuth 0 looks along
 * +x (camera behind the vehicle, arm 1 pointing away), negative elevation looks
 * down.  With the default 45 deg vertical field of view a sphere of radius R at
 * distance D spans R / (D tan 22.5 deg) of the half-height: D = 3.5 R fills about
 * 70 % of the frame height with the vehicle, D = 4 R leaves room to move. */
#define CHASE_AZIMUTH_DEG 30.0   /* behind (-x), turned a little to show the y arms */
#define CHASE_ELEVATION_DEG -25.0 /* above, looking down on the mass rails */
#define CHASE_DISTANCE_R 3.5
#define SIDE_AZIMUTH_DEG 90.0    /* from -y looking along +y: pitch motion in view */
#define SIDE_ELEVATION_DEG -10.0
#define SIDE_DISTANCE_R 4.0
/* Vehicle radius used before/without geometry (a MORUS arm is 0.84 m). */
#define DEFAULT_RADIUS_M 1.0

/* The scene holds the model's geoms plus decorations (none by default);
 * mjv_makeScene allocates this once. */
#define SCENE_EXTRA_GEOMS 500

struct mmc_renderer {
  OSMesaContext osmesa;      /* GL context, current per thread */
  unsigned char* osmesa_buf; /* OSMesa's own colour buffer, RGBA8 width x height (unused: we draw offscreen) */
  int width, height;         /* frame size, pixels */
  mjvScene scn;              /* abstract scene, sized for the model */
  mjvOption opt;             /* visualisation options (MuJoCo defaults) */
  mjrContext con;            /* MuJoCo GL resources (textures, offscreen FBO, fonts) */
  mjvCamera cam;             /* camera being used for the current frame */
  int overlay;               /* draw time and camera name */
  char hud_labels[1024];     /* a head-up display at the bottom left ("": none), two columns */
  char hud_values[1024];
  int vehicle_body;          /* body "vehicle", or -1 */
  int cameras_ready;         /* side_lookat_m and radius_m captured */
  mjtNum side_lookat_m[3];   /* vehicle position in the first frame, world */
  mjtNum radius_m;           /* vehicle's bounding radius about its body origin */
  unsigned char* rgb;        /* 3 * width * height, bottom row first */
  /* sizes of the model this renderer was made for, checked on every frame */
  int nbody, ngeom, ncam, ntex, nmesh, nskin;
  int rendered;              /* a frame was rendered (scn.camera valid) */
  char err[512];
};

int mmc_render_parse_size(const char* text, int* width, int* height, char* err, size_t errsz) {
  const char* s = text ? text : "";
  char* end = NULL;
  errno = 0;
  long w = strtol(s, &end, 10);
  int ok = end != s && errno == 0 && (*end == 'x' || *end == 'X') && s[0] >= '0' && s[0] <= '9';
  long h = 0;
  if (ok) {
    const char* s2 = end + 1;
    errno = 0;
    h = strtol(s2, &end, 10);
    ok = end != s2 && errno == 0 && *end == '\0' && s2[0] >= '0' && s2[0] <= '9';
  }
  if (!ok || w < MMC_RENDER_MIN_PX || w > MMC_RENDER_MAX_PX || h < MMC_RENDER_MIN_PX ||
      h > MMC_RENDER_MAX_PX) {
    mmc_err_text(err, errsz, "render: bad frame size \"%s\": expected WIDTHxHEIGHT, each in [%d, %d]", s,
                 MMC_RENDER_MIN_PX, MMC_RENDER_MAX_PX);
    return -1;
  }
  *width = (int)w;
  *height = (int)h;
  return 0;
}

static int builtin_available(const mjModel* m) {
  return mj_name2id(m, mjOBJ_BODY, "vehicle") >= 0;
}

size_t mmc_render_camera_list(const mjModel* m, char* buf, size_t n) {
  size_t len = 0;
  if (!buf || n == 0) return 0;
  buf[0] = '\0';
#define APPEND(s)                                                             \
  do {                                                                        \
    int k_ = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", (s));       \
    if (k_ < 0) return len;                                                   \
    len += (size_t)k_;                                                        \
    if (len >= n) return n - 1;                                               \
  } while (0)
  if (builtin_available(m)) {
    if (mj_name2id(m, mjOBJ_CAMERA, "chase") < 0) APPEND("chase");
    if (mj_name2id(m, mjOBJ_CAMERA, "side") < 0) APPEND("side");
  }
  for (int i = 0; i < m->ncam; i++) {
    const char* name = m->names + m->name_camadr[i];
    if (name[0]) APPEND(name);
  }
#undef APPEND
  if (len == 0) snprintf(buf, n, "(none: the model has no body \"vehicle\" and no named camera)");
  return strlen(buf);
}

/* Which camera: 0 model camera (id in *camid), 1 chase, 2 side, -1 unknown. */
enum { CAM_UNKNOWN = -1, CAM_FIXED = 0, CAM_CHASE = 1, CAM_SIDE = 2 };

static int camera_resolve(const mjModel* m, const char* name, int* camid) {
  if (!name || !name[0]) name = "chase";
  int id = mj_name2id(m, mjOBJ_CAMERA, name);
  if (id >= 0) {
    *camid = id;
    return CAM_FIXED;
  }
  if (!builtin_available(m)) return CAM_UNKNOWN;
  if (strcmp(name, "chase") == 0) return CAM_CHASE;
  if (strcmp(name, "side") == 0) return CAM_SIDE;
  return CAM_UNKNOWN;
}

int mmc_render_camera_check(const mmc_renderer* r, const mjModel* m, const char* camera, char* err,
                            size_t errsz) {
  (void)r;
  int camid = -1;
  if (camera_resolve(m, camera, &camid) != CAM_UNKNOWN) return 0;
  char list[400];
  mmc_render_camera_list(m, list, sizeof list);
  mmc_err_text(err, errsz, "render: unknown camera \"%s\"; valid cameras: %s", camera ? camera : "", list);
  return -1;
}

/* Make r's context current on the calling thread (OSMesa contexts are per thread). */
static int make_current(mmc_renderer* r) {
  if (OSMesaGetCurrentContext() == r->osmesa) return 0;
  if (!OSMesaMakeCurrent(r->osmesa, r->osmesa_buf, GL_UNSIGNED_BYTE, r->width, r->height)) {
    mmc_err_text(r->err, sizeof r->err, "render: OSMesaMakeCurrent failed");
    return -1;
  }
  return 0;
}

/* Parse "major.minor" at the start of GL_VERSION. */
static int gl_version_at_least(const char* v, int major, int minor) {
  int a = 0, b = 0;
  if (!v || sscanf(v, "%d.%d", &a, &b) != 2) return 0;
  return a > major || (a == major && b >= minor);
}

mmc_renderer* mmc_render_create(const mjModel* m, int width, int height, char* err, size_t errsz) {
  if (!m) {
    mmc_err_text(err, errsz, "render: no model");
    return NULL;
  }
  if (width < MMC_RENDER_MIN_PX || width > MMC_RENDER_MAX_PX || height < MMC_RENDER_MIN_PX ||
      height > MMC_RENDER_MAX_PX) {
    mmc_err_text(err, errsz, "render: frame size %dx%d out of range: width and height must be in [%d, %d]",
                 width, height, MMC_RENDER_MIN_PX, MMC_RENDER_MAX_PX);
    return NULL;
  }
  mmc_renderer* r = calloc(1, sizeof *r);
  if (!r) {
    mmc_err_text(err, errsz, "render: out of memory");
    return NULL;
  }
  r->width = width;
  r->height = height;
  r->overlay = 1;
  r->vehicle_body = mj_name2id(m, mjOBJ_BODY, "vehicle");
  r->nbody = m->nbody;
  r->ngeom = m->ngeom;
  r->ncam = m->ncam;
  r->ntex = m->ntex;
  r->nmesh = m->nmesh;
  r->nskin = m->nskin;
  mjv_defaultScene(&r->scn);
  mjr_defaultContext(&r->con);
  mjv_defaultOption(&r->opt);
  mjv_defaultCamera(&r->cam);

  r->osmesa_buf = malloc(4u * (size_t)width * (size_t)height);
  r->rgb = malloc(3u * (size_t)width * (size_t)height);
  if (!r->osmesa_buf || !r->rgb) {
    mmc_err_text(err, errsz, "render: out of memory for a %dx%d frame", width, height);
    mmc_render_free(r);
    return NULL;
  }
  /* RGBA colour, 24-bit depth, 8-bit stencil (MuJoCo's shadows and
   * reflections use the stencil), no accumulation buffer. */
  r->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!r->osmesa) {
    mmc_err_text(err, errsz, "render: OSMesaCreateContextExt failed (is libosmesa6 installed?)");
    mmc_render_free(r);
    return NULL;
  }
  if (!OSMesaMakeCurrent(r->osmesa, r->osmesa_buf, GL_UNSIGNED_BYTE, width, height)) {
    mmc_err_text(err, errsz, "render: OSMesaMakeCurrent failed for a %dx%d buffer", width, height);
    mmc_render_free(r);
    return NULL;
  }
  /* mjr_makeContext calls mju_error (which exits) when GL is too old or lacks
   * framebuffer objects; check first so the caller gets a message instead. */
  /* Ask OSMesa for its own entry points: if GLVND's libGL is also loaded in
   * the process, the plain glGetString symbol may resolve to libGL's, which
   * knows no OSMesa context. */
  typedef const GLubyte* (*get_string_fn)(GLenum);
  typedef void (*get_integerv_fn)(GLenum, GLint*);
  get_string_fn get_string = (get_string_fn)(void (*)(void))OSMesaGetProcAddress("glGetString");
  get_integerv_fn get_integerv = (get_integerv_fn)(void (*)(void))OSMesaGetProcAddress("glGetIntegerv");
  const char* version = get_string ? (const char*)get_string(GL_VERSION) : NULL;
  if (!gl_version_at_least(version, 1, 5)) {
    mmc_err_text(err, errsz, "render: OpenGL 1.5 or later needed, OSMesa gives \"%s\"",
                 version ? version : "(none)");
    mmc_render_free(r);
    return NULL;
  }
  GLint max_rb = 0;
  if (get_integerv) get_integerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  if (max_rb > 0 && (width > max_rb || height > max_rb)) {
    mmc_err_text(err, errsz, "render: frame size %dx%d exceeds this OpenGL's maximum renderbuffer size %d",
                 width, height, (int)max_rb);
    mmc_render_free(r);
    return NULL;
  }

  /* The offscreen buffer's size comes from the model (visual/global/offwidth,
   * offheight; 640x480 by default).  Raise it on a shallow copy of the struct:
   * mjr_makeContext only reads the model and keeps no pointer to it, and the
   * caller's mjModel stays untouched. */
  mjModel mc;
  memcpy(&mc, m, sizeof mc);
  if (mc.vis.global.offwidth < width) mc.vis.global.offwidth = width;
  if (mc.vis.global.offheight < height) mc.vis.global.offheight = height;

  mjv_makeScene(m, &r->scn, m->ngeom + SCENE_EXTRA_GEOMS);
  int fontscale = height >= 1000 ? mjFONTSCALE_200 : height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  mjr_makeContext(&mc, &r->con, fontscale);
  mjr_setBuffer(mjFB_OFFSCREEN, &r->con);
  if (r->con.currentBuffer != mjFB_OFFSCREEN) {
    mmc_err_text(err, errsz, "render: the offscreen framebuffer is not supported by this OpenGL (%s)",
                 version);
    mmc_render_free(r);
    return NULL;
  }
  if (r->con.offWidth < width || r->con.offHeight < height) {
    mmc_err_text(err, errsz, "render: offscreen buffer is %dx%d, smaller than the %dx%d frame asked for",
                 r->con.offWidth, r->con.offHeight, width, height);
    mmc_render_free(r);
    return NULL;
  }
  int glerr = mjr_getError();
  if (glerr) {
    mmc_err_text(err, errsz, "render: OpenGL error 0x%x while creating the context", (unsigned)glerr);
    mmc_render_free(r);
    return NULL;
  }
  return r;
}

void mmc_render_free(mmc_renderer* r) {
  if (!r) return;
  if (r->osmesa) {
    /* GL objects must be deleted with their context current. */
    if (OSMesaGetCurrentContext() != r->osmesa)
      OSMesaMakeCurrent(r->osmesa, r->osmesa_buf, GL_UNSIGNED_BYTE, r->width, r->height);
    mjr_freeContext(&r->con);
    /* Unbind first, so no destroyed context stays current on this thread. */
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(r->osmesa);
  }
  mjv_freeScene(&r->scn);
  free(r->osmesa_buf);
  free(r->rgb);
  free(r);
}

int mmc_render_width(const mmc_renderer* r) { return r->width; }
int mmc_render_height(const mmc_renderer* r) { return r->height; }
void mmc_render_set_overlay(mmc_renderer* r, int on) { r->overlay = on ? 1 : 0; }
void mmc_render_set_hud(mmc_renderer* r, const char* labels, const char* values) {
  snprintf(r->hud_labels, sizeof r->hud_labels, "%s", labels ? labels : "");
  snprintf(r->hud_values, sizeof r->hud_values, "%s", values ? values : "");
}

void mmc_render_mark_masses(const mjModel* m, const mjData* d, mjvScene* scn) {
  static const float rgba[4] = {1.0f, 0.45f, 0.0f, 1.0f};
  char name[16];
  /* the translucent geoms (the rotor discs) fainter, so the masses under them stay orange */
  for (int i = 0; i < scn->ngeom; i++)
    if (scn->geoms[i].rgba[3] < 1.0f) scn->geoms[i].rgba[3] *= MMC_RENDER_TRANSLUCENT_SCALE;
  for (int j = 1; j <= 4; j++) {
    snprintf(name, sizeof name, "mass%d", j);
    int b = mj_name2id(m, mjOBJ_BODY, name);
    if (b < 0 || scn->ngeom >= scn->maxgeom) continue;
    mjtNum size[3] = {MMC_RENDER_MASS_MARK_M, 0, 0};
    mjvGeom* g = &scn->geoms[scn->ngeom++];
    mjv_initGeom(g, mjGEOM_SPHERE, size, d->xpos + 3 * b, NULL, rgba);
    g->category = mjCAT_DECOR;
    g->emission = 0.4f; /* lit from within: seen in the shadow of the rotor discs */
  }
}
void mmc_render_reset_cameras(mmc_renderer* r) { r->cameras_ready = 0; }
const char* mmc_render_error(const mmc_renderer* r) { return r->err; }
const unsigned char* mmc_render_pixels(const mmc_renderer* r) { return r->rgb; }

/* Is body b in the subtree of body root? (parent ids are smaller than ids) */
static int in_subtree(const mjModel* m, int b, int root) {
  while (b > root) b = m->body_parentid[b];
  return b == root;
}

/* Capture, from the current (read-only) state, the vehicle's bounding radius
 * about its body origin and its position, for the chase and side cameras. */
static void capture_cameras(mmc_renderer* r, const mjModel* m, const mjData* d) {
  int vb = r->vehicle_body;
  mjtNum radius = 0.0;
  for (int g = 0; g < m->ngeom; g++) {
    if (m->geom_type[g] == mjGEOM_PLANE || !in_subtree(m, m->geom_bodyid[g], vb)) continue;
    mjtNum dx[3];
    mju_sub3(dx, d->geom_xpos + 3 * g, d->xpos + 3 * vb);
    mjtNum reach = mju_norm3(dx) + m->geom_rbound[g];
    if (reach > radius) radius = reach;
  }
  r->radius_m = radius > 0.0 ? radius : DEFAULT_RADIUS_M;
  mju_copy3(r->side_lookat_m, d->xpos + 3 * vb);
  r->cameras_ready = 1;
}

int mmc_render_frame(mmc_renderer* r, const mjModel* m, mjData* d, const char* camera,
                     unsigned char* rgb_out) {
  r->err[0] = '\0';
  if (!rgb_out) rgb_out = r->rgb;
  if (!m || !d) {
    mmc_err_text(r->err, sizeof r->err, "render: missing model, data or output buffer");
    return -1;
  }
  if (m->nbody != r->nbody || m->ngeom != r->ngeom || m->ncam != r->ncam || m->ntex != r->ntex ||
      m->nmesh != r->nmesh || m->nskin != r->nskin) {
    mmc_err_text(r->err, sizeof r->err, "render: the model differs from the one the renderer was created for");
    return -1;
  }
  int camid = -1;
  int kind = camera_resolve(m, camera, &camid);
  if (kind == CAM_UNKNOWN) {
    mmc_render_camera_check(r, m, camera, r->err, sizeof r->err);
    return -1;
  }
  if (make_current(r) != 0) return -1;

  mjvCamera* cam = &r->cam;
  mjv_defaultCamera(cam);
  if (kind == CAM_FIXED) {
    cam->type = mjCAMERA_FIXED;
    cam->fixedcamid = camid;
  } else {
    if (!r->cameras_ready) capture_cameras(r, m, d);
    if (kind == CAM_CHASE) {
      /* MuJoCo 2.2.2's tracking camera low-passes its look-at point, lookat +=
       * 0.2 (subtree_com - lookat) per update, so the view would lag by a number
       * of FRAMES (frame-rate dependent) and start at the origin.  Presetting
       * lookat to the subtree centre of mass makes that update a no-op: every
       * frame depends on the current state only. */
      cam->type = mjCAMERA_TRACKING;
      cam->trackbodyid = r->vehicle_body;
      mju_copy3(cam->lookat, d->subtree_com + 3 * r->vehicle_body);
      cam->distance = CHASE_DISTANCE_R * r->radius_m;
      cam->azimuth = CHASE_AZIMUTH_DEG;
      cam->elevation = CHASE_ELEVATION_DEG;
    } else {
      cam->type = mjCAMERA_FREE;
      mju_copy3(cam->lookat, r->side_lookat_m);
      cam->distance = SIDE_DISTANCE_R * r->radius_m;
      cam->azimuth = SIDE_AZIMUTH_DEG;
      cam->elevation = SIDE_ELEVATION_DEG;
    }
  }

  /* Reads d (positions, orientations, contacts for optional decorations);
   * writes only r->scn and r->cam. */
  mjv_updateScene(m, d, &r->opt, NULL, cam, mjCAT_ALL, &r->scn);
  mmc_render_mark_masses(m, d, &r->scn);
  mjr_setBuffer(mjFB_OFFSCREEN, &r->con);
  mjrRect viewport = {0, 0, r->width, r->height};
  mjr_render(viewport, &r->scn, &r->con);
  if (r->overlay) {
    char stamp[64], name[64];
    snprintf(stamp, sizeof stamp, "t = %.2f s", (double)d->time);
    snprintf(name, sizeof name, "%s", (camera && camera[0]) ? camera : "chase");
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, stamp, name, &r->con);
  }
  if (r->hud_labels[0]) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, r->hud_labels, r->hud_values, &r->con);
  mjr_readPixels(rgb_out, NULL, viewport, &r->con);
  r->rendered = 1;
  int glerr = mjr_getError();
  if (glerr) {
    mmc_err_text(r->err, sizeof r->err, "render: OpenGL error 0x%x while rendering", (unsigned)glerr);
    return -1;
  }
  return 0;
}

int mmc_render_png(mmc_renderer* r, const mjModel* m, mjData* d, const char* camera,
                   const char* path, char* err, size_t errsz) {
  if (mmc_render_frame(r, m, d, camera, r->rgb) != 0) {
    mmc_err_text(err, errsz, "%s", r->err);
    return -1;
  }
  if (mmc_png_write_rgb(path, r->rgb, r->width, r->height, 1, r->err, sizeof r->err) != 0) {
    mmc_err_text(err, errsz, "%s", r->err);
    return -1;
  }
  return 0;
}

int mmc_render_project(const mmc_renderer* r, const double pos_w_m[3], double* x_px, double* y_px) {
  if (!r->rendered) return -1;
  /* The camera mjr_render used: the average of the scene's two (stereo) eyes,
   * glFrustum(center -+ halfwidth, bottom, top, near) with halfwidth matching the
   * viewport's aspect ratio. */
  mjvGLCamera c = mjv_averageCamera(&r->scn.camera[0], &r->scn.camera[1]);
  double fwd[3] = {c.forward[0], c.forward[1], c.forward[2]};
  double up[3] = {c.up[0], c.up[1], c.up[2]};
  double right[3];
  mju_cross(right, fwd, up);
  double rel[3] = {pos_w_m[0] - c.pos[0], pos_w_m[1] - c.pos[1], pos_w_m[2] - c.pos[2]};
  double zc = mju_dot3(rel, fwd);
  if (zc <= c.frustum_near) return -1;
  double u = mju_dot3(rel, right) * c.frustum_near / zc;
  double v = mju_dot3(rel, up) * c.frustum_near / zc;
  double height = (double)c.frustum_top - (double)c.frustum_bottom;
  double halfwidth = 0.5 * height * (double)r->width / (double)r->height;
  double left = (double)c.frustum_center - halfwidth;
  *x_px = (u - left) / (2.0 * halfwidth) * r->width;
  *y_px = r->height - (v - (double)c.frustum_bottom) / height * r->height;
  return 0;
}

int mmc_render_camera_pos(const mmc_renderer* r, double pos_w_m[3]) {
  if (!r->rendered) return -1;
  mjvGLCamera c = mjv_averageCamera(&r->scn.camera[0], &r->scn.camera[1]);
  for (int i = 0; i < 3; i++) pos_w_m[i] = c.pos[i];
  return 0;
}
