/* Frequency response of the pitch (or roll) plant on the nonlinear simulation.
 *
 * In hover, the attitude cascade stays closed (it keeps the vehicle from
 * drifting) and a sinusoid u_add = A sin(w t) is added to its command
 * (ctl_flight_input.u_att_add).  The plant input is the saturated command
 * itself, u = out.u_att (mass reference, m, or differential rotor speed,
 * rad/s), the output the body rate.  Both are transformed by a DFT at w over a
 * window of whole periods after settle_s; because the loop is linear near hover
 * and there is no noise, Y/U is the plant whatever the controller does (the
 * controller only changes how large U is).
 *
 * Sampling: u is held over each tick (ZOH) and y sampled at the ticks, so Y/U
 * is the ZOH-discretised plant G_d(e^{jwT}).  Its phase lags G(jw) by the
 * hold's half sample, wT/2 (0.9 deg at 3 rad/s), which we add back; its
 * magnitude differs from |G(jw)| by O((wT)^2) (for 1/s exactly 1/sinc(wT/2),
 * 4e-5 at 3 rad/s), which we leave.
 *
 * Crossover: log-log interpolation between the bracketing grid points, then
 * `refine` secant runs at the estimate (each re-brackets), so the final value
 * rests on a measurement within a few percent of |G| = 1.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "ana_loops.h"
#include "ana_vehicle.h"
#include "mmc_fs.h"
#include "exp_freq.h"
#include "exp_lin.h"
#include "mmc_paper.h"
#include "sim_metrics.h"

typedef struct freq_ctx {
  int axis;
  double amp, w;
  long k0, k1;          /* DFT window [k0, k1) in ticks */
  double complex Y, U;
  double max_u;
} freq_ctx;

/* The excitation: u_att_add of the axis (before control). */
static int freq_before(void* vctx, sim* s, const sim_tick_info* tk, ctl_flight_input* in, mmc_err* e) {
  freq_ctx* c = vctx;
  (void)s;
  (void)e;
  in->u_att_add[0] = in->u_att_add[1] = 0.0;
  in->u_att_add[c->axis] = c->amp * sin(c->w * tk->t_s);
  return 0;
}

/* The DFT of the plant's input and output over the window (after control). */
static int freq_after(void* vctx, sim* s, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e) {
  freq_ctx* c = vctx;
  (void)s;
  (void)e;
  double u = out->u_att[c->axis];
  if (fabs(u) > c->max_u) c->max_u = fabs(u);
  if (tk->k < c->k0 || tk->k >= c->k1) return 0;
  double complex z = cexp(-I * c->w * tk->t_s);
  c->Y += tk->st->rate_b_rad_s[c->axis] * z;
  c->U += u * z;
  return 0;
}

/* The analytical plant matching the simulated vehicle (see note). */
static int matching_model(const mmc_params* p, int rotor, int gimbal, ana_tf* g, ana_tf* printed) {
  if (!rotor) { /* (47) on the gimbal testbed; in flight (38) with the free-flight servo, which the
                  * flying vehicle's masses have, of the set's servo law (analysis/ana_loops.h: the PT2S
                  * or the Gazebo PID); printed: (38) as printed */
    if (ana_g_mm(p, gimbal, printed) != 0) return -1;
    if (gimbal) {
      *g = *printed;
      return 0;
    }
    return ana_g_flight(p, g);
  }
  /* (48) describes a vehicle of inertia nu I_yy (no moving masses) at the
   * paper's omega_0.  We simulate the whole vehicle (masses held at mid-arm by
   * their servos, overall inertia I_yy) in hover at sqrt(M g / (4 b_f)): the
   * matching model is (48) with nu = 1 and that hover speed. */
  if (ana_g_r(p, printed) != 0) return -1;
  mmc_params q = *p;
  q.nu = 1.0;
  q.omega_0 = mmc_params_hover_omega(p);
  return ana_g_r(&q, g);
}

static double crossover_of(const ana_tf* g) {
  ana_margins mg;
  if (ana_margins_compute(g, &mg) != 0) return NAN;
  return mg.gc_rad_s;
}

