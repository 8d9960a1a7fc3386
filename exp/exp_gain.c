/* Critical outer gain on the nonlinear simulation (A10, Figs. 17, 18).
 *
 * gain_ramp (the paper's experiment): Kp_out of one axis starts at k_start and
 * rises by k_step every period_s; at the start of each level the angle
 * reference steps to +-ref_deg (alternating), which excites the loop.  A level
 * shows *sustained oscillation* when the oscillation does not halve within 5 s:
 * peak-to-peak of the angle over the last quarter of the level >= 0.5 times
 * that over the second quarter (both after the step's rise).  The onset gain is
 * the first such level.  Its linear counterpart: the first level at which the
 * exact sampled-data cascade's slowest closed-loop mode decays by less than
 * half in period_s / 2 (the windows' distance), i.e. rho^(period_s / (2 T_s)) >= 0.5
 * (rho its spectral radius).
 * The ramp continues to the end of duration_s, so the masses reach their stops
 * (Fig. 18); the CSV gain_ramp.csv holds t, Kp_out, angle, reference, masses.
 *
 * critical_gain (accurate): fixed-gain runs of window_s with a reference step of
 * ref_deg at t = 0, classified by the envelope: peak-to-peak of the angle over
 * the last third / over the middle third (the well-damped modes are gone by
 * then) < 1: stable.  A small step keeps the masses far from their stops, so
 * the loop stays linear and growth shows as growth.  Bisection on Kp_out in
 * [k_lo, k_hi] until (hi - lo) / lo < rel_tol.
 * A gain well above the critical one can grow out of the linear regime within
 * the first third and then swing at a constant amplitude, bounded by the rotors'
 * or the masses' limits (RK4 at 10 ms, T_r = 0.05 s, Kp_out 30 on the rotors:
 * pitch +-76 deg, ratio 0.985).  Such a trial is unstable too: a stable loop's
 * response to the step oscillates about it within its overshoot, at most 100 %
 * near the critical gain, so its peak-to-peak after the first third stays below
 * 2 |ref_deg|; the last third's beyond EXP_GAIN_LINEAR_P2P |ref_deg| (twice that)
 * has left the linear regime.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "ana_engine.h"
#include "ana_loops.h"
#include "ana_report.h"
#include "ana_vehicle.h"
#include "mmc_fs.h"
#include "exp_gain.h"
#include "exp_lin.h"
#include "mmc_paper.h"
#include "sim_metrics.h"


typedef struct gain_ctx {
  int axis;
  int ramp;
  double k_fixed;          /* critical_gain: the trial's gain */
  const exp_gain_cfg* g;
  double dl;
  /* per-tick record (allocated before the run) */
  long cap;
  float* angle_deg;
  float* ref_deg;
  float* gain;
  float* mass_a;           /* the axis' first mass (x1 or y2) */
  float* mass_b;           /* the second (x3 or y4) */
} gain_ctx;

static double level_gain(const exp_gain_cfg* g, double t_s, int* level) {
  int l = (int)floor(t_s / g->period_s + 1e-9);
  if (level) *level = l;
  return g->k_start + l * g->k_step;
}

/* The gain schedule and the reference of the axis (before control). */
static int gain_before(void* vctx, sim* s, const sim_tick_info* tk, ctl_flight_input* in, mmc_err* e) {
  gain_ctx* c = vctx;
  double t_s = tk->t_s, K, ref;
  (void)e;
  if (c->ramp) {
    int l;
    K = level_gain(c->g, t_s, &l);
    ref = (l % 2 ? -1.0 : 1.0) * c->g->ref_deg;
  } else {
    K = c->k_fixed;
    ref = c->g->ref_deg;
  }
  ctl_flight_set_Kp_out(sim_flight(s), c->axis, K);
  in->ref_euler_rad[c->axis] = ref / MMC_DEG_PER_RAD;
  in->u_att_add[0] = in->u_att_add[1] = 0.0;
  return 0;
}

