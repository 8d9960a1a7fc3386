/* The engine dynamics in a run (sim/sim_engine.c stepping plugin/mmc_rotor.h's mmc_engine), read from
 * the log's rows as a user reads log.csv:
 *  - hover with the authors' ripple (7.4 rad/s, 18 Hz) and quantisation (1.78 rad/s): every logged
 *    rotor speed a whole multiple of 1.78 rad/s, the thrust column b_f Omega^2 of it; the ripple's
 *    std and corner frequency from the rows (four rotors, 60 s) within their statistical tolerances;
 *  - a yaw step (the rotors' differential): with T_dead = 0.05 s the rotor speeds leave their hover
 *    value 0.05 s later than without (the command changes at the same tick in both);
 *  - the engine off: MuJoCo's filter (dyntype filter), on: held for the engine (dyntype user). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmc_units.h"
#include "test_exp.h"
#include "test_util.h"

static int open_run(const char* dir, const char* name, double duration_s, const char* rest, sim_scenario* sc, sim* s,
                    test_ctx* t) {
  char path[512];
  test_write_scenario(dir, name, "flight", "mmc_quad.xml", duration_s, rest);
  snprintf(path, sizeof path, "%s/%s", dir, name);
  if (test_scenario(path, sc) != 0 || test_sim_open(s, sc, NULL, 0, t) != 0) {
    fprintf(stderr, "%s\n", t->e.msg);
    CHECK(0);
    return -1;
  }
  return 0;
}

static double omega_of(const sim_log_row* r, int j) {
  const double w[4] = {r->omega1_rad_s, r->omega2_rad_s, r->omega3_rad_s, r->omega4_rad_s};
  return w[j];
}

static void ripple_and_quant(const char* dir) {
  static sim_scenario sc;
  sim s;
  test_ctx t;
  if (open_run(dir, "ripple.yaml", 60.0,
               "seed: 3\nparams: {omega_ripple_std: 7.4, omega_ripple_bw: 18, omega_quant: 1.78}\n"
               "initial: {height_m: 5}\n",
               &sc, &s, &t) != 0)
    return;
  CHECK(s.m->actuator_dyntype[s.v.act_rotor[0]] == mjDYN_USER);
  sim_result res;
  mmc_err e;
  CHECK(sim_run_for(&s, 0, 1, &res, &e) == 0);
  CHECK(res.end == MMC_OK && res.n_rows == 6001);
  if (res.n_rows != 6001) return;
  int whole = 1, thrust_ok = 1;
  double a = exp(-2.0 * MMC_PI * 18.0 * 0.01); /* the ripple's correlation from row to row */
  double var = 0.0, cov = 0.0;
  long n = 0;
  for (int j = 0; j < 4; j++) {
    double mean = 0.0;
    for (size_t k = 1; k < res.n_rows; k++) mean += omega_of(&res.rows[k], j);
    mean /= (double)(res.n_rows - 1);
    for (size_t k = 1; k < res.n_rows; k++) { /* row 0 is the initial state, before any engine step */
      double w = omega_of(&res.rows[k], j), u = w / 1.78;
      whole &= fabs(u - floor(u + 0.5)) < 1e-9; /* the rounding of q n */
      double th[4] = {res.rows[k].thrust1_n, res.rows[k].thrust2_n, res.rows[k].thrust3_n, res.rows[k].thrust4_n};
      thrust_ok &= fabs(th[j] - s.p.b_f * w * w) <= 1e-12 * th[j];
      var += (w - mean) * (w - mean);
      if (k + 1 < res.n_rows) cov += (w - mean) * (omega_of(&res.rows[k + 1], j) - mean);
      n++;
    }
  }
  var /= (double)n;
  cov /= (double)(n - 4);
  CHECK(whole);
  CHECK(thrust_ok);
  /* The logged speed is the lag's plus the ripple, quantised.  Quantisation adds q^2 / 12 (uniform
   * rounding error, q << sigma); the height and yaw loops move the lag by about 0.1 rad/s (the
   * ripple's thrust, 2 b_f omega_0 7.4 = 2.9 N a rotor at 18 Hz, moves the climb rate by ~1.5 mm/s,
   * times Kp_vz = 40): 2e-4 of the variance, below the tolerance.  Statistics of an AR(1) sampled at
   * 10 ms (coefficient a), 4 rotors x 6000 rows: var(s^2)/sigma^4 = 2 (1 + a^2) / ((1 - a^2) n);
   * var(r_1) = (1 - a^2) / n; 5 sigma each. */
  double sigma2 = 7.4 * 7.4 + 1.78 * 1.78 / 12.0;
  CHECK_REL(var, sigma2, 5.0 * sqrt(2.0 * (1.0 + a * a) / ((1.0 - a * a) * (double)n)));
  double r1 = cov / (var - 1.78 * 1.78 / 12.0); /* the quantisation's white part out of the lag-0 term */
  double f = -log(r1) / (2.0 * MMC_PI * 0.01);
  double sd_f = sqrt((1.0 - a * a) / (double)n) / (2.0 * MMC_PI * 0.01 * a);
  CHECK_NEAR(f, 18.0, 5.0 * sd_f);
  printf("ripple from the log: std %.3f rad/s (7.4 and q^2/12: %.3f), corner %.2f Hz (18 +- %.2f)\n", sqrt(var),
         sqrt(sigma2), f, 5.0 * sd_f);
  sim_result_free(&res);
  sim_close(&s);
  test_ctx_close(&t);
}

