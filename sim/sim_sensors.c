#include "sim_sensors.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "mmc_yaml.h"
#include "sim.h"
#include "sim_modules.h"

double sim_sensors_gauss(sim_sensors* s) { return mmc_rng_gauss(&s->rng); }

void sim_sensors_init(sim_sensors* s, const sim_sensors_cfg* cfg) {
  s->cfg = *cfg;
  sim_sensors_reset(s);
}

void sim_sensors_reset(sim_sensors* s) {
  mmc_rng_seed(&s->rng, s->cfg.seed);
  mmc_rng_seed(&s->rng_nav, s->cfg.seed ^ UINT64_C(0x6e61762d6e6f6973)); /* another stream of the same seed */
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

void sim_sensors_nav_step(sim_sensors* s, const double pos_w_m[3], const double vel_w_m_s[3], double pos_meas_m[3],
                          double vel_meas_m_s[3]) {
  const sim_sensors_cfg* c = &s->cfg;
  for (int k = 0; k < 3; k++) {
    double n_pos = mmc_rng_gauss(&s->rng_nav), n_vel = mmc_rng_gauss(&s->rng_nav);
    pos_meas_m[k] = pos_w_m[k] + c->pos_noise_m * n_pos;
    vel_meas_m_s[k] = vel_w_m_s[k] + c->vel_noise_m_s * n_vel;
  }
}

/* ---- the sensors: block ---- */

typedef struct yaml_sensors {
  char* gyro_noise_rad_s;
  char** gyro_bias_rad_s;
  unsigned gyro_bias_rad_s_count;
  char* att_noise_rad;
  char** att_bias_rad;
  unsigned att_bias_rad_count;
  char* vib_gain;
  char* vib_freq_hz;
  char* pos_noise_m;
  char* vel_noise_m_s;
} yaml_sensors;

#define STR_OPT(key, member) MMC_YAML_STR_OPT(key, yaml_sensors, member)
#define STR_SEQ(key, member) MMC_YAML_STR_LIST(key, 0, yaml_sensors, member, 1, 32)

static const cyaml_schema_field_t k_fields[] = {
    STR_OPT("gyro_noise_rad_s", gyro_noise_rad_s), STR_SEQ("gyro_bias_rad_s", gyro_bias_rad_s),
    STR_OPT("att_noise_rad", att_noise_rad),       STR_SEQ("att_bias_rad", att_bias_rad),
    STR_OPT("vib_gain", vib_gain),                 STR_OPT("vib_freq_hz", vib_freq_hz),
    STR_OPT("pos_noise_m", pos_noise_m),           STR_OPT("vel_noise_m_s", vel_noise_m_s),
    CYAML_FIELD_END};

static const mmc_num_rule k_noise = {0.0, 10.0, 0, 0, "(rad, rad/s or (rad/s)/(m/s^2))"};
static const mmc_num_rule k_bias = {-1.0, 1.0, 0, 0, "(rad or rad/s)"};
static const mmc_num_rule k_pos = {0.0, 1.0e6, 1, 0, ""};
static const mmc_num_rule k_nav = {0.0, 10.0, 0, 0, "(m or m/s)"};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  sim_sensors_cfg* o = cfg;
  memset(o, 0, sizeof *o);
  o->seed = sc->seed;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  const yaml_sensors* v = raw;
  sim_sensors_cfg* o = cfg;
  const char* b = "sensors";
  int nb = 0, na = 0;
  (void)sc;
  if (mmc_yaml_opt_number(d, b, "gyro_noise_rad_s", v->gyro_noise_rad_s, &k_noise, &o->gyro_noise_rad_s, err, errsz) ||
      mmc_yaml_opt_list(d, b, "gyro_bias_rad_s", v->gyro_bias_rad_s, v->gyro_bias_rad_s_count, &k_bias,
                        o->gyro_bias_rad_s, &nb, err, errsz) ||
      mmc_yaml_opt_number(d, b, "att_noise_rad", v->att_noise_rad, &k_noise, &o->att_noise_rad, err, errsz) ||
      mmc_yaml_opt_list(d, b, "att_bias_rad", v->att_bias_rad, v->att_bias_rad_count, &k_bias, o->att_bias_rad, &na,
                        err, errsz) ||
      mmc_yaml_opt_number(d, b, "vib_gain", v->vib_gain, &k_noise, &o->vib_gain_rad_s_per_m_s2, err, errsz) ||
      mmc_yaml_opt_number(d, b, "vib_freq_hz", v->vib_freq_hz, &k_pos, &o->vib_freq_hz, err, errsz) ||
      mmc_yaml_opt_number(d, b, "pos_noise_m", v->pos_noise_m, &k_nav, &o->pos_noise_m, err, errsz) ||
      mmc_yaml_opt_number(d, b, "vel_noise_m_s", v->vel_noise_m_s, &k_nav, &o->vel_noise_m_s, err, errsz))
    return -1;
  if ((v->gyro_bias_rad_s && nb != 3) || (v->att_bias_rad && na != 3))
    return mmc_yaml_fail(d, mmc_yaml_key_line(d->text, b, 0, 1), err, errsz,
                         "sensors: gyro_bias_rad_s and att_bias_rad are lists of 3 (roll, pitch, yaw)");
  return 0;
}