/* The record of the tick (after control). */
static int gain_after(void* vctx, sim* s, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e) {
  gain_ctx* c = vctx;
  long k = tk->k;
  double t_s = tk->t_s;
  const mmc_state* st = tk->st;
  (void)out;
  (void)e;
  if (k >= c->cap) return 0;
  c->angle_deg[k] = (float)(st->euler_rad[c->axis] * MMC_DEG_PER_RAD);
  c->gain[k] = (float)ctl_flight_Kp_out(sim_flight(s), c->axis);
  c->ref_deg[k] = (float)(c->ramp ? ((int)floor(t_s / c->g->period_s + 1e-9) % 2 ? -1.0 : 1.0) * c->g->ref_deg
                                   : c->g->ref_deg);
  int a = c->axis == SIM_AXIS_ROLL ? 1 : 0;
  c->mass_a[k] = (float)st->mass_pos_m[a];
  c->mass_b[k] = (float)st->mass_pos_m[a + 2];
  return 0;
}

static int ctx_alloc(gain_ctx* c, long n) {
  c->cap = n;
  c->angle_deg = calloc((size_t)n, sizeof(float));
  c->ref_deg = calloc((size_t)n, sizeof(float));
  c->gain = calloc((size_t)n, sizeof(float));
  c->mass_a = calloc((size_t)n, sizeof(float));
  c->mass_b = calloc((size_t)n, sizeof(float));
  return (c->angle_deg && c->ref_deg && c->gain && c->mass_a && c->mass_b) ? 0 : -1;
}

static void ctx_free(gain_ctx* c) {
  free(c->angle_deg);
  free(c->ref_deg);
  free(c->gain);
  free(c->mass_a);
  free(c->mass_b);
}

/* Peak-to-peak of x over ticks [a, b). */
static double p2p(const float* x, long a, long b) {
  if (b <= a) return 0.0;
  double lo = x[a], hi = x[a];
  for (long i = a; i < b; i++) {
    if (x[i] < lo) lo = x[i];
    if (x[i] > hi) hi = x[i];
  }
  return hi - lo;
}

/* Linear prediction of the ramp onset (see the header comment). */
static double predicted_onset(const mmc_params* p, const exp_gain_cfg* g, int axis, int n_levels) {
  if (p->servo_law == 1.0) return NAN; /* built on the PT2S cascade (ana_cascade_exact) */
  mmc_params q = *p;
  if (axis == SIM_AXIS_ROLL) q.I_yy = q.I_xx;
  ana_tf gc;
  if (ana_g_mm(&q, 0, &gc) != 0) return NAN;
  double n_q = 0.5 * g->period_s / p->T_s; /* the two windows' starts are half a level apart */
  for (int l = 0; l < n_levels; l++) {
    double K = g->k_start + l * g->k_step;
    ana_ss cl;
    if (ana_cascade_exact(&gc, p->T_s, p->Kp_in, K, &cl) != 0) return NAN;
    double rho = ana_spectral_radius(cl.n, (const double(*)[ANA_SS_CAP])cl.A);
    if (pow(rho, n_q) >= 0.5) return K;
  }
  return NAN;
}

/* The PID servo (servo_law 1): the critical Kp_out of ana_loops' sampled angle loop on the free-flight
 * plant with that servo, Ki_out held (analytical_exact); (38) as printed, the paper's values and the
 * linear prediction of a ramp's onset are of the PT2S: NAN. */
static int analytical_pid(const mmc_params* q, exp_gain_result* r, mmc_err* e) {
  ana_loops l;
  char err[512];
  if (ana_loops_compute(q, &l, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: %s", err);
  r->analytical_exact = l.kp_out_crit;
  r->analytical_printed = r->analytical_paper_conv = r->paper_root_locus = r->paper_sim = NAN;
  return 0;
}

static int analytical(const mmc_params* p, int axis, exp_gain_result* r, mmc_err* e) {
  mmc_params q = *p;
  if (axis == SIM_AXIS_ROLL) q.I_yy = q.I_xx;
  if (q.servo_law == 1.0) return analytical_pid(&q, r, e);
  ana_results* a = malloc(sizeof *a);
  if (!a) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  char err[512];
  int rc = ana_results_compute(&q, 0, a, err, sizeof err);
  if (rc != 0) mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: %s", err);
  if (rc == 0) {
    r->analytical_exact = a->ff_outer_critical_gain_exact; /* the plant the vehicle flies: (38), free-flight servo */
    r->analytical_printed = a->outer_critical_gain_exact;  /* (38) as printed */
    r->analytical_paper_conv = a->outer_critical_gain;
  }
  free(a);
  r->paper_root_locus = mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN);
  r->paper_sim = mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION);
  return rc;
}

