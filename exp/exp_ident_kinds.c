/* `mmcsim run` for the identification kinds identify_inertia (A12) and identify_servo (A13) on the
 * gimbal testbed (run_ident.h): a table on `table`, and with --json the result as JSON on stdout. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "cli.h"
#include "exp_ident.h"
#include "sim_scenario.h"

static void jnum(cJSON* o, const char* k, double v) {
  if (isfinite(v)) cJSON_AddNumberToObject(o, k, v);
  else cJSON_AddNullToObject(o, k);
}

/* The model's numerics, the scenario's params:, then --set. */
static int final_params(const sim_scenario* sc, const char* const* sets, int n_sets, mmc_params* p, char* err,
                        size_t errsz) {
  if (exp_ident_params(sc->model_path, NULL, 0, p, err, errsz) != 0) return -1;
  sim_scenario_apply_params(sc, p);
  for (int i = 0; i < n_sets; i++)
    if (mmc_params_set_assignment(p, sets[i], err, errsz) != 0) return -1;
  if (mmc_params_validate(p, err, errsz) != 0) return -1;
  return sim_scenario_check_timing(sc, p->T_s, err, errsz);
}

static int emit(cJSON* o, int json) {
  if (!o) return CLI_EXIT_FAIL;
  if (json) {
    char* s = cJSON_Print(o);
    if (s) {
      printf("%s\n", s);
      free(s);
    }
  }
  cJSON_Delete(o);
  return CLI_EXIT_OK;
}

/* out_dir/fit.csv being written, and what creating out_dir added (its first missing part, "" if none),
 * removed again when the identification fails. */
typedef struct {
  mmc_fs_file f;
  char created[1100];
} series_out;


/* out_dir/fit.csv through a temporary (mmc_fs): the series of the fits, for the report's Figs. 20-21. */
static FILE* series_open(series_out* s, const char* out_dir, char* err, size_t errsz) {
  char path[1100];
  mmc_fs_file* a = &s->f;
  s->created[0] = '\0';
  a->f = NULL;
  if (!out_dir) return NULL;
  mmc_fs_first_missing(out_dir, s->created, sizeof s->created);
  if (mmc_fs_mkdir_p(out_dir) != 0) {
    snprintf(err, errsz, "cannot create '%s'", out_dir);
    return NULL;
  }
  snprintf(path, sizeof path, "%s/fit.csv", out_dir);
  return mmc_fs_open(a, path, err, errsz);
}

/* After the identification (failed: it already said why): commit the series, or on failure remove it and
 * what creating out_dir added.  0, or -1 after a message. */
static int series_end(series_out* s, int failed) {
  char err[1024];
  if (!s->f.f && !failed) return 0;
  if (!failed && mmc_fs_commit(&s->f, err, sizeof err) == 0) return 0;
  if (!failed) fprintf(stderr, "mmcsim run: %s\n", err);
  if (s->f.f) mmc_fs_abort(&s->f);
  if (s->created[0]) mmc_fs_remove_tree(s->created);
  return -1;
}

