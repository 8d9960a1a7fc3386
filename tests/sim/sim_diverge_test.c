/* Divergence: NaN in the state, a MuJoCo warning and a body rate
 * beyond SIM_DIVERGE_RATE_DEG_S each stop the run within one control step with
 * a message naming the quantity and the time, and the log keeps every row to
 * there with the status as its last line.  The faults are injected through the
 * per-tick hook at t = 1 s (after mj_step1, before the checks of that tick):
 *   - qvel[0] = NaN: caught at the same tick, "qvel[0] = nan";
 *   - qpos[0] = 1e11 (beyond mjMAXVAL = 1e10): MuJoCo's mj_checkPos raises
 *     mjWARN_BADQPOS in the next mj_step (the tick's second physics step, at
 *     t = 1.001 s: the first is mj_step2, which checks only the acceleration)
 *     and resets the state; the run stops right there, so the log's last row
 *     and the summary are the state before the reset (t = 1 s, x = 1e11), not
 *     the model's initial state MuJoCo put in its place;
 *   - the free joint's yaw rate set to 30 rad/s = 1719 deg/s (> 1000): caught at
 *     the same tick, "yaw rate r". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "test_exp.h"
#include "test_util.h"

typedef enum { FAULT_NAN, FAULT_QPOS, FAULT_SPIN } fault;

typedef struct inject {
  fault kind;
  int done;
} inject;

/* An after-kinematics hook: the point right after mj_step1, before the state is read and checked
 * (sim.h); it writes the state only to inject the fault. */
static int hook(void* ctx, const sim* s, double t_s, mmc_err* e) {
  inject* in = ctx;
  (void)e;
  if (in->done || t_s < 1.0 - 1e-9) return 0;
  in->done = 1;
  int qv = s->m->jnt_dofadr[s->v.jnt_free];
  if (in->kind == FAULT_NAN) s->d->qvel[qv] = NAN;
  if (in->kind == FAULT_QPOS) s->d->qpos[s->free_qpos] = 1e11;
  if (in->kind == FAULT_SPIN) {
    s->d->qvel[qv + 5] = 30.0; /* free joint: 3 linear, then 3 angular (body frame) */
    mj_forward(s->m, s->d);
  }
  return 0;
}

/* MuJoCo's default handler would also write MUJOCO_LOG.TXT into the cwd. */
static int g_mj_warnings = 0;
static void count_warning(const char* msg) {
  (void)msg;
  g_mj_warnings++;
}

static char g_dir[] = "/tmp/mmc_diverge_XXXXXX";
static sim_scenario g_sc;
static sim_summary g_sum;

static double g_last_z_m = NAN;

/* Column name of the log's header: its value in row (a CSV line), NaN if absent. */
static double row_column(const char* row, const char* name, const char* path) {
  FILE* f = fopen(path, "r");
  char head[8192] = "";
  if (!f) return NAN;
  if (!fgets(head, sizeof head, f)) head[0] = '\0';
  fclose(f);
  int col = 0;
  for (char* tok = strtok(head, ",\n"); tok; tok = strtok(NULL, ",\n"), col++)
    if (!strcmp(tok, name)) break;
  const char* p = row;
  for (int i = 0; i < col && p; i++) {
    p = strchr(p, ',');
    if (p) p++;
  }
  return p ? atof(p) : NAN;
}

/* The log's last line (a row of numbers: the log has no status line) and its time. */
static void last_line(const char* path, char* last, size_t n1, double* t_last_row) {
  FILE* f = fopen(path, "r");
  last[0] = '\0';
  *t_last_row = -1.0;
  if (!f) return;
  char line[8192], cur[8192] = "";
  while (fgets(line, sizeof line, f)) snprintf(cur, sizeof cur, "%s", line);
  fclose(f);
  snprintf(last, n1, "%s", cur);
  *t_last_row = atof(cur);
  g_last_z_m = row_column(cur, "pos_z_m", path);
}

/* t_stop: the time in the status; t_row: the log's last row (the tick before the stop when the
 * physics found the fault). */
static void one(fault kind, const char* name, const char* what, double t_stop, double t_row_expect) {
  char out[700], logp[800], last[8192];
  mmc_err err;
  snprintf(out, sizeof out, "%s/%s", g_dir, name);
  snprintf(logp, sizeof logp, "%s/log.csv", out);
  inject in = {kind, 0};
  sim_hooks h = {.name = "inject", .ctx = &in, .after_kinematics = hook};
  int rc = test_fly_hooked(&g_sc, NULL, 0, out, &h, 1, &g_sum, &err);
  CHECK(rc == 0);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(g_sum.diverged);
  CHECK(strstr(g_sum.status, what) != NULL);
  char when[64];
  snprintf(when, sizeof when, "diverged at t = %.3f s", t_stop);
  CHECK(strstr(g_sum.status, when) != NULL);
  if (!strstr(g_sum.status, what) || !strstr(g_sum.status, when)) fprintf(stderr, "status: %s\n", g_sum.status);
  /* t_end is the last logged tick: the injection tick */
  CHECK_NEAR(g_sum.t_end_s, t_row_expect, 1e-9); /* tick times are k * T_s, exact to rounding */
  double t_row;
  last_line(logp, last, sizeof last, &t_row);
  CHECK(last[0] != '#' && strchr(last, ',') != NULL); /* the last line is a row: the status is the summary's */
  CHECK_NEAR(t_row, t_row_expect, 1e-9); /* the log's last row is the tick that stopped the run */
}