/* The classic rotor cascade's critical Kp_out (Kp_in_rotor held): the sampled cascade on the flying
 * vehicle's rotor plant 4 b_f w_h L / (I s (T_r s + 1)) with the dead time T_dead (analytical_exact),
 * and on (48) as printed, nu I_yy and omega_0 (analytical_printed). */
static int analytical_rotor(const mmc_params* p, int axis, exp_gain_result* r, mmc_err* e) {
  mmc_params q = *p;
  if (axis == SIM_AXIS_ROLL) q.I_yy = q.I_xx;
  ana_tf g;
  ana_cascade_margins m;
  if (ana_plant_rotor_pitch(&q, &g) ||
      ana_cascade_margins_compute(&g, q.T_s, q.T_dead, q.Kp_in_rotor, 0.0, q.Kp_out_rotor, &m))
    return mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: the rotor cascade's margins failed");
  r->analytical_exact = m.outer_crit_gain;
  if (ana_g_r(&q, &g) || ana_cascade_margins_compute(&g, q.T_s, q.T_dead, q.Kp_in_rotor, 0.0, q.Kp_out_rotor, &m))
    return mmc_err_set(e, MMC_ERR_INTERNAL, "analysis: the rotor cascade's margins on (48) failed");
  r->analytical_printed = m.outer_crit_gain;
  r->analytical_paper_conv = r->paper_root_locus = r->paper_sim = NAN;
  return 0;
}

