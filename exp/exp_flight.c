/* The flight kinds: flight and gimbal_steps (exp_flight.h). */
#include "exp_flight.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ana_vehicle.h"
#include "exp_plant.h"
#include "mmc_fs.h"
#include "mmc_units.h"
#include "sim_stop.h"

/* ---- flying the schedule once ---- */

/* The adaptive controller's state at the end of a run (ad->have 0 for another law). */
static void adapt_take(sim* s, exp_flight_adapt* ad) {
  const ctl_flight* f = sim_flight(s);
  memset(ad, 0, sizeof *ad);
  if (!f || f->mode != CTL_ATT_ADAPTIVE) return;
  ad->have = 1;
  for (int ax = 0; ax < 2; ax++) {
    ad->I_kgm2[ax] = f->adapt[ax].I_kgm2;
    ad->z_m[ax] = f->adapt[ax].z_m;
    ad->Kp_in[ax] = f->adapt[ax].Kp_in;
    ad->Kp_in0[ax] = f->adapt[ax].cfg.Kp_in0;
    ad->n_updates[ax] = f->adapt[ax].n_updates;
  }
}

static int fly_adapt(const exp_ctx* c, const sim_overrides* extra, int take_hooks, const char* out_dir,
                     sim_summary* sum, sim_result* res, exp_flight_adapt* ad, mmc_err* e) {
  sim s;
  memset(sum, 0, sizeof *sum);
  sum->sc = c->sc;
  if (exp_open(&s, c, extra, take_hooks, e) != 0) return -1;
  int rc = sim_run(&s, out_dir, res, e);
  if (rc == 0) sim_summary_from_result(sum, c->sc, &s.p, res, out_dir);
  if (ad) adapt_take(&s, ad);
  sim_close(&s);
  return rc;
}

static int fly(const exp_ctx* c, const sim_overrides* extra, int take_hooks, const char* out_dir, sim_summary* sum,
               sim_result* res, mmc_err* e) {
  return fly_adapt(c, extra, take_hooks, out_dir, sum, res, NULL, e);
}

/* ---- compare: {controller: NAME}: the same flight with a second built-in controller ---- */

typedef struct yaml_compare {
  char* controller;
} yaml_compare;

typedef struct compare_cfg {
  const ctl_law* law;
} compare_cfg;

static const cyaml_schema_field_t k_compare_fields[] = {EXP_FIELD_STR("controller", yaml_compare, controller),
                                                        CYAML_FIELD_END};

static void compare_defaults(void* cfg, const sim_scenario* sc) {
  (void)sc;
  ((compare_cfg*)cfg)->law = NULL;
}

static int compare_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                           size_t errsz) {
  const yaml_compare* y = raw;
  compare_cfg* c = cfg;
  (void)sc;
  const ctl_law* law = y->controller ? ctl_law_find(y->controller) : NULL;
  if (!law || !law->flight) {
    char names[160] = "";
    for (int i = 0; i < ctl_law_count(); i++)
      if (ctl_law_at(i)->flight)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", names[0] ? ", " : "", ctl_law_at(i)->name);
    int line = mmc_yaml_key_line(d->text, "controller", 0, mmc_yaml_key_line(d->text, "compare", 0, 1));
    return mmc_yaml_fail(d, line, err, errsz, "compare.controller: '%s' is not a built-in controller (allowed: %s)",
                         y->controller ? y->controller : "(missing)", names);
  }
  c->law = law;
  return 0;
}

const sim_block exp_compare_block =
    SIM_BLOCK("compare", k_compare_fields, yaml_compare, compare_cfg, compare_defaults, compare_convert,
              "    compare: {controller: mmc}   # flight: the same scenario flown again with this controller,\n"
              "                                 # its summary beside the run's, its log OUT/compare/log.csv\n");

void exp_flight_take(const exp_ctx* c, sim* s, exp_flight_result* r) {
  memset(&r->sum, 0, sizeof r->sum);
  r->sum.sc = c->sc;
  sim_summary_from_result(&r->sum, c->sc, &s->p, &r->res, c->out_dir);
  adapt_take(s, &r->adapt);
}

