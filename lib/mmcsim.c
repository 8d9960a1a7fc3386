/* The library API (mmcsim.h) over the simulation core: exp_scenario_load, sim_setup, sim_tick. */
#include "mmcsim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp.h"
#include "sim.h"

struct mmcsim_sim {
  sim_scenario sc;
  sim_model model;
  sim s;
  int open;      /* s is open */
  int ended;     /* the run has ended (status set) */
  char status[MMC_ERR_MSG_MAX];
};

static const char* const k_ref_keys[SIM_AXIS_COUNT] = {"roll_deg", "pitch_deg", "yaw_deg", "height_m"};

/* Start the run and fly its first tick (t = 0). */
static int begin(mmcsim_sim* x, mmc_err* e) {
  x->ended = 0;
  snprintf(x->status, sizeof x->status, "running");
  if (sim_begin(&x->s, NULL, 0, 0, e) != 0) return -1;
  int t = sim_tick(&x->s, e);
  if (t < 0) return -1;
  if (t == 0) { /* a run of one tick */
    sim_result r;
    if (sim_end(&x->s, 0, &r, e) != 0) return -1;
    snprintf(x->status, sizeof x->status, "%s", r.status);
    sim_result_free(&r);
    x->ended = 1;
  }
  return 0;
}

mmcsim_sim* mmcsim_open(const char* scenario_path, const char* const* sets, int n_sets, char* err, size_t errsz) {
  mmcsim_sim* x = calloc(1, sizeof *x);
  mmc_err e;
  mmc_err_clear(&e);
  if (!x) {
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  sim_overrides ov;
  sim_overrides_clear(&ov);
  mmc_params p;
  int ok = exp_scenario_load(scenario_path, &x->sc, &e) == 0;
  const exp_kind* k = ok ? exp_kind_of(&x->sc) : NULL;
  if (ok && k != exp_kind_find("flight") && k != exp_kind_find("gimbal_steps")) {
    mmc_err_set(&e, MMC_ERR_INPUT, "%s: kind %s cannot be stepped (the library steps kinds flight and gimbal_steps)",
                scenario_path, x->sc.kind_name);
    ok = 0;
  }
  ok = ok && sim_overrides_parse(&ov, sets, n_sets, &e) == 0 &&
       sim_model_load(&x->model, x->sc.model_path, x->sc.path, &e) == 0;
  ok = ok && sim_params_resolve(&x->model.params, &x->sc, &ov, &p, &e) == 0 &&
       sim_open(&x->s, &x->sc, &x->model, &p, NULL, NULL, &e) == 0;
  x->open = ok;
  if (ok && begin(x, &e) == 0) return x;
  snprintf(err, errsz, "%s", e.msg);
  mmcsim_close(x);
  return NULL;
}

int mmcsim_step(mmcsim_sim* x, int n_ticks) {
  if (x->ended) return 1;
  mmc_err e;
  mmc_err_clear(&e);
  for (int i = 0; i < n_ticks; i++) {
    int t = sim_tick(&x->s, &e);
    if (t > 0) continue;
    sim_result r;
    if (t < 0 || sim_end(&x->s, t < 0, &r, &e) != 0) {
      snprintf(x->status, sizeof x->status, "%s", e.msg);
      x->ended = 1;
      return -1;
    }
    snprintf(x->status, sizeof x->status, "%s", r.status);
    sim_result_free(&r);
    x->ended = 1;
    return 1;
  }
  return 0;
}

int mmcsim_reset(mmcsim_sim* x) {
  mmc_err e;
  mmc_err_clear(&e);
  if (!x->ended) {
    sim_result r;
    sim_end(&x->s, 1, &r, NULL);
  }
  if (begin(x, &e) == 0) return 0;
  snprintf(x->status, sizeof x->status, "%s", e.msg);
  x->ended = 1;
  return -1;
}

double mmcsim_time(const mmcsim_sim* x) { return sim_last_row(&x->s)->t_s; }

int mmcsim_get(const mmcsim_sim* x, const char* column, double* value) {
  int c = sim_log_column_find(column);
  if (c < 0) return -1;
  *value = sim_log_get(sim_last_row(&x->s), c);
  return 0;
}

int mmcsim_set_ref(mmcsim_sim* x, const char* key, double value) {
  mmc_err e;
  for (int a = 0; a < SIM_AXIS_COUNT; a++)
    if (!strcmp(key, k_ref_keys[a])) {
      if (sim_set_ref(&x->s, a, value, &e) == 0) return 0;
      snprintf(x->status, sizeof x->status, "%.64s: %.900s", key, e.msg);
      return -1;
    }
  snprintf(x->status, sizeof x->status, "unknown reference '%s' (allowed: roll_deg pitch_deg yaw_deg height_m)", key);
  return -1;
}

const char* mmcsim_status(const mmcsim_sim* x) { return x->status; }

void mmcsim_close(mmcsim_sim* x) {
  if (!x) return;
  if (x->open) sim_close(&x->s);
  sim_model_free(&x->model);
  free(x);
}
