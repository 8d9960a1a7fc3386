/* mmcsim check-model MODEL.xml [--set NAME=VALUE]... [--json]: see sim_check_model.h. */
#include <ccd/ccd.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#include "mmc_plugin.h"
#include "sim_check_model.h"
#include "sim.h" /* sim_vehicle_inertia */


/* ---- convex geoms as libccd objects (support function in world coordinates) ---- */
typedef struct cm_obj {
  int type;        /* mjGEOM_* */
  double size[3];  /* MuJoCo's geom_size */
  double pos[3];   /* world position */
  double mat[9];   /* world orientation, row-major (local to world) */
} cm_obj;

static int convex(int type) {
  return type == mjGEOM_BOX || type == mjGEOM_SPHERE || type == mjGEOM_CAPSULE || type == mjGEOM_CYLINDER ||
         type == mjGEOM_ELLIPSOID;
}

static double sgn(double x) { return x >= 0.0 ? 1.0 : -1.0; }

static void support(const void* vobj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const cm_obj* o = vobj;
  const double* R = o->mat;
  double dw[3] = {dir->v[0], dir->v[1], dir->v[2]}, d[3], s[3] = {0, 0, 0};
  for (int i = 0; i < 3; i++) d[i] = R[i] * dw[0] + R[3 + i] * dw[1] + R[6 + i] * dw[2]; /* R^T dir */
  double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double* z = o->size;
  switch (o->type) {
    case mjGEOM_SPHERE:
      for (int i = 0; i < 3; i++) s[i] = n > 0 ? z[0] * d[i] / n : 0.0;
      break;
    case mjGEOM_BOX:
      for (int i = 0; i < 3; i++) s[i] = sgn(d[i]) * z[i];
      break;
    case mjGEOM_CAPSULE:
      for (int i = 0; i < 3; i++) s[i] = n > 0 ? z[0] * d[i] / n : 0.0;
      s[2] += sgn(d[2]) * z[1];
      break;
    case mjGEOM_CYLINDER: {
      double r = sqrt(d[0] * d[0] + d[1] * d[1]);
      if (r > 0) {
        s[0] = z[0] * d[0] / r;
        s[1] = z[0] * d[1] / r;
      }
      s[2] = sgn(d[2]) * z[1];
      break;
    }
    case mjGEOM_ELLIPSOID: {
      double q = sqrt(z[0] * z[0] * d[0] * d[0] + z[1] * z[1] * d[1] * d[1] + z[2] * z[2] * d[2] * d[2]);
      for (int i = 0; i < 3; i++) s[i] = q > 0 ? z[i] * z[i] * d[i] / q : 0.0;
      break;
    }
    default:
      break;
  }
  for (int i = 0; i < 3; i++) out->v[i] = o->pos[i] + R[3 * i] * s[0] + R[3 * i + 1] * s[1] + R[3 * i + 2] * s[2];
}

static void center(const void* vobj, ccd_vec3_t* c) {
  const cm_obj* o = vobj;
  for (int i = 0; i < 3; i++) c->v[i] = o->pos[i];
}

static void obj_of(const mjModel* m, const mjData* d, int g, cm_obj* o) {
  o->type = m->geom_type[g];
  for (int i = 0; i < 3; i++) {
    o->size[i] = m->geom_size[3 * g + i];
    o->pos[i] = d->geom_xpos[3 * g + i];
  }
  for (int i = 0; i < 9; i++) o->mat[i] = d->geom_xmat[9 * g + i];
}

/* A geom that is only the fluid model's shape (fluidshape ellipsoid, no collisions): no obstacle. */
static int fluid_only(const mjModel* m, int g) {
  return m->geom_fluid[mjNFLUID * g] > 0.0 && m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0;
}

