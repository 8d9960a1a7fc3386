/* The convergence of the simulation on the analysis: the crossover and the critical gain against the
 * physics step and the integrator (exp_conv.h).  Each run is the frequency_response and the
 * critical_gain kind of the same scenario with timestep_s and integrator replaced. */
#include "exp_conv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "exp_freq.h"
#include "exp_gain.h"
#include "mmc_fs.h"
#include "mmc_units.h"

static double expected_order(int integrator) { return integrator == SIM_INTEGRATOR_RK4 ? 4.0 : 1.0; }

/* The critical gain interpolated in the final bracket: log(ratio) linear in K, to 0 (ratio 1). */
static double interpolated_critical(const exp_gain_result* g) {
  double r_lo = NAN, r_hi = NAN;
  for (int i = 0; i < g->n_trials; i++) {
    if (g->trial[i].Kp_out == g->bracket_lo) r_lo = g->trial[i].ratio;
    if (g->trial[i].Kp_out == g->bracket_hi) r_hi = g->trial[i].ratio;
  }
  if (!(r_lo > 0.0 && r_hi > 0.0 && isfinite(r_lo) && isfinite(r_hi)) || !(log(r_hi) > log(r_lo)))
    return g->critical_gain;
  double k = g->bracket_lo + (g->bracket_hi - g->bracket_lo) * (0.0 - log(r_lo)) / (log(r_hi) - log(r_lo));
  return k >= g->bracket_lo && k <= g->bracket_hi ? k : g->critical_gain;
}

/* Least-squares slope of log |err| on log h over the runs of integrator with |err| > floor (not the
 * reference run); NAN with fewer than two. */
static double observed_order(const exp_conv_result* r, int integrator, int critical, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int i = 0; i < r->n_runs; i++) {
    const exp_conv_run* u = &r->run[i];
    double err = fabs(critical ? u->err_critical : u->err_crossover);
    if (u->integrator != integrator || i == r->ref_run || !(err > floor)) continue;
    double x = log(u->timestep_s), y = log(err);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    n++;
  }
  if (n < 2) return NAN;
  double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : NAN;
}

/* The parts: (integrator a, step i, quantity q) as k = (a n_steps + i) n_q + q, the crossover before
 * the critical gain when both are measured. */
static int n_quantities(const exp_conv_cfg* cfg) { return cfg->crossover + cfg->critical_gain; }
static void part_of(const exp_conv_cfg* cfg, int k, int* a, int* i, int* critical) {
  int nq = n_quantities(cfg);
  *a = k / nq / cfg->n_steps;
  *i = (k / nq) % cfg->n_steps;
  *critical = !cfg->crossover || k % nq == 1;
}

/* Every step a divisor of T_s, named before any run; the number of parts. */
static int conv_count(const exp_ctx* c, mmc_err* e) {
  const exp_conv_cfg* cfg = exp_block(c, &exp_conv_block);
  mmc_params p;
  if (exp_params(c, NULL, &p, e) != 0) return -1;
  for (int i = 0; i < cfg->n_steps; i++) {
    double h = cfg->steps_s[i], n = p.T_s / h;
    if (h > p.T_s || fabs(n - floor(n + 0.5)) > 1e-9 * n)
      return mmc_err_set(e, MMC_ERR_INPUT,
                         "%s: convergence.steps_s[%d] = %g s: T_s = %g s must be an integer multiple of it "
                         "(allowed: T_s / N for a whole N >= 1)",
                         c->sc->path, i, h, p.T_s);
  }
  return cfg->n_integrators * cfg->n_steps * n_quantities(cfg);
}

/* A part's CPU time: its simulated seconds (the crossover: each frequency's settling and periods, the
 * secant runs at the grid's middle frequency; the critical gain: the bisection's trials of window_s) over
 * its step, times what a physics step costs (measured in the full report's 24 parts of
 * scenarios/convergence.yaml, 2026-12-20 under load, as the report runs' exp_report_run.cost_s: an
 * Euler step 8 us with its share of the controller's tick, RK4 3.7 (crossover) to 4.1 (critical gain)
 * times that; only the order the parts start in depends on it). */
