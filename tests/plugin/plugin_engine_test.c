/* The engine law beyond the paper (plugin/mmc_rotor.h, mmc_engine), one rotor stepped at dt = 1 ms.
 * Each effect against its own physics:
 *  - step responses up and down: the time to 1 - 1/e of the step is T_r (up) and T_r_down (down);
 *  - the speed-dependent lag T = T_dir (omega_0 / Omega)^n: a small step about omega_0 / 2 with n = 1
 *    settles with 2 T_r;
 *  - dead time: the output does not move for exactly round(T_dead / dt) steps after a command step;
 *  - ripple (sigma 7.4 rad/s, f_c 18 Hz, the authors' released simulator): sample mean, standard
 *    deviation and the corner frequency from the autocorrelation at 10 ms, within their statistical
 *    tolerances; the same seed repeats, another seed does not;
 *  - quantisation (1.78 rad/s): every output a whole multiple of q, successive levels q apart;
 *  - the ceiling: a rippled output never above omega_max. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mmc_rotor.h"
#include "mmc_units.h"
#include "test_util.h"

#define DT 0.001
#define W0 427.4311 /* omega_0 of Table 1 (sets the scale only) */
#define W_MAX 656.0

static mmc_engine_cfg base_cfg(void) {
  mmc_engine_cfg c;
  memset(&c, 0, sizeof c);
  c.T_up_s = 0.2;
  c.T_down_s = 0.2;
  c.omega_0_rad_s = W0;
  c.omega_max_rad_s = W_MAX;
  c.ripple_bw_hz = 18.0;
  c.dt_s = DT;
  return c;
}

/* Steps until the output has gone 1 - 1/e of the way from w_from to w_to, times dt: the time constant
 * of a first-order lag.  The output is the exact solution at the end of each step, so the crossing
 * lies within the last step: resolution dt. */
static double time_to_63(mmc_engine* en, double w_from, double w_to) {
  for (int k = 1; k < 100000; k++) {
    double w = mmc_engine_step(en, w_to);
    if ((w - w_from) / (w_to - w_from) >= 1.0 - exp(-1.0)) return k * DT;
  }
  return NAN;
}

static void step_up_down(void) {
  mmc_engine_cfg c = base_cfg();
  c.T_down_s = 0.5;
  mmc_engine en;
  CHECK(mmc_engine_init(&en, &c) == 0);
  mmc_engine_reset(&en, 400.0, 1);
  double t_up = time_to_63(&en, 400.0, 500.0);
  CHECK_NEAR(t_up, 0.2, DT); /* the crossing lies within the step it is seen in */
  for (int k = 0; k < 5000; k++) mmc_engine_step(&en, 500.0); /* 25 T_r: settled to e^-25 */
  double t_down = time_to_63(&en, 500.0, 400.0);
  CHECK_NEAR(t_down, 0.5, DT);
  mmc_engine_free(&en);
}

static void speed_dependent(void) {
  mmc_engine_cfg c = base_cfg();
  c.T_exp = 1.0;
  CHECK_REL(mmc_engine_time_const(&c, 900.0, W0), 0.2, 1e-15);        /* at omega_0: T_r itself */
  CHECK_REL(mmc_engine_time_const(&c, 900.0, 2.0 * W0), 0.1, 1e-15);  /* twice as fast: half */
  CHECK_REL(mmc_engine_time_const(&c, 900.0, 0.0), 0.2 * 10.0, 1e-15); /* the floor omega_0 / 10 */
  mmc_engine en;
  CHECK(mmc_engine_init(&en, &c) == 0);
  /* a 1 rad/s step at omega_0 / 2: T = 2 T_r, varying by 1 / 213 along the step (0.5 %) */
  mmc_engine_reset(&en, 0.5 * W0, 1);
  double t = time_to_63(&en, 0.5 * W0, 0.5 * W0 + 1.0);
  CHECK_NEAR(t, 0.4, 0.005 * 0.4 + DT);
  mmc_engine_free(&en);
}

static void dead_time(void) {
  mmc_engine_cfg c = base_cfg();
  c.n_dead = 50; /* T_dead 0.05 s at 1 ms */
  mmc_engine en;
  CHECK(mmc_engine_init(&en, &c) == 0);
  mmc_engine_reset(&en, 400.0, 1);
  int still = 0;
  while (still < 1000 && mmc_engine_step(&en, 500.0) == 400.0) still++;
  CHECK(still == 50); /* exactly: the output is the lag's, untouched by a command not yet arrived */
  /* after the dead time the lag of an undelayed engine, shifted: 1 - 1/e after T_r more */
  double w = 0.0;
  for (int k = 1; k < 200; k++) w = mmc_engine_step(&en, 500.0);
  CHECK_NEAR(w, 400.0 + 100.0 * (1.0 - exp(-0.2 / 0.2)), 1e-9); /* 200 exact steps: rounding */
  mmc_engine_free(&en);
}

