#include "sim_payload.h"

#include <gsl/gsl_eigen.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_yaml.h"
#include "sim.h"
#include "sim_modules.h"

/* Principal moments and axes of the symmetric I (row-major): each eigenvector assigned to the body
 * axis it is closest to, pointing along it, right-handed; I diagonal already: itself, no rotation. */
static void principal(const double I[9], double inertia[3], double iquat[4]) {
  double off = fabs(I[1]) + fabs(I[2]) + fabs(I[5]), tr = I[0] + I[4] + I[8];
  if (off <= 1e-12 * tr) {
    for (int k = 0; k < 3; k++) inertia[k] = I[4 * k];
    iquat[0] = 1.0, iquat[1] = iquat[2] = iquat[3] = 0.0;
    return;
  }
  double a[9];
  memcpy(a, I, sizeof a);
  gsl_matrix_view av = gsl_matrix_view_array(a, 3, 3);
  gsl_vector* ev = gsl_vector_alloc(3);
  gsl_matrix* vec = gsl_matrix_alloc(3, 3);
  gsl_eigen_symmv_workspace* w = gsl_eigen_symmv_alloc(3);
  double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, val[3] = {I[0], I[4], I[8]};
  if (ev && vec && w && gsl_eigen_symmv(&av.matrix, ev, vec, w) == 0) {
    int used[3] = {0, 0, 0};
    for (int j = 0; j < 3; j++) { /* eigenvector j -> the free axis of its largest component */
      int best = -1;
      for (int k = 0; k < 3; k++)
        if (!used[k] && (best < 0 || fabs(gsl_matrix_get(vec, (size_t)k, (size_t)j)) >
                                         fabs(gsl_matrix_get(vec, (size_t)best, (size_t)j))))
          best = k;
      used[best] = 1;
      double sg = gsl_matrix_get(vec, (size_t)best, (size_t)j) < 0.0 ? -1.0 : 1.0;
      for (int k = 0; k < 3; k++) R[3 * k + best] = sg * gsl_matrix_get(vec, (size_t)k, (size_t)j);
      val[best] = gsl_vector_get(ev, (size_t)j);
    }
    double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                 R[2] * (R[3] * R[7] - R[4] * R[6]);
    if (det < 0.0)
      for (int k = 0; k < 3; k++) R[3 * k + 2] = -R[3 * k + 2];
  }
  gsl_eigen_symmv_free(w);
  gsl_matrix_free(vec);
  gsl_vector_free(ev);
  memcpy(inertia, val, sizeof val);
  mju_mat2Quat(iquat, R);
}

void sim_payload_combine(const mjModel* m, int body, const sim_payload_cfg* c, const double c_p[3], double* mass,
                         double ipos[3], double inertia[3], double iquat[4]) {
  double mb = m->body_mass[body], mp = c->mass_kg, mt = mb + mp;
  const double* cb = m->body_ipos + 3 * body;
  double com[3];
  for (int k = 0; k < 3; k++) com[k] = (mb * cb[k] + mp * c_p[k]) / mt;
  double Ri[9], I[9] = {0};
  mju_quat2Mat(Ri, m->body_iquat + 4 * body);
  const double* dI = m->body_inertia + 3 * body;
  double db[3], dp[3];
  for (int k = 0; k < 3; k++) {
    db[k] = cb[k] - com[k];
    dp[k] = c_p[k] - com[k];
  }
  double b2 = db[0] * db[0] + db[1] * db[1] + db[2] * db[2], p2 = dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double rot = 0.0;
      for (int k = 0; k < 3; k++) rot += Ri[3 * i + k] * dI[k] * Ri[3 * j + k];
      I[3 * i + j] = rot + mb * ((i == j ? b2 : 0.0) - db[i] * db[j]) + (i == j ? c->inertia_kgm2[i] : 0.0) +
                     mp * ((i == j ? p2 : 0.0) - dp[i] * dp[j]);
    }
  *mass = mt;
  memcpy(ipos, com, sizeof com);
  principal(I, inertia, iquat);
}

/* ---- the payload: block ---- */

typedef struct yaml_payload {
  char* mass_kg;
  char** cog_m;
  unsigned cog_m_count;
  char** inertia_kgm2;
  unsigned inertia_kgm2_count;
  char* pickup_s;
  char* release_s;
} yaml_payload;

static const cyaml_schema_field_t k_fields[] = {
    MMC_YAML_STR_REQ("mass_kg", yaml_payload, mass_kg),
    MMC_YAML_STR_LIST("cog_m", 0, yaml_payload, cog_m, 1, 32),
    MMC_YAML_STR_LIST("inertia_kgm2", 0, yaml_payload, inertia_kgm2, 1, 32),
    MMC_YAML_STR_REQ("pickup_s", yaml_payload, pickup_s),
    MMC_YAML_STR_OPT("release_s", yaml_payload, release_s),
    CYAML_FIELD_END};

