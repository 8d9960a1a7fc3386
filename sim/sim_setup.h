/* sim_setup: the one setup path of every run, command and the library.
 *
 *   sim_model_load          the model file, loaded and compiled once (mj_loadXML), with its numerics;
 *                           a run edits a copy of it (mj_copyModel), never the loaded model itself, so
 *                           the trials of an experiment or a sweep share one load
 *   sim_overrides_parse     --set NAME=VALUE strings to typed overrides {parameter index, value},
 *                           each parsed and range-checked once (the library's sets are the same strings)
 *   sim_params_resolve      the parameters of a run, in this order: the model's numerics, the
 *                           scenario's params:, the overrides; then validated together
 *                           (mmc_params_validate) by this one function, for run, analyze, sweep,
 *                           check-model and the library alike
 *
 * Errors are MMC_ERR_INPUT (a model that does not load, a parameter out of its range or breaking a
 * rule between parameters) or MMC_ERR_NOMEM. */
#ifndef SIM_SETUP_H
#define SIM_SETUP_H

#include <mujoco/mujoco.h>

#include "mmc_err.h"
#include "mmc_params.h"

struct sim_scenario;

enum { SIM_OVERRIDES_MAX = 64 };

/* One typed parameter override. */
typedef struct sim_override {
  int param;    /* index into mmc_param_table() */
  double value; /* in the parameter's range */
} sim_override;

/* Overrides applied in order (a later one of the same parameter wins). */
typedef struct sim_overrides {
  int n;
  sim_override o[SIM_OVERRIDES_MAX];
} sim_overrides;

void sim_overrides_clear(sim_overrides* ov);
/* Append "NAME=VALUE" strings (--set), each checked: the message names the option, the parameter
 * (with a did-you-mean) and its allowed range. */
int sim_overrides_parse(sim_overrides* ov, const char* const* sets, int n_sets, mmc_err* e);
/* Append one override; a value outside the parameter's range is refused ("NAME = V is out of range
 * (allowed RANGE)"). */
int sim_overrides_add(sim_overrides* ov, int param, double value, mmc_err* e);
/* Append all of src to ov. */
int sim_overrides_append(sim_overrides* ov, const sim_overrides* src, mmc_err* e);

/* A model file, loaded once. */
typedef struct sim_model {
  mjModel* m;         /* compiled from the file; read only (runs edit copies of it) */
  mmc_params params;  /* its <custom><numeric> values */
  char path[1024];
} sim_model;

/* mj_loadXML with MuJoCo's message made one line: the model, or NULL with err "cannot load 'PATH':
 * MESSAGE".  The one way every command loads a model file (check-model too, which reads a model
 * whose numerics may be missing). */
mjModel* sim_load_model(const char* path, char* err, size_t errsz);

/* Load path and read its numerics.  context (a scenario's path, or NULL) prefixes a load failure:
 * "CONTEXT: model: cannot load ...".  Free with sim_model_free. */
int sim_model_load(sim_model* mdl, const char* path, const char* context, mmc_err* e);
void sim_model_free(sim_model* mdl);

/* The parameters of a run: base (a model's numerics), then sc's params: (sc may be NULL), then ov
 * (may be NULL), validated.  A rule a parameter of the scenario breaks is reported at its line of
 * the scenario file. */
int sim_params_resolve(const mmc_params* base, const struct sim_scenario* sc, const sim_overrides* ov,
                       mmc_params* p, mmc_err* e);

#endif
