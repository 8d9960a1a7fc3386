#include "sim_sensors.h"

#include <math.h>
#include <string.h>

#include "mmc_units.h"

double sim_sensors_gauss(sim_sensors* s) { return mmc_rng_gauss(&s->rng); }

void sim_sensors_init(sim_sensors* s, const sim_sensors_cfg* cfg) {
  s->cfg = *cfg;
  sim_sensors_reset(s);
}

void sim_sensors_reset(sim_sensors* s) {
  mmc_rng_seed(&s->rng, s->cfg.seed);
  for (int a = 0; a < 3; a++) s->phase_rad[a] = MMC_TWO_PI * mmc_rng_uniform(&s->rng);
  memset(s->mass_vel_prev, 0, sizeof s->mass_vel_prev);
  memset(s->mass_acc, 0, sizeof s->mass_acc);
  s->t_s = 0.0;
  s->primed = 0;
}

void sim_sensors_step(sim_sensors* s, const double euler_rad[3], const double rate_b_rad_s[3],
                      const double mass_vel_m_s[4], double euler_meas_rad[3], double rate_meas_rad_s[3]) {
  const sim_sensors_cfg* c = &s->cfg;
  if (mass_vel_m_s) {
    for (int j = 0; j < 4; j++) {
      s->mass_acc[j] = s->primed ? (mass_vel_m_s[j] - s->mass_vel_prev[j]) / c->T_s : 0.0;
      s->mass_vel_prev[j] = mass_vel_m_s[j];
    }
    s->primed = 1;
  }
  double drive[3];
  drive[0] = fabs(s->mass_acc[1]) + fabs(s->mass_acc[3]); /* roll: masses 2, 4 */
  drive[1] = fabs(s->mass_acc[0]) + fabs(s->mass_acc[2]); /* pitch: masses 1, 3 */
  drive[2] = 0.5 * (drive[0] + drive[1]);
  for (int a = 0; a < 3; a++) {
    /* draw both samples every tick whatever the gains, so one noise source never shifts another's
     * sequence (a scenario that turns gyro noise off keeps its attitude noise) */
    double n_att = sim_sensors_gauss(s), n_gyro = sim_sensors_gauss(s);
    double vib = c->vib_gain_rad_s_per_m_s2 * drive[a] * sin(MMC_TWO_PI * c->vib_freq_hz * s->t_s + s->phase_rad[a]);
    double e = euler_rad[a], r = rate_b_rad_s[a];
    euler_meas_rad[a] = e + c->att_bias_rad[a] + c->att_noise_rad * n_att;
    rate_meas_rad_s[a] = r + c->gyro_bias_rad_s[a] + c->gyro_noise_rad_s * n_gyro + vib;
  }
  s->t_s += c->T_s;
}