/* One fixed-gain trial into t: 1 stable, 0 unstable, -1 error. */
static int trial(sim* s, const exp_gain_cfg* g, int axis, double K, exp_gain_trial* t, mmc_err* e) {
  *t = (exp_gain_trial){.Kp_out = K};
  gain_ctx c = {.axis = axis, .ramp = 0, .k_fixed = K, .g = g, .dl = s->p.dl};
  long n = (long)floor(g->window_s / s->p.T_s + 1e-9);
  if (ctx_alloc(&c, n + 1) != 0) {
    ctx_free(&c);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  sim_hooks hook = {.name = "critical_gain", .ctx = &c, .before_control = gain_before, .after_control = gain_after};
  int n_hooks = sim_hook_count(s);
  sim_result res;
  int rc = sim_hook_add(s, &hook, e) == 0 ? sim_run_for(s, n, 0, &res, e) : -1;
  sim_hooks_keep(s, n_hooks);
  if (rc != 0) {
    ctx_free(&c);
    return -1;
  }
  if (res.diverged) {
    t->ratio = t->p2p_end_deg = INFINITY;
    t->stable = 0;
  } else {
    long t1 = n / 3, t2 = 2 * n / 3;
    double a_mid = p2p(c.angle_deg, t1, t2);
    t->p2p_end_deg = p2p(c.angle_deg, t2, n + 1);
    t->ratio = a_mid > 0 ? t->p2p_end_deg / a_mid : 0.0;
    t->beyond_linear = t->p2p_end_deg > EXP_GAIN_LINEAR_P2P * fabs(g->ref_deg);
    t->stable = t->ratio < 1.0 && !t->beyond_linear;
  }
  sim_result_free(&res);
  ctx_free(&c);
  return t->stable;
}

/* The ramp: one run with the gain rising level by level; its levels, the onset, DIR/gain_ramp.csv. */
static int ramp_levels(sim* s, const exp_gain_cfg* g, const char* out_dir, exp_gain_result* r, mmc_err* e) {
  int rc = 0;
  gain_ctx c = {.axis = g->axis, .ramp = 1, .g = g, .dl = s->p.dl};
  sim_hooks hook = {.name = "gain_ramp", .ctx = &c, .before_control = gain_before, .after_control = gain_after};
  if (ctx_alloc(&c, s->n_ticks + 1) != 0 || sim_hook_add(s, &hook, e) != 0) {
    ctx_free(&c);
    return e && e->code ? -1 : mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  sim_result res;
  rc = sim_run(s, out_dir, &res, e);
  if (rc == 0) {
    long n = (long)res.n_rows;
    long per = (long)floor(g->period_s / s->p.T_s + 0.5);
    for (int l = 0; l < EXP_GAIN_LEVELS_MAX && (long)l * per + per / 2 < n; l++) { /* levels run at least half */
      exp_gain_level* L = &r->level[r->n_levels++];
      long a = (long)l * per;
      long b = a + per < n ? a + per : n;
      L->Kp_out = g->k_start + l * g->k_step;
      L->t0_s = (double)a * s->p.T_s;
      double a1 = p2p(c.angle_deg, a + per / 4, a + per / 2);
      double a2 = p2p(c.angle_deg, a + 3 * per / 4, b);
      L->amp_deg = a2;
      L->decay = a1 > 0.01 * fabs(g->ref_deg) ? a2 / a1 : 0.0;
      for (long i = a; i < b; i++)
        if (fabs(c.mass_a[i]) >= s->p.dl - 1e-3 || fabs(c.mass_b[i]) >= s->p.dl - 1e-3) L->mass_at_stop = 1;
      if (!isfinite(r->onset_gain) && b - a == per && (L->decay >= 0.5 || L->mass_at_stop)) {
        r->onset_gain = L->Kp_out;
        r->onset_t_s = L->t0_s;
      }
      if (isfinite(r->onset_gain) && L->mass_at_stop) r->onset_mass_at_stop = 1;
    }
    r->predicted_onset_gain = predicted_onset(&s->p, g, g->axis, r->n_levels);
    if (out_dir) {
      char path[MMC_FS_PATH_MAX];
      mmc_fs_file a; /* through a temporary: the CSV is whole or absent */
      char err[1200];
      FILE* f = NULL;
      if (mmc_fs_path(path, sizeof path, "%s/gain_ramp.csv", out_dir) != 0)
        rc = mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", out_dir);
      else if (!(f = mmc_fs_open(&a, path, err, sizeof err)))
        rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
      if (f) {
        fprintf(f, "t_s,Kp_out,angle_deg,ref_deg,mass_a_m,mass_b_m\n");
        for (long i = 0; i < n; i++)
          fprintf(f, "%.4f,%.4g,%.7g,%.4g,%.7g,%.7g\n", (double)i * s->p.T_s, c.gain[i], c.angle_deg[i],
                  c.ref_deg[i], c.mass_a[i], c.mass_b[i]);
        if (mmc_fs_commit(&a, err, sizeof err) != 0) rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
      }
    }
    sim_result_free(&res);
  }
  ctx_free(&c);
  r->rel_diff = (r->onset_gain - r->analytical_exact) / r->analytical_exact;
  return rc;
}

/* The bisection: fixed-gain trials in [k_lo, k_hi] to rel_tol. */
static int bisect(sim* s, const exp_gain_cfg* g, const char* path, exp_gain_result* r, mmc_err* e) {
  int rc = 0;
  double lo = g->k_lo, hi = g->k_hi;
  exp_gain_trial t;
  int st_lo = trial(s, g, g->axis, lo, &t, e);
  if (st_lo >= 0) r->trial[r->n_trials++] = t;
  int st_hi = st_lo >= 0 ? trial(s, g, g->axis, hi, &t, e) : -1;
  if (st_hi >= 0) r->trial[r->n_trials++] = t;
  if (st_lo < 0 || st_hi < 0) {
    rc = -1;
  } else if (st_lo != 1 || st_hi != 0) {
    rc = mmc_err_set(e, MMC_ERR_INPUT,
                     "%s: critical_gain: [k_lo, k_hi] = [%g, %g] does not bracket the critical gain (%s at k_lo, %s "
                     "at k_hi)",
                     path, lo, hi, st_lo ? "stable" : "unstable", st_hi ? "stable" : "unstable");
  } else {
    while ((hi - lo) / lo >= g->rel_tol && r->n_trials < EXP_GAIN_TRIALS_MAX) {
      double mid = 0.5 * (lo + hi);
      int st = trial(s, g, g->axis, mid, &t, e);
      if (st < 0) {
        rc = -1;
        break;
      }
      r->trial[r->n_trials++] = t;
      if (st) lo = mid;
      else hi = mid;
    }
    r->bracket_lo = lo;
    r->bracket_hi = hi;
    r->critical_gain = 0.5 * (lo + hi);
    r->rel_diff = (r->critical_gain - r->analytical_exact) / r->analytical_exact;
  }
  return rc;
}

static int gain_run(const exp_ctx* ctx, int ramp, exp_gain_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  const sim_scenario* sc = ctx->sc;
  const char* out_dir = ctx->out_dir;
  const exp_gain_cfg* g = exp_block(ctx, ramp ? &exp_gain_ramp_block : &exp_critical_gain_block);
  r->axis = g->axis;
  r->ramp = ramp;
  r->onset_gain = r->critical_gain = r->onset_t_s = r->predicted_onset_gain = NAN;
  r->bracket_lo = r->bracket_hi = NAN;
  sim s;
  if (exp_open(&s, ctx, NULL, 0, e) != 0) return -1;
  if (!sim_flight(&s)) {
    sim_close(&s);
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: kind %s sets the gains of the flight controller: controller %s has none",
                       sc->path, sc->kind_name, sc->controller->name);
  }
  r->p = s.p;
  r->rotor = sim_flight(&s)->mode == CTL_ATT_ROTOR;
  if ((r->rotor ? analytical_rotor(&s.p, g->axis, r, e) : analytical(&s.p, g->axis, r, e)) != 0) {
    sim_close(&s);
    return -1;
  }
  /* third column: the exact sampled-data cascade around the MuJoCo linearisation (of the mass input) */
  r->linearised_exact = NAN;
  if (!r->rotor && s.p.servo_law != 1.0) { /* the PID servo's integral and kick are outside MuJoCo's state */
    exp_lin_result* lin = malloc(sizeof *lin);
    if (lin && exp_linearize_sim(&s, g->axis, 1e-4, lin, NULL) == 0) {
      double k;
      if (ana_cascade_exact_critical_gain(&lin->g_lin, s.p.T_s, s.p.Kp_in, &k) == 0) r->linearised_exact = k;
    }
    free(lin);
  }
  int rc = r->ramp ? ramp_levels(&s, g, out_dir, r, e) : bisect(&s, g, sc->path, r, e);
  r->wall_s = 0.0;
  sim_close(&s);
  return rc;
}

static double rel(double a, double b) { return (a - b) / b; }

void exp_gain_print(FILE* f, const exp_gain_result* r) {
  const char* ax = sim_axis_name(r->axis);
  if (r->ramp) {
    fprintf(f, "gain ramp (Fig. 17), %s axis: Kp_out per level, oscillation decay (last / second quarter), masses\n", ax);
    fprintf(f, "  %8s %8s %10s %12s %6s\n", "t0 s", "Kp_out", "decay", "p2p deg", "stop");
    for (int i = 0; i < r->n_levels; i++)
      fprintf(f, "  %8.1f %8.3g %10.4g %12.4g %6s\n", r->level[i].t0_s, r->level[i].Kp_out, r->level[i].decay,
              r->level[i].amp_deg, r->level[i].mass_at_stop ? "yes" : "");
  } else {
    fprintf(f,
            "critical gain by bisection, %s axis: trials (Kp_out, envelope ratio last / middle third, "
            "peak-to-peak of the last third)\n",
            ax);
    for (int i = 0; i < r->n_trials; i++)
      fprintf(f, "  Kp_out %9.5g  ratio %9.5g  p2p %9.4g deg  %s\n", r->trial[i].Kp_out, r->trial[i].ratio,
              r->trial[i].p2p_end_deg,
              r->trial[i].stable          ? "stable"
              : r->trial[i].beyond_linear ? "unstable (swings beyond the linear regime)"
                                          : "unstable");
  }
  fprintf(f, "\n  %-34s %10s %12s %12s %12s\n", "quantity", "paper", "analytical", "simulated", "sim vs ana");
  if (r->ramp) {
    fprintf(f, "  %-34s %10.3g %12.5g %12.5g %+12.3e\n", "ramp onset gain vs exact critical", r->paper_sim,
            r->analytical_exact, r->onset_gain, r->rel_diff);
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e\n", "ramp onset, linear prediction", "", r->predicted_onset_gain,
            r->onset_gain, rel(r->onset_gain, r->predicted_onset_gain));
    fprintf(f, "  masses at their stops at or after the onset: %s\n", r->onset_mass_at_stop ? "yes" : "no");
    if (r->p.servo_law == 1.0) {
      fprintf(f, "  (servo_law 1: the analytical column is ana_loops' critical Kp_out with the PID servo, Ki_out %g held; "
                 "no linear onset prediction, paper or (61) column: they are of the PT2S)\n", r->p.Ki_out);
      return;
    }
  } else if (r->rotor) {
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e   (Kp_out_rotor; near-hover rotor plant, T_r, T_dead)\n",
            "critical gain, rotor cascade", "", r->analytical_exact, r->critical_gain, r->rel_diff);
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e   ((48) as printed: nu I_yy, omega_0)\n",
            "critical gain, rotor, (48) printed", "", r->analytical_printed, r->critical_gain,
            rel(r->critical_gain, r->analytical_printed));
    return;
  } else if (r->p.servo_law == 1.0) {
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e   (Ki_out %g held; ana_loops, free flight)\n",
            "critical gain, PID servo", "", r->analytical_exact, r->critical_gain, r->rel_diff, r->p.Ki_out);
    fprintf(f, "  (servo_law 1: no (38)-as-printed, paper or linearised column: they are of the PT2S, and MuJoCo's "
               "linearisation does not see the PID's integral and kick)\n");
    return;
  } else {
    fprintf(f, "  %-34s %10.3g %12.5g %12.5g %+12.3e\n", "critical gain, exact, free flight", r->paper_root_locus,
            r->analytical_exact, r->critical_gain, r->rel_diff);
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e   ((38) as printed, Table 1's servo)\n",
            "critical gain, exact, (38) printed", "", r->analytical_printed, r->critical_gain,
            rel(r->critical_gain, r->analytical_printed));
    fprintf(f, "  %-34s %10s %12.5g %12.5g %+12.3e   (exact cascade on the MuJoCo linearisation)\n",
            "critical gain, linearised", "", r->linearised_exact, r->critical_gain,
            rel(r->critical_gain, r->linearised_exact));
  }
  fprintf(f, "  %-34s %10.3g %12.5g %12s %+12.3e\n", "critical gain, (61) convention", r->paper_root_locus,
          r->analytical_paper_conv, "", rel(r->analytical_paper_conv, r->analytical_printed));
  fprintf(f, "  (last column of the (61) row: (61) vs the exact cascade on (38) as printed.  Paper %g vs our (61) value: %+.2f %%%s)\n",
          r->paper_root_locus, 100.0 * rel(r->paper_root_locus, r->analytical_paper_conv),
          fabs(rel(r->paper_root_locus, r->analytical_paper_conv)) > 0.01 ? ", DIFFERS: read off a root-locus plot" : "");
  if (r->ramp)
    fprintf(f, "  (paper's ramp ~%g vs our onset: %+.2f %%; its onset criterion is not stated, ours: decay >= 0.5 in 5 s)\n",
            r->paper_sim, 100.0 * rel(r->paper_sim, r->onset_gain));
}