static double conv_cost_s(const exp_ctx* c, int k) {
  const exp_conv_cfg* cfg = exp_block(c, &exp_conv_block);
  int a, i, critical;
  part_of(cfg, k, &a, &i, &critical);
  double sim_s = 0.0;
  if (critical) {
    const exp_gain_cfg* g = exp_block(c, &exp_critical_gain_block);
    double halvings = g->k_hi > g->k_lo && g->rel_tol > 0 ? ceil(log2((g->k_hi - g->k_lo) / (g->rel_tol * g->k_lo))) : 1;
    sim_s = (2.0 + (halvings > 0 ? halvings : 0)) * g->window_s;
  } else {
    const exp_freq_cfg* f = exp_block(c, &exp_freq_block);
    for (int j = 0; j < f->n_w; j++) sim_s += f->settle_s + f->periods * 2.0 * MMC_PI / f->w_rad_s[j];
    double w_mid = f->n_w > 0 ? sqrt(f->w_rad_s[0] * f->w_rad_s[f->n_w - 1]) : 1.0;
    sim_s += f->refine * (f->settle_s + f->periods * 2.0 * MMC_PI / w_mid);
  }
  double step_s = cfg->integrators[a] == SIM_INTEGRATOR_RK4 ? 4.0 * 8e-6 : 8e-6;
  return sim_s / cfg->steps_s[i] * step_s;
}

/* Part k: the frequency_response or the critical_gain kind's run on the scenario with its step and
 * integrator (no files, no hooks).  Values: crossover, its analytical value; or the interpolated
 * critical gain, the bisection's midpoint, the analytical exact one. */
static int conv_part(const exp_ctx* c, int k, exp_part* out, mmc_err* e) {
  const exp_conv_cfg* cfg = exp_block(c, &exp_conv_block);
  int a, i, critical;
  part_of(cfg, k, &a, &i, &critical);
  for (int j = 0; j < EXP_PART_VALUES; j++) out->v[j] = NAN;
  sim_scenario* sc2 = malloc(sizeof *sc2);
  exp_freq_result* fr = critical ? NULL : malloc(sizeof *fr);
  exp_gain_result* gr = critical ? malloc(sizeof *gr) : NULL;
  int rc = 0;
  if (!sc2 || (!fr && !gr)) rc = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the convergence runs");
  if (rc == 0) {
    *sc2 = *c->sc;
    sc2->timestep_s = cfg->steps_s[i];
    sc2->integrator = cfg->integrators[a];
    exp_ctx c2 = *c;
    c2.sc = sc2;
    c2.out_dir = NULL; /* the runs' own files are not written */
    c2.hooks = NULL;
    c2.n_hooks = 0;
    if (!critical && (rc = exp_freq(&c2, fr, e)) == 0) {
      out->v[0] = fr->crossover_rad_s;
      out->v[1] = fr->crossover_ana_rad_s;
    } else if (critical && (rc = exp_kind_critical_gain.run(&c2, gr, e)) == 0) {
      out->v[0] = interpolated_critical(gr);
      out->v[1] = gr->critical_gain;
      out->v[2] = gr->analytical_exact;
    }
  }
  free(sc2);
  free(fr);
  free(gr);
  return rc == 0 ? 0 : -1;
}

/* The result from the parts: the runs (integrator-major, then step), the reference, the errors, the
 * observed orders. */
