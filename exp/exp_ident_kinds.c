/* The identification kinds on the gimbal testbed, identify_inertia (A12) and identify_servo (A13)
 * (exp_ident.h): the identify: block, the runs with DIR/fit.csv, tables and JSON. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp_ident.h"
#include "mmc_fs.h"

/* ---- the identify: block ---- */

typedef struct yaml_identify {
  char* runs;
  char* hold_s;
  char* window_s;
  char* step_m;
} yaml_identify;

static const cyaml_schema_field_t k_fields[] = {
    EXP_FIELD_STR("runs", yaml_identify, runs),         EXP_FIELD_STR("hold_s", yaml_identify, hold_s),
    EXP_FIELD_STR("window_s", yaml_identify, window_s), EXP_FIELD_STR("step_m", yaml_identify, step_m),
    CYAML_FIELD_END};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  exp_ident_block_cfg* id = cfg;
  (void)sc;
  id->runs = 4;
  id->hold_s = 1.0;
  id->window_s = NAN; /* the kind's own */
  id->step_m = 0.1;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  static const mmc_num_rule k_runs = {1.0, EXP_IDENT_RUNS_MAX, 0, 0, ""};
  static const mmc_num_rule k_step = {-1.0, 1.0, 0, 0, "m"};
  const yaml_identify* v = raw;
  exp_ident_block_cfg* id = cfg;
  const char* b = "identify";
  double runs = id->runs;
  (void)sc;
  if (mmc_yaml_opt_number(d, b, "runs", v->runs, &k_runs, &runs, err, errsz) ||
      mmc_yaml_opt_number(d, b, "hold_s", v->hold_s, &exp_rule_pos, &id->hold_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "window_s", v->window_s, &exp_rule_pos, &id->window_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "step_m", v->step_m, &k_step, &id->step_m, err, errsz))
    return -1;
  id->runs = (int)runs;
  return 0;
}

const sim_block exp_ident_block =
    SIM_BLOCK("identify", k_fields, yaml_identify, exp_ident_block_cfg, block_defaults, block_convert,
              "    identify: {runs: 4, hold_s: 1, window_s: 0.8, step_m: 0.1}\n");

/* ---- DIR/fit.csv through a temporary (mmc_fs): the series of the fits, for the report's Figs. 20-21 ---- */

static FILE* series_open(mmc_fs_file* f, const char* out_dir, mmc_err* e) {
  memset(f, 0, sizeof *f);
  if (!out_dir) return NULL;
  char path[MMC_FS_PATH_MAX], err[1200];
  if (mmc_fs_path(path, sizeof path, "%s/fit.csv", out_dir) != 0) {
    mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
    return NULL;
  }
  FILE* s = mmc_fs_open(f, path, err, sizeof err);
  if (!s) mmc_err_set(e, MMC_ERR_IO, "%s", err);
  return s;
}

/* After the identification (rc its result): commit the series, or remove it. */
static int series_end(mmc_fs_file* f, int rc, mmc_err* e) {
  char err[1200];
  if (!f->f) return rc;
  if (rc != 0) {
    mmc_fs_abort(f);
    return rc;
  }
  return mmc_fs_commit(f, err, sizeof err) == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "%s", err);
}

/* The parameters and the testbed model of an identification. */
static int ident_params(const exp_ctx* c, mmc_params* p, mmc_err* e) {
  if (exp_params(c, NULL, p, e) != 0) return -1;
  return sim_scenario_check_timing(c->sc, p->T_s, e);
}

/* The identification fit(c, result, e) with *series writing DIR/fit.csv (when c has a folder), committed
 * after it or removed; an error names the scenario. */
static int ident_fit(const exp_ctx* c, FILE** series, int (*fit)(const exp_ctx*, void*, mmc_err*), void* result,
                     mmc_err* e) {
  mmc_fs_file f;
  *series = series_open(&f, c->out_dir, e);
  if (c->out_dir && !*series) return -1;
  int rc = fit(c, result, e);
  if (rc != 0) mmc_err_prefix(e, "%s", c->sc->path);
  *series = NULL;
  return series_end(&f, rc, e);
}

/* ---- identify_inertia ---- */

typedef struct inertia_result {
  const sim_scenario* sc;
  mmc_params p;
  exp_ident_inertia_cfg cfg;
  exp_ident_inertia_result r;
} inertia_result;

static int inertia_fit(const exp_ctx* c, void* result, mmc_err* e) {
  inertia_result* x = result;
  return exp_ident_inertia(c->model, &x->p, &x->cfg, &x->r, e);
}

static int inertia_run(const exp_ctx* c, void* result, mmc_err* e) {
  inertia_result* x = result;
  const sim_scenario* sc = c->sc;
  const exp_ident_block_cfg* id = exp_block(c, &exp_ident_block);
  x->sc = sc;
  if (ident_params(c, &x->p, e) != 0) return -1;
  exp_ident_inertia_cfg* cfg = &x->cfg;
  cfg->n_runs = id->runs;
  cfg->hold_s = id->hold_s;
  cfg->window_s = isnan(id->window_s) ? 0.8 : id->window_s;
  cfg->timestep_s = sc->timestep_s;
  cfg->integrator = sc->integrator;
  cfg->sensors = *(const sim_sensors_cfg*)exp_block(c, &sim_sensors_block);
  cfg->sensors.seed = sc->seed;
  return ident_fit(c, &cfg->series, inertia_fit, x, e);
}