cJSON* exp_gain_json(const exp_gain_result* r) {
  cJSON* o = exp_json_doc(r->ramp ? "gain_ramp" : "critical_gain");
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "axis", sim_axis_name(r->axis));
  if (r->ramp) {
    mmc_json_add(o, "onset_gain", r->onset_gain);
    mmc_json_add(o, "onset_t_s", r->onset_t_s);
    mmc_json_add(o, "predicted_onset_gain", r->predicted_onset_gain);
    cJSON_AddBoolToObject(o, "masses_at_stops", r->onset_mass_at_stop);
    cJSON* lv = cJSON_AddArrayToObject(o, "levels");
    for (int i = 0; lv && i < r->n_levels; i++) {
      cJSON* q = cJSON_CreateObject();
      if (!q) break;
      mmc_json_add(q, "Kp_out", r->level[i].Kp_out);
      mmc_json_add(q, "t0_s", r->level[i].t0_s);
      mmc_json_add(q, "decay", r->level[i].decay);
      mmc_json_add(q, "p2p_deg", r->level[i].amp_deg);
      cJSON_AddBoolToObject(q, "mass_at_stop", r->level[i].mass_at_stop);
      cJSON_AddItemToArray(lv, q);
    }
  } else {
    mmc_json_add(o, "critical_gain", r->critical_gain);
    mmc_json_add(o, "bracket_lo", r->bracket_lo);
    mmc_json_add(o, "bracket_hi", r->bracket_hi);
    cJSON* tr = cJSON_AddArrayToObject(o, "trials");
    for (int i = 0; tr && i < r->n_trials; i++) {
      cJSON* q = cJSON_CreateObject();
      if (!q) break;
      mmc_json_add(q, "Kp_out", r->trial[i].Kp_out);
      mmc_json_add(q, "ratio", r->trial[i].ratio);
      mmc_json_add(q, "p2p_end_deg", r->trial[i].p2p_end_deg);
      cJSON_AddBoolToObject(q, "beyond_linear", r->trial[i].beyond_linear);
      cJSON_AddBoolToObject(q, "stable", r->trial[i].stable);
      cJSON_AddItemToArray(tr, q);
    }
  }
  if (r->rotor) cJSON_AddStringToObject(o, "loop", "rotor");
  mmc_json_add(o, "analytical_critical_gain", r->analytical_exact);
  mmc_json_add(o, "printed_plant_critical_gain", r->analytical_printed);
  mmc_json_add(o, "linearised_critical_gain", r->linearised_exact);
  mmc_json_add(o, "paper_convention_critical_gain", r->analytical_paper_conv);
  mmc_json_add(o, "paper_root_locus_gain", r->paper_root_locus);
  mmc_json_add(o, "paper_simulated_gain", r->paper_sim);
  mmc_json_add(o, "rel_diff", r->rel_diff);
  mmc_json_add(o, "rel_diff_paper_convention", rel(r->analytical_paper_conv, r->analytical_printed));
  return o;
}