const sim_block sim_sensors_block =
    SIM_BLOCK("sensors", k_fields, yaml_sensors, sim_sensors_cfg, block_defaults, block_convert,
              "  sensors: {att_noise_rad: 0.0005, att_bias_rad: [0, 0, 0], gyro_noise_rad_s: 0.005,\n"
              "            gyro_bias_rad_s: [0, 0, 0], vib_gain: 0.003, vib_freq_hz: 25,\n"
              "            pos_noise_m: 0.02, vel_noise_m_s: 0.01}\n"
              "    any kind: seeded noise, bias, and a rate vibration driven by the masses' acceleration\n"
              "    in what the controller measures, white noise on the position and velocity the position\n"
              "    and height loops see (the log keeps the truth)\n");

/* ---- the sensors module (sim_modules.h): the sensors between the state and the controller ---- */

static int module_before_control(void* ctx, sim* s, const sim_tick_info* tk, ctl_flight_input* in, mmc_err* e) {
  (void)s;
  (void)e;
  sim_sensors* sen = ctx;
  sim_sensors_step(sen, tk->st->euler_rad, tk->st->rate_b_rad_s, tk->st->mass_vel_m_s, in->euler_rad,
                   in->rate_b_rad_s);
  if (sen->cfg.pos_noise_m > 0.0 || sen->cfg.vel_noise_m_s > 0.0) {
    sim_sensors_nav_step(sen, tk->st->pos_w_m, tk->st->vel_w_m_s, in->pos_w_m, in->vel_w_m_s);
    in->height_m = in->pos_w_m[2];
    in->vz_m_s = in->vel_w_m_s[2];
  }
  return 0;
}

static void module_reset(void* ctx, sim* s) {
  (void)s;
  sim_sensors_reset(ctx); /* same seed, same noise */
}

static int module_attach(sim* s, const void* cfg, mmc_err* e) {
  sim_sensors* sen = malloc(sizeof *sen);
  if (!sen) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the sensors");
  sim_sensors_cfg c = *(const sim_sensors_cfg*)cfg;
  c.T_s = s->p.T_s;
  c.seed = s->sc->seed;
  sim_sensors_init(sen, &c);
  sim_hooks h = {.name = "sensors", .ctx = sen, .before_control = module_before_control, .reset = module_reset,
                 .close = free};
  if (sim_hook_add(s, &h, e) == 0) return 0;
  free(sen);
  return -1;
}

const sim_module sim_module_sensors = {.block = &sim_sensors_block, .attach = module_attach};
