/* Tests of runner/run_metrics: synthetic step responses whose metrics follow
 * analytically (first-order lag, second-order underdamped, non-minimum phase). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "sim_metrics.h"
#include "test_pt2s.h"
#include "test_util.h"

enum { N = 10001 };
static double t[N], y[N];
static const double dt = 1e-3; /* 1 ms sampling, 10 s window */

/* Sampling error bound for times from interpolated crossings: linear
 * interpolation of a smooth signal over dt = 1 ms errs by ~ y'' dt^2 / (8 y'),
 * far below dt / 10 = 1e-4 s, which is the tolerance used for crossing times.
 * Times of a sampled extremum are exact only to dt / 2. */
static const double tol_cross_s = 1e-4;
static const double tol_peak_s = 0.5e-3;

static void test_first_order(void) {
  /* y = y0 + A (1 - exp(-t/tau)): rise tau ln 9, settling (2 %) tau ln 50, no overshoot. */
  const double tau = 0.5, y0 = 2.0, A = 5.0;
  for (int i = 0; i < N; i++) {
    t[i] = 3.0 + i * dt; /* the window starts at the step time, 3 s */
    y[i] = y0 + A * (1.0 - exp(-(t[i] - 3.0) / tau));
  }
  sim_step_response r;
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), N, y0 + A, &r) == 0);
  CHECK_NEAR(r.amplitude, A, 1e-12);                     /* exact */
  CHECK_NEAR(r.t10_s, tau * log(1.0 / 0.9), tol_cross_s); /* 1 - e^{-t/tau} = 0.1 */
  CHECK_NEAR(r.t90_s, tau * log(10.0), tol_cross_s);
  CHECK_NEAR(r.rise_time_s, tau * log(9.0), 2 * tol_cross_s);
  CHECK_NEAR(r.settling_time_s, tau * log(50.0), tol_cross_s);
  CHECK_NEAR(r.overshoot_pct, 0.0, 1e-12); /* monotonic: exactly none */
  CHECK_NEAR(r.undershoot, 0.0, 1e-12);
  CHECK_NEAR(r.ss_error, A * exp(-10.0 / tau), 1e-12); /* A e^{-T/tau} ~ 1e-8 */

  /* The same response downwards: metrics are sign-independent. */
  for (int i = 0; i < N; i++) y[i] = y0 - A * (1.0 - exp(-(t[i] - 3.0) / tau));
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), N, y0 - A, &r) == 0);
  CHECK_NEAR(r.rise_time_s, tau * log(9.0), 2 * tol_cross_s);
  CHECK_NEAR(r.settling_time_s, tau * log(50.0), tol_cross_s);
  CHECK_NEAR(r.undershoot, 0.0, 1e-12);

  /* A window too short to settle or reach 90 %: NaN, not a made-up number. */
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), 500, y0 - A, &r) == 0); /* 0.5 s = tau */
  CHECK(isnan(r.t90_s) && isnan(r.rise_time_s) && isnan(r.settling_time_s));
  CHECK(!isnan(r.t10_s));
  /* no step at all */
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), N, y[0], &r) == -1);
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), 1, 0.0, &r) == -1);
}