/* ---- the gain_ramp: and critical_gain: blocks and the two kinds ---- */

typedef struct yaml_gain {
  char* axis;
  char* k_start;
  char* k_step;
  char* period_s;
  char* ref_deg;
  char* k_lo;
  char* k_hi;
  char* rel_tol;
  char* window_s;
} yaml_gain;

static const cyaml_schema_field_t k_fields[] = {
    EXP_FIELD_STR("axis", yaml_gain, axis),         EXP_FIELD_STR("k_start", yaml_gain, k_start),
    EXP_FIELD_STR("k_step", yaml_gain, k_step),     EXP_FIELD_STR("period_s", yaml_gain, period_s),
    EXP_FIELD_STR("ref_deg", yaml_gain, ref_deg),   EXP_FIELD_STR("k_lo", yaml_gain, k_lo),
    EXP_FIELD_STR("k_hi", yaml_gain, k_hi),         EXP_FIELD_STR("rel_tol", yaml_gain, rel_tol),
    EXP_FIELD_STR("window_s", yaml_gain, window_s), CYAML_FIELD_END};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  exp_gain_cfg* g = cfg;
  (void)sc;
  g->axis = SIM_AXIS_PITCH;
  g->k_start = 1.4; /* the nominal Kp_out */
  g->k_step = mmc_paper(MMC_PAPER_A10_RAMP_STEP);
  g->period_s = mmc_paper(MMC_PAPER_A10_RAMP_PERIOD_S);
  g->ref_deg = 1.0;
  g->k_lo = 1.0;
  g->k_hi = 20.0;
  g->rel_tol = 0.01;
  g->window_s = 30.0;
}