static int cmd_inertia(const sim_scenario* sc, const mmc_params* p, const char* out_dir, int json, FILE* t) {
  static exp_ident_inertia_result r;
  exp_ident_inertia_cfg cfg;
  memset(&cfg, 0, sizeof cfg);
  cfg.n_runs = sc->ident.runs;
  cfg.hold_s = sc->ident.hold_s;
  cfg.window_s = sc->ident.window_s;
  cfg.timestep_s = sc->timestep_s;
  cfg.sensors = sc->sensors;
  cfg.sensors.seed = sc->seed;
  char err[1024];
  series_out series;
  cfg.series = series_open(&series, out_dir, err, sizeof err);
  if (out_dir && !cfg.series) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    series_end(&series, 1);
    return CLI_EXIT_FAIL;
  }
  int rc = exp_ident_inertia(sc->model_path, p, &cfg, &r, err, sizeof err);
  if (rc != 0) fprintf(stderr, "mmcsim run: %s: %s\n", sc->path, err);
  if (series_end(&series, rc != 0) != 0) return CLI_EXIT_FAIL;
  const char* names[2] = {"I_xx", "I_yy"};
  fprintf(t, "identify_inertia (A12): %d runs per axis, masses at +-dl = %g m, window %g s, fit (62) by Nelder-Mead\n",
          cfg.n_runs, p->dl, cfg.window_s);
  fprintf(t, "  x_b = %g, y_b = %g, z_b = %g m; gimbal friction %g N m, damping %g N m s/rad; attitude noise %g rad\n",
          p->x_b, p->y_b, p->z_b, p->gimbal_friction, p->gimbal_damping, cfg.sensors.att_noise_rad);
  fprintf(t, "%-6s %12s %10s %12s %9s %12s %12s %9s %12s\n", "", "fit mean", "std", "axis truth", "diff %",
          "as paper I", "parameter", "diff %", "bias model");
  cJSON* o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "kind", "identify_inertia");
  cJSON_AddStringToObject(o, "scenario", sc->name);
  for (int a = 0; a < 2; a++) {
    const exp_ident_axis* A = &r.axis[a];
    fprintf(t, "%-6s %12.5f %10.5f %12.5f %+9.3f %12.5f %12.5f %+9.3f %12.5f\n", names[a], A->I_mean, A->I_std,
            A->I_axis, 100 * A->err_axis_rel, A->I_cog_est, A->I_param, 100 * A->err_param_rel, A->I_pred);
    fprintf(t, "       runs:");
    for (int i = 0; i < cfg.n_runs; i++) fprintf(t, " %.5f (%+d)", A->I_fit[i], A->sign[i]);
    fprintf(t, "\n       why: %s\n", A->why);
    cJSON* j = cJSON_AddObjectToObject(o, names[a]);
    jnum(j, "fit_mean_kgm2", A->I_mean);
    jnum(j, "fit_std_kgm2", A->I_std);
    cJSON* runs = cJSON_AddArrayToObject(j, "fit_runs_kgm2");
    for (int i = 0; i < cfg.n_runs; i++) cJSON_AddItemToArray(runs, cJSON_CreateNumber(A->I_fit[i]));
    jnum(j, "axis_truth_kgm2", A->I_axis);
    jnum(j, "rel_diff_axis", A->err_axis_rel);
    jnum(j, "as_paper_kgm2", A->I_cog_est);
    jnum(j, "parameter_kgm2", A->I_param);
    jnum(j, "rel_diff_parameter", A->err_param_rel);
    jnum(j, "bias_model_fit_kgm2", A->I_pred);
    jnum(j, "stiffness_nm_rad", A->stiffness_nm_rad);
    jnum(j, "cog_height_above_point_m", A->cz_m);
    jnum(j, "torque_assumed_nm", A->tau_assumed_nm);
    jnum(j, "torque_true_nm", A->tau_true_nm[0]);
    cJSON_AddStringToObject(j, "why", A->why);
  }
  fprintf(t, "  axis truth: the inertia about the hinge axis with the masses displaced (mj_fullM); 'as paper I':\n"
             "  the fit minus the model's own difference to the paper's definition (about the CoG, masses at mid-arm).\n");
  return emit(o, json);
}

