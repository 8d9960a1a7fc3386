/* The air and the external loads (sim/sim_wind.h, sim/sim_forces.h, plugin/mmc_rotor.h):
 *  - the 1-cosine gust: zero before and after, A/2 at a quarter and three quarters, A at the middle;
 *  - Dryden turbulence against its definition: variance sigma^2 of each component, autocorrelation
 *    exp(-V tau / L) (u) and (1 - V tau / (2 L)) exp(-V tau / L) (v, w: zero at tau = 2 L / V), a
 *    stationary start (the value at t = 0 over many seeds has variance sigma^2); same seed, same air;
 *  - steady wind: MuJoCo's fluid force on the vehicle at rest equals the ellipsoid model's drag of the
 *    `drag` geom, (C_blunt A_proj + C_slender (A_max - A_proj)) rho v^2, plus the inertia-box drag of
 *    the four mass cubes, 2 rho r_y r_z v^2 each;
 *  - rotor drag: a vehicle moving at v in still air gets -4 k_H Omega v at the hubs, and the moment
 *    z_r times it about y (the rotors above the CoG pitch it nose up);
 *  - a force pulse: the logged force during [t, t + D) only, and the momentum it gives, F D = M dv;
 *    a body-frame pulse turns with the vehicle;
 *  - the blocks: bad gusts, turbulence without an airspeed, a wind on the testbed refused by name. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "exp.h"
#include "mmc_rotor.h"
#include "mmc_units.h"
#include "sim.h"
#include "sim_forces.h"
#include "sim_wind.h"
#include "test_exp.h"
#include "test_util.h"

static void gust_shape(void) {
  sim_gust g = {.t_s = 10.0, .amplitude_m_s = 3.0, .duration_s = 2.0, .dir = {0, 1, 0}};
  CHECK(sim_gust_speed(&g, 9.999) == 0.0);
  CHECK(sim_gust_speed(&g, 12.001) == 0.0);
  CHECK_NEAR(sim_gust_speed(&g, 10.0), 0.0, 1e-12);
  CHECK_NEAR(sim_gust_speed(&g, 10.5), 1.5, 1e-12);  /* A/2 (1 - cos(pi/2)) */
  CHECK_NEAR(sim_gust_speed(&g, 11.0), 3.0, 1e-12);  /* the peak A */
  CHECK_NEAR(sim_gust_speed(&g, 11.5), 1.5, 1e-12);
  CHECK_NEAR(sim_gust_speed(&g, 12.0), 0.0, 1e-12);
  /* through the wind: steady plus the gust along its direction */
  sim_wind_cfg c;
  memset(&c, 0, sizeof c);
  c.steady_w_m_s[0] = 5.0;
  c.n_gusts = 1;
  c.gust[0] = g;
  c.h_s = 0.001;
  sim_wind w;
  CHECK(sim_wind_init(&w, &c) == 0);
  double a[3];
  sim_wind_at(&w, 11.0, a);
  CHECK_NEAR(a[0], 5.0, 1e-12);
  CHECK_NEAR(a[1], 3.0, 1e-12);
  CHECK_NEAR(a[2], 0.0, 1e-12);
  sim_wind_free(&w);
}

enum { k_lag_max = 801 };

