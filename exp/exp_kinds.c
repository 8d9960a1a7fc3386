/* The table of kinds, and what every kind shares: loading a scenario with them, opening a
 * simulation, running a kind into a result. */
#include <stdlib.h>
#include <string.h>

#include "exp.h"

extern const exp_kind exp_kind_flight;            /* exp_flight.c */
extern const exp_kind exp_kind_frequency_response; /* exp_freq.c */
extern const exp_kind exp_kind_gain_ramp;         /* exp_gain.c */
extern const exp_kind exp_kind_critical_gain;     /* exp_gain.c */
extern const exp_kind exp_kind_rate_steps;        /* exp_rate.c */
extern const exp_kind exp_kind_linearize;         /* exp_lin.c */
extern const exp_kind exp_kind_gimbal_steps;      /* exp_flight.c */
extern const exp_kind exp_kind_identify_inertia;  /* exp_ident_kinds.c */
extern const exp_kind exp_kind_identify_servo;    /* exp_ident_kinds.c */
extern const exp_kind exp_kind_convergence;       /* exp_conv.c */

/* The kinds, in the order --help and the report list them. */
static const exp_kind* const k_kinds[] = {
    &exp_kind_flight,
    &exp_kind_frequency_response,
    &exp_kind_gain_ramp,
    &exp_kind_critical_gain,
    &exp_kind_rate_steps,
    &exp_kind_linearize,
    &exp_kind_gimbal_steps,
    &exp_kind_identify_inertia,
    &exp_kind_identify_servo,
    &exp_kind_convergence,
};
enum { k_n_kinds = sizeof k_kinds / sizeof k_kinds[0] };

int exp_kind_count(void) { return k_n_kinds; }

const exp_kind* exp_kind_at(int i) { return i >= 0 && i < k_n_kinds ? k_kinds[i] : NULL; }

const exp_kind* exp_kind_find(const char* name) {
  for (int i = 0; name && i < k_n_kinds; i++)
    if (!strcmp(k_kinds[i]->decl.name, name)) return k_kinds[i];
  return NULL;
}

const exp_kind* exp_kind_of(const sim_scenario* sc) { return exp_kind_at(sc->kind); }

int exp_scenario_load(const char* path, sim_scenario* sc, mmc_err* e) {
  return exp_scenario_load_set(path, NULL, 0, sc, e);
}

int exp_scenario_load_set(const char* path, const sim_field_set* sets, int n_sets, sim_scenario* sc, mmc_err* e) {
  sim_kind_decl decl[k_n_kinds];
  for (int i = 0; i < k_n_kinds; i++) decl[i] = k_kinds[i]->decl;
  sim_scenario_schema schema = {.kinds = decl, .n_kinds = k_n_kinds, .blocks = NULL, .n_blocks = 0};
  return sim_scenario_load_set(path, &schema, sets, n_sets, sc, e);
}

int exp_scenario_field_check(const char* path, char* err, size_t errsz) {
  sim_kind_decl decl[k_n_kinds];
  for (int i = 0; i < k_n_kinds; i++) decl[i] = k_kinds[i]->decl;
  sim_scenario_schema schema = {.kinds = decl, .n_kinds = k_n_kinds, .blocks = NULL, .n_blocks = 0};
  return sim_scenario_field_check(&schema, path, err, errsz);
}

int exp_params(const exp_ctx* c, const sim_overrides* extra, mmc_params* p, mmc_err* e) {
  sim_overrides all;
  sim_overrides_clear(&all);
  if (sim_overrides_append(&all, c->ov, e) != 0 || sim_overrides_append(&all, extra, e) != 0) return -1;
  return sim_params_resolve(&c->model->params, c->sc, &all, p, e);
}

int exp_open(sim* s, const exp_ctx* c, const sim_overrides* extra, int take_hooks, mmc_err* e) {
  mmc_params p;
  memset(s, 0, sizeof *s);
  if (exp_params(c, extra, &p, e) != 0) return -1;
  if (sim_open(s, c->sc, c->model, &p, c->m_work, c->d_work, e) != 0) return -1;
  for (int i = 0; take_hooks && i < c->n_hooks; i++)
    if (sim_hook_add(s, &c->hooks[i], e) != 0) {
      sim_close(s);
      return -1;
    }
  return 0;
}

void* exp_result_run(const exp_kind* k, const exp_ctx* c, mmc_err* e) {
  void* r = calloc(1, k->result_size);
  if (!r) {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the result of kind %s", k->decl.name);
    return NULL;
  }
  if (k->run(c, r, e) != 0) {
    exp_result_free(k, r);
    return NULL;
  }
  return r;
}

void exp_result_free(const exp_kind* k, void* result) {
  if (result && k->free) k->free(result);
  free(result);
}

const void* exp_block(const exp_ctx* c, const sim_block* b) { return sim_scenario_block(c->sc, b, NULL); }

int exp_block_axis(const mmc_yaml_doc* d, const char* block, const char* text, int* axis, char* err, size_t errsz) {
  if (!text) return 0;
  if (!strcmp(text, "roll")) {
    *axis = SIM_AXIS_ROLL;
  } else if (!strcmp(text, "pitch")) {
    *axis = SIM_AXIS_PITCH;
  } else {
    int line = mmc_yaml_key_line(d->text, "axis", 0, mmc_yaml_key_line(d->text, block, 0, 1));
    return mmc_yaml_fail(d, line, err, errsz, "%s.axis: '%s' is not an axis (allowed: roll, pitch)", block, text);
  }
  return 0;
}

cJSON* exp_json_doc(const char* kind) {
  cJSON* o = cJSON_CreateObject();
  if (o) cJSON_AddStringToObject(o, "kind", kind);
  return o;
}

const mmc_num_rule exp_rule_pos = {0.0, 1.0e6, 1, 0, ""};