/* The first row after k0 where a rotor speed has left the row k0's by more than 0.05 rad/s. */
static long onset(const sim_result* res, long k0) {
  for (size_t k = (size_t)k0 + 1; k < res->n_rows; k++)
    for (int j = 0; j < 4; j++)
      if (fabs(omega_of(&res->rows[k], j) - omega_of(&res->rows[k0], j)) > 0.05) return (long)k;
  return -1;
}

static void dead_time(const char* dir) {
  long first[2] = {-1, -1}, cmd[2] = {-1, -1};
  for (int i = 0; i < 2; i++) {
    static sim_scenario sc;
    sim s;
    test_ctx t;
    if (open_run(dir, i ? "dead.yaml" : "nodead.yaml", 2.0,
                 i ? "params: {T_dead: 0.05}\ninitial: {height_m: 5}\nschedule:\n  - {t_s: 1, yaw_deg: 10}\n"
                   : "initial: {height_m: 5}\nschedule:\n  - {t_s: 1, yaw_deg: 10}\n",
                 &sc, &s, &t) != 0)
      return;
    CHECK(s.m->actuator_dyntype[s.v.act_rotor[0]] == (i ? mjDYN_USER : mjDYN_FILTER));
    sim_result res;
    mmc_err e;
    CHECK(sim_run_for(&s, 0, 1, &res, &e) == 0);
    if (res.n_rows != 201) {
      CHECK(0);
      return;
    }
    for (size_t k = 1; k < res.n_rows && cmd[i] < 0; k++)
      if (res.rows[k].omega1_ref_rad_s != res.rows[k - 1].omega1_ref_rad_s) cmd[i] = (long)k;
    first[i] = onset(&res, 99);
    sim_result_free(&res);
    sim_close(&s);
    test_ctx_close(&t);
  }
  CHECK(cmd[0] == 100 && cmd[1] == 100); /* the step's tick, t = 1 s */
  /* 0.05 s = 5 ticks of 10 ms: whole ticks, the onsets are rows */
  CHECK(first[1] - first[0] == 5);
  printf("dead time: command at row %ld, speeds move at rows %ld (none) and %ld (T_dead 0.05 s)\n", cmd[1], first[0],
         first[1]);
}

int main(void) {
  char dir[] = "/tmp/sim_engine_test_XXXXXX";
  if (!mkdtemp(dir)) return 2;
  ripple_and_quant(dir);
  dead_time(dir);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) return 2;
  return TEST_SUMMARY();
}
