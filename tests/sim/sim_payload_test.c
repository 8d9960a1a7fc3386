/* The payload (sim/sim_payload.h) and the analysis of the simulated plant (exp/exp_plant.h):
 *  - the model's mass after the pickup is the vehicle's plus the payload's, and back after the
 *    release; the log's payload_kg says which;
 *  - the phases' plants against the parallel-axis computation: M' = M + m_p, CoG' = c_0 - m_p d / M',
 *    I' = I + M m_p / M' d^2 about x and y, z_m' = z_m - m_p (c_0 - d) / (M - 4 m + m_p) (the masses'
 *    height above the new CoG of the rest), d = 0.1 m below the vehicle's CoG c_0 = 4 m z_m / M;
 *  - an offset payload: the principal moments and axes MuJoCo gets give back the parallel-axis
 *    matrix, products of inertia included;
 *  - the multibody dynamics carry it: at the end of the carrying phase the rotors hold (M + m_p) g;
 *  - the analysis of each phase: the nominal phase's critical Kp_out is the exact cascade's 8.7569 of
 *    Table 1 with the free-flight servo (README); the carrying phase's is that of the parameters with M', I', z_m';
 *    a Kp_in between the carrying and the nominal rate-loop critical gains is flagged for the
 *    carrying phase only, and the simulation agrees: stable before the pickup, unstable after;
 *  - the block's bad values named. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ana_tf.h"
#include "ana_vehicle.h"
#include "exp.h"
#include "exp_plant.h"
#include "mmc_units.h"
#include "sim.h"
#include "sim_payload.h"
#include "test_exp.h"
#include "test_util.h"

static int load(const char* dir, const char* name, double duration_s, const char* rest, sim_scenario* sc) {
  char path[512];
  test_write_scenario(dir, name, "flight", "mmc_quad.xml", duration_s, rest);
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return test_scenario(path, sc);
}

static void mass_and_phases(const char* dir) {
  static sim_scenario sc;
  if (load(dir, "pickup.yaml", 50.0,
           "initial: {height_m: 5}\npayload: {mass_kg: 5, cog_m: [0, 0, -0.1], pickup_s: 10, release_s: 40}\n",
           &sc) != 0) {
    CHECK(0);
    return;
  }
  sim s;
  test_ctx t;
  if (test_sim_open(&s, &sc, NULL, 0, &t) != 0) {
    fprintf(stderr, "%s\n", t.e.msg);
    CHECK(0);
    return;
  }
  const mmc_params* p = &s.p;
  double mp = 5.0, d = 0.1, M = p->M, m = p->m;
  double c0 = 4.0 * m * p->z_m / M, Mt = M + mp;
  CHECK(s.n_phases == 3);
  const sim_plant* nom = &s.phase[0].plant;
  const sim_plant* car = &s.phase[1].plant;
  /* nominal: the parameters themselves (mmc_model_apply builds the model from them); sums of
   * double products: 1e-12 relative */
  CHECK_REL(nom->mass_kg, M, 1e-12);
  CHECK_REL(nom->inertia_kgm2[1], p->I_yy, 1e-12);
  CHECK_REL(nom->z_m_m, p->z_m, 1e-12);
  CHECK_REL(nom->cog_b_m[2], c0, 1e-12);
  /* carrying: the parallel-axis computation */
  double cp = c0 - d;
  CHECK_REL(car->mass_kg, Mt, 1e-12);
  CHECK_REL(car->cog_b_m[2], (M * c0 + mp * cp) / Mt, 1e-12);
  CHECK_REL(car->inertia_kgm2[0], p->I_xx + M * mp / Mt * d * d, 1e-12);
  CHECK_REL(car->inertia_kgm2[1], p->I_yy + M * mp / Mt * d * d, 1e-12);
  CHECK_REL(car->inertia_kgm2[2], p->I_zz, 1e-12);
  double z_rest = mp * cp / (M - 4.0 * m + mp); /* the rigid body's CoG at 0, the payload at cp */
  CHECK_REL(car->z_m_m, p->z_m - z_rest, 1e-12);
  CHECK(car->z_m_m > p->z_m); /* a payload below the CoG raises z_m */
  CHECK(s.phase[1].t0_s == 10.0 && s.phase[2].t0_s == 40.0);

  /* the model during the run */
  mmc_err e;
  sim_plant now;
  CHECK(sim_begin(&s, NULL, 0, 0, &e) == 0);
  int rc = 1;
  while (rc > 0 && sim_last_row(&s)->t_s < 9.985) /* the last row 9.99 s: its physics steps end at 10 s */ rc = sim_tick(&s, &e);
  sim_plant_from_model(s.m, &s.v, &now);
  CHECK(now.mass_kg == nom->mass_kg && sim_last_row(&s)->payload_kg == 0.0);
  double thrust_hover = 0.0;
  long n_hover = 0;
  while (rc > 0 && sim_last_row(&s)->t_s < 39.985) {
    rc = sim_tick(&s, &e);
    const sim_log_row* r = sim_last_row(&s);
    if (r->t_s > 38.0)
      thrust_hover += r->thrust1_n + r->thrust2_n + r->thrust3_n + r->thrust4_n, n_hover++;
  }
  sim_plant_from_model(s.m, &s.v, &now);
  CHECK(now.mass_kg == car->mass_kg);
  CHECK(sim_last_row(&s)->payload_kg == mp);
  /* 28 s after the pickup the height loop has settled (its integrator time constant is a few
   * seconds): the thrust carries the new weight; 0.5 % for what is left of the transient (the
   * mean of the last 2 s) */
  CHECK(n_hover > 0);
  CHECK_REL(thrust_hover / (double)(n_hover > 0 ? n_hover : 1), Mt * p->g, 0.005);
  while (rc > 0 && sim_last_row(&s)->t_s < 40.995) rc = sim_tick(&s, &e);
  sim_plant_from_model(s.m, &s.v, &now);
  CHECK(now.mass_kg == nom->mass_kg && sim_last_row(&s)->payload_kg == 0.0);
  sim_result res;
  sim_end(&s, 1, &res, NULL);
  CHECK(isnan(s.phase[1].horiz_dev_max_m)); /* no position loop: no horizontal error */
  CHECK(s.phase[1].alt_dip_max_m > 0.0 && s.phase[1].ticks > 0); /* the pickup's sag, in its phase */

  /* the analysis of the phases */
  exp_plant_lin lin_nom, lin_car;
  CHECK(exp_plant_analyse(p, nom, &lin_nom) == 0 && exp_plant_analyse(p, car, &lin_car) == 0);
  /* Table 1's exact sampled cascade with the free-flight servo: critical Kp_out 8.7569 (4 digits
   * printed, README) */
  CHECK_NEAR(lin_nom.axis[1].kp_out_crit, 8.7569, 5e-5);
  mmc_params q0 = *p, q;
  q0.M = Mt;
  q0.I_yy = car->inertia_kgm2[1];
  q0.z_m = car->z_m_m;
  ana_free_flight_servo(&q0, &q); /* mu = m / M' */
  ana_tf gc, gd;
  double k_in, k_out;
  CHECK(ana_g_mm(&q, 0, &gc) == 0 && ana_tf_c2d_zoh(&gc, q.T_s, &gd) == 0 && ana_critical_gain(&gd, &k_in) == 0 &&
        ana_cascade_exact_critical_gain(&gc, q.T_s, q.Kp_in, &k_out) == 0);
  CHECK_REL(lin_car.axis[1].kp_in_crit, k_in, 1e-12);
  CHECK_REL(lin_car.axis[1].kp_out_crit, k_out, 1e-12);
  CHECK(lin_car.axis[1].kp_in_crit < lin_nom.axis[1].kp_in_crit); /* z_m up: less rate gain tolerated */
  CHECK(!lin_nom.axis[1].beyond && !lin_car.axis[1].beyond);  /* Table 1's gains hold both */
  double kin_mid = 0.5 * (lin_car.axis[1].kp_in_crit + lin_nom.axis[1].kp_in_crit);
  mmc_params hi = *p;
  hi.Kp_in = kin_mid;
  hi.Kp_out = 0.5; /* at that Kp_in the nominal cascade tolerates Kp_out < 1.366 (below Table 1's 1.4) */
  CHECK(exp_plant_analyse(&hi, nom, &lin_nom) == 0 && exp_plant_analyse(&hi, car, &lin_car) == 0);
  CHECK(!lin_nom.axis[1].beyond && lin_car.axis[1].beyond);
  sim_close(&s);
  test_ctx_close(&t);

  /* the simulation agrees: at that Kp_in a 1 deg pitch step before the pickup settles, and the
   * oscillation grows once the payload is on (the simulated critical gain lies within 1.5 % of the
   * linear one, README; the two plants' critical gains are 13 % apart) */
  char rest[512];
  snprintf(rest, sizeof rest,
           "initial: {height_m: 5}\nparams: {Kp_in: %.6f, Kp_out: 0.5}\nschedule:\n  - {t_s: 1, pitch_deg: 1}\n"
           "payload: {mass_kg: 5, cog_m: [0, 0, -0.1], pickup_s: 15}\n",
           kin_mid);
  if (load(dir, "unstable.yaml", 40.0, rest, &sc) != 0) {
    CHECK(0);
    return;
  }
  if (test_sim_open(&s, &sc, NULL, 0, &t) != 0) {
    fprintf(stderr, "%s\n", t.e.msg);
    CHECK(0);
    return;
  }
  CHECK(sim_run_for(&s, 0, 1, &res, &e) == 0);
  double late_before = 0.0, late_after = 0.0;
  for (size_t k = 0; k < res.n_rows; k++) {
    double t_s = res.rows[k].t_s, err = fabs(res.rows[k].pitch_deg - res.rows[k].pitch_ref_deg);
    if (t_s > 11.0 && t_s < 15.0) late_before = fmax(late_before, err);
    if (t_s > 15.0) late_after = fmax(late_after, err);
  }
  CHECK(late_before < 0.1);                       /* settled within a tenth of the step */
  CHECK(res.diverged || late_after > 10.0 * late_before); /* grows after the pickup */
  sim_result_free(&res);
  sim_close(&s);
  test_ctx_close(&t);
}