/* One excitation run at w (adjusted to whole periods on the tick grid). */
static int measure(sim* s, const exp_freq_cfg* f, int axis, double w, exp_freq_point* pt, double* max_u,
                   mmc_err* e) {
  const double T = s->p.T_s;
  long N = (long)floor(f->periods * 2.0 * MMC_PI / (w * T) + 0.5);
  if (N < 8) N = 8;
  freq_ctx c = {.axis = axis, .amp = f->amplitude};
  c.w = f->periods * 2.0 * MMC_PI / ((double)N * T);
  c.k0 = (long)ceil(f->settle_s / T - 1e-9);
  c.k1 = c.k0 + N;
  sim_hooks hook = {.name = "frequency_response", .ctx = &c, .before_control = freq_before, .after_control = freq_after};
  int n_hooks = sim_hook_count(s);
  if (sim_hook_add(s, &hook, e) != 0) return -1;
  sim_result res;
  int rc = sim_run_for(s, c.k1, 0, &res, e);
  sim_hooks_keep(s, n_hooks); /* this run's excitation only */
  if (rc != 0) return -1;
  int div = res.diverged;
  if (div) mmc_err_set(e, MMC_ERR_DIVERGED, "frequency response at w = %g rad/s: %s", c.w, res.status);
  sim_result_free(&res);
  if (div) return -1;
  double complex G = c.Y / c.U;
  double x = 0.5 * c.w * T;
  G *= cexp(I * x); /* undo the hold's half-sample delay */
  pt->w_rad_s = c.w;
  pt->mag = cabs(G);
  pt->phase_deg = carg(G) * 180.0 / MMC_PI;
  if (c.max_u > *max_u) *max_u = c.max_u;
  return 0;
}

static int cmp_w(const void* a, const void* b) {
  double x = ((const exp_freq_point*)a)->w_rad_s, y = ((const exp_freq_point*)b)->w_rad_s;
  return (x > y) - (x < y);
}

/* |G| = 1 in log-log: secant through the two points nearest to |G| = 1 when
 * they are distinct in w (after secant runs), else interpolation in the first
 * bracket of the grid (points sorted by w).  NAN if |G| never crosses 1. */
static double interp_crossover(const exp_freq_point* pt, int n) {
  int bracket = 0;
  for (int i = 0; i + 1 < n; i++) bracket |= pt[i].mag >= 1.0 && pt[i + 1].mag < 1.0;
  if (!bracket) return NAN;
  int a = -1, b = -1;
  for (int i = 0; i < n; i++) {
    double d = fabs(log(pt[i].mag));
    if (a < 0 || d < fabs(log(pt[a].mag))) {
      b = a;
      a = i;
    } else if (b < 0 || d < fabs(log(pt[b].mag))) {
      b = i;
    }
  }
  int secant_ok = 0;
  for (int i = 0; i < n; i++) secant_ok |= pt[i].refine;
  if (secant_ok && b >= 0 && fabs(log(pt[a].w_rad_s / pt[b].w_rad_s)) > 1e-4 &&
      fabs(log(pt[a].mag) - log(pt[b].mag)) > 1e-9) {
    double la = log(pt[a].mag), lb = log(pt[b].mag);
    double wa = log(pt[a].w_rad_s), wb = log(pt[b].w_rad_s);
    double est = exp(wa - la * (wb - wa) / (lb - la));
    if (isfinite(est) && est > 0) return est;
  }
  for (int i = 0; i + 1 < n; i++) {
    if (pt[i].mag >= 1.0 && pt[i + 1].mag < 1.0) {
      double l0 = log(pt[i].mag), l1 = log(pt[i + 1].mag);
      double a = log(pt[i].w_rad_s), b = log(pt[i + 1].w_rad_s);
      return exp(a + (0.0 - l0) * (b - a) / (l1 - l0));
    }
  }
  return NAN;
}

