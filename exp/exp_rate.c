/* Rate-loop steps over z_m (A8, Fig. 13) on the nonlinear simulation.
 *
 * The angle loop is opened (Kp_out = 0) and the rate loop runs with the P gain
 * Kp_rate (1.5, designed for z_m = 0): u = Kp_rate (r - omega), the step r
 * entering as u_add = Kp_rate r.  One run per z_m (--set z_m=...), duration_s
 * long.  The rate step is small (default 1 deg/s) so that the attitude, which
 * integrates the rate with no angle loop, stays within a few degrees.
 * The same metrics are computed on the analytical discrete step response of
 * the rate loop Kp gd / (1 + Kp gd), gd the ZOH of (38) at the same z_m:
 * wrong-way start (undershoot, fraction of the final value r), overshoot, and
 * the oscillation envelope growth (peak-to-peak of the rate over the last third
 * / middle third: < 1 decaying, ~1 at the stability edge, > 1 growing).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "ana_vehicle.h"
#include "mmc_fs.h"
#include "exp_lin.h"
#include "exp_rate.h"
#include "mmc_paper.h"


typedef struct rate_ctx {
  int axis;
  double Kp, r_rad_s;
  long cap;
  double* y;   /* rate per tick */
} rate_ctx;

/* The angle loop open, the rate loop's P gain, the rate step (before control). */
static int rate_before(void* vctx, sim* s, const sim_tick_info* tk, ctl_flight_input* in, mmc_err* e) {
  rate_ctx* c = vctx;
  ctl_flight* f = sim_flight(s);
  (void)tk;
  (void)e;
  ctl_flight_set_angle_loop_open(f, c->axis, 1);
  ctl_flight_set_Kp_in(f, c->axis, c->Kp);
  in->ref_euler_rad[c->axis] = 0.0;
  in->u_att_add[0] = in->u_att_add[1] = 0.0;
  in->u_att_add[c->axis] = ctl_flight_u_add_for_rate(f, c->axis, c->r_rad_s);
  return 0;
}

/* The body rate of the axis (after control). */
static int rate_after(void* vctx, sim* s, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e) {
  rate_ctx* c = vctx;
  (void)s;
  (void)out;
  (void)e;
  if (tk->k < c->cap) c->y[tk->k] = tk->st->rate_b_rad_s[c->axis];
  return 0;
}

/* Metrics of a unit-normalised response y[0..n-1] (final value 1). */
static void metrics(const double* y, long n, double* under, double* over_pct, double* growth) {
  double mn = 0.0, mx = 0.0;
  for (long i = 0; i < n; i++) {
    if (y[i] < mn) mn = y[i];
    if (y[i] > mx) mx = y[i];
  }
  *under = mn < 0.0 ? -mn : 0.0;
  *over_pct = 100.0 * (mx - 1.0 > 0 ? mx - 1.0 : 0.0);
  long a = n / 3, b = 2 * n / 3;
  double lo1 = y[a], hi1 = y[a], lo2 = y[b], hi2 = y[b];
  for (long i = a; i < b; i++) {
    if (y[i] < lo1) lo1 = y[i];
    if (y[i] > hi1) hi1 = y[i];
  }
  for (long i = b; i < n; i++) {
    if (y[i] < lo2) lo2 = y[i];
    if (y[i] > hi2) hi2 = y[i];
  }
  *growth = (hi1 - lo1) > 1e-12 ? (hi2 - lo2) / (hi1 - lo1) : 0.0;
}