static void test_pt2(void) {
  /* zeta 0.5, wn 2: overshoot exp(-pi z / sqrt(1-z^2)) = 16.3 %, peak at pi / wd. */
  const double z = 0.5, wn = 2.0, A = -10.0; /* a -10 deg step */
  for (int i = 0; i < N; i++) {
    t[i] = i * dt;
    y[i] = A * test_pt2s_step(t[i], wn, z);
  }
  sim_step_response r;
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), N, A, &r) == 0);
  double os = 100.0 * exp(-MMC_PI * z / sqrt(1.0 - z * z));
  double tp = MMC_PI / (wn * sqrt(1.0 - z * z));
  /* the sampled peak lies within dt/2 of tp, where y' = 0: the value errs by
   * ~ y'' (dt/2)^2 / 2 ~ 1e-6 of the step, so 1e-3 percentage points is ample */
  CHECK_NEAR(r.overshoot_pct, os, 1e-3);
  CHECK_NEAR(r.peak_time_s, tp, tol_peak_s);
  CHECK_NEAR(r.t10_s, test_pt2s_time_to(0.1, wn, z), tol_cross_s);
  CHECK_NEAR(r.t90_s, test_pt2s_time_to(0.9, wn, z), tol_cross_s);
  CHECK_NEAR(r.rise_time_s, test_pt2s_time_to(0.9, wn, z) - test_pt2s_time_to(0.1, wn, z), 2 * tol_cross_s);
  /* Settling: after the peak (16 % > 2 % outside the band) and no later than the
   * envelope bound exp(-z wn t) / sqrt(1-z^2) = 0.02. */
  double t_env = -log(0.02 * sqrt(1.0 - z * z)) / (z * wn);
  CHECK(r.settling_time_s > tp && r.settling_time_s <= t_env + tol_cross_s);
  CHECK_NEAR(r.undershoot, 0.0, 1e-12); /* a PT2 never starts the wrong way */
  /* at 10 s the response lies within its envelope e^{-z wn t} / sqrt(1-z^2) of the target */
  CHECK(fabs(r.ss_error) <= fabs(A) * exp(-z * wn * 10.0) / sqrt(1.0 - z * z));
}

static void test_wrong_way(void) {
  /* G = (1 - a s) / (s + 1)^2: y = 1 - e^{-t} (1 + t) - a t e^{-t}, minimum at
   * t* = a / (1 + a) with y(t*) = 1 - e^{-t*} (1 + t* + a t*); a = 0.5 gives
   * t* = 1/3, y* = 1 - 1.5 e^{-1/3} = -0.0748: a 7.48 % wrong-way start. */
  const double a = 0.5, A = 5.0;
  for (int i = 0; i < N; i++) {
    t[i] = i * dt;
    y[i] = A * (1.0 - exp(-t[i]) * (1.0 + t[i]) - a * t[i] * exp(-t[i]));
  }
  sim_step_response r;
  CHECK(sim_step_response_compute(t, sizeof(double), y, sizeof(double), N, A, &r) == 0);
  double ts = a / (1.0 + a);
  double ys = 1.0 - exp(-ts) * (1.0 + ts + a * ts);
  /* at a sampled minimum the value errs by ~ y'' (dt/2)^2 / 2 ~ 1e-7 of the step */
  CHECK_NEAR(r.undershoot_pct, -100.0 * ys, 1e-4);
  CHECK_NEAR(r.undershoot, -ys * A, 1e-5);
  CHECK_NEAR(r.overshoot_pct, 0.0, 1e-12); /* y < 1 for all t > 0 */
}

/* A synthetic log and scenario: roll step at 1 s to 5 deg (first order), pitch
 * held with a 0.3 deg bump, height held with a 2 cm bump, mass 2 reaching its
 * stop at 2.5 s; then at 4 s a pitch step to -10 deg. */