static int conv_merge(const exp_ctx* c, const exp_part* parts, int n, void* result, mmc_err* e) {
  exp_conv_result* r = result;
  memset(r, 0, sizeof *r);
  const exp_conv_cfg* cfg = exp_block(c, &exp_conv_block);
  if (exp_params(c, NULL, &r->p, e) != 0) return -1;
  int nq = n_quantities(cfg);
  if (n != cfg->n_integrators * cfg->n_steps * nq)
    return mmc_err_set(e, MMC_ERR_INTERNAL, "convergence: %d parts for %d runs", n, cfg->n_integrators * cfg->n_steps);
  r->n_integrators = cfg->n_integrators;
  memcpy(r->integrators, cfg->integrators, sizeof r->integrators);
  r->ana_crossover_rad_s = r->ana_critical_gain = NAN;
  for (int a = 0; a < cfg->n_integrators; a++)
    for (int i = 0; i < cfg->n_steps; i++) {
      const exp_part* pt = &parts[(a * cfg->n_steps + i) * nq];
      exp_conv_run* u = &r->run[r->n_runs++];
      u->integrator = cfg->integrators[a];
      u->timestep_s = cfg->steps_s[i];
      u->crossover_rad_s = u->critical_gain = u->critical_mid = NAN;
      if (cfg->crossover) {
        u->crossover_rad_s = pt->v[0];
        r->ana_crossover_rad_s = pt->v[1];
        u->wall_s += pt->wall_s;
        pt++;
      }
      if (cfg->critical_gain) {
        u->critical_gain = pt->v[0];
        u->critical_mid = pt->v[1];
        r->ana_critical_gain = pt->v[2];
        u->wall_s += pt->wall_s;
      }
    }

  /* the reference: RK4 at its smallest step, else the first integrator's smallest step */
  r->ref_run = -1;
  for (int pass = 0; pass < 2 && r->ref_run < 0; pass++)
    for (int i = 0; i < r->n_runs; i++) {
      const exp_conv_run* u = &r->run[i];
      if (pass == 0 && u->integrator != SIM_INTEGRATOR_RK4) continue;
      if (pass == 1 && u->integrator != r->integrators[0]) continue;
      if (r->ref_run < 0 || u->timestep_s < r->run[r->ref_run].timestep_s) r->ref_run = i;
    }
  r->ref_crossover_rad_s = r->run[r->ref_run].crossover_rad_s;
  r->ref_critical_gain = r->run[r->ref_run].critical_gain;
  for (int i = 0; i < r->n_runs; i++) {
    exp_conv_run* u = &r->run[i];
    u->err_crossover = (u->crossover_rad_s - r->ref_crossover_rad_s) / r->ref_crossover_rad_s;
    u->err_critical = (u->critical_gain - r->ref_critical_gain) / r->ref_critical_gain;
  }
  /* the floors: where the measurement itself stops resolving (RK4 at 0.5 and 1 ms: crossover 3e-12,
   * 5e-11 from 0.25 ms; the interpolated critical gain 6e-11 at 1 and 2 ms, the same bracket) */
  r->floor_crossover = 1e-10;
  r->floor_critical = 1e-9;
  for (int a = 0; a < r->n_integrators; a++) {
    r->expected_order[a] = expected_order(r->integrators[a]);
    r->order_crossover[a] = cfg->crossover ? observed_order(r, r->integrators[a], 0, r->floor_crossover) : NAN;
    r->order_critical[a] = cfg->critical_gain ? observed_order(r, r->integrators[a], 1, r->floor_critical) : NAN;
  }
  return 0;
}

static const exp_parts k_conv_parts = {
    .count = conv_count, .cost_s = conv_cost_s, .run = conv_part, .merge = conv_merge};

int exp_conv(const exp_ctx* c, exp_conv_result* r, mmc_err* e) { return exp_parts_run(&k_conv_parts, c, r, e); }

static double pct(double a, double b) { return 100.0 * (a - b) / b; }

void exp_conv_print(FILE* f, const exp_conv_result* r) {
  fprintf(f, "convergence: the crossover and the critical gain (interpolated in the final bisection bracket)\n"
             "against the physics step; errors against the reference (%s at %g s), analysis: the free-flight plant\n",
          sim_integrator_name(r->run[r->ref_run].integrator), r->run[r->ref_run].timestep_s);
  fprintf(f, "  %-6s %9s %13s %12s %11s %13s %12s %11s %8s\n", "integ", "step_s", "crossover", "vs ref", "vs ana",
          "critical", "vs ref", "vs ana", "wall_s");
  for (int i = 0; i < r->n_runs; i++) {
    const exp_conv_run* u = &r->run[i];
    fprintf(f, "  %-6s %9.5g %13.8g %+12.3e %+10.4f%% %13.8g %+12.3e %+10.4f%% %8.2f\n", sim_integrator_name(u->integrator),
            u->timestep_s, u->crossover_rad_s, u->err_crossover, pct(u->crossover_rad_s, r->ana_crossover_rad_s),
            u->critical_gain, u->err_critical, pct(u->critical_gain, r->ana_critical_gain), u->wall_s);
  }
  fprintf(f, "  analysis (free-flight plant): crossover %.8g rad/s, exact sampled critical gain %.8g\n",
          r->ana_crossover_rad_s, r->ana_critical_gain);
  for (int a = 0; a < r->n_integrators; a++)
    fprintf(f, "  observed order, %s (expected %g): crossover %.3f, critical gain %.3f (log-log slope of |error| above "
               "%.0e and %.0e)\n",
            sim_integrator_name(r->integrators[a]), r->expected_order[a], r->order_crossover[a], r->order_critical[a],
            r->floor_crossover, r->floor_critical);
}

