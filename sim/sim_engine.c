#include "sim_engine.h"

#include <stdlib.h>

#include "mmc_rotor.h"
#include "sim.h"

typedef struct engine_ctx {
  mmc_engine en[4];
  int n_init; /* engines initialised (freed by close) */
} engine_ctx;

/* The ripple streams of the four rotors: the scenario's seed, the rotor's index and a constant of
 * this module's own, so that the wind's stream of the same seed is not this one. */
static uint64_t rotor_seed(unsigned long long seed, int j) {
  return mmc_rng_hash(mmc_rng_hash((uint64_t)seed ^ UINT64_C(0x656e67696e65)) + (uint64_t)j);
}

static int engine_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  (void)t_s;
  (void)e;
  engine_ctx* c = ctx;
  for (int j = 0; j < 4; j++)
    s->d->act[s->v.actadr_rotor[j]] = mmc_engine_step(&c->en[j], s->d->ctrl[s->v.act_rotor[j]]);
  return 0;
}

static void engine_reset(void* ctx, sim* s) {
  engine_ctx* c = ctx;
  double omega = mmc_params_hover_omega(&s->p); /* the rotors' initial speed (sim_reset) */
  for (int j = 0; j < 4; j++) mmc_engine_reset(&c->en[j], omega, rotor_seed(s->sc->seed, j));
}

static void engine_close(void* ctx) {
  engine_ctx* c = ctx;
  for (int j = 0; j < c->n_init; j++) mmc_engine_free(&c->en[j]);
  free(c);
}

int sim_engine_attach(sim* s, mmc_err* e) {
  if (!mmc_engine_on(&s->p)) return 0;
  engine_ctx* c = calloc(1, sizeof *c);
  if (!c) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the engine dynamics");
  mmc_engine_cfg cfg;
  mmc_engine_cfg_from_params(&s->p, s->m->opt.timestep, &cfg);
  for (; c->n_init < 4; c->n_init++) {
    if (mmc_engine_init(&c->en[c->n_init], &cfg) != 0) {
      engine_close(c);
      return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the engine's dead time (%d steps)", cfg.n_dead);
    }
  }
  sim_hooks h = {.name = "engine", .ctx = c, .substep = engine_substep, .reset = engine_reset, .close = engine_close};
  if (sim_hook_add(s, &h, e) != 0) {
    engine_close(c);
    return -1;
  }
  mmc_model_engine_hold(s->m, &s->v);
  return 0;
}