static int convert(const mmc_yaml_doc* d, const char* b, const yaml_gain* y, exp_gain_cfg* g, char* err,
                   size_t errsz) {
  static const mmc_num_rule k_ref_small = {-80.0, 80.0, 1, 1, "deg"};
  const mmc_num_rule* pos = &exp_rule_pos;
  if (exp_block_axis(d, b, y->axis, &g->axis, err, errsz) ||
      mmc_yaml_opt_number(d, b, "k_start", y->k_start, pos, &g->k_start, err, errsz) ||
      mmc_yaml_opt_number(d, b, "k_step", y->k_step, pos, &g->k_step, err, errsz) ||
      mmc_yaml_opt_number(d, b, "period_s", y->period_s, pos, &g->period_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "ref_deg", y->ref_deg, &k_ref_small, &g->ref_deg, err, errsz) ||
      mmc_yaml_opt_number(d, b, "k_lo", y->k_lo, pos, &g->k_lo, err, errsz) ||
      mmc_yaml_opt_number(d, b, "k_hi", y->k_hi, pos, &g->k_hi, err, errsz) ||
      mmc_yaml_opt_number(d, b, "rel_tol", y->rel_tol, pos, &g->rel_tol, err, errsz) ||
      mmc_yaml_opt_number(d, b, "window_s", y->window_s, pos, &g->window_s, err, errsz))
    return -1;
  if (!(g->k_hi > g->k_lo))
    return mmc_yaml_fail(d, mmc_yaml_key_line(d->text, b, 0, 1), err, errsz, "%s: k_hi = %g must exceed k_lo = %g", b,
                         g->k_hi, g->k_lo);
  return 0;
}