static void ripple(void) {
  mmc_engine_cfg c = base_cfg();
  c.ripple_std_rad_s = 7.4;
  const int n = 400000; /* 400 s */
  const int lag = 10;   /* 10 ms, the log's step */
  mmc_engine en, en2;
  CHECK(mmc_engine_init(&en, &c) == 0);
  CHECK(mmc_engine_init(&en2, &c) == 0);
  mmc_engine_reset(&en, 400.0, 7);
  mmc_engine_reset(&en2, 400.0, 7);
  static double x[400000];
  int same = 1;
  for (int k = 0; k < n; k++) {
    x[k] = mmc_engine_step(&en, 400.0) - 400.0;
    same &= mmc_engine_step(&en2, 400.0) - 400.0 == x[k];
  }
  CHECK(same);
  mmc_engine_reset(&en2, 400.0, 8);
  CHECK(mmc_engine_step(&en2, 400.0) - 400.0 != x[0]);
  double mean = 0.0, var = 0.0, cov = 0.0;
  for (int k = 0; k < n; k++) mean += x[k];
  mean /= n;
  for (int k = 0; k < n; k++) var += (x[k] - mean) * (x[k] - mean);
  var /= n;
  for (int k = 0; k + lag < n; k++) cov += (x[k] - mean) * (x[k + lag] - mean);
  cov /= n - lag;
  double a = exp(-2.0 * MMC_PI * 18.0 * DT), rho = pow(a, lag);
  /* AR(1) statistics (Box, Jenkins): var(mean) = sigma^2 (1 + a) / ((1 - a) n);
   * var(s^2) / sigma^4 = 2 (1 + a^2) / ((1 - a^2) n), so s within half that relative; 5 sigma each */
  double sd_mean = 7.4 * sqrt((1.0 + a) / ((1.0 - a) * n));
  double sd_rel_s = 0.5 * sqrt(2.0 * (1.0 + a * a) / ((1.0 - a * a) * n));
  CHECK_NEAR(mean, 0.0, 5.0 * sd_mean);
  CHECK_REL(sqrt(var), 7.4, 5.0 * sd_rel_s);
  /* the corner frequency from rho(10 ms) = exp(-2 pi f_c 10 ms); Bartlett's variance of the
   * autocorrelation of an AR(1) at lag m: [(1 + a^2)(1 - a^(2m)) / (1 - a^2) - 2 m a^(2m)] / n, and
   * df = drho / (2 pi m dt rho); 5 sigma */
  double r = cov / var;
  double var_r = ((1.0 + a * a) * (1.0 - rho * rho) / (1.0 - a * a) - 2.0 * lag * rho * rho) / n;
  double f = -log(r) / (2.0 * MMC_PI * lag * DT);
  CHECK_NEAR(f, 18.0, 5.0 * sqrt(var_r) / (2.0 * MMC_PI * lag * DT * rho));
  printf("ripple: mean %.4f rad/s, std %.4f rad/s (7.4), corner %.3f Hz (18)\n", mean, sqrt(var), f);
  mmc_engine_free(&en);
  mmc_engine_free(&en2);
}

static void quantisation_and_ceiling(void) {
  mmc_engine_cfg c = base_cfg();
  c.quant_rad_s = 1.78;
  mmc_engine en;
  CHECK(mmc_engine_init(&en, &c) == 0);
  mmc_engine_reset(&en, 400.0, 1);
  int whole = 1, steps_ok = 1, levels = 0;
  double prev = mmc_engine_step(&en, 400.0);
  for (int k = 0; k < 3000; k++) { /* a slow ramp from 400 to 430 rad/s, then held */
    double w = mmc_engine_step(&en, 400.0 + 0.01 * k);
    double units = w / 1.78;
    whole &= fabs(units - floor(units + 0.5)) < 1e-9; /* rounding of the product q n */
    if (w != prev) {
      levels++;
      steps_ok &= fabs(fabs(w - prev) - 1.78) < 1e-9;
    }
    prev = w;
  }
  CHECK(whole);
  CHECK(steps_ok);
  CHECK(levels >= 14); /* the lag lags the 10 rad/s-per-second ramp by T_r 10 = 2 rad/s: 28 of 30 rad/s seen */
  mmc_engine_free(&en);
  /* the ceiling: commanded far above omega_max with a 7.4 rad/s ripple */
  c = base_cfg();
  c.ripple_std_rad_s = 7.4;
  CHECK(mmc_engine_init(&en, &c) == 0);
  mmc_engine_reset(&en, W_MAX, 3);
  int below = 1, at = 0;
  for (int k = 0; k < 10000; k++) {
    double w = mmc_engine_step(&en, 2.0 * W_MAX);
    below &= w <= W_MAX;
    at += w == W_MAX;
  }
  CHECK(below);
  CHECK(at > 1000); /* about half the time the ripple pushes above: clipped there */
  mmc_engine_free(&en);
}

int main(void) {
  step_up_down();
  speed_dependent();
  dead_time();
  ripple();
  quantisation_and_ceiling();
  return TEST_SUMMARY();
}