int exp_freq(const exp_ctx* c, exp_freq_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  const sim_scenario* sc = c->sc;
  const exp_freq_cfg* f = exp_block(c, &exp_freq_block);
  if (f->n_w < 2) return mmc_err_set(e, MMC_ERR_INPUT, "%s: frequency_response.w_rad_s needs at least 2 frequencies", sc->path);
  sim s;
  if (exp_open(&s, c, NULL, 0, e) != 0) return -1;
  r->p = s.p;
  r->axis = f->axis;
  const int rotor = sc->controller->u_kind == CTL_U_ROTOR_RAD_S;
  r->rotor = rotor;
  mmc_params pa = s.p;
  if (f->axis == SIM_AXIS_ROLL) pa.I_yy = pa.I_xx; /* (38), (48) for roll: the same with I_xx */
  ana_tf g, gp;
  if (matching_model(&pa, rotor, s.gimbal, &g, &gp) != 0) {
    sim_close(&s);
    return mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: cannot build the plant model");
  }
  r->crossover_ana_rad_s = crossover_of(&g);
  /* on the testbed, a further analytical column: G_tb, (47) with the gravity stiffness it drops */
  ana_tf gtb;
  r->gimbal = s.gimbal && !rotor;
  r->crossover_tb_rad_s = NAN;
  if (r->gimbal) {
    ana_testbed tb;
    ana_testbed_from_params(&pa, ANA_GIMBAL_RING_I_KGM2, &tb);
    if (ana_g_testbed(&pa, &tb, &gtb) != 0) {
      sim_close(&s);
      return mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: cannot build the testbed model");
    }
    r->crossover_tb_rad_s = crossover_of(&gtb);
  }
  r->crossover_printed_rad_s = crossover_of(&gp);
  r->crossover_paper_rad_s = mmc_paper(rotor ? MMC_PAPER_CROSSOVER_ROTOR_RAD_S : MMC_PAPER_CROSSOVER_MMC_RAD_S);
  snprintf(r->note, sizeof r->note, "%s",
           rotor ? "simulated: the whole vehicle (masses held at mid-arm, inertia I) under rotor-speed control; "
                   "analytical: (48) with nu = 1 and omega_0 = sqrt(M g / (4 b_f)) (the simulated vehicle); "
                   "'as printed': (48) with nu I, the paper's vehicle without masses"
                 : s.gimbal
                       ? "simulated: the gimbal testbed (fixed rotation point), masses by PT2S servos; analytical: (47) "
                         "(mu = 0), which drops the testbed's gravity stiffness: below the crossover the testbed "
                         "reads lower (tests/exp/exp_gimbal_freq_test.c); 'testbed': G_tb with that stiffness "
                         "(analysis/ana_vehicle.h); the linearisation assumes free flight"
                       : "simulated: free flight, masses by PT2S servos; analytical: (38), mu = m / M, with the free-flight "
                         "servo omega_mm / sqrt(1 - 2 mu), zeta_mm / sqrt(1 - 2 mu); 'as printed': (38) with Table 1's servo");
  double t0 = 0.0;
  int rc = 0;
  for (int i = 0; i < f->n_w && rc == 0; i++) rc = measure(&s, f, f->axis, f->w_rad_s[i], &r->pt[r->n++], &r->max_u, e);
  if (rc == 0) {
    qsort(r->pt, (size_t)r->n, sizeof r->pt[0], cmp_w);
    for (int it = 0; it < f->refine && rc == 0 && r->n < EXP_POINTS_MAX; it++) {
      double wc = interp_crossover(r->pt, r->n);
      if (!isfinite(wc)) break;
      exp_freq_point* pt = &r->pt[r->n];
      rc = measure(&s, f, f->axis, wc, pt, &r->max_u, e);
      if (rc != 0) break;
      pt->refine = 1;
      r->n++;
      qsort(r->pt, (size_t)r->n, sizeof r->pt[0], cmp_w);
    }
  }
  for (int i = 0; i < r->n; i++) {
    double complex ga = ana_tf_freq(&g, r->pt[i].w_rad_s);
    r->pt[i].mag_ana = cabs(ga);
    r->pt[i].phase_ana_deg = carg(ga) * 180.0 / MMC_PI;
    r->pt[i].mag_lin = NAN;
    double complex gt = r->gimbal ? ana_tf_freq(&gtb, r->pt[i].w_rad_s) : NAN;
    r->pt[i].mag_tb = cabs(gt);
    r->pt[i].phase_tb_deg = carg(gt) * 180.0 / MMC_PI;
  }
  r->crossover_rad_s = rc == 0 ? interp_crossover(r->pt, r->n) : NAN;
  r->rel_diff = (r->crossover_rad_s - r->crossover_ana_rad_s) / r->crossover_ana_rad_s;

  /* third column: the linearised MuJoCo model at the same frequencies and its crossover */
  r->crossover_lin_rad_s = NAN;
  r->rel_diff_lin = NAN;
  /* not with the PID servo (servo_law 1): its integral and D kick (d->userdata) are states that MuJoCo's
   * linearisation (qpos, qvel, act) does not see; the column stays NaN */
  if (rc == 0 && s.p.servo_law != 1.0) {
    double w[EXP_POINTS_MAX], mag[EXP_POINTS_MAX], ph[EXP_POINTS_MAX];
    for (int i = 0; i < r->n; i++) w[i] = r->pt[i].w_rad_s;
    if (exp_lin_freq(&s, f->axis, rotor, 1e-4, r->n, w, mag, ph, NULL) == 0) {
      for (int i = 0; i < r->n; i++) r->pt[i].mag_lin = mag[i];
      /* crossover of the linearisation: bisection in log w on its own |G| */
      double lo = NAN, hi = NAN, wl;
      for (int i = 0; i + 1 < r->n; i++)
        if (mag[i] >= 1.0 && mag[i + 1] < 1.0) {
          lo = w[i];
          hi = w[i + 1];
          break;
        }
      if (isfinite(lo) && exp_lin_crossover(&s, f->axis, rotor, 1e-4, lo, hi, &wl, NULL) == 0)
        lo = hi = wl;
      else
        lo = NAN;
      if (isfinite(lo)) {
        r->crossover_lin_rad_s = sqrt(lo * hi);
        r->rel_diff_lin = (r->crossover_lin_rad_s - r->crossover_ana_rad_s) / r->crossover_ana_rad_s;
      }
    }
  }
  (void)t0;
  sim_close(&s);
  return rc;
}