static void dryden_stats(void) {
  /* V = 5 m/s, L_u = L_v = 20 m, L_w = 10 m: T = 4, 4, 2 s; sampled at h = 0.01 s for 1e5 s */
  sim_wind_cfg c;
  memset(&c, 0, sizeof c);
  c.steady_w_m_s[0] = 5.0;
  c.turbulence = 1;
  double sig[3] = {1.5, 1.0, 0.7}, len[3] = {20.0, 20.0, 10.0};
  memcpy(c.sigma_m_s, sig, sizeof sig);
  memcpy(c.length_m, len, sizeof len);
  c.airspeed_m_s = 5.0;
  c.h_s = 0.01;
  c.seed = 7;
  sim_wind w;
  CHECK(sim_wind_init(&w, &c) == 0);
  const long n = 10000000;
  static double ring[3][k_lag_max];
  double sum[3] = {0}, sq[3] = {0}, lag1[3] = {0}, lag2[3] = {0};
  int lags[3][2];
  for (int k = 0; k < 3; k++) {
    double T = len[k] / 5.0;
    lags[k][0] = (int)lround(T / c.h_s);       /* tau = T */
    lags[k][1] = (int)lround(2.0 * T / c.h_s); /* tau = 2 T */
  }
  for (long i = 0; i < n; i++) {
    double a[3];
    sim_wind_at(&w, (double)i * c.h_s, a);
    double y[3] = {a[0] - 5.0, a[1], a[2]}; /* u along x (the steady wind), v along y, w up */
    for (int k = 0; k < 3; k++) {
      sum[k] += y[k];
      sq[k] += y[k] * y[k];
      if (i >= lags[k][1]) {
        lag1[k] += y[k] * ring[k][(i - lags[k][0]) % k_lag_max];
        lag2[k] += y[k] * ring[k][(i - lags[k][1]) % k_lag_max];
      }
      ring[k][i % k_lag_max] = y[k];
    }
  }
  for (int k = 0; k < 3; k++) {
    double var = sq[k] / n - (sum[k] / n) * (sum[k] / n);
    double m = n - lags[k][1];
    /* the sample variance of a correlated process over T_run = 1e5 s has the relative standard
     * deviation sqrt(2 int rho^2 dtau / T_run): u 0.9 %, v 0.7 %, w 0.5 %; 5 % is beyond 5 of them */
    CHECK_REL(var, sig[k] * sig[k], 0.05);
    double r1 = lag1[k] / m / var, r2 = lag2[k] / m / var;
    /* autocorrelation estimates: standard deviation about sqrt(int rho^2 / T_run) <= 0.0063;
     * tolerance 0.03 */
    if (k == 0) {
      CHECK_NEAR(r1, exp(-1.0), 0.03);
      CHECK_NEAR(r2, exp(-2.0), 0.03);
    } else {
      CHECK_NEAR(r1, 0.5 * exp(-1.0), 0.03);
      CHECK_NEAR(r2, 0.0, 0.03);
    }
  }
  /* same seed, same air; the same step twice, the same value */
  double a1[3], a2[3], b1[3];
  sim_wind_reset(&w);
  sim_wind_at(&w, 3.0, a1);
  sim_wind_at(&w, 3.0, a2);
  sim_wind w2;
  CHECK(sim_wind_init(&w2, &c) == 0);
  sim_wind_at(&w2, 3.0, b1);
  for (int k = 0; k < 3; k++) CHECK(a1[k] == a2[k] && a1[k] == b1[k]);
  /* a stationary start: over 4000 seeds the value at t = 0 has variance sigma^2 (relative standard
   * deviation of the estimate sqrt(2 / 4000) = 2.2 %; tolerance 5 of them) */
  double s0[3] = {0};
  const int seeds = 4000;
  for (int i = 0; i < seeds; i++) {
    w2.cfg.seed = (uint64_t)i + 100;
    sim_wind_reset(&w2);
    sim_wind_at(&w2, 0.0, a1);
    double y[3] = {a1[0] - 5.0, a1[1], a1[2]};
    for (int k = 0; k < 3; k++) s0[k] += y[k] * y[k];
  }
  for (int k = 0; k < 3; k++) CHECK_REL(s0[k] / seeds, sig[k] * sig[k], 0.11);
  sim_wind_free(&w);
  sim_wind_free(&w2);
}

/* A flight scenario in dir with the given blocks, loaded. */
static int scenario(const char* dir, const char* name, const char* model, double duration_s, const char* rest,
                    sim_scenario* sc) {
  char path[512];
  test_write_scenario(dir, name, "flight", model, duration_s, rest);
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return test_scenario(path, sc);
}