int exp_rate(const exp_ctx* ctx, exp_rate_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  const sim_scenario* sc = ctx->sc;
  const char* out_dir = ctx->out_dir;
  const exp_rate_cfg* rc = exp_block(ctx, &exp_rate_block);
  char err[1200];
  size_t errsz = sizeof err;
  FILE* csv = NULL;
  mmc_fs_file csv_file; /* rate_steps.csv through a temporary: whole or absent */
  double* yana = NULL;
  rate_ctx c = {.axis = rc->axis, .Kp = rc->Kp_rate, .r_rad_s = rc->rate_deg_s / MMC_DEG_PER_RAD};
  int ret = 0;
  for (int j = 0; j < rc->n_z && ret == 0; j++) {
    sim_overrides zm; /* this step's mass-plane height, after the caller's overrides */
    sim_overrides_clear(&zm);
    sim s;
    if (sim_overrides_add(&zm, mmc_param_find("z_m"), rc->z_m[j], e) != 0 || exp_open(&s, ctx, &zm, 0, e) != 0) {
      ret = -1;
      break;
    }
    if (!sim_flight(&s)) {
      sim_close(&s);
      ret = mmc_err_set(e, MMC_ERR_INPUT, "%s: kind %s opens the angle loop of the flight controller: controller %s "
                        "has none", sc->path, sc->kind_name, sc->controller->name);
      break;
    }
    if (j == 0) r->p = s.p;
    long n = s.n_ticks + 1;
    if (!c.y) {
      c.cap = n;
      c.y = calloc((size_t)n, sizeof(double));
      yana = calloc((size_t)n, sizeof(double));
      if (!c.y || !yana) {
        sim_close(&s);
        ret = mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
        break;
      }
    }
    sim_hooks hook = {.name = "rate_steps", .ctx = &c, .before_control = rate_before, .after_control = rate_after};
    sim_result res;
    if (sim_hook_add(&s, &hook, e) != 0 || sim_run(&s, NULL, &res, e) != 0) {
      sim_close(&s);
      ret = -1;
      break;
    }
    exp_rate_case* k = &r->c[r->n++];
    k->z_m = rc->z_m[j];
    k->diverged = res.diverged;
    long got = (long)res.n_rows < n ? (long)res.n_rows : n;
    sim_result_free(&res);
    for (long i = 0; i < got; i++) c.y[i] /= c.r_rad_s;
    metrics(c.y, got, &k->undershoot_sim, &k->overshoot_sim_pct, &k->growth_sim);
    /* analytical: ZOH of (38) at this z_m, rate loop closed with Kp */
    mmc_params q = s.p;
    if (rc->axis == SIM_AXIS_ROLL) q.I_yy = q.I_xx;
    ana_tf gcnt, gd, L, cl;
    ana_tf one;
    double onec = 1.0;
    ana_tf_set(&one, 1, &onec, 1, &onec, q.T_s);
    if (ana_g_mm(&q, 0, &gcnt) || ana_tf_c2d_zoh(&gcnt, q.T_s, &gd) || ana_tf_scale(&gd, rc->Kp_rate, &L) ||
        ana_tf_feedback(&L, &one, &cl) || ana_step_response(&cl, (int)n, yana) ||
        ana_critical_gain(&gd, &k->critical_gain_ana)) {
      sim_close(&s);
      ret = mmc_err_set(e, MMC_ERR_INTERNAL, "analysis of the rate loop failed at z_m = %g", k->z_m);
      break;
    }
    metrics(yana, n, &k->undershoot_ana, &k->overshoot_ana_pct, &k->growth_ana);
    /* third column: the same loop around the MuJoCo linearisation at this z_m */
    k->growth_lin = k->undershoot_lin = k->critical_gain_lin = NAN;
    {
      exp_lin_result* lin = malloc(sizeof *lin);
      ana_tf gdl, Ll, cll;
      if (lin && exp_linearize_sim(&s, rc->axis, 1e-4, lin, NULL) == 0 &&
          ana_tf_c2d_zoh(&lin->g_lin, q.T_s, &gdl) == 0 && ana_tf_scale(&gdl, rc->Kp_rate, &Ll) == 0 &&
          ana_tf_feedback(&Ll, &one, &cll) == 0 && ana_step_response(&cll, (int)n, yana) == 0 &&
          ana_critical_gain(&gdl, &k->critical_gain_lin) == 0) {
        double over;
        metrics(yana, n, &k->undershoot_lin, &over, &k->growth_lin);
      }
      free(lin);
    }
    if (out_dir) {
      if (!csv) {
        char path[MMC_FS_PATH_MAX];
        if (mmc_fs_path(path, sizeof path, "%s/rate_steps.csv", out_dir) != 0) {
          sim_close(&s);
          ret = mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
          break;
        }
        csv = mmc_fs_open(&csv_file, path, err, errsz);
        if (!csv) {
          sim_close(&s);
          ret = mmc_err_set(e, MMC_ERR_IO, "%s", err);
          break;
        }
        fprintf(csv, "z_m,t_s,rate_sim_norm,rate_ana_norm\n");
      }
      for (long i = 0; i < got; i++)
        fprintf(csv, "%g,%.4f,%.9g,%.9g\n", k->z_m, (double)i * q.T_s, c.y[i], yana[i]);
    }
    sim_close(&s);
  }
  if (csv && ret == 0) {
    if (mmc_fs_commit(&csv_file, err, errsz) != 0) ret = mmc_err_set(e, MMC_ERR_IO, "%s", err);
  } else if (csv) {
    mmc_fs_abort(&csv_file); /* a failed run leaves no partial CSV */
  }
  free(c.y);
  free(yana);
  return ret;
}

void exp_rate_print(FILE* f, const exp_rate_result* r) {
  fprintf(f, "rate-loop steps (Fig. 13): outer loop open, P on the rate; values relative to the step\n");
  fprintf(f, "  %7s %10s %10s %10s %10s %10s %9s %9s %9s %9s %9s  %s\n", "z_m", "under sim", "under ana",
          "under lin", "over% sim", "over% ana", "grow sim", "grow ana", "grow lin", "Kcrit ana", "Kcrit lin", "");
  for (int i = 0; i < r->n; i++) {
    const exp_rate_case* k = &r->c[i];
    fprintf(f, "  %7.3g %10.4g %10.4g %10.4g %10.4g %10.4g %9.4g %9.4g %9.4g %9.4g %9.4g  %s\n", k->z_m,
            k->undershoot_sim, k->undershoot_ana, k->undershoot_lin, k->overshoot_sim_pct, k->overshoot_ana_pct,
            k->growth_sim, k->growth_ana, k->growth_lin, k->critical_gain_ana, k->critical_gain_lin,
            k->diverged ? "diverged" : "");
  }
  fprintf(f, "  paper (Fig. 13): z_m = -0.2 stable; +0.2 oscillating at the stability edge with a wrong-way start\n"
             "  (sim: MuJoCo; ana: ZOH of (38); lin: ZOH of the MuJoCo linearisation; grow: envelope last / middle third)\n");
}