static double rel(double a, double b) { return (a - b) / b; }

void exp_freq_print(FILE* f, const exp_freq_result* r) {
  const int rotor = r->rotor;
  fprintf(f, "frequency response, %s axis, %s controller (u in %s, y = body rate in rad/s)\n",
          sim_axis_name(r->axis), rotor ? "rotor" : "mmc", rotor ? "rad/s" : "m");
  fprintf(f, "  %s\n", r->note);
  fprintf(f, "  %10s %10s %10s %10s %10s %10s %9s", "w rad/s", "|G| sim", "|G| ana", "|G| lin", "ph sim", "ph ana",
          "|G| rel");
  if (r->gimbal) fprintf(f, " %10s %10s %9s", "|G| tb", "ph tb", "tb rel");
  fprintf(f, "\n");
  for (int i = 0; i < r->n; i++) {
    const exp_freq_point* p = &r->pt[i];
    fprintf(f, "  %10.5g %10.5g %10.5g %10.5g %10.2f %10.2f %+9.2e", p->w_rad_s, p->mag, p->mag_ana, p->mag_lin,
            p->phase_deg, p->phase_ana_deg, rel(p->mag, p->mag_ana));
    if (r->gimbal) fprintf(f, " %10.5g %10.2f %+9.2e", p->mag_tb, p->phase_tb_deg, rel(p->mag, p->mag_tb));
    fprintf(f, "%s\n", p->refine ? "  (secant run)" : "");
  }
  fprintf(f, "\n  %-26s %10s %12s %12s %12s %12s %12s\n", "quantity", "paper", "analytical", "simulated",
          "linearised", "sim vs ana", "lin vs ana");
  fprintf(f, "  %-26s %10.4g %12.5g %12.5g %12.5g %+12.3e %+12.3e\n", "crossover, rad/s", r->crossover_paper_rad_s,
          r->crossover_ana_rad_s, r->crossover_rad_s, r->crossover_lin_rad_s, r->rel_diff, r->rel_diff_lin);
  fprintf(f, "  %-26s %10s %12.5g\n", "crossover, model as printed", "", r->crossover_printed_rad_s);
  if (r->gimbal)
    fprintf(f, "  %-26s %10s %12.5g %12s %12s %+12.3e\n", "crossover, testbed G_tb", "", r->crossover_tb_rad_s, "", "",
            rel(r->crossover_rad_s, r->crossover_tb_rad_s));
  double dp = rel(r->crossover_paper_rad_s, r->crossover_printed_rad_s);
  fprintf(f, "  paper (49) vs the model as printed with these parameters: %+.2f %%%s\n", 100.0 * dp,
          fabs(dp) > 0.01 ? "  DIFFERS (not tuned; reason not found, see 'mmcsim analyze')"
                          : "");
  fprintf(f, "  largest |u| in the runs: %.4g %s\n", r->max_u, rotor ? "rad/s" : "m");
}