/* Open a run of a free-flight scenario of duration_s with the given blocks: 0, or -1 (a failed check). */
static int open_run(const char* dir, const char* name, double duration_s, const char* rest, sim_scenario* sc, sim* s,
                    test_ctx* t) {
  if (scenario(dir, name, "mmc_quad.xml", duration_s, rest, sc) != 0) {
    CHECK(0);
    return -1;
  }
  if (test_sim_open(s, sc, NULL, 0, t) != 0) {
    fprintf(stderr, "%s\n", t->e.msg);
    CHECK(0);
    return -1;
  }
  return 0;
}

static void steady_drag(const char* dir) {
  static sim_scenario sc;
  sim s;
  test_ctx t;
  if (open_run(dir, "steady.yaml", 1.0, "initial: {height_m: 5}\nwind: {velocity_m_s: [5, 0, 0], rotor_drag: 0}\n",
               &sc, &s, &t) != 0)
    return;
  sim_reset(&s);
  CHECK_NEAR(s.m->opt.density, SIM_WIND_DENSITY_ISA, 0.0);
  CHECK_NEAR(s.m->opt.wind[0], 5.0, 0.0);
  mj_forward(s.m, s.d);
  int va = s.m->jnt_dofadr[s.v.jnt_free];
  /* the drag ellipsoid, semi-axes read from the model; air along x: A_proj = pi r_y r_z, A_max = pi
   * r_max r_mid (MuJoCo's ellipsoid model), coefficients from the geom */
  int g = mj_name2id(s.m, mjOBJ_GEOM, "drag");
  CHECK(g >= 0);
  if (g < 0) return;
  const double* r = s.m->geom_size + 3 * g;
  const double* cf = s.m->geom_fluid + mjNFLUID * g;
  double rmax = fmax(r[0], fmax(r[1], r[2])), rmin = fmin(r[0], fmin(r[1], r[2]));
  double rmid = r[0] + r[1] + r[2] - rmax - rmin;
  double a_proj = MMC_PI * r[1] * r[2], a_max = MMC_PI * rmax * rmid, rho = SIM_WIND_DENSITY_ISA, v = 5.0;
  double f_body = (cf[1] * a_proj + cf[2] * (a_max - a_proj)) * rho * v * v;
  /* the masses: 0.08 m cubes, their equivalent inertia boxes of half-size 0.04 m */
  double f_masses = 4.0 * 2.0 * rho * 0.04 * 0.04 * v * v;
  /* MuJoCo's model exactly (same formulas, double precision): 1e-9 relative */
  CHECK_REL(s.d->qfrc_passive[va], f_body + f_masses, 1e-9);
  CHECK_NEAR(s.d->qfrc_passive[va + 1], 0.0, 1e-9);
  CHECK_NEAR(s.d->qfrc_passive[va + 2], 0.0, 1e-9);
  /* the log's columns: one tick, the row's wind and fluid force */
  mmc_err e;
  CHECK(sim_begin(&s, NULL, 1, 2, &e) == 0);
  CHECK(sim_tick(&s, &e) == 1);
  const sim_log_row* row = sim_last_row(&s);
  CHECK_NEAR(row->wind_x_m_s, 5.0, 0.0);
  CHECK_REL(row->aero_fx_n, f_body + f_masses, 1e-9);
  CHECK_NEAR(row->ext_fx_n, 0.0, 0.0);
  sim_result res;
  sim_end(&s, 1, &res, NULL);
  sim_close(&s);
  test_ctx_close(&t);
}

