/* The seeded sensor model (sim/sim_sensors.h).
 *  - same seed, same samples; another seed, other samples;
 *  - zero configuration passes the truth through exactly;
 *  - white noise: sample mean and standard deviation of 20000 samples within their statistical
 *    tolerances (mean: 5 sigma / sqrt(n); std: 5 sigma / sqrt(2 n));
 *  - bias adds exactly;
 *  - navigation noise: mean and standard deviation of position and velocity samples within the same
 *    statistical tolerances, and turning it on leaves the attitude and gyro sequence of a seed as it was;
 *  - vibration: zero while the masses do not accelerate; with mass 1 and 3 accelerating at a m/s^2 the
 *    pitch rate's vibration has amplitude vib_gain * 2a (its RMS = amplitude / sqrt 2 over whole
 *    periods) and the roll rate (masses 2, 4) none;
 *  - the scenario's sensors: and identify: blocks: values parsed, bad ones rejected naming the field. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "exp.h"
#include "exp_ident.h"
#include "sim_scenario.h"
#include "sim_sensors.h"
#include "test_util.h"

int main(void) {
  sim_sensors_cfg c;
  memset(&c, 0, sizeof c);
  c.T_s = 0.01;
  sim_sensors s, s2;
  double e0[3] = {0.1, -0.2, 0.3}, w0[3] = {1, 2, 3}, e[3], w[3], mv[4] = {0, 0, 0, 0};
  sim_sensors_init(&s, &c);
  sim_sensors_step(&s, e0, w0, mv, e, w);
  for (int a = 0; a < 3; a++) CHECK(e[a] == e0[a] && w[a] == w0[a]);

  c.gyro_noise_rad_s = 0.05;
  c.att_noise_rad = 0.01;
  c.seed = 42;
  sim_sensors_init(&s, &c);
  sim_sensors_init(&s2, &c);
  int same = 1;
  const int n = 20000;
  double sum = 0, sq = 0, suma = 0, sqa = 0;
  for (int k = 0; k < n; k++) {
    double ea[3], wa[3];
    sim_sensors_step(&s, e0, w0, mv, e, w);
    sim_sensors_step(&s2, e0, w0, mv, ea, wa);
    for (int a = 0; a < 3; a++) same &= e[a] == ea[a] && w[a] == wa[a];
    sum += w[1] - w0[1];
    sq += (w[1] - w0[1]) * (w[1] - w0[1]);
    suma += e[0] - e0[0];
    sqa += (e[0] - e0[0]) * (e[0] - e0[0]);
  }
  CHECK(same);
  CHECK_NEAR(sum / n, 0.0, 5 * 0.05 / sqrt(n));
  CHECK_NEAR(sqrt(sq / n), 0.05, 5 * 0.05 / sqrt(2.0 * n));
  CHECK_NEAR(suma / n, 0.0, 5 * 0.01 / sqrt(n));
  CHECK_NEAR(sqrt(sqa / n), 0.01, 5 * 0.01 / sqrt(2.0 * n));
  /* another seed: another sequence */
  c.seed = 43;
  sim_sensors_init(&s2, &c);
  sim_sensors_reset(&s);
  s.cfg.seed = 42;
  sim_sensors_reset(&s);
  double ea[3], wa[3];
  sim_sensors_step(&s, e0, w0, mv, e, w);
  sim_sensors_step(&s2, e0, w0, mv, ea, wa);
  CHECK(e[0] != ea[0]);

  /* navigation noise: its own stream */
  memset(&c, 0, sizeof c);
  c.T_s = 0.01;
  c.att_noise_rad = 0.01;
  c.seed = 42;
  sim_sensors_init(&s2, &c); /* attitude noise only */
  c.pos_noise_m = 0.02;
  c.vel_noise_m_s = 0.05;
  sim_sensors_init(&s, &c);
  double p0[3] = {1, -2, 5}, v0[3] = {0.5, 0, -0.1}, pm[3], vm[3];
  double psum = 0, psq = 0, vsum = 0, vsq = 0;
  int att_same = 1;
  for (int k = 0; k < n; k++) {
    sim_sensors_step(&s, e0, w0, mv, e, w);
    sim_sensors_nav_step(&s, p0, v0, pm, vm);
    sim_sensors_step(&s2, e0, w0, mv, ea, wa);
    for (int a = 0; a < 3; a++) att_same &= e[a] == ea[a] && w[a] == wa[a];
    psum += pm[2] - p0[2];
    psq += (pm[2] - p0[2]) * (pm[2] - p0[2]);
    vsum += vm[0] - v0[0];
    vsq += (vm[0] - v0[0]) * (vm[0] - v0[0]);
  }
  CHECK(att_same);
  CHECK_NEAR(psum / n, 0.0, 5 * 0.02 / sqrt(n));
  CHECK_NEAR(sqrt(psq / n), 0.02, 5 * 0.02 / sqrt(2.0 * n));
  CHECK_NEAR(vsum / n, 0.0, 5 * 0.05 / sqrt(n));
  CHECK_NEAR(sqrt(vsq / n), 0.05, 5 * 0.05 / sqrt(2.0 * n));

  /* bias */
  memset(&c, 0, sizeof c);
  c.T_s = 0.01;
  c.gyro_bias_rad_s[2] = 0.02;
  c.att_bias_rad[1] = -0.01;
  sim_sensors_init(&s, &c);
  sim_sensors_step(&s, e0, w0, mv, e, w);
  CHECK(w[2] == w0[2] + 0.02 && e[1] == e0[1] - 0.01 && w[0] == w0[0]);

  /* vibration: masses 1, 3 accelerate at 3 m/s^2 (speed + 0.03 m/s per tick) */
  memset(&c, 0, sizeof c);
  c.T_s = 0.01;
  c.vib_gain_rad_s_per_m_s2 = 0.01;
  c.vib_freq_hz = 12.5; /* 8 samples per period */
  c.seed = 3;
  sim_sensors_init(&s, &c);
  sim_sensors_step(&s, e0, w0, mv, e, w);
  CHECK(w[0] == w0[0] && w[1] == w0[1]); /* at rest: nothing */
  double rms = 0, roll = 0;
  const int np = 800; /* 100 whole periods */
  for (int k = 0; k < np; k++) {
    mv[0] += 0.03;
    mv[2] += 0.03;
    sim_sensors_step(&s, e0, w0, mv, e, w);
    rms += (w[1] - w0[1]) * (w[1] - w0[1]);
    roll += fabs(w[0] - w0[0]);
  }
  /* amplitude 0.01 * (3 + 3) = 0.06 rad/s; RMS of a sinusoid sampled 8 times per period over whole
   * periods is exactly amplitude / sqrt 2 (up to rounding) */
  CHECK_NEAR(sqrt(rms / np), 0.06 / sqrt(2.0), 1e-6); /* the speed sums round at 1e-15 */
  CHECK(roll == 0.0);

  /* the scenario blocks */
  char path[] = "/tmp/mmc_sensors_scn_XXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0);
  close(fd);
  static sim_scenario sc;
  mmc_err err;
  const char* head = "kind: gimbal_steps\nmodel: m.xml\nduration_s: 1\ntimestep_s: 0.001\ncontroller: mmc\nseed: 9\n";
  struct { const char* block; int ok; const char* needle; } cases[] = {
      {"sensors: {att_noise_rad: 0.001, gyro_bias_rad_s: [0.1, 0.2, 0.3], vib_gain: 0.5, vib_freq_hz: 20}\n"
       "identify: {runs: 3, window_s: 0.5, step_m: 0.05}\n", 1, NULL},
      {"sensors: {gyro_bias_rad_s: [0.1, 0.2]}\n", 0, "lists of 3"},
      {"sensors: {att_noise_rad: -1}\n", 0, "att_noise_rad"},
      {"sensors: {vib_freq_hz: 3x}\n", 0, "vib_freq_hz"},
      {"sensors: {pos_noise_m: -0.1}\n", 0, "pos_noise_m"},
      {"sensors: {vel_noise_m_s: 20}\n", 0, "vel_noise_m_s"},
      {"identify: {runs: 0}\n", 0, "identify.runs"},
      {"sensors: {gyro_nosie_rad_s: 1}\n", 0, "gyro_noise_rad_s"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    FILE* f = fopen(path, "w");
    fprintf(f, "%s%s", head, cases[i].block);
    fclose(f);
    int rc = exp_scenario_load(path, &sc, &err);
    if (cases[i].ok) {
      if (rc) fprintf(stderr, "%s\n", err.msg);
      int sensors_on = 0, ident_on = 0;
      const sim_sensors_cfg* sens = rc == 0 ? sim_scenario_block(&sc, &sim_sensors_block, &sensors_on) : NULL;
      const exp_ident_block_cfg* ident = rc == 0 ? sim_scenario_block(&sc, &exp_ident_block, &ident_on) : NULL;
      CHECK(rc == 0 && sensors_on == 1 && !strcmp(sc.kind_name, "gimbal_steps") &&
            exp_kind_of(&sc) == exp_kind_find("gimbal_steps"));
      CHECK(sens != NULL && ident != NULL && ident_on == 1);
      if (!sens || !ident) continue;
      CHECK(sens->att_noise_rad == 0.001 && sens->gyro_bias_rad_s[2] == 0.3);
      CHECK(sens->vib_gain_rad_s_per_m_s2 == 0.5 && sens->vib_freq_hz == 20 && sens->seed == 9);
      CHECK(ident->runs == 3 && ident->window_s == 0.5 && ident->step_m == 0.05 && ident->hold_s == 1.0);
    } else {
      CHECK(rc != 0);
      if (rc && !strstr(err.msg, cases[i].needle))
        fprintf(stderr, "case %zu: '%s' lacks '%s'\n", i, err.msg, cases[i].needle);
      CHECK(rc != 0 && strstr(err.msg, cases[i].needle) != NULL);
    }
  }
  remove(path);
  return TEST_SUMMARY();
}
