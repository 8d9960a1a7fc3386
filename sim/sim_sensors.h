/* sim_sensors: the measured attitude and body rates the controller sees, seeded.
 *
 * Per controller tick (every T_s), for each axis a (roll, pitch, yaw):
 *   attitude_meas[a] = attitude[a] + att_bias[a] + att_noise * n1
 *   rate_meas[a]     = rate[a] + gyro_bias[a] + gyro_noise * n2 + vib[a]
 *   vib[a]           = vib_gain * A_a * sin(2 pi vib_freq t + phase_a)
 * n1, n2 independent standard normal samples (splitmix64 + Box-Muller, so a seed gives the same
 * sequence on every machine: same seed, same log); phase_a uniform in [0, 2 pi), drawn at reset.
 * A_a is the magnitude of the acceleration of the masses that drive axis a, estimated from their
 * speeds tick to tick: roll |a_2| + |a_4|, pitch |a_1| + |a_3|, yaw the mean of both.  So a testbed
 * whose masses move hard reads a vibrating gyro (the paper's noisy rate signal, MODEL.md section 4)
 * and the rate low-pass T_f has something real to remove; masses at rest add no vibration.
 * The navigation solution the position and height loops see (GNSS/INS-like), per tick and world axis:
 *   pos_meas[k] = pos[k] + pos_noise * n3,   vel_meas[k] = vel[k] + vel_noise * n4
 * (z of both also the measured height and climb rate), from a second generator of its own (seeded
 * from the same seed: turning it on leaves the attitude and gyro noise sequences as they were).
 * All zero: the sensors pass the truth through.  Pure C, no allocation.
 *
 * The scenario block (any kind; seeded by the scenario's seed:):
 *   sensors: {gyro_noise_rad_s: 0.005, gyro_bias_rad_s: [0, 0, 0], att_noise_rad: 0.0005,
 *             att_bias_rad: [0, 0, 0], vib_gain: 0.002, vib_freq_hz: 25,
 *             pos_noise_m: 0.02, vel_noise_m_s: 0.01}
 * With the block the simulation puts the sensors between the state and the controller (a
 * before-control hook, sim.h); without it the controller sees the truth. */
#ifndef SIM_SENSORS_H
#define SIM_SENSORS_H

#include <stdint.h>

#include "mmc_rng.h"
#include "sim_scenario.h"

typedef struct sim_sensors_cfg {
  double T_s;                     /* sample time (controller tick), s, > 0 */
  double gyro_noise_rad_s;        /* white-noise standard deviation of each rate sample, rad/s */
  double gyro_bias_rad_s[3];      /* constant rate bias per axis, rad/s */
  double att_noise_rad;           /* white-noise standard deviation of each attitude sample, rad */
  double att_bias_rad[3];         /* constant attitude bias per axis, rad */
  double vib_gain_rad_s_per_m_s2; /* vibration amplitude per unit mass acceleration, (rad/s)/(m/s^2) */
  double vib_freq_hz;             /* vibration frequency, Hz (keep below 1 / (2 T_s)) */
  double pos_noise_m;             /* white-noise standard deviation of each position sample, m */
  double vel_noise_m_s;           /* white-noise standard deviation of each velocity sample, m/s */
  uint64_t seed;                  /* noise seed */
} sim_sensors_cfg;

typedef struct sim_sensors {
  sim_sensors_cfg cfg;
  mmc_rng rng;              /* the noise generator (util/mmc_rng.h), seeded by cfg.seed */
  mmc_rng rng_nav;          /* the navigation noise's own generator (seeded from cfg.seed) */
  double phase_rad[3];      /* vibration phase per axis */
  double mass_vel_prev[4];  /* mass speeds at the previous tick, m/s */
  double mass_acc[4];       /* their estimated accelerations, m/s^2 */
  double t_s;               /* time of the next sample */
  int primed;               /* 0 until the first sample (no acceleration estimate yet) */
} sim_sensors;

void sim_sensors_init(sim_sensors* s, const sim_sensors_cfg* cfg); /* reset included */
void sim_sensors_reset(sim_sensors* s);                            /* reseeds, keeps cfg */

/* One sample.  euler_rad / rate_b_rad_s: truth (roll, pitch, yaw); mass_vel_m_s: x1', y2', x3', y4'
 * (may be NULL: no vibration).  Writes the measurements (may alias the inputs). */
void sim_sensors_step(sim_sensors* s, const double euler_rad[3], const double rate_b_rad_s[3],
                      const double mass_vel_m_s[4], double euler_meas_rad[3], double rate_meas_rad_s[3]);

/* One navigation sample: pos_w_m / vel_w_m_s truth (world x, y, z) to the measurements (may alias). */
void sim_sensors_nav_step(sim_sensors* s, const double pos_w_m[3], const double vel_w_m_s[3], double pos_meas_m[3],
                          double vel_meas_m_s[3]);

/* A standard normal sample from the sensors' generator (exposed for tests and experiments). */
double sim_sensors_gauss(sim_sensors* s);

/* The sensors: block of a scenario (sim_scenario.h); its configuration is a sim_sensors_cfg (T_s set
 * when a run opens, seed = the scenario's seed:). */
extern const sim_block sim_sensors_block;

#endif