/* Does geom a touch geom b (GJK), and how deep (MPR, if depth)? */
static int touch(const mjModel* m, const mjData* d, int a, int b, double* depth) {
  double dx = d->geom_xpos[3 * a] - d->geom_xpos[3 * b], dy = d->geom_xpos[3 * a + 1] - d->geom_xpos[3 * b + 1],
         dz = d->geom_xpos[3 * a + 2] - d->geom_xpos[3 * b + 2];
  if (sqrt(dx * dx + dy * dy + dz * dz) > m->geom_rbound[a] + m->geom_rbound[b]) return 0; /* bounding spheres */
  cm_obj oa, ob;
  obj_of(m, d, a, &oa);
  obj_of(m, d, b, &ob);
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = support;
  ccd.support2 = support;
  ccd.center1 = center;
  ccd.center2 = center;
  ccd.max_iterations = 200;
  if (!ccdGJKIntersect(&oa, &ob, &ccd)) return 0;
  if (depth) {
    ccd_real_t dep = 0;
    ccd_vec3_t dir, pos;
    *depth = ccdMPRPenetration(&oa, &ob, &ccd, &dep, &dir, &pos) == 0 ? dep : 0.0;
  }
  return 1;
}

/* Is mass j, displaced by s, clear?  *by: the first geom it touches. */
static int mass_clear(const mjModel* m, mjData* d, const mmc_vehicle* v, int j, double s, const int* obst, int n_obst,
                      int* by, double* depth) {
  d->qpos[v->qpos_mass[j]] = s;
  mj_kinematics(m, d);
  int clear = 1;
  double deepest = 0.0;
  for (int a = 0; a < m->ngeom; a++) {
    if (m->geom_bodyid[a] != v->body_mass[j] || !convex(m->geom_type[a])) continue;
    for (int k = 0; k < n_obst; k++) {
      double dep = 0.0;
      if (touch(m, d, a, obst[k], depth ? &dep : NULL)) {
        if (clear || dep > deepest) *by = obst[k];
        clear = 0;
        if (dep > deepest) deepest = dep;
        if (!depth) break;
      }
    }
    if (!clear && !depth) break;
  }
  if (depth) *depth = deepest;
  d->qpos[v->qpos_mass[j]] = 0.0;
  return clear;
}

/* Usable travel of mass j in direction dirn (+1, -1) up to dl: 1 mm scan, then bisection. */
static double sweep(const mjModel* m, mjData* d, const mmc_vehicle* v, int j, double dirn, double dl, const int* obst,
                    int n_obst, char* by, size_t bysz, double* depth_full) {
  const double h = 0.001;
  double last = 0.0;
  int g = -1;
  by[0] = '\0';
  *depth_full = 0.0;
  for (double s = h;; s += h) {
    if (s > dl) s = dl;
    if (!mass_clear(m, d, v, j, dirn * s, obst, n_obst, &g, NULL)) {
      double lo = last, hi = s;
      while (hi - lo > 5e-5) {
        double mid = 0.5 * (lo + hi);
        if (mass_clear(m, d, v, j, dirn * mid, obst, n_obst, &g, NULL)) lo = mid;
        else hi = mid;
      }
      mass_clear(m, d, v, j, dirn * hi, obst, n_obst, &g, NULL);
      const char* nm = mj_id2name(m, mjOBJ_GEOM, g);
      snprintf(by, bysz, "%s", nm ? nm : "(unnamed geom)");
      int g2 = g;
      mass_clear(m, d, v, j, dirn * dl, obst, n_obst, &g2, depth_full);
      return lo;
    }
    last = s;
    if (s >= dl) break;
  }
  return dl;
}


static void add_problem(sim_check_model_result* r, const char* text) {
  size_t n = strlen(r->problems);
  snprintf(r->problems + n, sizeof r->problems - n, "%s\n", text);
  r->n_problems++;
}

