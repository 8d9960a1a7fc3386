/* Helpers shared by the plugin tests: load a model of the source tree, read its parameters, apply
 * them and attach the plugin, failing loudly (with MuJoCo's or the plugin's message). */
#ifndef PLUGIN_TEST_UTIL_H
#define PLUGIN_TEST_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_plugin.h"

static inline mjModel* pt_load(const char* rel_path, char* err, int errsz) {
  char path[1024];
  snprintf(path, sizeof(path), "%s/%s", MMC_SOURCE_DIR, rel_path);
  err[0] = '\0';
  return mj_loadXML(path, NULL, err, errsz);
}

static inline mjModel* pt_load_or_die(const char* rel_path) {
  char err[1024];
  mjModel* m = pt_load(rel_path, err, sizeof(err));
  if (!m) {
    fprintf(stderr, "cannot load %s: %s\n", rel_path, err);
    exit(2);
  }
  if (err[0]) { /* a compiler warning is a failure, as in MuJoCo's own tests */
    fprintf(stderr, "MuJoCo warned on %s: %s\n", rel_path, err);
    exit(2);
  }
  return m;
}

/* Apply an edited parameter set and attach (the model's own values already read into p). */
static inline mmc_plugin* pt_apply_attach(mjModel* m, const mmc_params* p, mmc_vehicle* v) {
  char err[512];
  if (mmc_model_apply(m, p, err, sizeof(err)) != 0 || mmc_vehicle_find(m, v, err, sizeof(err)) != 0) {
    fprintf(stderr, "apply failed: %s\n", err);
    exit(2);
  }
  mmc_plugin* pl = mmc_plugin_attach(m, p, err, sizeof(err));
  if (!pl) {
    fprintf(stderr, "attach failed: %s\n", err);
    exit(2);
  }
  return pl;
}

static inline void pt_read_params_or_die(const mjModel* m, mmc_params* p) {
  char err[512];
  if (mmc_params_from_model(m, p, err, sizeof(err)) != 0) {
    fprintf(stderr, "params: %s\n", err);
    exit(2);
  }
}

/* Read params into p (from the model), apply them, attach. */
static inline mmc_plugin* pt_setup(mjModel* m, mmc_params* p, mmc_vehicle* v) {
  pt_read_params_or_die(m, p);
  return pt_apply_attach(m, p, v);
}

/* A test's vehicle: a model of the source tree, its parameters, the vehicle's ids, the plugin attached
 * and data.  pt_rig_open; or pt_rig_load, an edit of p, pt_rig_attach; then pt_rig_close. */
typedef struct pt_rig {
  mjModel* m;
  mmc_params p;
  mmc_vehicle v;
  mmc_plugin* pl; /* NULL once detached by the test itself */
  mjData* d;
} pt_rig;

/* Load rel_path and read its parameters into r->p. */
static inline void pt_rig_load(pt_rig* r, const char* rel_path) {
  memset(r, 0, sizeof *r);
  r->m = pt_load_or_die(rel_path);
  pt_read_params_or_die(r->m, &r->p);
}

/* Apply r->p, attach the plugin, make the data. */
static inline void pt_rig_attach(pt_rig* r) {
  r->pl = pt_apply_attach(r->m, &r->p, &r->v);
  r->d = mj_makeData(r->m);
}

/* pt_rig_load and pt_rig_attach: the model's own parameters. */
static inline void pt_rig_open(pt_rig* r, const char* rel_path) {
  pt_rig_load(r, rel_path);
  pt_rig_attach(r);
}

static inline void pt_rig_close(pt_rig* r) {
  mmc_plugin_detach(r->pl);
  mj_deleteData(r->d);
  mj_deleteModel(r->m);
}

#endif