static const mmc_num_rule k_mass = {0.0, 1000.0, 1, 0, "kg"};
static const mmc_num_rule k_offset = {-10.0, 10.0, 0, 0, "m"};
static const mmc_num_rule k_inertia = {0.0, 1.0e4, 0, 0, "kg m^2"};
static const mmc_num_rule k_time = {0.0, 1.0e6, 0, 0, "s"};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  sim_payload_cfg* o = cfg;
  (void)sc;
  memset(o, 0, sizeof *o);
  o->release_s = INFINITY;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  const yaml_payload* v = raw;
  sim_payload_cfg* o = cfg;
  const char* b = "payload";
  int line = mmc_yaml_key_line(d->text, b, 0, 1), nc = 0, ni = 0;
  (void)sc;
  if ((v->cog_m && v->cog_m_count != 3) || (v->inertia_kgm2 && v->inertia_kgm2_count != 3))
    return mmc_yaml_fail(d, line, err, errsz, "payload: cog_m and inertia_kgm2 are lists of 3 (x, y, z)");
  if (mmc_yaml_opt_number(d, b, "mass_kg", v->mass_kg, &k_mass, &o->mass_kg, err, errsz) ||
      mmc_yaml_opt_list(d, b, "cog_m", v->cog_m, v->cog_m_count, &k_offset, o->cog_m, &nc, err, errsz) ||
      mmc_yaml_opt_list(d, b, "inertia_kgm2", v->inertia_kgm2, v->inertia_kgm2_count, &k_inertia, o->inertia_kgm2,
                        &ni, err, errsz) ||
      mmc_yaml_opt_number(d, b, "pickup_s", v->pickup_s, &k_time, &o->pickup_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "release_s", v->release_s, &k_time, &o->release_s, err, errsz))
    return -1;
  const double* I = o->inertia_kgm2;
  for (int k = 0; k < 3; k++)
    if (I[k] > I[(k + 1) % 3] + I[(k + 2) % 3] * (1.0 + 1e-12))
      return mmc_yaml_fail(d, mmc_yaml_key_line(d->text, "inertia_kgm2", 0, line), err, errsz,
                           "payload.inertia_kgm2 = [%g, %g, %g] breaks the triangle rule (each moment at most the "
                           "sum of the other two)", I[0], I[1], I[2]);
  if (!(o->release_s > o->pickup_s))
    return mmc_yaml_fail(d, mmc_yaml_key_line(d->text, "release_s", 0, line), err, errsz,
                         "payload.release_s = %g must be later than pickup_s = %g", o->release_s, o->pickup_s);
  return 0;
}

const sim_block sim_payload_block =
    SIM_BLOCK("payload", k_fields, yaml_payload, sim_payload_cfg, block_defaults, block_convert,
              "  payload: {mass_kg: 5, cog_m: [0, 0, -0.1], inertia_kgm2: [0, 0, 0], pickup_s: 10, release_s: 40}\n"
              "    any kind: a payload added to body vehicle at pickup_s (its CoG at cog_m from the vehicle's\n"
              "    CoG, body frame; its own principal inertia) and removed at release_s (optional); the summary\n"
              "    gives the plant of each phase and its linear analysis\n");

/* ---- the payload module (sim_modules.h) ---- */

typedef struct payload_module {
  sim_payload_cfg cfg;
  int body;
  double mass0, ipos0[3], inertia0[3], iquat0[4]; /* the body's own */
  double mass1, ipos1[3], inertia1[3], iquat1[4]; /* with the payload */
  mjData* scratch;                                /* mj_setConst's workspace (the run's data untouched) */
  int attached;
  mjtByte sameframe0; /* the body's body_sameframe as compiled */
} payload_module;

static void set_body(mjModel* m, int b, double mass, const double ipos[3], const double inertia[3],
                     const double iquat[4]) {
  m->body_mass[b] = mass;
  memcpy(m->body_ipos + 3 * b, ipos, 3 * sizeof *ipos);
  memcpy(m->body_inertia + 3 * b, inertia, 3 * sizeof *inertia);
  memcpy(m->body_iquat + 4 * b, iquat, 4 * sizeof *iquat);
}

/* Carry the payload or not: the body's mass properties, the model's constants, and the kinematics
 * and mass matrix of the current state again (for the physics step about to be taken). */
