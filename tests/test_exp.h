/* Helpers for tests of sim/ and exp/: load a scenario with every kind, and the context of a kind's
 * run (the model loaded once, the --set strings as typed overrides), as `mmcsim run` builds them
 * (header-only, like test_util.h). */
#ifndef MMC_TEST_EXP_H
#define MMC_TEST_EXP_H

#include <stdio.h>
#include <string.h>

#include "exp.h"
#include "exp_flight.h"
#include "sim_setup.h"
#include "sim_summary.h"
#include "test_util.h"

/* exp_scenario_load; 0, or -1 after printing the error. */
static inline int test_scenario(const char* path, sim_scenario* sc) {
  mmc_err e;
  if (exp_scenario_load(path, sc, &e) == 0) return 0;
  fprintf(stderr, "%s\n", e.msg);
  return -1;
}

/* exp_scenario_load of the source tree's file rel; 0, or -1 after printing the error. */
static inline int test_source_scenario(const char* rel, sim_scenario* sc) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", MMC_SOURCE_DIR, rel);
  return test_scenario(path, sc);
}

/* Load the model at path for the whole test (sim_model_free it); 0, or -1 after printing the error and
 * failing a check. */
static inline int test_model_load(sim_model* mdl, const char* path) {
  mmc_err e;
  if (sim_model_load(mdl, path, NULL, &e) == 0) return 0;
  fprintf(stderr, "%s\n", e.msg);
  CHECK(0);
  return -1;
}

/* The parameters of a run on the loaded model mdl without a scenario: its numerics, then the --set
 * strings sets[0..n), validated (what the identifications are given; the old exp_ident_params).
 * 0, or -1 with e. */
static inline int test_model_params(const sim_model* mdl, const char* const* sets, int n, mmc_params* p, mmc_err* e) {
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (sim_overrides_parse(&ov, sets, n, e) != 0) return -1;
  return sim_params_resolve(&mdl->params, NULL, &ov, p, e);
}

/* The parameters of the free-flight model models/mmc_quad.xml as a run without --set has them.  0, or -1
 * after printing the error and failing a check. */
static inline int test_quad_params(mmc_params* p) {
  sim_model mdl;
  mmc_err e;
  char model[512];
  snprintf(model, sizeof model, "%s/models/mmc_quad.xml", MMC_SOURCE_DIR);
  if (test_model_load(&mdl, model) != 0) return -1;
  int rc = test_model_params(&mdl, NULL, 0, p, &e);
  sim_model_free(&mdl);
  if (rc != 0) {
    fprintf(stderr, "%s\n", e.msg);
    CHECK(0);
  }
  return rc;
}

/* The configuration of block b in sc, writable (a test that edits a loaded block, as it edited the
 * scenario's own fields before blocks); NULL when b is not in sc's schema.  sc is the caller's own,
 * so its block storage is writable. */
static inline void* test_block(sim_scenario* sc, const sim_block* b) {
  return (void*)sim_scenario_block(sc, b, NULL);
}

/* Take block b out of sc as if the file had none: its configuration zeroed (for the sensors: the
 * truth passed through) and not present (a run opens without it).  0, or -1 when b is not in sc's
 * schema. */
static inline int test_block_remove(sim_scenario* sc, const sim_block* b) {
  for (int i = 0; i < sc->n_blocks; i++)
    if (sc->block[i].def == b) {
      memset(sc->block[i].cfg, 0, sizeof sc->block[i].cfg);
      sc->block[i].present = 0;
      return 0;
    }
  return -1;
}

/* What a kind's run needs (free with test_ctx_close). */
typedef struct test_ctx {
  sim_model model;
  sim_overrides ov;
  exp_ctx c;
  mmc_err e; /* the last error */
} test_ctx;

/* The context of sc with the --set strings sets[0..n) and out_dir (NULL: none).  0, or -1 with t->e. */
static inline int test_ctx_open(test_ctx* t, const sim_scenario* sc, const char* const* sets, int n,
                                const char* out_dir) {
  memset(t, 0, sizeof *t);
  sim_overrides_clear(&t->ov);
  if (sim_overrides_parse(&t->ov, sets, n, &t->e) != 0) return -1;
  if (sim_model_load(&t->model, sc->model_path, sc->path, &t->e) != 0) return -1;
  t->c.sc = sc;
  t->c.model = &t->model;
  t->c.ov = &t->ov;
  t->c.out_dir = out_dir;
  return 0;
}

static inline void test_ctx_close(test_ctx* t) { sim_model_free(&t->model); }

/* Defines static int NAME(sc, sets, n, out_dir, r, err): the kind's own function
 * FN(const exp_ctx*, RESULT*, mmc_err*) on sc with the --set strings sets[0..n) and its files into out_dir
 * (NULL: none), in a context of its own (test_ctx); 0, or -1 with *err. */
#define TEST_EXP_RUNNER(name, fn, result_type)                                                               \
  static int name(const sim_scenario* sc, const char* const* sets, int n, const char* out_dir, result_type* r, \
                  mmc_err* err) {                                                                           \
    test_ctx t;                                                                                             \
    int rc = test_ctx_open(&t, sc, sets, n, out_dir);                                                       \
    if (rc == 0) rc = fn(&t.c, r, &t.e);                                                                    \
    if (rc != 0) *err = t.e;                                                                                \
    test_ctx_close(&t);                                                                                     \
    return rc;                                                                                              \
  }

/* Open a simulation of sc with the --set strings (the kind's own setup, exp_open).  0, or -1 with
 * the message in err. */
static inline int test_sim_open(sim* s, const sim_scenario* sc, const char* const* sets, int n, test_ctx* t) {
  if (test_ctx_open(t, sc, sets, n, NULL) != 0) return -1;
  if (exp_open(s, &t->c, NULL, 0, &t->e) == 0) return 0;
  test_ctx_close(t);
  return -1;
}

/* Fly sc once, as exp_fly does, with the hooks hooks[0..n_hooks) added to the simulation (what the
 * old sim_fly_hooked did with a per-tick hook): the log into out_dir (NULL: none), the summary into
 * sum.  0 when the run completed or diverged (sum->diverged), -1 with e. */
static inline int test_fly_hooked(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir,
                                  const sim_hooks* hooks, int n_hooks, sim_summary* sum, mmc_err* e) {
  memset(sum, 0, sizeof *sum);
  sum->sc = sc;
  test_ctx t;
  if (test_ctx_open(&t, sc, sets, n_sets, out_dir) != 0) {
    *e = t.e;
    test_ctx_close(&t);
    return -1;
  }
  t.c.hooks = hooks;
  t.c.n_hooks = n_hooks;
  sim s;
  if (exp_open(&s, &t.c, NULL, 1, e) != 0) {
    test_ctx_close(&t);
    return -1;
  }
  sim_result res;
  int rc = sim_run(&s, out_dir, &res, e);
  if (rc == 0) {
    sim_summary_from_result(sum, sc, &s.p, &res, out_dir);
    sim_result_free(&res);
  }
  sim_close(&s);
  test_ctx_close(&t);
  return rc;
}

#endif