static int cmd_servo(const sim_scenario* sc, const mmc_params* p, const char* out_dir, int json, FILE* t) {
  exp_ident_servo_result r;
  exp_ident_servo_cfg cfg = {.step_m = sc->ident.step_m, .hold_s = sc->ident.hold_s, .window_s = sc->ident.window_s,
                             .timestep_s = sc->timestep_s};
  char err[1024];
  series_out series;
  cfg.series = series_open(&series, out_dir, err, sizeof err);
  if (out_dir && !cfg.series) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    series_end(&series, 1);
    return CLI_EXIT_FAIL;
  }
  int rc = exp_ident_servo(sc->model_path, p, &cfg, &r, err, sizeof err);
  if (rc != 0) fprintf(stderr, "mmcsim run: %s: %s\n", sc->path, err);
  if (series_end(&series, rc != 0) != 0) return CLI_EXIT_FAIL;
  fprintf(t, "identify_servo (A13): step of %g m on each mass' reference, vehicle held, PT2S (29) fit by Nelder-Mead\n",
          cfg.step_m);
  fprintf(t, "%-6s %10s %10s %12s\n", "mass", "omega", "zeta", "rms [m]");
  for (int j = 0; j < 4; j++) fprintf(t, "%-6d %10.4f %10.4f %12.3g\n", j + 1, r.omega_fit[j], r.zeta_fit[j], r.rms_m[j]);
  fprintf(t, "mean   %10.4f %10.4f   (std %.2g, %.2g)\n", r.omega_mean, r.zeta_mean, r.omega_std, r.zeta_std);
  fprintf(t, "set    %10.4f %10.4f   (diff %+.2f %%, %+.2f %%; the integrator step's bias, first order in timestep_s)\n",
          r.omega_mm, r.zeta_mm, 100 * r.err_omega_rel, 100 * r.err_zeta_rel);
  if (isnan(r.omega_min_a4))
    fprintf(t, "minimum omega_mm (analyze A4: GM >= 5, PM >= 60 deg, I = 6, zeta 0.7) at z_m = %g: never met "
               "(see mmcsim analyze)\n", p->z_m);
  else
    fprintf(t, "minimum omega_mm (analyze A4: GM >= 5, PM >= 60 deg, I = 6, zeta 0.7) at z_m = %g: %.3f rad/s\n",
            p->z_m, r.omega_min_a4);
  fprintf(t, "  z_m = 0: %.3f rad/s -> the identified omega %s it\n", r.omega_min_a4_zm0,
          r.clears_a4_zm0 ? "clears" : "does NOT clear");
  fprintf(t, "  this vehicle (I_yy = %g, identified zeta, z_m = 0): %.3f rad/s -> %s\n", p->I_yy, r.omega_min_vehicle,
          r.clears_vehicle ? "clears" : "does NOT clear");
  cJSON* o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "kind", "identify_servo");
  cJSON_AddStringToObject(o, "scenario", sc->name);
  cJSON* om = cJSON_AddArrayToObject(o, "omega_fit_rad_s");
  cJSON* ze = cJSON_AddArrayToObject(o, "zeta_fit");
  for (int j = 0; j < 4; j++) {
    cJSON_AddItemToArray(om, cJSON_CreateNumber(r.omega_fit[j]));
    cJSON_AddItemToArray(ze, cJSON_CreateNumber(r.zeta_fit[j]));
  }
  jnum(o, "omega_mean_rad_s", r.omega_mean);
  jnum(o, "zeta_mean", r.zeta_mean);
  jnum(o, "omega_mm_rad_s", r.omega_mm);
  jnum(o, "zeta_mm", r.zeta_mm);
  jnum(o, "rel_diff_omega", r.err_omega_rel);
  jnum(o, "rel_diff_zeta", r.err_zeta_rel);
  jnum(o, "omega_min_a4_rad_s", r.omega_min_a4);
  jnum(o, "omega_min_a4_zm0_rad_s", r.omega_min_a4_zm0);
  jnum(o, "omega_min_vehicle_rad_s", r.omega_min_vehicle);
  cJSON_AddBoolToObject(o, "clears_a4_zm0", r.clears_a4_zm0);
  cJSON_AddBoolToObject(o, "clears_vehicle", r.clears_vehicle);
  return emit(o, json);
}

int exp_ident_command(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, int json,
                      FILE* table) {
  mmc_params p;
  char err[1024];
  if (final_params(sc, sets, n_sets, &p, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim run: %s: %s\n", sc->path, err);
    return CLI_EXIT_USAGE;
  }
  return sc->kind == SIM_KIND_IDENTIFY_INERTIA ? cmd_inertia(sc, &p, out_dir, json, table)
                                                : cmd_servo(sc, &p, out_dir, json, table);
}