static void offset_payload(void) {
  /* a body of 30 kg with a diagonal inertia and a 5 kg payload at (0.1, 0.05, -0.1) with its own
   * moments: MuJoCo's principal form must give back the parallel-axis matrix */
  mjModel* m = NULL;
  char err[256];
  m = mj_loadXML(MMC_SOURCE_DIR "/models/mmc_quad.xml", NULL, err, sizeof err);
  CHECK(m != NULL);
  if (!m) return;
  int b = mj_name2id(m, mjOBJ_BODY, "vehicle");
  sim_payload_cfg c = {.mass_kg = 5.0, .inertia_kgm2 = {0.02, 0.03, 0.04}};
  double cp[3] = {0.1, 0.05, -0.1}, mass, ipos[3], inertia[3], iquat[4], R[9];
  sim_payload_combine(m, b, &c, cp, &mass, ipos, inertia, iquat);
  mju_quat2Mat(R, iquat);
  double mb = m->body_mass[b], com[3], want[9] = {0};
  const double* I0 = m->body_inertia + 3 * b;
  for (int k = 0; k < 3; k++) com[k] = (mb * m->body_ipos[3 * b + k] + 5.0 * cp[k]) / (mb + 5.0);
  double db[3], dp[3];
  for (int k = 0; k < 3; k++) {
    db[k] = m->body_ipos[3 * b + k] - com[k];
    dp[k] = cp[k] - com[k];
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double bb = db[0] * db[0] + db[1] * db[1] + db[2] * db[2], pp = dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2];
      want[3 * i + j] = (i == j ? I0[i] + c.inertia_kgm2[i] : 0.0) + mb * ((i == j ? bb : 0.0) - db[i] * db[j]) +
                        5.0 * ((i == j ? pp : 0.0) - dp[i] * dp[j]);
    }
  CHECK_REL(mass, mb + 5.0, 1e-15);
  for (int k = 0; k < 3; k++) CHECK_NEAR(ipos[k], com[k], 1e-15);
  CHECK(fabs(want[1]) > 0.01); /* products of inertia: the eigen path is taken */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double got = 0.0;
      for (int k = 0; k < 3; k++) got += R[3 * i + k] * inertia[k] * R[3 * j + k];
      CHECK_NEAR(got, want[3 * i + j], 1e-12); /* GSL's eigensolver to rounding */
    }
  mj_deleteModel(m);
}

static void bad_blocks(const char* dir) {
  static sim_scenario sc;
  struct {
    const char* rest;
    const char* fragment;
  } bad[] = {
      {"payload: {mass_kg: 0, pickup_s: 1}\n", "payload.mass_kg"},
      {"payload: {mass_kg: 5}\n", "pickup_s"},
      {"payload: {mass_kg: 5, pickup_s: 10, release_s: 5}\n", "payload.release_s = 5 must be later than pickup_s"},
      {"payload: {mass_kg: 5, pickup_s: 1, inertia_kgm2: [1, 1, 3]}\n", "breaks the triangle rule"},
      {"payload: {mass_kg: 5, pickup_s: 1, cog_m: [0, 0]}\n", "lists of 3"},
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
}

int main(void) {
  char dir[] = "/tmp/sim_payload_test_XXXXXX";
  if (!mkdtemp(dir)) return 2;
  mass_and_phases(dir);
  offset_payload();
  bad_blocks(dir);
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) return 2;
  return TEST_SUMMARY();
}