static void inertia_print(FILE* t, const void* result) {
  const inertia_result* x = result;
  const exp_ident_inertia_result* r = &x->r;
  const exp_ident_inertia_cfg* cfg = &x->cfg;
  const mmc_params* p = &x->p;
  const char* names[2] = {"I_xx", "I_yy"};
  fprintf(t, "identify_inertia (A12): %d runs per axis, masses at +-dl = %g m, window %g s, fit (62) by Nelder-Mead\n",
          cfg->n_runs, p->dl, cfg->window_s);
  fprintf(t, "  x_b = %g, y_b = %g, z_b = %g m; gimbal friction %g N m, damping %g N m s/rad; attitude noise %g rad\n",
          p->x_b, p->y_b, p->z_b, p->gimbal_friction, p->gimbal_damping, cfg->sensors.att_noise_rad);
  fprintf(t, "%-6s %12s %10s %12s %9s %12s %12s %9s %12s\n", "", "fit mean", "std", "axis truth", "diff %",
          "as paper I", "parameter", "diff %", "bias model");
  for (int a = 0; a < 2; a++) {
    const exp_ident_axis* A = &r->axis[a];
    fprintf(t, "%-6s %12.5f %10.5f %12.5f %+9.3f %12.5f %12.5f %+9.3f %12.5f\n", names[a], A->I_mean, A->I_std,
            A->I_axis, 100 * A->err_axis_rel, A->I_cog_est, A->I_param, 100 * A->err_param_rel, A->I_pred);
    fprintf(t, "       runs:");
    for (int i = 0; i < cfg->n_runs; i++) fprintf(t, " %.5f (%+d)", A->I_fit[i], A->sign[i]);
    fprintf(t, "\n       why: %s\n", A->why);
  }
  fprintf(t, "  axis truth: the inertia about the hinge axis with the masses displaced (mj_fullM); 'as paper I':\n"
             "  the fit minus the model's own difference to the paper's definition (about the CoG, masses at mid-arm).\n");
}

static cJSON* inertia_json(const void* result) {
  const inertia_result* x = result;
  const exp_ident_inertia_result* r = &x->r;
  const char* names[2] = {"I_xx", "I_yy"};
  cJSON* o = exp_json_doc("identify_inertia");
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "scenario", x->sc->name);
  for (int a = 0; a < 2; a++) {
    const exp_ident_axis* A = &r->axis[a];
    cJSON* j = cJSON_AddObjectToObject(o, names[a]);
    mmc_json_add(j, "fit_mean_kgm2", A->I_mean);
    mmc_json_add(j, "fit_std_kgm2", A->I_std);
    cJSON* runs = cJSON_AddArrayToObject(j, "fit_runs_kgm2");
    for (int i = 0; i < x->cfg.n_runs; i++) cJSON_AddItemToArray(runs, cJSON_CreateNumber(A->I_fit[i]));
    mmc_json_add(j, "axis_truth_kgm2", A->I_axis);
    mmc_json_add(j, "rel_diff_axis", A->err_axis_rel);
    mmc_json_add(j, "as_paper_kgm2", A->I_cog_est);
    mmc_json_add(j, "parameter_kgm2", A->I_param);
    mmc_json_add(j, "rel_diff_parameter", A->err_param_rel);
    mmc_json_add(j, "bias_model_fit_kgm2", A->I_pred);
    mmc_json_add(j, "stiffness_nm_rad", A->stiffness_nm_rad);
    mmc_json_add(j, "cog_height_above_point_m", A->cz_m);
    mmc_json_add(j, "torque_assumed_nm", A->tau_assumed_nm);
    mmc_json_add(j, "torque_true_nm", A->tau_true_nm[0]);
    cJSON_AddStringToObject(j, "why", A->why);
  }
  return o;
}

const exp_kind exp_kind_identify_inertia = {
    EXP_KIND("identify_inertia", SIM_MODEL_GIMBAL, &exp_ident_block, inertia_result, inertia_run, inertia_print,
             inertia_json,
             "A12: masses to +-dl, release, fit (62): I_xx, I_yy with spread"),
    .report = {{"identify_inertia", NULL, NULL, 1, 0.3}},
};

/* ---- identify_servo ---- */

typedef struct servo_result {
  const sim_scenario* sc;
  mmc_params p;
  exp_ident_servo_cfg cfg;
  exp_ident_servo_result r;
} servo_result;

static int servo_fit(const exp_ctx* c, void* result, mmc_err* e) {
  servo_result* x = result;
  return exp_ident_servo(c->model, &x->p, &x->cfg, &x->r, e);
}