cJSON* exp_rate_json(const exp_rate_result* r) {
  cJSON* o = exp_json_doc("rate_steps");
  if (!o) return NULL;
  cJSON* a = cJSON_AddArrayToObject(o, "cases");
  for (int i = 0; a && i < r->n; i++) {
    const exp_rate_case* k = &r->c[i];
    cJSON* q = cJSON_CreateObject();
    if (!q) break;
    cJSON_AddNumberToObject(q, "z_m", k->z_m);
    cJSON_AddNumberToObject(q, "undershoot_sim", k->undershoot_sim);
    cJSON_AddNumberToObject(q, "undershoot_analytical", k->undershoot_ana);
    cJSON_AddNumberToObject(q, "overshoot_pct_sim", k->overshoot_sim_pct);
    cJSON_AddNumberToObject(q, "overshoot_pct_analytical", k->overshoot_ana_pct);
    cJSON_AddNumberToObject(q, "growth_sim", k->growth_sim);
    cJSON_AddNumberToObject(q, "growth_analytical", k->growth_ana);
    cJSON_AddNumberToObject(q, "critical_gain_analytical", k->critical_gain_ana);
    if (isfinite(k->growth_lin)) cJSON_AddNumberToObject(q, "growth_linearised", k->growth_lin);
    if (isfinite(k->undershoot_lin)) cJSON_AddNumberToObject(q, "undershoot_linearised", k->undershoot_lin);
    if (isfinite(k->critical_gain_lin)) cJSON_AddNumberToObject(q, "critical_gain_linearised", k->critical_gain_lin);
    cJSON_AddBoolToObject(q, "diverged", k->diverged);
    cJSON_AddItemToArray(a, q);
  }
  return o;
}

/* ---- the rate_steps: block and the kind ---- */

typedef struct yaml_rate {
  char* axis;
  char* Kp_rate;
  char* rate_deg_s;
  char** z_m;
  unsigned z_m_count;
} yaml_rate;

static const cyaml_schema_field_t k_fields[] = {
    EXP_FIELD_STR("axis", yaml_rate, axis), EXP_FIELD_STR("Kp_rate", yaml_rate, Kp_rate),
    EXP_FIELD_STR("rate_deg_s", yaml_rate, rate_deg_s), EXP_FIELD_LIST("z_m", yaml_rate, z_m), CYAML_FIELD_END};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  exp_rate_cfg* r = cfg;
  (void)sc;
  r->axis = SIM_AXIS_PITCH;
  r->Kp_rate = mmc_paper(MMC_PAPER_A8_RATE_KP);
  r->rate_deg_s = 5.0;
  r->n_z = 3;
  r->z_m[0] = mmc_paper(MMC_PAPER_A8_Z_M_STABLE_M);
  r->z_m[1] = mmc_paper(MMC_PAPER_A8_Z_M_DESIGN_M);
  r->z_m[2] = mmc_paper(MMC_PAPER_A8_Z_M_BOUNDARY_M);
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  static const mmc_num_rule k_zm = {-10.0, 10.0, 0, 0, "m"};
  const yaml_rate* y = raw;
  exp_rate_cfg* r = cfg;
  const char* b = "rate_steps";
  (void)sc;
  if (exp_block_axis(d, b, y->axis, &r->axis, err, errsz) ||
      mmc_yaml_opt_number(d, b, "Kp_rate", y->Kp_rate, &exp_rule_pos, &r->Kp_rate, err, errsz) ||
      mmc_yaml_opt_number(d, b, "rate_deg_s", y->rate_deg_s, &exp_rule_pos, &r->rate_deg_s, err, errsz) ||
      mmc_yaml_opt_list(d, b, "z_m", y->z_m, y->z_m_count, &k_zm, r->z_m, &r->n_z, err, errsz))
    return -1;
  return 0;
}

const sim_block exp_rate_block =
    SIM_BLOCK("rate_steps", k_fields, yaml_rate, exp_rate_cfg, block_defaults, block_convert,
              "    rate_steps: {axis: pitch, Kp_rate: 1.5, rate_deg_s: 1, z_m: [-0.2, 0, 0.2]}\n");

EXP_KIND_ADAPT(exp_rate)

const exp_kind exp_kind_rate_steps = {
    EXP_KIND("rate_steps", SIM_MODEL_FREE | SIM_MODEL_GIMBAL, &exp_rate_block, exp_rate_result, exp_rate_run_any,
             exp_rate_print_any, exp_rate_json_any,
             "rate-loop P steps over z_m, angle loop open (Fig. 13)"),
    .report = {{"rate_steps_zm", NULL, NULL, 1, 0.3}},
};