int exp_conv_csv(const exp_conv_result* r, const char* out_dir, mmc_err* e) {
  char err[1200];
  char path[MMC_FS_PATH_MAX];
  if (mmc_fs_path(path, sizeof path, "%s/convergence.csv", out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, err, sizeof err);
  if (!f) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  fprintf(f, "integrator,timestep_s,crossover_rad_s,err_crossover,critical_gain,critical_gain_bisection_mid,"
             "err_critical_gain,crossover_analytical_rad_s,critical_gain_analytical\n");
  for (int i = 0; i < r->n_runs; i++) {
    const exp_conv_run* u = &r->run[i];
    fprintf(f, "%s,%.9g,%.12g,%.9g,%.12g,%.12g,%.9g,%.12g,%.12g\n", sim_integrator_name(u->integrator),
            u->timestep_s, u->crossover_rad_s, u->err_crossover, u->critical_gain, u->critical_mid, u->err_critical,
            r->ana_crossover_rad_s, r->ana_critical_gain);
  }
  return mmc_fs_commit(&a, err, sizeof err) == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "%s", err);
}

cJSON* exp_conv_json(const exp_conv_result* r) {
  cJSON* o = exp_json_doc("convergence");
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "reference_integrator", sim_integrator_name(r->run[r->ref_run].integrator));
  mmc_json_add(o, "reference_timestep_s", r->run[r->ref_run].timestep_s);
  mmc_json_add(o, "reference_crossover_rad_s", r->ref_crossover_rad_s);
  mmc_json_add(o, "reference_critical_gain", r->ref_critical_gain);
  mmc_json_add(o, "analytical_crossover_rad_s", r->ana_crossover_rad_s);
  mmc_json_add(o, "analytical_critical_gain", r->ana_critical_gain);
  cJSON* runs = cJSON_AddArrayToObject(o, "runs");
  for (int i = 0; runs && i < r->n_runs; i++) {
    const exp_conv_run* u = &r->run[i];
    cJSON* q = cJSON_CreateObject();
    if (!q) break;
    cJSON_AddStringToObject(q, "integrator", sim_integrator_name(u->integrator));
    mmc_json_add(q, "timestep_s", u->timestep_s);
    mmc_json_add(q, "crossover_rad_s", u->crossover_rad_s);
    mmc_json_add(q, "err_crossover", u->err_crossover);
    mmc_json_add(q, "critical_gain", u->critical_gain);
    mmc_json_add(q, "critical_gain_bisection_mid", u->critical_mid);
    mmc_json_add(q, "err_critical_gain", u->err_critical);
    cJSON_AddItemToArray(runs, q);
  }
  cJSON* ord = cJSON_AddArrayToObject(o, "orders");
  for (int a = 0; ord && a < r->n_integrators; a++) {
    cJSON* q = cJSON_CreateObject();
    if (!q) break;
    cJSON_AddStringToObject(q, "integrator", sim_integrator_name(r->integrators[a]));
    mmc_json_add(q, "expected", r->expected_order[a]);
    mmc_json_add(q, "crossover", r->order_crossover[a]);
    mmc_json_add(q, "critical_gain", r->order_critical[a]);
    cJSON_AddItemToArray(ord, q);
  }
  cJSON* perf = cJSON_AddObjectToObject(o, "performance"); /* wall clock: not reproducible */
  cJSON* walls = perf ? cJSON_AddArrayToObject(perf, "wall_s") : NULL;
  for (int i = 0; walls && i < r->n_runs; i++) cJSON_AddItemToArray(walls, cJSON_CreateNumber(r->run[i].wall_s));
  mmc_json_add(o, "floor_crossover", r->floor_crossover);
  mmc_json_add(o, "floor_critical_gain", r->floor_critical);
  cJSON* par = cJSON_AddObjectToObject(o, "params");
  for (int i = 0; par && i < mmc_param_count(); i++) mmc_json_add(par, mmc_param_table()[i].name, mmc_param_get(&r->p, i));
  return o;
}

/* ---- the convergence: block and the kind ---- */

typedef struct yaml_conv {
  char** steps_s;
  unsigned steps_s_count;
  char** integrators;
  unsigned integrators_count;
  char** quantities;
  unsigned quantities_count;
} yaml_conv;