static int servo_run(const exp_ctx* c, void* result, mmc_err* e) {
  servo_result* x = result;
  const sim_scenario* sc = c->sc;
  const exp_ident_block_cfg* id = exp_block(c, &exp_ident_block);
  x->sc = sc;
  if (ident_params(c, &x->p, e) != 0) return -1;
  if (x->p.servo_law == 1.0)
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s: kind identify_servo fits the PT2S (29): parameter servo_law = 1 (the PID servo, a "
                       "third-order law with an integral) has no PT2S to identify: allowed servo_law 0",
                       sc->path);
  x->cfg = (exp_ident_servo_cfg){.step_m = id->step_m, .hold_s = id->hold_s,
                                 .window_s = isnan(id->window_s) ? 1.0 : id->window_s, .timestep_s = sc->timestep_s, .integrator = sc->integrator};
  return ident_fit(c, &x->cfg.series, servo_fit, x, e);
}

static void servo_print(FILE* t, const void* result) {
  const servo_result* x = result;
  const exp_ident_servo_result* r = &x->r;
  const mmc_params* p = &x->p;
  fprintf(t, "identify_servo (A13): step of %g m on each mass' reference, vehicle held, PT2S (29) fit by Nelder-Mead\n",
          x->cfg.step_m);
  fprintf(t, "%-6s %10s %10s %12s\n", "mass", "omega", "zeta", "rms [m]");
  for (int j = 0; j < 4; j++) fprintf(t, "%-6d %10.4f %10.4f %12.3g\n", j + 1, r->omega_fit[j], r->zeta_fit[j], r->rms_m[j]);
  fprintf(t, "mean   %10.4f %10.4f   (std %.2g, %.2g)\n", r->omega_mean, r->zeta_mean, r->omega_std, r->zeta_std);
  fprintf(t, "set    %10.4f %10.4f   (diff %+.2f %%, %+.2f %%; the integrator step's bias, first order in timestep_s)\n",
          r->omega_mm, r->zeta_mm, 100 * r->err_omega_rel, 100 * r->err_zeta_rel);
  if (isnan(r->omega_min_a4))
    fprintf(t, "minimum omega_mm (analyze A4: GM >= 5, PM >= 60 deg, I = 6, zeta 0.7) at z_m = %g: never met "
               "(see mmcsim analyze)\n", p->z_m);
  else
    fprintf(t, "minimum omega_mm (analyze A4: GM >= 5, PM >= 60 deg, I = 6, zeta 0.7) at z_m = %g: %.3f rad/s\n",
            p->z_m, r->omega_min_a4);
  fprintf(t, "  z_m = 0: %.3f rad/s -> the identified omega %s it\n", r->omega_min_a4_zm0,
          r->clears_a4_zm0 ? "clears" : "does NOT clear");
  fprintf(t, "  this vehicle (I_yy = %g, identified zeta, z_m = 0): %.3f rad/s -> %s\n", p->I_yy, r->omega_min_vehicle,
          r->clears_vehicle ? "clears" : "does NOT clear");
}

static cJSON* servo_json(const void* result) {
  const servo_result* x = result;
  const exp_ident_servo_result* r = &x->r;
  cJSON* o = exp_json_doc("identify_servo");
  cJSON_AddStringToObject(o, "scenario", x->sc->name);
  cJSON* om = cJSON_AddArrayToObject(o, "omega_fit_rad_s");
  cJSON* ze = cJSON_AddArrayToObject(o, "zeta_fit");
  for (int j = 0; j < 4; j++) {
    cJSON_AddItemToArray(om, cJSON_CreateNumber(r->omega_fit[j]));
    cJSON_AddItemToArray(ze, cJSON_CreateNumber(r->zeta_fit[j]));
  }
  mmc_json_add(o, "omega_mean_rad_s", r->omega_mean);
  mmc_json_add(o, "zeta_mean", r->zeta_mean);
  mmc_json_add(o, "omega_mm_rad_s", r->omega_mm);
  mmc_json_add(o, "zeta_mm", r->zeta_mm);
  mmc_json_add(o, "rel_diff_omega", r->err_omega_rel);
  mmc_json_add(o, "rel_diff_zeta", r->err_zeta_rel);
  mmc_json_add(o, "omega_min_a4_rad_s", r->omega_min_a4);
  mmc_json_add(o, "omega_min_a4_zm0_rad_s", r->omega_min_a4_zm0);
  mmc_json_add(o, "omega_min_vehicle_rad_s", r->omega_min_vehicle);
  cJSON_AddBoolToObject(o, "clears_a4_zm0", r->clears_a4_zm0);
  cJSON_AddBoolToObject(o, "clears_vehicle", r->clears_vehicle);
  return o;
}

const exp_kind exp_kind_identify_servo = {
    EXP_KIND("identify_servo", SIM_MODEL_GIMBAL, &exp_ident_block, servo_result, servo_run, servo_print, servo_json,
             "A13: a step on each mass reference, fit PT2S (omega, zeta)"),
    .report = {{"identify_servo", NULL, NULL, 1, 0.5}},
};