static void carry(payload_module* pm, sim* s, int on) {
  if (on)
    set_body(s->m, pm->body, pm->mass1, pm->ipos1, pm->inertia1, pm->iquat1);
  else
    set_body(s->m, pm->body, pm->mass0, pm->ipos0, pm->inertia0, pm->iquat0);
  /* MuJoCo skips the inertial frame of a body compiled with it at the body's origin
   * (body_sameframe): the moved CoG would be ignored (mass counted, its offset not) */
  s->m->body_sameframe[pm->body] = on ? 0 : pm->sameframe0;
  mj_setConst(s->m, pm->scratch);
  pm->attached = on;
}

static int module_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  payload_module* pm = ctx;
  (void)e;
  int want = t_s >= pm->cfg.pickup_s - 1e-9 && t_s < pm->cfg.release_s - 1e-9; /* step times carry rounding */
  if (want != pm->attached) {
    carry(pm, s, want);
    mj_step1(s->m, s->d); /* this step's kinematics, inertia and gravity with the new mass properties */
  }
  return 0;
}

static int module_after_kinematics(void* ctx, const sim* s, double t_s, mmc_err* e) {
  const payload_module* pm = ctx;
  (void)t_s;
  (void)e;
  s->loads->payload_kg = pm->attached ? pm->cfg.mass_kg : 0.0;
  return 0;
}

static void module_reset(void* ctx, sim* s) {
  payload_module* pm = ctx;
  int want = pm->cfg.pickup_s <= 0.0; /* carried from the start, or not yet */
  if (want != pm->attached) carry(pm, s, want);
}

static void module_close(void* ctx) {
  payload_module* pm = ctx;
  if (pm->scratch) mj_deleteData(pm->scratch);
  free(pm);
}

static int module_attach(sim* s, const void* cfg, mmc_err* e) {
  payload_module* pm = calloc(1, sizeof *pm);
  if (!pm) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the payload");
  pm->cfg = *(const sim_payload_cfg*)cfg;
  pm->body = s->v.body;
  mjModel* m = s->m;
  int b = pm->body;
  pm->mass0 = m->body_mass[b];
  memcpy(pm->ipos0, m->body_ipos + 3 * b, sizeof pm->ipos0);
  memcpy(pm->inertia0, m->body_inertia + 3 * b, sizeof pm->inertia0);
  memcpy(pm->iquat0, m->body_iquat + 4 * b, sizeof pm->iquat0);
  pm->sameframe0 = m->body_sameframe[b];
  /* geoms and sites placed at the inertial frame (sameframe 2) stay where they are in the body's
   * frame when the CoG moves: computed from their own pos and quat, which hold the same frame */
  for (int g = 0; g < m->ngeom; g++)
    if (m->geom_bodyid[g] == b && m->geom_sameframe[g] == 2) m->geom_sameframe[g] = 0;
  for (int k = 0; k < m->nsite; k++)
    if (m->site_bodyid[k] == b && m->site_sameframe[k] == 2) m->site_sameframe[k] = 0;
  const sim_plant* nominal = &s->phase[0].plant;
  double c_p[3];
  for (int k = 0; k < 3; k++) c_p[k] = nominal->cog_b_m[k] + pm->cfg.cog_m[k];
  sim_payload_combine(m, b, &pm->cfg, c_p, &pm->mass1, pm->ipos1, pm->inertia1, pm->iquat1);
  /* the carrying plant, measured on the model with the payload, then the model restored */
  sim_plant carrying;
  set_body(m, b, pm->mass1, pm->ipos1, pm->inertia1, pm->iquat1);
  int rc = sim_plant_from_model(m, &s->v, &carrying);
  set_body(m, b, pm->mass0, pm->ipos0, pm->inertia0, pm->iquat0);
  if (rc != 0) {
    free(pm);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the payload's plant");
  }
  snprintf(s->phase[0].name, sizeof s->phase[0].name, "before pickup");
  if (pm->cfg.pickup_s > 0.0) {
    rc = sim_phase_add(s, "carrying", pm->cfg.pickup_s, &carrying, e);
  } else { /* carried from the start */
    snprintf(s->phase[0].name, sizeof s->phase[0].name, "carrying");
    s->phase[0].plant = carrying;
  }
  if (rc == 0 && isfinite(pm->cfg.release_s) && pm->cfg.release_s < s->sc->duration_s)
    rc = sim_phase_add(s, "after release", pm->cfg.release_s, nominal, e);
  if (rc != 0) {
    free(pm);
    return -1;
  }
  if (!(pm->scratch = mj_makeData(m))) {
    free(pm);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the payload's workspace");
  }
  sim_hooks h = {.name = "payload", .ctx = pm, .after_kinematics = module_after_kinematics,
                 .substep = module_substep, .reset = module_reset, .close = module_close};
  if (sim_hook_add(s, &h, e) == 0) return 0;
  module_close(pm);
  return -1;
}

const sim_module sim_module_payload = {.block = &sim_payload_block, .attach = module_attach};