int exp_freq_csv(const exp_freq_result* r, const char* out_dir, mmc_err* e) {
  char err[1200];
  size_t errsz = sizeof err;
  char path[MMC_FS_PATH_MAX];
  if (mmc_fs_path(path, sizeof path, "%s/frequency_response.csv", out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, err, errsz);
  if (!f) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  fprintf(f, "w_rad_s,mag_sim,phase_sim_deg,mag_ana,phase_ana_deg,mag_lin,secant,mag_testbed,phase_testbed_deg\n");
  for (int i = 0; i < r->n; i++) {
    const exp_freq_point* p = &r->pt[i];
    fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g\n", p->w_rad_s, p->mag, p->phase_deg, p->mag_ana,
            p->phase_ana_deg, p->mag_lin, p->refine, p->mag_tb, p->phase_tb_deg);
  }
  return mmc_fs_commit(&a, err, errsz) == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "%s", err);
}


cJSON* exp_freq_json(const exp_freq_result* r) {
  cJSON* o = exp_json_doc("frequency_response");
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "controller", r->rotor ? "rotor" : "mmc");
  cJSON_AddStringToObject(o, "axis", sim_axis_name(r->axis));
  mmc_json_add(o, "crossover_rad_s", r->crossover_rad_s);
  mmc_json_add(o, "analytical_crossover_rad_s", r->crossover_ana_rad_s);
  mmc_json_add(o, "rel_diff", r->rel_diff);
  mmc_json_add(o, "linearised_crossover_rad_s", r->crossover_lin_rad_s);
  mmc_json_add(o, "rel_diff_linearised", r->rel_diff_lin);
  mmc_json_add(o, "printed_model_crossover_rad_s", r->crossover_printed_rad_s);
  if (r->gimbal) mmc_json_add(o, "testbed_model_crossover_rad_s", r->crossover_tb_rad_s);
  mmc_json_add(o, "paper_crossover_rad_s", r->crossover_paper_rad_s);
  mmc_json_add(o, "max_abs_u", r->max_u);
  cJSON_AddStringToObject(o, "note", r->note);
  cJSON* pts = cJSON_AddArrayToObject(o, "points");
  for (int i = 0; pts && i < r->n; i++) {
    cJSON* q = cJSON_CreateObject();
    if (!q) break;
    mmc_json_add(q, "w", r->pt[i].w_rad_s);
    mmc_json_add(q, "mag", r->pt[i].mag);
    mmc_json_add(q, "phase_deg", r->pt[i].phase_deg);
    mmc_json_add(q, "mag_analytical", r->pt[i].mag_ana);
    mmc_json_add(q, "phase_analytical_deg", r->pt[i].phase_ana_deg);
    mmc_json_add(q, "mag_linearised", r->pt[i].mag_lin);
    if (r->gimbal) {
      mmc_json_add(q, "mag_testbed", r->pt[i].mag_tb);
      mmc_json_add(q, "phase_testbed_deg", r->pt[i].phase_tb_deg);
    }
    cJSON_AddBoolToObject(q, "secant", r->pt[i].refine);
    cJSON_AddItemToArray(pts, q);
  }
  cJSON* par = cJSON_AddObjectToObject(o, "params");
  for (int i = 0; par && i < mmc_param_count(); i++)
    cJSON_AddNumberToObject(par, mmc_param_table()[i].name, mmc_param_get(&r->p, i));
  return o;
}