int exp_flight_compare(const exp_ctx* c, exp_flight_result* r, mmc_err* e) {
  int present = 0;
  const compare_cfg* cc = sim_scenario_block(c->sc, &exp_compare_block, &present);
  if (!cc || !present || sim_stop_requested()) return 0;
  /* the scenario as it is, with the other controller: a shallow copy (fly neither frees nor keeps it) */
  r->other_sc = malloc(sizeof *r->other_sc);
  r->other = malloc(sizeof *r->other);
  if (!r->other_sc || !r->other) return mmc_err_set(e, MMC_ERR_NOMEM, "compare: out of memory");
  *r->other_sc = *c->sc;
  r->other_sc->controller = cc->law;
  exp_ctx c2 = *c;
  c2.sc = r->other_sc;
  /* its log beside the run's: OUT/compare/log.csv */
  char other_dir[MMC_FS_PATH_MAX];
  if (c->out_dir && mmc_fs_path(other_dir, sizeof other_dir, "%s/compare", c->out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "compare: '%.64s...': path too long", c->out_dir);
  sim_result res;
  if (fly(&c2, NULL, 0, c->out_dir ? other_dir : NULL, r->other, &res, e) != 0) return -1;
  sim_result_free(&res);
  r->other->sc = c->sc; /* the run's own scenario (the copy is freed with the result) */
  r->compared = 1;
  return 0;
}

static int flight_run(const exp_ctx* c, void* result, mmc_err* e) {
  exp_flight_result* r = result;
  if (fly_adapt(c, NULL, 1, c->out_dir, &r->sum, &r->res, &r->adapt, e) != 0) return -1;
  return exp_flight_compare(c, r, e);
}

int exp_fly(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, sim_summary* sum,
            mmc_err* e) {
  memset(sum, 0, sizeof *sum);
  sum->sc = sc;
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (sim_overrides_parse(&ov, sets, n_sets, e) != 0) return -1;
  sim_model mdl;
  if (sim_model_load(&mdl, sc->model_path, sc->path, e) != 0) return -1;
  exp_ctx c = {.sc = sc, .model = &mdl, .ov = &ov, .out_dir = out_dir};
  sim_result res;
  int rc = fly(&c, NULL, 0, out_dir, sum, &res, e);
  if (rc == 0) sim_result_free(&res);
  sim_model_free(&mdl);
  return rc;
}

/* The end of both runs side by side (hold.final_*, hold's peaks, status). */
static void compare_print(FILE* f, const exp_flight_result* r) {
  const sim_summary* s[2] = {&r->sum, r->other};
  const char* name[2] = {r->sum.sc->controller->name, r->other_sc->controller->name};
  fprintf(f, "\ncompare: the same flight with controller %s (compare:), the run's last tenth (means):\n", name[1]);
  fprintf(f, "%-10s %-8s %10s %10s %10s %10s %12s %12s %9s %9s %10s %10s %9s\n", "controller", "status", "roll_err",
          "pitch_err", "mass_roll", "mass_pitch", "dO_roll", "dO_pitch", "p_rms", "q_rms", "mass_max", "at_stop_%",
          "tilt_max");
  for (int i = 0; i < 2; i++) {
    const sim_hold_metrics* h = &s[i]->hold;
    fprintf(f, "%-10s %-8s %10.4f %10.4f %10.5f %10.5f %12.4f %12.4f %9.4f %9.4f %10.5f %10.2f %9.3f\n", name[i],
            s[i]->diverged ? "diverged" : h->limit_cycle ? "limit" : "ok", h->final_err_deg[0], h->final_err_deg[1], h->final_mass_m[0],
            h->final_mass_m[1], h->final_domega_rad_s[0], h->final_domega_rad_s[1], h->final_rate_rms_deg_s[0],
            h->final_rate_rms_deg_s[1], h->mass_max_m, 100.0 * h->mass_stop_share, h->tilt_max_deg);
  }
  fprintf(f, "columns: angle - ref (deg), the masses' mean displacement of the axis (m, the sign of u), the rotor "
             "differential of the axis (rad/s, the sign of rotor mode), the body rates' RMS (deg/s), largest |mass| (m, stop at %g), share of "
             "the rows with a mass at its stop, largest tilt (deg)\n",
          r->sum.params.dl);
}

/* The adaptive controller's end against the last phase's plant: its estimates beside the plant's
 * I and (1 - 4 m / M') z_m, the scheduled Kp_in and the gain margin kp_in_crit / Kp_in of the exact
 * ZOH rate loop on that plant, beside the design margin (the first phase's, with Kp_in0). */
int exp_flight_adapt_margins(const sim_summary* sum, const exp_flight_adapt* ad, int axis, double* gm_design,
                             double* gm_end, double* I_true, double* z_true) {
  exp_plant_lin first, last;
  if (sum->n_phases < 1) return -1;
  const sim_plant* p0 = &sum->phase[0].plant;
  const sim_plant* p1 = &sum->phase[sum->n_phases - 1].plant;
  if (exp_plant_analyse(&sum->params, p0, &first) || exp_plant_analyse(&sum->params, p1, &last)) return -1;
  *gm_design = first.axis[axis].kp_in_crit / ad->Kp_in0[axis];
  *gm_end = last.axis[axis].kp_in_crit / ad->Kp_in[axis];
  *I_true = p1->inertia_kgm2[axis];
  *z_true = (1.0 - 4.0 * sum->params.m / p1->mass_kg) * p1->z_m_m;
  return 0;
}

static void adapt_print(FILE* f, const exp_flight_result* r) {
  fprintf(f, "\nadaptive: %-6s %9s %9s %9s %9s %8s %8s %9s %9s %8s\n", "axis", "I_est", "I_plant", "z_est", "z_plant",
          "Kp_in0", "Kp_in", "GM_design", "GM_end", "updates");
  for (int ax = 0; ax < 2; ax++) {
    double gd, ge, Ip, zp;
    if (exp_flight_adapt_margins(&r->sum, &r->adapt, ax, &gd, &ge, &Ip, &zp) != 0) continue;
    fprintf(f, "          %-6s %9.4f %9.4f %9.5f %9.5f %8.4f %8.4f %9.4f %9.4f %8ld\n", ax ? "pitch" : "roll",
            r->adapt.I_kgm2[ax], Ip, r->adapt.z_m[ax], zp, r->adapt.Kp_in0[ax], r->adapt.Kp_in[ax], gd, ge,
            r->adapt.n_updates[ax]);
  }
  fprintf(f, "columns: the RLS estimates at the end against the last phase's plant (I kg m^2, z = (1 - 4 m / M) z_m, m), "
             "the design and the scheduled Kp_in, the rate loop's gain margin (exact ZOH critical gain / Kp_in) of "
             "the first phase with Kp_in0 and of the last phase with the scheduled Kp_in, RLS updates\n");
}

/* One flight's table (the steps, hold, the plants of its phases) and JSON document (sim_summary_json with
 * the phases' plants), without the adaptive controller's and the comparison's parts. */
static void exp_flight_summary_print(FILE* f, const sim_summary* sum) {
  sim_summary_print(f, sum);
  exp_plant_print(f, sum); /* the plant simulated, when it is not the parameters' own */
}

static cJSON* exp_flight_summary_json(const sim_summary* sum) {
  cJSON* doc = sim_summary_json(sum);
  if (doc) exp_plant_json(doc, sum);
  return doc;
}

static void flight_print(FILE* f, const void* result) {
  const exp_flight_result* r = result;
  exp_flight_summary_print(f, &r->sum);
  if (r->adapt.have) adapt_print(f, r);
  if (r->compared) compare_print(f, r);
}

static cJSON* flight_json(const void* result) {
  const exp_flight_result* r = result;
  cJSON* doc = exp_flight_summary_json(&r->sum);
  cJSON* ad = doc && r->adapt.have ? cJSON_AddObjectToObject(doc, "adaptive") : NULL;
  for (int ax = 0; ad && ax < 2; ax++) {
    double gd, ge, Ip, zp;
    cJSON* o = cJSON_AddObjectToObject(ad, ax ? "pitch" : "roll");
    if (!o) break;
    mmc_json_add(o, "I_est_kgm2", r->adapt.I_kgm2[ax]);
    mmc_json_add(o, "z_est_m", r->adapt.z_m[ax]);
    mmc_json_add(o, "Kp_in0", r->adapt.Kp_in0[ax]);
    mmc_json_add(o, "Kp_in", r->adapt.Kp_in[ax]);
    cJSON_AddNumberToObject(o, "updates", (double)r->adapt.n_updates[ax]);
    if (exp_flight_adapt_margins(&r->sum, &r->adapt, ax, &gd, &ge, &Ip, &zp) == 0) {
      mmc_json_add(o, "I_plant_kgm2", Ip);
      mmc_json_add(o, "z_plant_m", zp);
      mmc_json_add(o, "gain_margin_design", gd);
      mmc_json_add(o, "gain_margin_end", ge);
    }
  }
  if (doc && r->compared) {
    cJSON* o = sim_summary_json(r->other);
    if (o) {
      cJSON_DeleteItemFromObjectCaseSensitive(o, "performance");
      cJSON_DeleteItemFromObjectCaseSensitive(o, "controller"); /* the run's, from the shallow copy's name */
      cJSON_AddStringToObject(o, "controller", r->other_sc->controller->name);
      cJSON_AddItemToObject(doc, "compare", o);
    }
  }
  return doc;
}

static mmc_status flight_ended(const void* result, int* signal, const char** status) {
  const exp_flight_result* r = result;
  *signal = r->res.signal;
  *status = r->sum.status;
  return r->res.end;
}

static void flight_cost(const void* result, double* loop_s, double* physics_steps) {
  const exp_flight_result* r = result;
  *loop_s = r->res.wall_s;
  *physics_steps = (double)r->res.physics_steps;
}

static void flight_free(void* result) {
  exp_flight_result* r = result;
  sim_result_free(&r->res);
  free(r->other);
  r->other = NULL;
  free(r->other_sc);
  r->other_sc = NULL;
}

/* ---- the sweep's verdicts ---- */

/* response.*: the stability verdict of the last reference step (exp_flight.h), from its window's
 * err_mid / err_late (sim_metrics.h); a limit cycle between the rails is not stable either. */
static void add_response(cJSON* doc, const sim_summary* sum) {
  cJSON* o = cJSON_AddObjectToObject(doc, "response");
  if (!o) return;
  double mid = NAN, late = NAN, ratio = NAN;
  int stable = !sum->diverged && !sum->hold.limit_cycle;
  if (sum->n_steps > 0) {
    const sim_step_metrics* st = &sum->steps[sum->n_steps - 1];
    double a = fabs(st->ref_to - st->ref_from);
    mid = st->err_mid;
    late = st->err_late;
    if (st->n_mid && st->n_late) {
      ratio = mid > 0 ? late / mid : (late > 0 ? INFINITY : 0.0);
      stable = stable && (ratio < 0.95 || late < 1e-3 * a);
    } else {
      mid = late = NAN;
      stable = 0; /* the window is too short to judge */
    }
  }
  cJSON_AddStringToObject(o, "axis", sum->n_steps > 0 ? sim_axis_name(sum->steps[sum->n_steps - 1].axis) : "none");
  cJSON_AddItemToObject(o, "err_mid", mmc_json_num(mid));
  cJSON_AddItemToObject(o, "err_late", mmc_json_num(late));
  cJSON_AddItemToObject(o, "decay_ratio", mmc_json_num(ratio));
  cJSON_AddBoolToObject(o, "limit_cycle", sum->hold.limit_cycle);
  cJSON_AddBoolToObject(o, "stable", stable);
}

/* analysis.*: the exact sampled cascade for the same parameters (exp_flight.h), on the plant the run
 * simulated at its start when that is not the parameters' own (a model with a payload body). */
static void add_analysis(cJSON* doc, const sim_summary* sum, int axis) {
  cJSON* o = cJSON_AddObjectToObject(doc, "analysis");
  if (!o) return;
  mmc_params p = sum->params;
  if (sim_summary_plant_changed(sum) && sum->n_phases > 0) exp_plant_params(&sum->params, &sum->phase[0].plant, &p);
  if (axis == SIM_AXIS_ROLL) p.I_yy = p.I_xx; /* (38) for roll: the same with I_xx */
  ana_tf g;
  ana_ss cl;
  double rho = NAN, kc = NAN;
  if (ana_g_mm(&p, 0, &g) == 0) {
    if (ana_cascade_exact(&g, p.T_s, p.Kp_in, p.Kp_out, &cl) == 0)
      rho = ana_spectral_radius(cl.n, (const double(*)[ANA_SS_CAP])cl.A);
    if (ana_cascade_exact_critical_gain(&g, p.T_s, p.Kp_in, &kc) != 0) kc = NAN;
  }
  cJSON_AddItemToObject(o, "kp_out_crit", isinf(kc) ? cJSON_CreateString("inf") : mmc_json_num(kc));
  cJSON_AddItemToObject(o, "spectral_radius", mmc_json_num(rho));
  if (isnan(rho))
    cJSON_AddNullToObject(o, "stable");
  else
    cJSON_AddBoolToObject(o, "stable", rho < 1.0);
}

static cJSON* flight_sweep_doc(const void* result, int with_analysis) {
  const exp_flight_result* r = result;
  cJSON* doc = sim_summary_json(&r->sum);
  if (!doc) return NULL;
  cJSON_DeleteItemFromObjectCaseSensitive(doc, "performance"); /* wall times: not reproducible */
  add_response(doc, &r->sum);
  if (with_analysis)
    add_analysis(doc, &r->sum, r->sum.n_steps > 0 ? r->sum.steps[r->sum.n_steps - 1].axis : SIM_AXIS_PITCH);
  return doc;
}

const exp_kind exp_kind_flight = {
    EXP_KIND("flight", SIM_MODEL_FREE, &exp_compare_block, exp_flight_result, flight_run, flight_print, flight_json,
             "free flight: the schedule's reference steps, DIR/log.csv and the step summary"),
    .takes_hooks = 1,
    .sweep_doc = flight_sweep_doc,
    .ended = flight_ended,
    .free = flight_free,
    .cost = flight_cost,
    .report = {{"flight_steps", "chase", "free flight, scenarios/flight_steps.yaml, chase camera", 1, 24.5},
               {"hybrid_offset_payload", NULL, NULL, 1, 0.8},
               {"adaptive_pickup", NULL, NULL, 1, 1.1},
               {"engine_step", NULL, NULL, 1},
               {"engine_step_lag", NULL, NULL, 1},
               {"engine_step_combustion", NULL, NULL, 1}},
};

/* ---- gimbal_steps: the testbed, and the integrator the other way ---- */

/* The testbed's gravity stiffness k (N m/rad), from the analysis' testbed model (same about both
 * axes: the masses' plane and the body's offset are symmetric in roll and pitch). */
static double pendulum_stiffness(const mmc_params* p) {
  ana_testbed tb;
  ana_testbed_from_params(p, ANA_GIMBAL_RING_I_KGM2, &tb);
  return tb.k_nm_rad;
}

/* The P loop's static gain K = 2 m g Kp_in Kp_out (N m/rad) against the testbed's moments. */
static double static_gain(const mmc_params* p) { return 2 * p->m * p->g * p->Kp_in * p->Kp_out; }

void exp_gimbal_static_error(const mmc_params* p, int axis, double r_deg, double* e_deg, double* band_deg) {
  double K = static_gain(p);
  double k = pendulum_stiffness(p);
  double tau = axis == SIM_AXIS_PITCH ? p->M * p->g * p->x_b : -p->M * p->g * p->y_b;
  *e_deg = -(k * r_deg / MMC_DEG_PER_RAD + tau) / (K - k) * MMC_DEG_PER_RAD;
  *band_deg = p->gimbal_friction / (K - k) * MMC_DEG_PER_RAD;
}

static int gimbal_run(const exp_ctx* c, void* result, mmc_err* e) {
  exp_flight_result* r = result;
  if (flight_run(c, result, e) != 0) return -1;
  if (r->sum.diverged || sim_stop_requested()) return 0;
  int had = r->sum.params.Ki_out > 0.0;
  sim_overrides extra;
  sim_overrides_clear(&extra);
  sim_overrides_add(&extra, mmc_param_find("Ki_out"), had ? 0.0 : 1.0, NULL);
  r->other = malloc(sizeof *r->other);
  mmc_err e2;
  mmc_err_clear(&e2);
  sim_result res;
  if (!r->other || fly(c, &extra, 0, NULL, r->other, &res, &e2) != 0) {
    snprintf(r->note, sizeof r->note, "the run with the integrator %s: %s", had ? "off" : "on",
             r->other ? e2.msg : "out of memory");
    free(r->other);
    r->other = NULL;
    return 0; /* the comparison is missing; the run itself stands */
  }
  sim_result_free(&res);
  r->compared = 1;
  return 0;
}

static void gimbal_pair(const exp_flight_result* r, const sim_summary** with, const sim_summary** without) {
  int had = r->sum.params.Ki_out > 0.0;
  *with = had ? &r->sum : r->other;
  *without = had ? r->other : &r->sum;
}

/* Step i of the pair when it is a roll or pitch step (else 0): its metrics with and without the
 * integrator, and the statics' error and friction band of the P-only loop. */
typedef struct gimbal_row {
  const sim_step_metrics *a, *b;
  double e, band;
} gimbal_row;

static int gimbal_row_at(const sim_summary* with, const sim_summary* without, const mmc_params* p, int i,
                         gimbal_row* w) {
  w->a = &with->steps[i];
  w->b = &without->steps[i];
  if (w->a->axis != SIM_AXIS_ROLL && w->a->axis != SIM_AXIS_PITCH) return 0;
  exp_gimbal_static_error(p, w->a->axis, w->a->ref_to, &w->e, &w->band);
  return 1;
}

static void gimbal_print(FILE* t, const void* result) {
  const exp_flight_result* r = result;
  sim_summary_print(t, &r->sum);
  if (r->note[0]) fprintf(t, "\n%s\n", r->note);
  if (!r->compared) return;
  const sim_summary *with, *without;
  gimbal_pair(r, &with, &without);
  const mmc_params* p = &r->sum.params;
  double K = static_gain(p);
  double k = pendulum_stiffness(p);
  fprintf(t, "\nthe integrator (Ki_out = %g vs 0), static error = ref - final value per step, deg:\n",
          with->params.Ki_out);
  fprintf(t, "%4s %-6s %8s %12s %12s %20s\n", "step", "axis", "to", "with PI", "P only", "P only, statics");
  for (int i = 0; i < with->n_steps && i < without->n_steps; i++) {
    gimbal_row w;
    if (!gimbal_row_at(with, without, p, i, &w)) continue;
    fprintf(t, "%4d %-6s %8.3g %12.4f %12.4f %11.4f +- %.4f\n", i + 1,
            sim_axis_name(w.a->axis), w.a->ref_to, w.a->resp.ss_error, w.b->resp.ss_error, w.e,
            w.band);
  }
  fprintf(t, "  statics: K = 2 m g Kp_in Kp_out = %.4g N m/rad against the offset's moment, the friction band and the\n"
             "  pendulum stiffness k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2 = %.4g N m/rad (sensor bias not included)%s\n",
          K, k, k >= K ? "; k >= K: the P-only testbed cannot hold itself up" : "");
}

static cJSON* gimbal_json(const void* result) {
  const exp_flight_result* r = result;
  cJSON* root = sim_summary_json(&r->sum);
  if (!root || !r->compared) return root;
  const sim_summary *with, *without;
  gimbal_pair(r, &with, &without);
  const mmc_params* p = &r->sum.params;
  cJSON* o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "Ki_out", with->params.Ki_out);
  cJSON_AddNumberToObject(o, "static_gain_nm_rad", static_gain(p));
  cJSON_AddNumberToObject(o, "pendulum_stiffness_nm_rad", pendulum_stiffness(p));
  cJSON_AddBoolToObject(o, "without_diverged", without->diverged);
  cJSON* arr = cJSON_AddArrayToObject(o, "steps");
  for (int i = 0; i < with->n_steps && i < without->n_steps; i++) {
    gimbal_row w;
    if (!gimbal_row_at(with, without, p, i, &w)) continue;
    cJSON* s = cJSON_CreateObject();
    cJSON_AddNumberToObject(s, "step", i + 1);
    cJSON_AddStringToObject(s, "axis", sim_axis_name(w.a->axis));
    cJSON_AddNumberToObject(s, "ref_deg", w.a->ref_to);
    if (isfinite(w.a->resp.ss_error)) cJSON_AddNumberToObject(s, "ss_error_pi_deg", w.a->resp.ss_error);
    if (isfinite(w.b->resp.ss_error)) cJSON_AddNumberToObject(s, "ss_error_p_deg", w.b->resp.ss_error);
    cJSON_AddNumberToObject(s, "ss_error_p_statics_deg", w.e);
    cJSON_AddNumberToObject(s, "friction_band_deg", w.band);
    cJSON_AddItemToArray(arr, s);
  }
  cJSON_AddItemToObject(root, "integrator", o);
  return root;
}

const exp_kind exp_kind_gimbal_steps = {
    EXP_KIND("gimbal_steps", SIM_MODEL_GIMBAL, NULL, exp_flight_result, gimbal_run, gimbal_print,
             gimbal_json,
             "the schedule's steps on the gimbal testbed (summary as for flight), and again with the angle "
             "integrator the other way"),
    .takes_hooks = 1,
    .sweep_doc = flight_sweep_doc,
    .ended = flight_ended,
    .free = flight_free,
    .report = {{"gimbal_steps", "side", "gimbal testbed, scenarios/gimbal_steps.yaml, side camera (pitch tilts in view)",
                1, 74.2}},
};