/* Stiff cases without any injection (the step limits):
 *   - T_r = 1e-5 s with timestep 1 ms: the rotor lag under the explicit step has
 *     the factor 1 - dt / T_r = -99 per step (the rotor speeds blew up within a
 *     few steps, MuJoCo reset the state with mjWARN_BADQACC): refused at open;
 *     T_r = dt exactly (factor 0: the lag reaches its reference in one step)
 *     opens and flies;
 *   - the mass servo under MuJoCo's Euler step is stable iff omega_mm dt <
 *     2 (sqrt(zeta^2 + 1) - zeta) (sim.c): 2 % above the limit the run is
 *     refused at open (before: at omega_mm dt = 10 it ran "ok" with the masses
 *     chattering between their rails and the pitch wandering by 4 deg with no
 *     pitch step); 2 % below it opens and flies.  (Whether the flight is
 *     sensible there is the controller's business: with a servo that fast the
 *     sampled rate loop limit-cycles on the rails from omega_mm ~ 200 rad/s on,
 *     bounded, and the sweep's response.stable says so.) */
static void stiff(void) {
  mmc_err err;
  mmc_err_clear(&err);
  const char* rotor[] = {"T_r=1e-5"};
  int rc = exp_fly(&g_sc, rotor, 1, NULL, &g_sum, &err);
  CHECK(rc == -1 && err.code == MMC_ERR_INPUT);
  CHECK(strstr(err.msg, "T_r = 1e-05 s is shorter than the physics step timestep_s = 0.001 s") != NULL);
  CHECK(strstr(err.msg, "-99 per step") != NULL);
  if (rc != -1) fprintf(stderr, "status: %s\n", g_sum.status);
  const char* rotor_ok[] = {"T_r=0.001"};
  mmc_err_clear(&err);
  rc = exp_fly(&g_sc, rotor_ok, 1, NULL, &g_sum, &err);
  CHECK(rc == 0 && !g_sum.diverged);
  if (rc != 0 || g_sum.diverged) fprintf(stderr, "T_r = dt: %s %s\n", err.msg, g_sum.status);

  double z = 0.85, dt = 0.001; /* models/vehicle_defs.xml zeta_mm, short_step.yaml timestep_s */
  double h_max = 2.0 * (sqrt(z * z + 1.0) - z);
  char over[64], under[64];
  snprintf(over, sizeof over, "omega_mm=%.6g", 1.02 * h_max / dt);
  snprintf(under, sizeof under, "omega_mm=%.6g", 0.98 * h_max / dt);
  const char* so[] = {over};
  mmc_err_clear(&err);
  CHECK(exp_fly(&g_sc, so, 1, NULL, &g_sum, &err) == -1);
  CHECK(strstr(err.msg, "too coarse for the mass servo") != NULL);
  if (!strstr(err.msg, "too coarse")) fprintf(stderr, "err: %s\n", err.msg);

  sim s;
  test_ctx t;
  /* servo_torque_max = 1 N m: the end stops hold that servo (sim.c check_stops: its full-rail step
   * hits them at under 5 m/s); with the 4 N m of Table 1 a servo this fast would go 11.6 mm through */
  const char* su[] = {under, "servo_torque_max=1"};
  rc = test_sim_open(&s, &g_sc, su, 2, &t);
  CHECK(rc == 0);
  if (rc) {
    fprintf(stderr, "%s\n", t.e.msg);
    return;
  }
  sim_result r;
  CHECK(sim_run(&s, NULL, &r, &err) == 0);
  CHECK(!r.diverged && r.n_rows == 501); /* 5 s at T_s = 0.01 s, t = 0 included */
  sim_result_free(&r);
  sim_close(&s);
  test_ctx_close(&t);
}

int main(void) {
  if (!mkdtemp(g_dir)) return 2;
  mju_user_warning = count_warning;
  char scen[512];
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  CHECK(test_scenario(scen, &g_sc) == 0);
  one(FAULT_NAN, "nan", "qvel[0] = nan", 1.0, 1.0);
  one(FAULT_QPOS, "qpos", "mjWARN_BADQPOS", 1.001, 1.0);
  CHECK(g_mj_warnings >= 1); /* MuJoCo itself reported the bad qpos */
  /* the last row is the flight (5 m, short_step.yaml), not MuJoCo's reset state (the model's body at 2 m) */
  CHECK_NEAR(g_last_z_m, 5.0, 0.05); /* a 5 deg roll step holds the height within cm (hover_test: 1 cm) */
  one(FAULT_SPIN, "spin", "yaw rate r = 1719 deg/s beyond +-1000 deg/s", 1.0, 1.0);
  stiff();
  if (test_failures == 0) {
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", g_dir);
  }
  return TEST_SUMMARY();
}
