#include "sim_setup.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "mmc_parse.h"
#include "mmc_plugin.h"
#include "sim_scenario.h"

void sim_overrides_clear(sim_overrides* ov) { ov->n = 0; }

static int room(sim_overrides* ov, mmc_err* e) {
  if (ov->n < SIM_OVERRIDES_MAX) return 0;
  return mmc_err_set(e, MMC_ERR_INPUT, "at most %d parameter overrides (--set)", SIM_OVERRIDES_MAX);
}

int sim_overrides_parse(sim_overrides* ov, const char* const* sets, int n_sets, mmc_err* e) {
  for (int i = 0; i < n_sets; i++) {
    if (room(ov, e) != 0) return -1;
    sim_override* o = &ov->o[ov->n];
    char lerr[512];
    if (mmc_params_parse_assignment(sets[i], &o->param, &o->value, lerr, sizeof lerr) != 0)
      return mmc_err_set(e, MMC_ERR_INPUT, "%s", lerr);
    ov->n++;
  }
  return 0;
}

int sim_overrides_add(sim_overrides* ov, int param, double value, mmc_err* e) {
  if (param < 0 || param >= mmc_param_count())
    return mmc_err_set(e, MMC_ERR_INTERNAL, "parameter index %d is not a canonical parameter", param);
  if (!mmc_param_in_range(param, value)) {
    char range[64];
    return mmc_err_set(e, MMC_ERR_INPUT, "%s = %s is out of range (allowed %s)", mmc_param_table()[param].name,
                       mmc_num_str(value).s, mmc_param_range_str(param, range, sizeof range));
  }
  if (room(ov, e) != 0) return -1;
  ov->o[ov->n++] = (sim_override){param, value};
  return 0;
}

int sim_overrides_append(sim_overrides* ov, const sim_overrides* src, mmc_err* e) {
  for (int i = 0; src && i < src->n; i++)
    if (sim_overrides_add(ov, src->o[i].param, src->o[i].value, e) != 0) return -1;
  return 0;
}

mjModel* sim_load_model(const char* path, char* err, size_t errsz) {
  FILE* f = fopen(path, "rb"); /* the reason a file cannot be read: MuJoCo says "file not found" for all */
  if (!f) {
    snprintf(err, errsz, "cannot read '%.500s': %s", path, mmc_err_reason(errno));
    return NULL;
  }
  fclose(f);
  char lerr[1024] = "";
  mjModel* m = mj_loadXML(path, NULL, lerr, sizeof lerr);
  if (!m) {
    for (char* c = lerr; *c; c++) /* MuJoCo's message spans lines: one line */
      if (*c == '\n') *c = (c[1] == '\0') ? '\0' : ' ';
    snprintf(err, errsz, "cannot load '%.500s': %.500s", path, lerr);
  }
  return m;
}

int sim_model_load(sim_model* mdl, const char* path, const char* context, mmc_err* e) {
  memset(mdl, 0, sizeof *mdl);
  if (strlen(path) >= sizeof mdl->path) return mmc_err_set(e, MMC_ERR_INPUT, "%s: path too long", path);
  snprintf(mdl->path, sizeof mdl->path, "%s", path);
  char lerr[1100];
  mdl->m = sim_load_model(path, lerr, sizeof lerr);
  if (!mdl->m) {
    if (context) return mmc_err_set(e, MMC_ERR_INPUT, "%s: model: %s", context, lerr);
    return mmc_err_set(e, MMC_ERR_INPUT, "%s", lerr);
  }
  if (mmc_params_from_model(mdl->m, &mdl->params, lerr, sizeof lerr) != 0) {
    sim_model_free(mdl);
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: %s", path, lerr);
  }
  return 0;
}

void sim_model_free(sim_model* mdl) {
  if (mdl->m) mj_deleteModel(mdl->m);
  mdl->m = NULL;
}

int sim_params_resolve(const mmc_params* base, const sim_scenario* sc, const sim_overrides* ov, mmc_params* p,
                       mmc_err* e) {
  *p = *base;
  if (sc) sim_scenario_apply_params(sc, p);
  for (int i = 0; ov && i < ov->n; i++) mmc_param_set(p, ov->o[i].param, ov->o[i].value);
  char lerr[512] = "";
  if (mmc_params_validate(p, lerr, sizeof lerr) == 0) return 0;
  if (!sc) return mmc_err_set(e, MMC_ERR_INPUT, "%s", lerr);
  /* name the line of a parameter of the message that the scenario sets */
  int line = 0;
  const char* name = NULL;
  for (int i = 0; i < mmc_param_count() && !line; i++) {
    if (!sc->param_set[i]) continue;
    char pat[80];
    snprintf(pat, sizeof pat, "%s = ", mmc_param_table()[i].name);
    for (const char* q = strstr(lerr, pat); q && !line; q = strstr(q + 1, pat))
      if (q == lerr || q[-1] == ' ') {
        name = mmc_param_table()[i].name;
        line = sim_scenario_key_line(sc, "params", name);
      }
  }
  if (line > 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s:%d: params.%s: %s (after the scenario's params: and --set)", sc->path,
                       line, name, lerr);
  return mmc_err_set(e, MMC_ERR_INPUT, "%s (after the scenario's params: and --set): %s", sc->path, lerr);
}
