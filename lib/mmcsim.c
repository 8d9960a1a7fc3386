/* The library API (include/mmcsim/mmcsim.h) over the simulation core: exp_scenario_load, sim_setup,
 * sim_tick. */
#include "mmcsim/mmcsim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ana_report.h"
#include "ctl_plugin.h"
#include "exp.h"
#include "mmc_json.h"
#include "sim.h"
#include "sim_summary.h"

struct mmcsim_sim {
  sim_scenario sc;
  sim_model model;
  sim s;
  int open;      /* s is open */
  int ended;     /* the run has ended (status set) */
  char status[MMC_ERR_MSG_MAX];
  double force_w_n[3], torque_w_n_m[3]; /* mmcsim_set_force's, on body v.body */
  char* summary;                        /* the summary JSON of the ended run, or NULL */
};

/* The force of mmcsim_set_force, added before every physics step (the hook table's substep: the
 * arrays are cleared before the substep hooks, which add, so a scenario's wind or pulses stay). */
static int force_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  (void)t_s, (void)e;
  const mmcsim_sim* x = ctx;
  double* f = s->d->xfrc_applied + 6 * s->v.body;
  for (int i = 0; i < 3; i++) {
    f[i] += x->force_w_n[i];
    f[3 + i] += x->torque_w_n_m[i];
  }
  return 0;
}

static void force_reset(void* ctx, sim* s) {
  (void)s;
  mmcsim_sim* x = ctx;
  memset(x->force_w_n, 0, sizeof x->force_w_n);
  memset(x->torque_w_n_m, 0, sizeof x->torque_w_n_m);
}

/* The run has ended with r: its status, its summary as JSON. */
static void ended(mmcsim_sim* x, const sim_result* r) {
  snprintf(x->status, sizeof x->status, "%s", r->status);
  x->ended = 1;
  sim_summary* sum = calloc(1, sizeof *sum);
  if (!sum) return;
  sim_summary_from_result(sum, &x->sc, &x->s.p, r, NULL);
  cJSON* o = sim_summary_json(sum);
  free(sum);
  if (!o) return;
  cJSON_DeleteItemFromObjectCaseSensitive(o, "performance"); /* wall times: not reproducible */
  mmc_json_stamp(o, "mmcsim.run");
  x->summary = cJSON_PrintUnformatted(o);
  cJSON_Delete(o);
}


/* Start the run and fly its first tick (t = 0). */
static int begin(mmcsim_sim* x, mmc_err* e) {
  x->ended = 0;
  free(x->summary);
  x->summary = NULL;
  snprintf(x->status, sizeof x->status, "running");
  if (sim_begin(&x->s, NULL, 0, 0, e) != 0) return -1;
  int t = sim_tick(&x->s, e);
  if (t < 0) return -1;
  if (t == 0) { /* a run of one tick */
    sim_result r;
    if (sim_end(&x->s, 0, &r, e) != 0) return -1;
    ended(x, &r);
    sim_result_free(&r);
  }
  return 0;
}

static mmcsim_sim* open_sim(const char* scenario_path, const char* const* sets, int n_sets,
                            const mmcsim_controller* ctl, void* user, char* err, size_t errsz) {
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
  if (ok && ctl) { /* the caller's controller in place of the scenario's */
    char why[512];
    if (ctl_plugin_check_api(ctl, why, sizeof why) != 0) {
      mmc_err_set(&e, MMC_ERR_INPUT, "mmcsim_open_controller: %s", why);
      ok = 0;
    }
    memset(&x->sc.controller_cfg, 0, sizeof x->sc.controller_cfg);
    x->sc.controller_cfg.api = ctl;
    x->sc.controller_cfg.user = user;
    x->sc.controller = &ctl_law_plugin;
  }
  ok = ok && sim_overrides_parse(&ov, sets, n_sets, &e) == 0 &&
       sim_model_load(&x->model, x->sc.model_path, x->sc.path, &e) == 0;
  ok = ok && sim_params_resolve(&x->model.params, &x->sc, &ov, &p, &e) == 0 &&
       sim_open(&x->s, &x->sc, &x->model, &p, NULL, NULL, &e) == 0;
  x->open = ok;
  sim_hooks force = {.name = "mmcsim_set_force", .ctx = x, .substep = force_substep, .reset = force_reset};
  ok = ok && sim_hook_add(&x->s, &force, &e) == 0;
  if (ok && begin(x, &e) == 0) return x;
  snprintf(err, errsz, "%s", e.msg);
  mmcsim_close(x);
  return NULL;
}

mmcsim_sim* mmcsim_open(const char* scenario_path, const char* const* sets, int n_sets, char* err, size_t errsz) {
  return open_sim(scenario_path, sets, n_sets, NULL, NULL, err, errsz);
}

