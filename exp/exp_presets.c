#include "exp_presets.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exp.h"
#include "exp_flight.h"
#include "mmc_fs.h"
#include "mmc_json.h"
#include "mmc_units.h"
#include "sim_check_model.h"

static const char* const k_names[EXP_PRESETS_N] = {"table1", "gazebo", "gazebo_t1gains"};

/* The flight's pitch at every tick (an after_control hook: the state the controller saw). */
static int record(void* ctx, sim* sm, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e) {
  (void)sm;
  (void)out;
  (void)e;
  exp_preset* s = ctx;
  if (s->n_traj < EXP_PRESETS_TRAJ_MAX) {
    s->traj_t_s[s->n_traj] = tk->t_s;
    s->traj_pitch_deg[s->n_traj++] = tk->st->euler_rad[1] * MMC_DEG_PER_RAD;
  }
  return 0;
}

static void record_reset(void* ctx, sim* sm) {
  (void)sm;
  ((exp_preset*)ctx)->n_traj = 0;
}

/* The scenario's first pitch step, flown: its response and the masses' peak. */
static int fly(const sim_scenario* sc, const sim_model* mdl, const sim_overrides* ov, exp_preset* s, mmc_err* e) {
  const exp_kind* k = exp_kind_of(sc);
  if (!k || strcmp(k->decl.name, "flight") != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: the side by side flies a scenario of kind flight", sc->path);
  sim_hooks h = {.name = "presets", .ctx = s, .after_control = record, .reset = record_reset};
  exp_ctx c = {.sc = sc, .model = mdl, .ov = ov, .hooks = &h, .n_hooks = 1};
  exp_flight_result* fr = exp_result_run(k, &c, e);
  if (!fr) return -1;
  int rc = 0;
  const sim_summary* sum = &fr->sum;
  int found = -1;
  for (int i = 0; i < sum->n_steps && found < 0; i++)
    if (sum->steps[i].axis == SIM_AXIS_PITCH) found = i;
  if (fr->res.diverged || found < 0) {
    rc = mmc_err_set(e, MMC_ERR_INPUT, "%s: %s", sc->path,
                     found < 0 ? "has no pitch step to compare" : "diverged: no step response to compare");
  } else {
    s->sim = sum->steps[found].resp;
    s->step_deg = sum->steps[found].ref_to - sum->steps[found].ref_from;
    s->t_step_s = sum->steps[found].t_step_s;
    s->sim_mass_max_m = sum->hold.mass_max_m;
    s->sim_limit_cycle = sum->hold.limit_cycle;
  }
  exp_result_free(k, fr);
  return rc;
}

/* One set: its scenario (sc, loaded), its model's parameters and mass properties, its loops, its step. */
static int one_set(const sim_scenario* sc, const sim_overrides* ov, exp_preset* s, sim_check_model_result* cm,
                   mmc_err* e) {
  sim_model mdl;
  snprintf(s->model, sizeof s->model, "%s", sc->model_path);
  if (sim_model_load(&mdl, sc->model_path, sc->path, e) != 0) return -1;
  exp_ctx c = {.sc = sc, .model = &mdl, .ov = ov};
  int rc = exp_params(&c, NULL, &s->p, e);
  if (rc == 0) rc = sim_check_model(sc->model_path, ov, cm, e);
  if (rc == 0) {
    s->mass_kg = cm->mass_kg;
    memcpy(s->inertia_kgm2, cm->inertia_kgm2, sizeof s->inertia_kgm2);
    char err[256];
    if (ana_loops_compute(&s->p, &s->lin, err, sizeof err) != 0)
      rc = mmc_err_set(e, MMC_ERR_INTERNAL, "%s: %s", sc->path, err);
  }
  if (rc == 0) rc = fly(sc, &mdl, ov, s, e);
  sim_model_free(&mdl);
  return rc;
}

int exp_presets_run(const char* const scenarios[EXP_PRESETS_N], const sim_overrides* ov, exp_presets* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  sim_scenario* sc = malloc(sizeof *sc);
  sim_check_model_result* cm = malloc(sizeof *cm);
  int rc = (sc && cm) ? 0 : mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the side by side");
  for (int i = 0; rc == 0 && i < EXP_PRESETS_N; i++) {
    exp_preset* s = &r->set[i];
    s->name = k_names[i];
    snprintf(s->scenario, sizeof s->scenario, "%s", scenarios[i]);
    rc = exp_scenario_load(scenarios[i], sc, e);
    if (rc == 0) rc = one_set(sc, ov, s, cm, e);
  }
  free(sc);
  free(cm);
  return rc;
}

static void row(FILE* f, const char* label, const char* fmt, const double v[EXP_PRESETS_N]) {
  fprintf(f, "  %-44s", label);
  for (int i = 0; i < EXP_PRESETS_N; i++) {
    char b[32];
    snprintf(b, sizeof b, fmt, v[i]);
    fprintf(f, " %14s", isfinite(v[i]) ? b : isinf(v[i]) ? "inf" : "-");
  }
  fprintf(f, "\n");
}

/* One row: expr of each set s. */
#define ROW(label, fmt, expr)                                           \
  do {                                                                  \
    double v_[EXP_PRESETS_N];                                           \
    for (int i_ = 0; i_ < EXP_PRESETS_N; i_++) {                        \
      const exp_preset* s = &r->set[i_];                                \
      v_[i_] = (expr);                                                  \
    }                                                                   \
    row(f, label, fmt, v_);                                             \
  } while (0)

void exp_presets_print(FILE* f, const exp_presets* r) {
  fprintf(f, "G1  Table 1 against the authors' released Gazebo simulator's set (docs/MODEL.md 7.1)\n");
  fprintf(f, "  %-44s", "");
  for (int i = 0; i < EXP_PRESETS_N; i++) fprintf(f, " %14s", r->set[i].name);
  fprintf(f, "\n");
  for (int i = 0; i < EXP_PRESETS_N; i++) fprintf(f, "  %s: %s\n", r->set[i].name, r->set[i].scenario);
  ROW("vehicle mass M [kg] (check-model)", "%.4f", s->mass_kg);
  ROW("I_xx about the CoG [kg m^2] (check-model)", "%.4f", s->inertia_kgm2[0]);
  ROW("I_yy about the CoG [kg m^2] (check-model)", "%.4f", s->inertia_kgm2[1]);
  ROW("I_zz about the CoG [kg m^2] (check-model)", "%.4f", s->inertia_kgm2[2]);
  ROW("arm L [m]", "%.4f", s->p.L);
  ROW("masses' rest from the centre [m]", "%.4f", mmc_params_mass_rest(&s->p));
  ROW("travel dl [m]", "%.3f", s->p.dl);
  ROW("rail damping c_d [N s/m]", "%.3f", s->p.c_d);
  ROW("z_m [m]", "%.4f", s->p.z_m);
  ROW("mass servo law (0 PT2S, 1 PID on effort)", "%.0f", s->p.servo_law);
  ROW("Kp_in [m/(rad/s)]", "%.4g", s->p.Kp_in);
  ROW("Kp_out [1/s]", "%.4g", s->p.Kp_out);
  ROW("Ki_out [1/s^2]", "%.4g", s->p.Ki_out);
  ROW("plant crossover |G| = 1 [rad/s]", "%.4f", s->lin.plant_gc_rad_s);
  ROW("rate loop crossover [rad/s]", "%.4f", s->lin.rate.gc_rad_s);
  ROW("rate loop phase margin [deg]", "%.2f", s->lin.rate.pm_deg);
  ROW("rate loop gain margin", "%.3f", s->lin.rate.gm);
  ROW("rate loop critical Kp_in", "%.4f", s->lin.kp_in_crit);
  ROW("angle loop crossover [rad/s]", "%.4f", s->lin.angle.gc_rad_s);
  ROW("angle loop phase margin [deg]", "%.2f", s->lin.angle.pm_deg);
  ROW("angle loop gain margin", "%.3f", s->lin.angle.gm);
  ROW("angle loop critical Kp_out (Ki_out held)", "%.4f", s->lin.kp_out_crit);
  ROW("cascade stable at these gains (1 yes)", "%.0f", (double)s->lin.stable);
  ROW("angle step, analysis: rise [s]", "%.3f", s->lin.step.rise_s);
  ROW("  overshoot [%]", "%.2f", s->lin.step.overshoot_pct);
  ROW("  settling 2 % [s]", "%.3f", s->lin.step.settling_s);
  ROW("pitch step flown [deg]", "%.3g", s->step_deg);
  ROW("  simulation: rise [s]", "%.3f", s->sim_limit_cycle ? NAN : s->sim.rise_time_s);
  ROW("  overshoot [%]", "%.2f", s->sim_limit_cycle ? NAN : s->sim.overshoot_pct);
  ROW("  settling 2 % [s]", "%.3f", s->sim_limit_cycle ? NAN : s->sim.settling_time_s);
  ROW("  wrong-way start [% of the step]", "%.2f", s->sim_limit_cycle ? NAN : s->sim.undershoot_pct);
  ROW("  masses' peak displacement [m]", "%.4f", s->sim_mass_max_m);
  ROW("  limit cycle, stop to stop or sustained (1 yes)", "%.0f", (double)s->sim_limit_cycle);
  fprintf(f, "  (- : none; an unstable loop has no step metrics, its flight a limit cycle between the stops)\n");
}

static void add_margins(cJSON* o, const char* key, const ana_margins* m, double crit, const char* crit_key) {
  cJSON* x = cJSON_AddObjectToObject(o, key);
  mmc_json_add(x, "crossover_rad_s", m->gc_rad_s);
  mmc_json_add(x, "phase_margin_deg", m->pm_deg);
  mmc_json_add(x, "gain_margin", m->gm);
  mmc_json_add(x, crit_key, crit);
}

static void add_step(cJSON* o, const char* key, double rise, double over, double settle) {
  cJSON* x = cJSON_AddObjectToObject(o, key);
  mmc_json_add(x, "rise_s", rise);
  mmc_json_add(x, "overshoot_pct", over);
  mmc_json_add(x, "settling_s", settle);
}

cJSON* exp_presets_json(const exp_presets* r) {
  cJSON* o = cJSON_CreateObject();
  cJSON* arr = cJSON_AddArrayToObject(o, "sets");
  for (int i = 0; i < EXP_PRESETS_N; i++) {
    const exp_preset* s = &r->set[i];
    cJSON* x = cJSON_CreateObject();
    cJSON_AddItemToArray(arr, x);
    cJSON_AddStringToObject(x, "name", s->name);
    cJSON_AddStringToObject(x, "scenario", s->scenario);
    cJSON_AddStringToObject(x, "model", s->model);
    cJSON* mp = cJSON_AddObjectToObject(x, "mass_properties");
    mmc_json_add(mp, "M_kg", s->mass_kg);
    mmc_json_add(mp, "I_xx_kgm2", s->inertia_kgm2[0]);
    mmc_json_add(mp, "I_yy_kgm2", s->inertia_kgm2[1]);
    mmc_json_add(mp, "I_zz_kgm2", s->inertia_kgm2[2]);
    mmc_json_add(x, "servo_law", s->p.servo_law);
    mmc_json_add(x, "plant_crossover_rad_s", s->lin.plant_gc_rad_s);
    add_margins(x, "rate_loop", &s->lin.rate, s->lin.kp_in_crit, "critical_Kp_in");
    add_margins(x, "angle_loop", &s->lin.angle, s->lin.kp_out_crit, "critical_Kp_out");
    add_step(x, "step_analysis", s->lin.step.rise_s, s->lin.step.overshoot_pct, s->lin.step.settling_s);
    cJSON_AddBoolToObject(x, "stable", s->lin.stable);
    double nan = NAN;
    int lc = s->sim_limit_cycle;
    add_step(x, "step_simulation", lc ? nan : s->sim.rise_time_s, lc ? nan : s->sim.overshoot_pct,
             lc ? nan : s->sim.settling_time_s);
    cJSON* ss = cJSON_GetObjectItem(x, "step_simulation");
    cJSON_AddBoolToObject(ss, "limit_cycle", lc);
    mmc_json_add(ss, "step_deg", s->step_deg);
    mmc_json_add(ss, "wrong_way_pct", lc ? nan : s->sim.undershoot_pct);
    mmc_json_add(ss, "mass_max_m", s->sim_mass_max_m);
  }
  return o;
}

int exp_presets_write_steps(const exp_presets* r, const char* path, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, err, errsz);
  if (!f) return -1;
  int k0[EXP_PRESETS_N], n = EXP_PRESETS_TRAJ_MAX;
  double* y[EXP_PRESETS_N] = {NULL};
  int rc = 0;
  fprintf(f, "t_s");
  for (int i = 0; i < EXP_PRESETS_N; i++) {
    const exp_preset* s = &r->set[i];
    fprintf(f, ",%s_sim_deg,%s_ana_deg", s->name, s->name);
    for (k0[i] = 0; k0[i] < s->n_traj && s->traj_t_s[k0[i]] < s->t_step_s - 1e-9; k0[i]++) {}
    if (s->n_traj - k0[i] < n) n = s->n_traj - k0[i];
    y[i] = malloc(sizeof(double) * EXP_PRESETS_TRAJ_MAX);
    if (!y[i]) rc = -1;
  }
  fprintf(f, "\n");
  for (int i = 0; rc == 0 && i < EXP_PRESETS_N; i++) {
    if (!r->set[i].lin.stable || ana_loops_step(&r->set[i].p, n, y[i]) != 0)
      for (int k = 0; k < n; k++) y[i][k] = NAN;
  }
  for (int k = 0; rc == 0 && k < n; k++) {
    const exp_preset* s0 = &r->set[0];
    fprintf(f, "%.6g", s0->traj_t_s[k0[0] + k] - s0->t_step_s);
    for (int i = 0; i < EXP_PRESETS_N; i++) {
      const exp_preset* s = &r->set[i];
      fprintf(f, ",%.9g,%.9g", s->traj_pitch_deg[k0[i] + k] - s->traj_pitch_deg[k0[i]], s->step_deg * y[i][k]);
    }
    fprintf(f, "\n");
  }
  for (int i = 0; i < EXP_PRESETS_N; i++) free(y[i]);
  if (rc != 0) {
    snprintf(err, errsz, "%s: out of memory", path);
    mmc_fs_abort(&a);
    return -1;
  }
  return mmc_fs_commit(&a, err, errsz);
}
