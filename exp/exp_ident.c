#include "exp_ident.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mujoco/mujoco.h>

#include "ana_design.h"
#include "ana_fit.h"
#include "ana_report.h"
#include "mmc_plugin.h"
#include "sim.h"

/* The testbed: a bare simulation (sim.h) on the gimbal model; its own stepping below. */
typedef sim testbed;

static int tb_open(testbed* t, const sim_model* mdl, const mmc_params* p, double timestep_s, int integrator,
                   const char* what, mmc_err* e) {
  return sim_open_bare(t, mdl, p, timestep_s, integrator, SIM_MODEL_GIMBAL, what, e);
}

static void tb_close(testbed* t) { sim_close(t); }

/* The vehicle held level: the hinges clamped after each physics step. */
static void tb_hold(testbed* t) {
  t->d->qpos[t->g.qpos_pitch] = t->d->qpos[t->g.qpos_roll] = 0.0;
  t->d->qvel[t->g.dof_pitch] = t->d->qvel[t->g.dof_roll] = 0.0;
}

static void tb_rest(testbed* t, const double ref[4]) {
  mj_resetData(t->m, t->d);
  mmc_state_set_rotors(t->d, &t->v, 0.0);
  mmc_command_write(t->d, &t->v, ref, NULL);
  mj_forward(t->m, t->d);
}

/* Gravity's moment about hinge dof at hinge angle th (other hinge 0), masses at ref. */
static double tb_moment(testbed* t, int dof, int qadr, const double ref[4], double th) {
  tb_rest(t, ref);
  for (int j = 0; j < 4; j++) t->d->qpos[t->v.qpos_mass[j]] = ref[j];
  t->d->qpos[qadr] = th;
  mj_forward(t->m, t->d);
  return -t->d->qfrc_bias[dof];
}