static void test_log_steps(void) {
  static sim_scenario sc;
  memset(&sc, 0, sizeof sc);
  sc.duration_s = 7.0;
  sc.init_height_m = 5.0;
  sc.n_schedule = 2;
  sc.schedule[0].t_s = 1.0;
  sc.schedule[0].ref[SIM_AXIS_ROLL] = 5.0;
  sc.schedule[0].ref[SIM_AXIS_HEIGHT] = 5.0;
  sc.schedule[0].set_mask = SIM_REF_ROLL;
  sc.schedule[1] = sc.schedule[0];
  sc.schedule[1].t_s = 4.0;
  sc.schedule[1].ref[SIM_AXIS_PITCH] = -10.0;
  sc.schedule[1].set_mask = SIM_REF_PITCH;
  const double Ts = 0.01, dl = 0.25, tau = 0.3;
  enum { NR = 701 };
  static sim_log_row rows[NR];
  memset(rows, 0, sizeof rows);
  for (int i = 0; i < NR; i++) {
    sim_log_row* r = &rows[i];
    double tt = i * Ts;
    r->t_s = tt;
    double ref[SIM_AXIS_COUNT];
    sim_scenario_refs_at(&sc, tt, ref);
    r->roll_ref_deg = ref[0];
    r->pitch_ref_deg = ref[1];
    r->height_ref_m = ref[3];
    r->roll_deg = tt < 1.0 ? 0.0 : 5.0 * (1.0 - exp(-(tt - 1.0) / tau));
    r->pitch_deg = tt < 4.0 ? 0.3 * exp(-pow((tt - 2.0) / 0.2, 2)) : -10.0 * (1.0 - exp(-(tt - 4.0) / tau));
    r->pos_z_m = 5.0 + 0.02 * exp(-pow((tt - 2.0) / 0.2, 2));
    r->mass2_m = (tt >= 2.5 && tt < 3.0) ? -dl : 0.0;
  }
  sim_step_metrics m[8];
  int n = sim_metrics_steps(&sc, rows, NR, dl, m, 8);
  CHECK(n == 2);
  CHECK(m[0].axis == SIM_AXIS_ROLL && m[0].entry == 0);
  CHECK_NEAR(m[0].ref_from, 0.0, 0);
  CHECK_NEAR(m[0].ref_to, 5.0, 0);
  /* sampled at 10 ms: crossings within ~ y'' Ts^2 / (8 y') ~ 4e-5 s (tau 0.3) */
  CHECK_NEAR(m[0].resp.rise_time_s, tau * log(9.0), 1e-3);
  CHECK(m[0].cross_axis == SIM_AXIS_PITCH);
  CHECK_NEAR(m[0].cross_dev_deg, 0.3, 1e-9);  /* the bump's peak lies on a sample (t = 2.00) */
  CHECK_NEAR(m[0].altitude_dev_m, 0.02, 1e-9);
  CHECK(m[0].mass_at_stop == 1);
  CHECK_NEAR(m[0].mass_stop_t_s, 2.5, 1e-9);
  CHECK(m[1].axis == SIM_AXIS_PITCH && m[1].cross_axis == SIM_AXIS_ROLL);
  CHECK_NEAR(m[1].resp.rise_time_s, tau * log(9.0), 1e-3);
  /* the roll holds at 5 (1 - e^{-3/0.3}) ~ 5 - 2.3e-4 deg during the pitch step */
  CHECK_NEAR(m[1].cross_dev_deg, 5.0 * exp(-3.0 / tau), 1e-6);
  CHECK(m[1].mass_at_stop == 0 && isnan(m[1].mass_stop_t_s));

  /* the decay test's errors of the roll step (window [1, 4) s, W = 3 s): |y - 5| = 5 e^{-(t - 1)/tau},
   * largest at the first row of each quarter: t = 2.5 s (third quarter, 75 rows of 10 ms) and 3.25 s
   * (the last, through t = 4 s inclusive: 76 rows); to the sampling, the quarters' starts fall on
   * rows exactly or the next (e^{-Ts/tau} = 3.3 % smaller), hence 4 % and one row */
  CHECK_REL(m[0].err_mid, 5.0 * exp(-1.5 / tau), 0.04);
  CHECK_REL(m[0].err_late, 5.0 * exp(-2.25 / tau), 0.04);
  CHECK(labs(m[0].n_mid - 75) <= 1 && labs(m[0].n_late - 76) <= 1);

  sim_hold_metrics h;
  sim_metrics_hold(&sc, rows, NR, dl, &h);
  CHECK_NEAR(h.altitude_dev_m, 0.02, 1e-9);
  CHECK_NEAR(h.mass_max_m, dl, 0);
  CHECK(h.rail_swings == 0 && !h.limit_cycle); /* mass 2 at one stop only */
  /* held, the transients left out: the roll step settles into its 2 % band (0.1 deg) at 1 + tau ln 50 =
   * 2.174 s; the first row after it (10 ms later at most) is the largest held roll error, in
   * (0.1 e^{-Ts/tau}, 0.1]; during the pitch step the roll is held at 2.3e-4 deg.  The pitch is held
   * through the roll step (its 0.3 deg bump, on a row) and its own step leaves at most its band (0.2). */
  printf("held: roll %.6f pitch %.6f altitude %.6f; tracking: roll %.6f pitch %.6f\n", h.roll_dev_deg, h.pitch_dev_deg,
         h.altitude_dev_m, h.roll_err_max_deg, h.pitch_err_max_deg);
  CHECK(h.roll_dev_deg <= 0.1 && h.roll_dev_deg > 0.1 * exp(-Ts / tau));
  CHECK_NEAR(h.pitch_dev_deg, 0.3, 1e-9);
  CHECK(h.unsettled_steps == 0);
  /* tracking: every row, the steps' first rows (roll 0 against 5 at 1 s, pitch 0 against -10 at 4 s) */
  CHECK_NEAR(h.roll_err_max_deg, 5.0, 1e-12);
  CHECK_NEAR(h.pitch_err_max_deg, 10.0, 1e-12);
  CHECK_NEAR(h.altitude_err_max_m, 0.02, 1e-9);
  /* without the schedule every row is held: the held deviations are the tracking ones */
  sim_hold_metrics h0;
  sim_metrics_hold(NULL, rows, NR, dl, &h0);
  CHECK(h0.roll_dev_deg == h.roll_err_max_deg && h0.pitch_dev_deg == h.pitch_err_max_deg);
  /* the run ends at 1.5 s, before the roll step settles (2.174 s): it leaves out nothing (its whole
   * window counts, 5 deg at its first row) and is flagged; the pitch step, no row reached, is neither
   * (the pitch held: its bump's flank at the last row, 0.3 e^{-(0.5 / 0.2)^2}) */
  sim_hold_metrics h1;
  sim_metrics_hold(&sc, rows, 151, dl, &h1);
  CHECK(h1.unsettled_steps == 1);
  CHECK_NEAR(h1.roll_dev_deg, 5.0, 1e-12);
  CHECK_NEAR(h1.pitch_dev_deg, 0.3 * exp(-6.25), 1e-12);

  /* the online accumulator fed row by row gives what the rows' functions give, bit for bit */
  static sim_metrics_acc acc;
  sim_step_metrics m2[8];
  sim_hold_metrics h2;
  sim_metrics_begin(&acc, &sc, dl, m2, 8);
  for (int i = 0; i < NR; i++) sim_metrics_add(&acc, &rows[i]);
  CHECK(sim_metrics_end(&acc, &h2) == 2);
  CHECK(memcmp(m, m2, 2 * sizeof m[0]) == 0 && memcmp(&h, &h2, sizeof h) == 0);

  /* a limit cycle: mass 1 at +dl and -dl in turn, 0.2 s at each, over the whole 7 s: the last quarter
   * (5.25 to 7 s) holds 1.75 s / 0.2 s = 8.75 swings: 8 or 9 */
  for (int i = 0; i < NR; i++) rows[i].mass1_m = ((int)floor(rows[i].t_s / 0.2) % 2 ? -1.0 : 1.0) * dl;
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  CHECK(h.rail_swings >= 8 && h.rail_swings <= 9 && h.rail_cycle && h.limit_cycle);
  /* one swing (a big step saturating the mass once each way) is not a limit cycle */
  for (int i = 0; i < NR; i++) rows[i].mass1_m = rows[i].t_s < 6.0 ? dl : -dl;
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  CHECK(h.rail_swings == 1 && !h.rail_cycle && !h.oscillating && !h.limit_cycle);
  /* a mass 2 mm short of its stops is at neither (SIM_STOP_MARGIN_M = 1 mm): no rail swing, but the
   * chatter is a sustained oscillation (swings of 2 (dl - 2 mm) every 0.1 s: 8 or 9 in each eighth of the run) */
  for (int i = 0; i < NR; i++) rows[i].mass1_m = ((int)floor(rows[i].t_s / 0.1) % 2 ? -1.0 : 1.0) * (dl - 2e-3);
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  CHECK(h.rail_swings == 0 && !h.rail_cycle && h.oscillating && h.limit_cycle && h.osc_mass == 1);
  CHECK_NEAR(h.osc_amp_m, dl - 2e-3, 1e-12);
  CHECK_NEAR(h.osc_period_s, 0.2, 1e-9); /* the turning points lie on rows 0.1 s apart */
}