static const cyaml_schema_field_t k_fields[] = {
    MMC_YAML_STR_LIST("steps_s", 0, yaml_conv, steps_s, 2, EXP_CONV_STEPS_MAX),
    MMC_YAML_STR_LIST("integrators", 0, yaml_conv, integrators, 1, EXP_CONV_INTEGRATORS),
    MMC_YAML_STR_LIST("quantities", 0, yaml_conv, quantities, 1, 2), CYAML_FIELD_END};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  static const double k_steps[] = {0.00025, 0.0005, 0.001, 0.002, 0.005, 0.01};
  exp_conv_cfg* g = cfg;
  (void)sc;
  g->n_steps = (int)(sizeof k_steps / sizeof k_steps[0]);
  memcpy(g->steps_s, k_steps, sizeof k_steps);
  g->n_integrators = 2;
  g->integrators[0] = SIM_INTEGRATOR_EULER;
  g->integrators[1] = SIM_INTEGRATOR_RK4;
  g->crossover = g->critical_gain = 1;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  static const mmc_num_rule k_step = {0.0, 1.0, 1, 0, "s"};
  const yaml_conv* y = raw;
  exp_conv_cfg* g = cfg;
  const char* b = "convergence";
  (void)sc;
  int line = mmc_yaml_key_line(d->text, b, 0, 1);
  if (mmc_yaml_opt_list(d, b, "steps_s", y->steps_s, y->steps_s_count, &k_step, g->steps_s, &g->n_steps, err, errsz))
    return -1;
  if (y->integrators) {
    g->n_integrators = 0;
    for (unsigned i = 0; i < y->integrators_count; i++) {
      const char* t = y->integrators[i];
      int v = !strcmp(t, "euler") ? SIM_INTEGRATOR_EULER : !strcmp(t, "rk4") ? SIM_INTEGRATOR_RK4 : -2;
      if (v == -2)
        return mmc_yaml_fail(d, line, err, errsz, "%s.integrators[%u]: '%s' is not an integrator (allowed: euler, rk4)",
                             b, i, t);
      for (int k = 0; k < g->n_integrators; k++)
        if (g->integrators[k] == v)
          return mmc_yaml_fail(d, line, err, errsz, "%s.integrators[%u]: '%s' is listed twice", b, i, t);
      g->integrators[g->n_integrators++] = v;
    }
  }
  if (y->quantities) {
    g->crossover = g->critical_gain = 0;
    for (unsigned i = 0; i < y->quantities_count; i++) {
      const char* t = y->quantities[i];
      if (!strcmp(t, "crossover"))
        g->crossover = 1;
      else if (!strcmp(t, "critical_gain"))
        g->critical_gain = 1;
      else
        return mmc_yaml_fail(d, line, err, errsz,
                             "%s.quantities[%u]: '%s' is not a quantity (allowed: crossover, critical_gain)", b, i, t);
    }
  }
  for (int i = 1; i < g->n_steps; i++)
    if (!(g->steps_s[i] > g->steps_s[i - 1]))
      return mmc_yaml_fail(d, line, err, errsz, "%s.steps_s[%d] = %g: the steps must increase strictly", b, i,
                           g->steps_s[i]);
  return 0;
}

const sim_block exp_conv_block =
    SIM_BLOCK("convergence", k_fields, yaml_conv, exp_conv_cfg, block_defaults, block_convert,
              "    convergence: {steps_s: [0.00025, 0.0005, 0.001, 0.002, 0.005, 0.01],\n"
              "                  integrators: [euler, rk4], quantities: [crossover, critical_gain]}\n"
              "                  (with the frequency_response: and critical_gain: blocks it runs)\n");

EXP_KIND_ADAPT(exp_conv)
static int kind_write(const void* r, const char* out_dir, mmc_err* e) { return exp_conv_csv(r, out_dir, e); }

const exp_kind exp_kind_convergence = {
    EXP_KIND("convergence", SIM_MODEL_FREE, &exp_conv_block, exp_conv_result, exp_conv_run_any, exp_conv_print_any,
             exp_conv_json_any, "crossover and critical gain against the physics step and the integrator, orders"),
    .write = kind_write,
    .report = {{"convergence", NULL, NULL, 0, 159.0}}, /* the full report only; run in its 24 parts */
    .parts = &k_conv_parts,
};