static void rotor_drag(const char* dir) {
  static sim_scenario sc;
  sim s;
  test_ctx t;
  if (open_run(dir, "rotor.yaml", 1.0, "initial: {height_m: 5}\nwind: {density_kg_m3: 0, rotor_drag: 2e-3}\n", &sc,
               &s, &t) != 0)
    return;
  mmc_err e;
  CHECK(sim_begin(&s, NULL, 1, 2, &e) == 0);
  int va = s.m->jnt_dofadr[s.v.jnt_free];
  s.d->qvel[va] = 2.0; /* flying at 2 m/s along x in still air */
  CHECK(sim_tick(&s, &e) == 1);
  const sim_log_row* row = sim_last_row(&s);
  double omega = sqrt(s.p.M * s.p.g / (4.0 * s.p.b_f)); /* the rotors at the hover speed */
  double f = -4.0 * 2e-3 * omega * 2.0;
  /* the law exactly; the rotors' speed is the hover speed at t = 0 */
  CHECK_REL(row->ext_fx_n, f, 1e-12);
  CHECK_NEAR(row->ext_fy_n, 0.0, 1e-12);
  CHECK_NEAR(row->ext_fz_n, 0.0, 1e-12);
  CHECK_REL(row->ext_my_nm, s.p.z_r * f, 1e-12); /* negative: nose up */
  CHECK_NEAR(row->ext_mx_nm, 0.0, 1e-12);
  CHECK_NEAR(row->ext_mz_nm, 0.0, 1e-12);
  CHECK_NEAR(row->aero_fx_n, 0.0, 0.0); /* no density: no fluid force */
  double h[2], vp[2] = {1.0, -2.0};
  mmc_rotor_h_force(1e-3, -400.0, vp, h); /* |Omega|: either spin direction opposes the air */
  CHECK_NEAR(h[0], -0.4, 1e-15);
  CHECK_NEAR(h[1], 0.8, 1e-15);
  sim_result res;
  sim_end(&s, 1, &res, NULL);
  sim_close(&s);
  test_ctx_close(&t);
}

static void force_pulse(const char* dir) {
  static sim_scenario sc;
  sim s;
  test_ctx t;
  if (open_run(dir, "pulse.yaml", 4.0,
               "initial: {height_m: 5}\nforces:\n  pulses:\n    - {t_s: 1, duration_s: 0.5, force_n: [50, 0, 0]}\n",
               &sc, &s, &t) != 0)
    return;
  sim_result res;
  mmc_err e;
  CHECK(sim_run_for(&s, 0, 1, &res, &e) == 0);
  CHECK(res.n_rows == 401);
  if (res.n_rows == 401) {
    CHECK(res.rows[99].ext_fx_n == 0.0 && res.rows[100].ext_fx_n == 50.0 && res.rows[149].ext_fx_n == 50.0 &&
          res.rows[150].ext_fx_n == 0.0);
    /* the horizontal momentum at the end is the pulse's F D plus the thrust's horizontal share (the
     * force acts at the rigid body's CoG, 5.9 mm below the system's: the vehicle pitches about half a
     * degree and the thrust takes back about 15 %): M v_x = F D + sum T sin(theta) cos(phi) T_s.
     * Still air, nothing else pushes.  The rectangle rule over 10 ms ticks of a smooth integrand and
     * the origin's speed against the CoG's (pitch rate below 0.1 deg/s at the end) stay below 0.2 % */
    double impulse = 50.0 * 0.5;
    for (int k = 0; k < 400; k++) {
      const sim_log_row* w = &res.rows[k];
      double T = w->thrust1_n + w->thrust2_n + w->thrust3_n + w->thrust4_n;
      impulse += T * sin(w->pitch_deg / MMC_DEG_PER_RAD) * cos(w->roll_deg / MMC_DEG_PER_RAD) * s.p.T_s;
    }
    double vx = (res.rows[400].pos_x_m - res.rows[390].pos_x_m) / 0.1;
    CHECK_REL(s.p.M * vx, impulse, 0.005);
    CHECK(impulse < 0.95 * 50.0 * 0.5); /* the thrust did take some back: the test sees the tilt */
  }
  sim_result_free(&res);
  sim_close(&s);
  test_ctx_close(&t);
  /* a body-frame pulse turns with the vehicle: yawed 90 deg, body x is world y */
  sim_forces_cfg c;
  memset(&c, 0, sizeof c);
  c.n = 1;
  c.pulse[0] = (sim_pulse){.t_s = 0, .duration_s = 1, .force_n = {1, 0, 0}, .torque_nm = {0, 2, 0}, .body_frame = 1};
  double R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1}, fw[3], tw[3];
  sim_forces_at(&c, 0.5, R, fw, tw);
  CHECK_NEAR(fw[0], 0.0, 1e-15);
  CHECK_NEAR(fw[1], 1.0, 1e-15);
  CHECK_NEAR(tw[0], -2.0, 1e-15);
  CHECK_NEAR(tw[1], 0.0, 1e-15);
  sim_forces_at(&c, 1.0, R, fw, tw); /* [t, t + D): over at t + D */
  CHECK(fw[1] == 0.0);
}