int sim_check_model(const char* path, const sim_overrides* ov, sim_check_model_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  char lerr[1024] = "";
  mjModel* m = sim_load_model(path, lerr, sizeof lerr); /* as run: MuJoCo's message on one line */
  if (!m) return mmc_err_set(e, MMC_ERR_INPUT, "%s", lerr);
  mmc_vehicle v;
  int parts = mmc_vehicle_find(m, &v, lerr, sizeof lerr) == 0;
  if (!parts) add_problem(r, lerr);
  int nums = mmc_params_from_model(m, &r->p, lerr, sizeof lerr) == 0;
  if (!nums) add_problem(r, lerr);
  if (parts && nums) {
    mmc_params base = r->p; /* the model's numerics, then the overrides: the setup path of every run */
    if (sim_params_resolve(&base, NULL, ov, &r->p, e) != 0) {
      mj_deleteModel(m);
      return -1;
    }
    if (mmc_model_apply(m, &r->p, lerr, sizeof lerr) != 0) add_problem(r, lerr);
    else r->parts_ok = 1;
  }
  if (!r->parts_ok) {
    mj_deleteModel(m);
    return 0;
  }
  mmc_gimbal gb;
  r->is_gimbal = mmc_gimbal_find(m, &gb) == 0;
  if (v.jnt_free < 0 && !r->is_gimbal)
    add_problem(r, "body 'vehicle' has neither a free joint (flight) nor the gimbal hinges 'gimbal_pitch', "
                   "'gimbal_roll' (testbed): only kinds that hold it still can use this model");
  mjData* d = mj_makeData(m);
  if (!d) {
    mj_deleteModel(m);
    return mmc_err_set(e, MMC_ERR_NOMEM, "mj_makeData failed");
  }
  mj_forward(m, d);
  double I[9];
  sim_vehicle_inertia(m, d, &v, &r->mass_kg, I); /* body 'vehicle' and below, as the runs */
  for (int k = 0; k < 3; k++) r->inertia_kgm2[k] = I[4 * k];
  const double* R = d->xmat + 9 * v.body;
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = d->subtree_com[3 * v.body + k] - d->xpos[3 * v.body + k];
  for (int k = 0; k < 3; k++) r->cog_b_m[k] = R[k] * c[0] + R[3 + k] * c[1] + R[6 + k] * c[2];

  /* obstacles of each mass: every convex geom except its own and its guides (arm j, rail j), and the
   * shapes that exist only for MuJoCo's fluid model (fluidshape ellipsoid: the body's drag, MODEL.md) */
  int* obst = malloc(sizeof(int) * (size_t)(m->ngeom > 0 ? m->ngeom : 1));
  if (!obst) {
    mj_deleteData(d);
    mj_deleteModel(m);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  for (int g = 0; g < m->ngeom; g++) r->n_convex += convex(m->geom_type[g]) && !fluid_only(m, g);
  r->dl_m = r->p.dl;
  for (int j = 0; j < 4; j++) {
    char arm[16], rail[16];
    snprintf(arm, sizeof arm, "arm%d", j + 1);
    snprintf(rail, sizeof rail, "rail%d", j + 1);
    int n_obst = 0;
    for (int g = 0; g < m->ngeom; g++) {
      if (!convex(m->geom_type[g]) || fluid_only(m, g) || m->geom_bodyid[g] == v.body_mass[j]) continue;
      const char* nm = mj_id2name(m, mjOBJ_GEOM, g);
      if (nm && (!strcmp(nm, arm) || !strcmp(nm, rail))) continue;
      obst[n_obst++] = g;
    }
    sim_check_travel* t = &r->travel[j];
    int g = -1;
    if (!mass_clear(m, d, &v, j, 0.0, obst, n_obst, &g, NULL)) {
      t->blocked_at_rest = 1;
      const char* nm = mj_id2name(m, mjOBJ_GEOM, g);
      snprintf(t->rest_by, sizeof t->rest_by, "%s", nm ? nm : "(unnamed geom)");
      r->travel_reduced = 1;
      continue;
    }
    t->hi_m = sweep(m, d, &v, j, 1.0, r->p.dl, obst, n_obst, t->hi_by, sizeof t->hi_by, &t->hi_depth_m);
    t->lo_m = -sweep(m, d, &v, j, -1.0, r->p.dl, obst, n_obst, t->lo_by, sizeof t->lo_by, &t->lo_depth_m);
    if (t->hi_by[0] || t->lo_by[0]) r->travel_reduced = 1;
  }
  free(obst);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