/* Sustained oscillations short of the stops (sim_metrics.h, SIM_OSC_*): a mass on a sine, sampled at
 * 10 ms over 7 s (the last quarter 5.25 to 7 s, its eighths 0.875 s: 4.4 periods of 0.2 s, 8 or 9
 * swings each). */
static void test_oscillation(void) {
  enum { NR = 701 };
  static sim_log_row rows[NR];
  const double Ts = 0.01, dl = 0.25, P = 0.2, w = 2.0 * MMC_PI / P;
  sim_hold_metrics h;
  memset(rows, 0, sizeof rows);
  for (int i = 0; i < NR; i++) rows[i].t_s = i * Ts;
  /* +-0.1 m, no decay: flagged; the sampled peaks fall within Ts / 2 of the sine's, |x| >= 0.1
   * cos(w Ts / 2) = 0.1 (1 - 0.0123), hence 1.3 %; turning points on rows, each within Ts / 2 of the
   * sine's: the mean half-period (the span of n of them over n) within Ts / n, the period 2 ms */
  for (int i = 0; i < NR; i++) rows[i].mass2_m = 0.1 * sin(w * rows[i].t_s + 0.3);
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  printf("sine 0.1 m, 0.2 s: oscillating %d mass %d swings %d amp %.5f period %.5f decay %.4f cv %.4f\n",
         h.oscillating, h.osc_mass, h.osc_swings, h.osc_amp_m, h.osc_period_s, h.osc_decay_ratio, h.osc_period_cv);
  CHECK(h.oscillating && h.limit_cycle && !h.rail_cycle && h.osc_mass == 2);
  CHECK_REL(h.osc_amp_m, 0.1, 0.013);
  CHECK_NEAR(h.osc_period_s, P, 2e-3);
  CHECK(h.osc_swings >= 2 * SIM_OSC_SWINGS_MIN);
  /* the same decaying from 5 s on, 0.2 e^{-(t - 5 s) / 2 s} (swings of 0.07 m and more to the end): over
   * an eighth (0.875 s) the swings shrink to e^{-0.4375} = 0.65 < SIM_OSC_DECAY_MIN: no limit cycle,
   * but its numbers are reported */
  for (int i = 0; i < NR; i++)
    rows[i].mass2_m = 0.2 * exp(-fmax(0.0, rows[i].t_s - 5.0) / 2.0) * sin(w * rows[i].t_s + 0.3);
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  printf("decaying: oscillating %d decay %.4f (e^-0.4375 = %.4f)\n", h.oscillating, h.osc_decay_ratio, exp(-0.4375));
  CHECK(!h.oscillating && !h.limit_cycle && h.osc_mass == 2);
  /* the eighths' ends cut a swing: the means of 8 or 9 swings of a geometric run, within 0.02 */
  CHECK_NEAR(h.osc_decay_ratio, exp(-0.875 / 2.0), 0.02);
  /* +-4 mm (below the swing threshold SIM_OSC_SWING_DL dl = 1 cm of turning back): no swing at all */
  for (int i = 0; i < NR; i++) rows[i].mass2_m = 0.004 * sin(w * rows[i].t_s);
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  CHECK(!h.oscillating && h.osc_mass == 0 && h.osc_swings == 0 && isnan(h.osc_amp_m));
  /* irregular swings, +-0.1 m, whole sines of 0.1 and 0.3 s in turn: half-periods 0.05, 0.1, 0.15,
   * 0.1 s (from the first sine's maximum), coefficient of variation sqrt(0.005 / 4) / 0.1 = 0.354 >
   * SIM_OSC_PERIOD_CV_MAX: no limit cycle */
  for (int i = 0; i < NR; i++) {
    double ph = fmod(rows[i].t_s, 0.4);
    rows[i].mass2_m = ph < 0.1 ? 0.1 * sin(2.0 * MMC_PI * ph / 0.1) : 0.1 * sin(2.0 * MMC_PI * (ph - 0.1) / 0.3);
  }
  sim_metrics_hold(NULL, rows, NR, dl, &h);
  printf("irregular: oscillating %d cv %.4f swings %d\n", h.oscillating, h.osc_period_cv, h.osc_swings);
  CHECK(!h.oscillating && h.osc_mass == 2);
  CHECK_NEAR(h.osc_period_cv, sqrt(0.005 / 4.0) / 0.1, 0.05); /* turning points on rows: 5 ms of 50 to 150 ms */
}

int main(void) {
  test_first_order();
  test_pt2();
  test_wrong_way();
  test_log_steps();
  test_oscillation();
  return TEST_SUMMARY();
}