/* ---- the frequency_response: block and the kind ---- */

typedef struct yaml_freq {
  char* axis;
  char* amplitude;
  char** w_rad_s;
  unsigned w_rad_s_count;
  char* settle_s;
  char* periods;
  char* refine;
} yaml_freq;

static const cyaml_schema_field_t k_fields[] = {
    EXP_FIELD_STR("axis", yaml_freq, axis),         EXP_FIELD_STR("amplitude", yaml_freq, amplitude),
    EXP_FIELD_LIST("w_rad_s", yaml_freq, w_rad_s),  EXP_FIELD_STR("settle_s", yaml_freq, settle_s),
    EXP_FIELD_STR("periods", yaml_freq, periods),   EXP_FIELD_STR("refine", yaml_freq, refine),
    CYAML_FIELD_END};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  exp_freq_cfg* f = cfg;
  f->axis = SIM_AXIS_PITCH;
  f->amplitude = sc->controller && sc->controller->u_kind == CTL_U_ROTOR_RAD_S ? 5.0 : 0.005;
  f->n_w = 0;
  f->settle_s = 6.0;
  f->periods = 3;
  f->refine = 2;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  static const mmc_num_rule k_count = {1.0, 1000.0, 0, 0, ""};
  static const mmc_num_rule k_small_count = {0.0, 20.0, 0, 0, ""};
  const yaml_freq* y = raw;
  exp_freq_cfg* f = cfg;
  const char* b = "frequency_response";
  double periods = f->periods, refine = f->refine;
  (void)sc;
  if (exp_block_axis(d, b, y->axis, &f->axis, err, errsz) ||
      mmc_yaml_opt_number(d, b, "amplitude", y->amplitude, &exp_rule_pos, &f->amplitude, err, errsz) ||
      mmc_yaml_opt_list(d, b, "w_rad_s", y->w_rad_s, y->w_rad_s_count, &exp_rule_pos, f->w_rad_s, &f->n_w, err,
                        errsz) ||
      mmc_yaml_opt_number(d, b, "settle_s", y->settle_s, &exp_rule_pos, &f->settle_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "periods", y->periods, &k_count, &periods, err, errsz) ||
      mmc_yaml_opt_number(d, b, "refine", y->refine, &k_small_count, &refine, err, errsz))
    return -1;
  f->periods = (int)periods;
  f->refine = (int)refine;
  return 0;
}

const sim_block exp_freq_block =
    SIM_BLOCK("frequency_response", k_fields, yaml_freq, exp_freq_cfg, block_defaults, block_convert,
              "    frequency_response: {axis: pitch, amplitude: 0.005, w_rad_s: [1, 2, 4, 8],\n"
              "                         settle_s: 6, periods: 3, refine: 2}\n");

EXP_KIND_ADAPT(exp_freq)
static int kind_write(const void* r, const char* out_dir, mmc_err* e) { return exp_freq_csv(r, out_dir, e); }

const exp_kind exp_kind_frequency_response = {
    EXP_KIND("frequency_response", SIM_MODEL_FREE | SIM_MODEL_GIMBAL, &exp_freq_block, exp_freq_result,
             exp_freq_run_any, exp_freq_print_any, exp_freq_json_any,
             "sinusoids of u in hover, G = Y/U by DFT, crossover |G| = 1"),
    .write = kind_write,
    .report = {{"crossover_mmc", NULL, NULL, 1, 2.6}, {"crossover_rotor", NULL, NULL, 1, 1.6}},
};