/* Bias model: I th'' = tau + k th - c th' - f (moving forward), from rest; samples every T_s. */
static void bias_model(double inertia, double tau, double k, double c, double f, double T_s, int n, double* th) {
  double x = 0.0, v = 0.0;
  const int sub = 100;
  double h = T_s / sub;
  th[0] = 0.0;
  for (int i = 1; i < n; i++) {
    for (int s = 0; s < sub; s++) {
      /* RK4 on (x, v) */
#define ACC(X, V) ((tau + k * (X) - c * (V) - ((tau > f || (V) > 0.0) ? f : tau)) / inertia)
      double a1 = ACC(x, v), v1 = v;
      double a2 = ACC(x + 0.5 * h * v1, v + 0.5 * h * a1), v2 = v + 0.5 * h * a1;
      double a3 = ACC(x + 0.5 * h * v2, v + 0.5 * h * a2), v3 = v + 0.5 * h * a2;
      double a4 = ACC(x + h * v3, v + h * a3), v4 = v + h * a3;
#undef ACC
      x += h / 6.0 * (v1 + 2 * v2 + 2 * v3 + v4);
      v += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    th[i] = x;
  }
}

static void mean_std(const double* x, int n, double* mean, double* sd) {
  double s = 0.0, q = 0.0;
  for (int i = 0; i < n; i++) s += x[i];
  *mean = s / n;
  for (int i = 0; i < n; i++) q += (x[i] - *mean) * (x[i] - *mean);
  *sd = n > 1 ? sqrt(q / (n - 1)) : 0.0;
}

int exp_ident_inertia(const sim_model* mdl, const mmc_params* p, const exp_ident_inertia_cfg* cfg,
                      exp_ident_inertia_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  if (cfg->n_runs < 1 || cfg->n_runs > EXP_IDENT_RUNS_MAX || !(cfg->window_s > 0.0) || !(cfg->hold_s >= 0.0))
    return mmc_err_set(e, MMC_ERR_INPUT, "identify_inertia: runs must be in [1, %d], window_s > 0, hold_s >= 0",
                       EXP_IDENT_RUNS_MAX);
  testbed t;
  if (tb_open(&t, mdl, p, cfg->timestep_s, cfg->integrator, "identify_inertia", e) != 0) return -1;
  int n = (int)floor(cfg->window_s / p->T_s + 1e-9) + 1; /* samples, t = 0 included */
  double* ts = malloc(sizeof(double) * (size_t)n * 3);
  if (!ts) {
    tb_close(&t);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  double *th = ts + n, *pred = ts + 2 * n;
  for (int k = 0; k < n; k++) ts[k] = k * p->T_s;
  int hold_steps = (int)floor(cfg->hold_s / cfg->timestep_s + 0.5);
  double tau0 = 2.0 * p->m * p->g * p->dl;
  if (cfg->series) fputs(EXP_IDENT_INERTIA_CSV_HEADER, cfg->series);

  for (int ax = 0; ax < 2; ax++) {
    exp_ident_axis* A = &r->axis[ax];
    int dof = ax == 0 ? t.g.dof_roll : t.g.dof_pitch, qadr = ax == 0 ? t.g.qpos_roll : t.g.qpos_pitch;
    A->I_param = ax == 0 ? p->I_xx : p->I_yy;
    A->tau_assumed_nm = tau0;
    double i_axis_sum = 0.0, pred_sum = 0.0;
    double c = t.m->dof_damping[dof], f = t.m->dof_frictionloss[dof];
    for (int run = 0; run < cfg->n_runs; run++) {
      int sign = run % 2 == 0 ? 1 : -1;
      double ref[4] = {0, 0, 0, 0};
      /* pitch: x1 = x3 = +dl moves the CoG to +x, a positive moment; roll: y2 = y4 = -dl (CoG to -y) */
      if (ax == 1) ref[0] = ref[2] = sign * p->dl;
      else ref[1] = ref[3] = -sign * p->dl;
      /* truth and bias model for this configuration, from the model itself */
      double tau = sign * tb_moment(&t, dof, qadr, ref, 0.0);
      const double h = 1e-4;
      double k = (tb_moment(&t, dof, qadr, ref, h) - tb_moment(&t, dof, qadr, ref, -h)) / (2 * h);
      tb_rest(&t, ref);
      for (int j = 0; j < 4; j++) t.d->qpos[t.v.qpos_mass[j]] = ref[j];
      mj_forward(t.m, t.d);
      double* M = malloc(sizeof(double) * (size_t)(t.m->nv * t.m->nv));
      if (!M) break;
      mj_fullM(t.m, M, t.d->qM);
      double i_axis = M[dof * t.m->nv + dof];
      free(M);
      A->tau_true_nm[run % 2] = tau;
      A->stiffness_nm_rad = k;
      i_axis_sum += i_axis;
      bias_model(i_axis, tau, k, c, f, p->T_s, n, pred);
      double i_pred;
      ana_fit_info info;
      if (ana_fit_double_integrator(ts, pred, n, tau0, A->I_param, &i_pred, &info) != 0) i_pred = NAN;
      pred_sum += i_pred;

      /* the experiment: masses driven while held (from mid-arm), then released from level */
      double zero[4] = {0, 0, 0, 0};
      tb_rest(&t, zero);
      mmc_command_write(t.d, &t.v, ref, NULL);
      for (int s = 0; s < hold_steps; s++) {
        mj_step(t.m, t.d);
        tb_hold(&t);
      }
      sim_sensors_cfg sc = cfg->sensors;
      sc.T_s = p->T_s;
      sc.seed = cfg->sensors.seed + (uint64_t)(ax * EXP_IDENT_RUNS_MAX + run);
      sim_sensors sen;
      sim_sensors_init(&sen, &sc);
      for (int kk = 0; kk < n; kk++) {
        mj_forward(t.m, t.d);
        mmc_state st;
        mmc_state_read(t.m, t.d, &t.v, p, &st);
        double meas[3], w[3];
        sim_sensors_step(&sen, st.euler_rad, st.rate_b_rad_s, st.mass_vel_m_s, meas, w);
        th[kk] = sign * meas[ax];
        for (int s = 0; s < t.steps_per_tick && kk + 1 < n; s++) mj_step(t.m, t.d);
      }
      ana_fit_info info2;
      if (ana_fit_double_integrator(ts, th, n, tau0, A->I_param, &A->I_fit[run], &info2) != 0) {
        free(ts);
        tb_close(&t);
        return mmc_err_set(e, MMC_ERR_INTERNAL, "identify_inertia: the fit of run %d did not converge", run + 1);
      }
      A->rms_rad[run] = info2.rms;
      A->sign[run] = sign;
      if (cfg->series)
        for (int kk = 0; kk < n; kk++)
          fprintf(cfg->series, "%d,%d,%d,%.9g,%.9g,%.9g,%.9g\n", ax, run + 1, sign, ts[kk], th[kk],
                  tau0 * ts[kk] * ts[kk] / (2.0 * A->I_fit[run]), pred[kk]);
    }
    mean_std(A->I_fit, cfg->n_runs, &A->I_mean, &A->I_std);
    A->I_axis = i_axis_sum / cfg->n_runs;
    A->I_pred = pred_sum / cfg->n_runs;
    A->I_cog_est = A->I_mean - (A->I_axis - A->I_param);
    A->err_axis_rel = A->I_mean / A->I_axis - 1.0;
    A->err_param_rel = A->I_cog_est / A->I_param - 1.0;
    double mtot = t.m->body_subtreemass[t.v.body]; /* the vehicle with its masses */
    A->cz_m = A->stiffness_nm_rad / (p->g * mtot);
    double pred_rel = A->I_pred / A->I_axis - 1.0;
    snprintf(A->why, sizeof A->why,
             "(62) ignores the gravity moment's growth with the angle: the CoG is %.4g m %s the rotation point "
             "(z_b and the mass plane), stiffness %.4g N m/rad (%s); true moment at level %.4g N m vs the "
             "assumed 2 m g dl = %.4g N m (offsets x_b, y_b change it); dry friction %.4g N m, damping %.4g "
             "N m s/rad.  (62) fitted to the exact linear response with these predicts I = %.5g (%+.2f %% from "
             "the axis inertia); measured %+.2f %%.",
             fabs(A->cz_m), A->cz_m >= 0 ? "above" : "below", A->stiffness_nm_rad,
             A->stiffness_nm_rad > 0 ? "destabilising: the fit reads a smaller I" : "restoring: a larger I",
             0.5 * (A->tau_true_nm[0] + (cfg->n_runs > 1 ? A->tau_true_nm[1] : A->tau_true_nm[0])), tau0, f, c,
             A->I_pred, 100.0 * pred_rel, 100.0 * A->err_axis_rel);
  }
  free(ts);
  tb_close(&t);
  return 0;
}

int exp_ident_servo(const sim_model* mdl, const mmc_params* p, const exp_ident_servo_cfg* cfg,
                    exp_ident_servo_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  if (!(fabs(cfg->step_m) > 0.0) || !(fabs(cfg->step_m) < p->dl) || !(cfg->window_s > 0.0))
    return mmc_err_set(e, MMC_ERR_INPUT, "identify_servo: step_m must satisfy 0 < |step_m| < dl = %g, window_s > 0",
                       p->dl);
  testbed t;
  if (tb_open(&t, mdl, p, cfg->timestep_s, cfg->integrator, "identify_servo", e) != 0) return -1;
  int n = (int)floor(cfg->window_s / cfg->timestep_s + 1e-9) + 1;
  double* ts = malloc(sizeof(double) * (size_t)n * 2);
  if (!ts) {
    tb_close(&t);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  }
  double* x = ts + n;
  if (cfg->series) fputs(EXP_IDENT_SERVO_CSV_HEADER, cfg->series);
  int hold_steps = (int)floor(cfg->hold_s / cfg->timestep_s + 0.5);
  for (int j = 0; j < 4; j++) {
    double ref[4] = {0, 0, 0, 0};
    tb_rest(&t, ref);
    for (int s = 0; s < hold_steps; s++) {
      mj_step(t.m, t.d);
      tb_hold(&t);
    }
    double x0 = t.d->qpos[t.v.qpos_mass[j]];
    ref[j] = cfg->step_m;
    mmc_command_write(t.d, &t.v, ref, NULL);
    for (int k = 0; k < n; k++) {
      ts[k] = k * cfg->timestep_s;
      x[k] = t.d->qpos[t.v.qpos_mass[j]] - x0;
      mj_step(t.m, t.d);
      tb_hold(&t);
    }
    ana_fit_info info;
    if (ana_fit_pt2s(ts, x, n, cfg->step_m, 10.0, 0.7, &r->omega_fit[j], &r->zeta_fit[j], &info) != 0) {
      free(ts);
      tb_close(&t);
      return mmc_err_set(e, MMC_ERR_INTERNAL, "identify_servo: the fit of mass %d did not converge", j + 1);
    }
    r->rms_m[j] = info.rms;
    if (cfg->series)
      for (int k = 0; k < n; k++)
        fprintf(cfg->series, "%d,%.9g,%.9g,%.9g,%.9g\n", j + 1, ts[k], x[k],
                cfg->step_m * ana_pt2s_step(r->omega_fit[j], r->zeta_fit[j], ts[k]),
                cfg->step_m * ana_pt2s_step(p->omega_mm, p->zeta_mm, ts[k]));
  }
  free(ts);
  tb_close(&t);
  mean_std(r->omega_fit, 4, &r->omega_mean, &r->omega_std);
  mean_std(r->zeta_fit, 4, &r->zeta_mean, &r->zeta_std);
  r->omega_mm = p->omega_mm;
  r->zeta_mm = p->zeta_mm;
  r->err_omega_rel = r->omega_mean / p->omega_mm - 1.0;
  r->err_zeta_rel = r->zeta_mean / p->zeta_mm - 1.0;
  mmc_params q = *p;
  if (ana_omega_mm_min(&q, ANA_A4_I_YY, ANA_A4_ZETA, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG, ANA_A4_W_LO, ANA_A4_W_HI,
                       &r->omega_min_a4) != 0)
    r->omega_min_a4 = NAN;
  q.z_m = 0.0;
  if (ana_omega_mm_min(&q, ANA_A4_I_YY, ANA_A4_ZETA, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG, ANA_A4_W_LO, ANA_A4_W_HI,
                       &r->omega_min_a4_zm0) != 0)
    r->omega_min_a4_zm0 = NAN;
  if (ana_omega_mm_min(&q, p->I_yy, r->zeta_mean, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG, ANA_A4_W_LO, ANA_A4_W_HI,
                       &r->omega_min_vehicle) != 0)
    r->omega_min_vehicle = NAN;
  r->clears_a4_zm0 = r->omega_mean >= r->omega_min_a4_zm0;
  r->clears_vehicle = r->omega_mean >= r->omega_min_vehicle;
  return 0;
}