static int convert_ramp(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                        size_t errsz) {
  (void)sc;
  return convert(d, "gain_ramp", raw, cfg, err, errsz);
}

static int convert_critical(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                            size_t errsz) {
  (void)sc;
  return convert(d, "critical_gain", raw, cfg, err, errsz);
}

const sim_block exp_gain_ramp_block =
    SIM_BLOCK("gain_ramp", k_fields, yaml_gain, exp_gain_cfg, block_defaults, convert_ramp,
              "    gain_ramp: {axis: pitch, k_start: 1.4, k_step: 1, period_s: 10, ref_deg: 1}\n");

const sim_block exp_critical_gain_block =
    SIM_BLOCK("critical_gain", k_fields, yaml_gain, exp_gain_cfg, block_defaults, convert_critical,
              "    critical_gain: {axis: pitch, k_lo: 4, k_hi: 16, rel_tol: 0.01, ref_deg: 0.2, window_s: 30}\n");

int exp_gain(const exp_ctx* c, exp_gain_result* r, mmc_err* e) {
  return gain_run(c, exp_kind_of(c->sc) == &exp_kind_gain_ramp, r, e);
}

static int run_ramp(const exp_ctx* c, void* r, mmc_err* e) { return gain_run(c, 1, r, e); }
static int run_critical(const exp_ctx* c, void* r, mmc_err* e) { return gain_run(c, 0, r, e); }
EXP_KIND_OUTPUT(exp_gain)

const exp_kind exp_kind_gain_ramp = {
    EXP_KIND("gain_ramp", SIM_MODEL_FREE | SIM_MODEL_GIMBAL, &exp_gain_ramp_block, exp_gain_result, run_ramp,
             exp_gain_print_any, exp_gain_json_any,
             "Kp_out from k_start, +k_step every period_s (Figs. 17, 18)"),
    .report = {{"gain_ramp", NULL, NULL, 1, 1.3}},
};

const exp_kind exp_kind_critical_gain = {
    EXP_KIND("critical_gain", SIM_MODEL_FREE | SIM_MODEL_GIMBAL, &exp_critical_gain_block, exp_gain_result,
             run_critical, exp_gain_print_any, exp_gain_json_any,
             "fixed-gain runs, stable/unstable, bisected to rel_tol"),
    .report = {{"critical_gain", NULL, NULL, 0, 12.0}}, /* the full report only */
};