static void bad_blocks(const char* dir) {
  static sim_scenario sc;
  struct {
    const char* rest;
    const char* fragment;
  } bad[] = {
      {"wind: {gusts: [{t_s: 1, amplitude_m_s: 3, duration_s: 2, length_m: 10}]}\n",
       "wind.gusts[0]: give exactly one of duration_s and length_m"},
      {"wind: {gusts: [{t_s: 1, amplitude_m_s: 3, length_m: 10}]}\n", "wind.gusts[0].length_m: a length needs an airspeed"},
      {"wind: {turbulence: {sigma_m_s: [1, 1, 1], length_m: [10, 10, 5]}}\n", "give airspeed_m_s"},
      {"wind: {velocity_m_s: [5, 0]}\n", "wind.velocity_m_s: a list of 3 numbers"},
      {"wind: {density_kg_m3: -1}\n", "wind.density_kg_m3"},
      {"forces: {pulses: [{t_s: 1, duration_s: 0, force_n: [1, 0, 0]}]}\n", "forces.pulses[0].duration_s"},
      {"forces: {pulses: [{t_s: 1, duration_s: 1, frame: ned}]}\n", "forces.pulses[0].frame: 'ned' is not a frame"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char path[512];
    test_write_scenario(dir, "bad.yaml", "flight", "mmc_quad.xml", 1.0, bad[i].rest);
    snprintf(path, sizeof path, "%s/bad.yaml", dir);
    mmc_err e;
    int rc = exp_scenario_load(path, &sc, &e);
    CHECK(rc != 0 && e.code == MMC_ERR_INPUT && strstr(e.msg, bad[i].fragment));
    if (rc == 0 || !strstr(e.msg, bad[i].fragment)) fprintf(stderr, "case %zu: %s\n", i, rc ? e.msg : "(accepted)");
  }
  /* the testbed holds the vehicle: a wind is refused when the run opens */
  char gpath[512];
  test_write_scenario(dir, "gw.yaml", "gimbal_steps", "mmc_gimbal.xml", 1.0, "wind: {velocity_m_s: [5, 0, 0]}\n");
  snprintf(gpath, sizeof gpath, "%s/gw.yaml", dir);
  if (test_scenario(gpath, &sc) == 0) {
    sim s;
    test_ctx t;
    int rc = test_sim_open(&s, &sc, NULL, 0, &t);
    CHECK(rc != 0 && strstr(t.e.msg, "wind: needs a free-flying vehicle"));
    if (rc == 0) {
      sim_close(&s);
      test_ctx_close(&t);
    }
  } else {
    CHECK(0);
  }
}

int main(void) {
  char dir[] = "/tmp/sim_wind_test_XXXXXX";
  if (!mkdtemp(dir)) return 2;
  gust_shape();
  dryden_stats();
  steady_drag(dir);
  rotor_drag(dir);
  force_pulse(dir);
  bad_blocks(dir);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) return 2;
  return TEST_SUMMARY();
}