mmcsim_sim* mmcsim_open_controller(const char* scenario_path, const char* const* sets, int n_sets,
                                   const mmcsim_controller* controller, void* user, char* err, size_t errsz) {
  if (!controller) {
    snprintf(err, errsz, "mmcsim_open_controller: no controller given");
    return NULL;
  }
  return open_sim(scenario_path, sets, n_sets, controller, user, err, errsz);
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
    ended(x, &r);
    sim_result_free(&r);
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
    if (sim_axis_key(a) && !strcmp(key, sim_axis_key(a))) {
      if (sim_set_ref(&x->s, a, value, &e) == 0) return 0;
      snprintf(x->status, sizeof x->status, "%.64s: %.900s", key, e.msg);
      return -1;
    }
  char allowed[256] = "";
  for (int a = 0; a < SIM_AXIS_COUNT; a++)
    snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s%s", a ? " " : "", sim_axis_key(a));
  snprintf(x->status, sizeof x->status, "unknown reference '%.64s' (allowed: %s)", key, allowed);
  return -1;
}

int mmcsim_column_count(const mmcsim_sim* x) {
  (void)x;
  return sim_log_column_count();
}

const char* mmcsim_column_name(const mmcsim_sim* x, int i) {
  return i >= 0 && i < mmcsim_column_count(x) ? sim_log_columns()[i].name : NULL;
}

const char* mmcsim_column_unit(const mmcsim_sim* x, int i) {
  return i >= 0 && i < mmcsim_column_count(x) ? sim_log_columns()[i].unit : NULL;
}

int mmcsim_get_row(const mmcsim_sim* x, double* values, int n) {
  int nc = sim_log_column_count();
  if (n < nc) return -1;
  const sim_log_row* r = sim_last_row(&x->s);
  for (int c = 0; c < nc; c++) values[c] = sim_log_get(r, c);
  return 0;
}

int mmcsim_step_rows(mmcsim_sim* x, int n_ticks, double* rows, int row_len, int* n_rows) {
  *n_rows = 0;
  if (row_len < sim_log_column_count()) {
    snprintf(x->status, sizeof x->status, "mmcsim_step_rows: row_len %d is below the %d columns", row_len,
             sim_log_column_count());
    return -1;
  }
  for (int i = 0; i < n_ticks; i++) {
    double t0 = mmcsim_time(x);
    int rc = mmcsim_step(x, 1);
    if (rc >= 0 && mmcsim_time(x) != t0) { /* a new row, the run's last one too */
      mmcsim_get_row(x, rows + (size_t)*n_rows * (size_t)row_len, row_len);
      (*n_rows)++;
    }
    if (rc != 0) return rc;
  }
  return 0;
}

int mmcsim_set_force(mmcsim_sim* x, const double force_w_n[3], const double torque_w_n_m[3]) {
  for (int i = 0; i < 3; i++)
    if ((force_w_n && !isfinite(force_w_n[i])) || (torque_w_n_m && !isfinite(torque_w_n_m[i]))) {
      snprintf(x->status, sizeof x->status, "mmcsim_set_force: a component is not a finite number");
      return -1;
    }
  for (int i = 0; i < 3; i++) {
    x->force_w_n[i] = force_w_n ? force_w_n[i] : 0.0;
    x->torque_w_n_m[i] = torque_w_n_m ? torque_w_n_m[i] : 0.0;
  }
  return 0;
}

const char* mmcsim_summary_json(mmcsim_sim* x) { return x->ended ? x->summary : NULL; }

int mmcsim_get_param(const mmcsim_sim* x, const char* name, double* value) {
  int i = mmc_param_find(name);
  if (i < 0) return -1;
  *value = mmc_param_get(&x->s.p, i);
  return 0;
}

char* mmcsim_analyze_json(const mmcsim_sim* x, const char* const* sets, int n_sets, char* err, size_t errsz) {
  mmc_err e;
  mmc_err_clear(&e);
  sim_overrides ov;
  sim_overrides_clear(&ov);
  mmc_params p;
  if (sim_overrides_parse(&ov, sets, n_sets, &e) != 0 || sim_params_resolve(&x->s.p, NULL, &ov, &p, &e) != 0) {
    snprintf(err, errsz, "%s", e.msg);
    return NULL;
  }
  ana_results* r = malloc(sizeof *r);
  if (!r) return snprintf(err, errsz, "out of memory"), NULL;
  char* text = NULL;
  if (ana_results_compute(&p, x->s.gimbal, r, err, errsz) == 0 && ana_results_compare(r, err, errsz) == 0) {
    cJSON* o = ana_results_json(r);
    text = o ? cJSON_Print(o) : NULL;
    cJSON_Delete(o);
    if (!text) snprintf(err, errsz, "out of memory for the analysis JSON");
  }
  free(r);
  return text;
}

void mmcsim_free(void* p) { free(p); }

const char* mmcsim_status(const mmcsim_sim* x) { return x->status; }

void mmcsim_close(mmcsim_sim* x) {
  if (!x) return;
  if (x->open) sim_close(&x->s);
  sim_model_free(&x->model);
  free(x->summary);
  free(x);
}
