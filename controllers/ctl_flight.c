#include "ctl_flight.h"
#include "ctl_law.h"

#include <math.h>

/* Bounds chosen for the nominal vehicle (see ctl_flight.h for the check). */
static const double k_domega_yaw_max_rad_s = 60.0;
static const double k_domega_att_max_rad_s = 100.0;
static const double k_tilt_cos_min = 0.5;
static const double k_T_d_vz_in_T_s = 5.0; /* D-term filter: 5 samples */
/* The adaptive mode's estimator (ctl_adapt.h, docs/MODEL.md section 5): filter bandwidth, forgetting
 * (a memory of 1 / (1 - lambda) = 200 updates, 2 s of excited flight), covariance at the start and its
 * bound (the regressors are centimetres: P ~ 1e4 lets one excited second move the estimate), the
 * least regressor that teaches (2 cm: the masses' jitter under gyro noise, about 1 cm, is correlated
 * with the noise in the regression's output through the loop and would bias it), the schedule's
 * bounds and lag. */
static const double k_adapt_w_f_rad_s = 10.0;
static const double k_adapt_lambda = 0.995;
static const double k_adapt_p0 = 1.0e3, k_adapt_p_max = 1.0e5;
static const double k_adapt_phi_min_m = 2.0e-2;
static const double k_adapt_kp_lo = 0.2, k_adapt_kp_hi = 2.0;
static const double k_adapt_T_k_s = 0.2;

void ctl_flight_cfg_from_params(const mmc_params* p, ctl_att_mode mode, ctl_flight_cfg* cfg) {
  ctl_flight_cfg c = {0};
  c.mode = mode;
  c.T_s = p->T_s;
  if (mode == CTL_ATT_ROTOR) {
    c.Kp_out = p->Kp_out_rotor;
    c.Kp_in = p->Kp_in_rotor;
    c.Ki_out = 0.0;
    c.T_f = 0.0;
  } else {
    c.Kp_out = p->Kp_out;
    c.Kp_in = p->Kp_in;
    c.Ki_out = p->Ki_out;
    c.T_f = p->T_f;
  }
  c.u_max_m = p->dl;
  c.domega_att_max_rad_s = k_domega_att_max_rad_s;
  c.Kp_z = p->Kp_z;
  c.Ki_z = p->Ki_z;
  c.Kd_z = p->Kd_z;
  c.Kp_vz = p->Kp_vz;
  c.Ki_vz = p->Ki_vz;
  c.Kd_vz = p->Kd_vz;
  c.vz_max_m_s = p->vz_max;
  c.Kp_yaw = p->Kp_yaw;
  c.Kd_yaw = p->Kd_yaw;
  c.Kp_yaw_rate = p->Kp_yaw_rate;
  c.domega_yaw_max_rad_s = k_domega_yaw_max_rad_s;
  c.omega_hover_rad_s = mmc_params_hover_omega(p);
  c.omega_max_rad_s = p->omega_max;
  c.height_enabled = 1;
  c.yaw_enabled = 1;
  /* the collective correction gets what the other differentials leave of the
   * rotor speed range around hover, on both sides */
  double att = (mode == CTL_ATT_ROTOR || mode == CTL_ATT_HYBRID) ? c.domega_att_max_rad_s : 0.0;
  double up = c.omega_max_rad_s - c.omega_hover_rad_s - c.domega_yaw_max_rad_s - att;
  double down = c.omega_hover_rad_s - c.domega_yaw_max_rad_s - att;
  double d = up < down ? up : down;
  c.domega_z_max_rad_s = p->domega_z_max > 0.0 ? p->domega_z_max : d > 0.0 ? d : 0.0;
  c.T_d_vz_s = k_T_d_vz_in_T_s * p->T_s;
  c.tilt_cos_min = k_tilt_cos_min;
  c.position_enabled = 0;
  c.position = (ctl_position_cfg){.Kp_xy = p->Kp_xy,
                                  .Kp_vxy = p->Kp_vxy,
                                  .Ki_vxy = p->Ki_vxy,
                                  .v_max_m_s = p->v_xy_max,
                                  .tilt_max_rad = p->tilt_max,
                                  .g = p->g,
                                  .T_s = p->T_s};
  for (int ax = 0; ax < 2; ax++) {
    double mu = p->m / p->M;
    c.adapt[ax] = (ctl_adapt_cfg){.T_s = p->T_s,
                                  .m = p->m,
                                  .g = p->g,
                                  .I0_kgm2 = ax == 0 ? p->I_xx : p->I_yy,
                                  .z0_m = (1.0 - 4.0 * mu) * p->z_m,
                                  .w_s_rad_s = p->omega_mm / sqrt(1.0 - 2.0 * mu),
                                  .w_f_rad_s = k_adapt_w_f_rad_s,
                                  .lambda = k_adapt_lambda,
                                  .p0 = k_adapt_p0,
                                  .p_max = k_adapt_p_max,
                                  .phi_min = k_adapt_phi_min_m,
                                  .Kp_in0 = c.Kp_in,
                                  .kp_lo = k_adapt_kp_lo,
                                  .kp_hi = k_adapt_kp_hi,
                                  .T_k_s = k_adapt_T_k_s};
  }
  c.K_o = mode == CTL_ATT_HYBRID ? mmc_params_mass_rotor_ratio(p) : 0.0;
  c.K_h = p->omega_h * c.K_o;
  *cfg = c;
}

void ctl_flight_init(ctl_flight* c, const ctl_flight_cfg* cfg) {
  c->mode = cfg->mode;
  c->height_enabled = cfg->height_enabled != 0;
  c->yaw_enabled = cfg->yaw_enabled != 0;
  c->position_enabled = cfg->position_enabled != 0;
  ctl_position_init(&c->position, &cfg->position);
  const int rotor = cfg->mode == CTL_ATT_ROTOR;
  ctl_attitude_cfg ac = {.Kp_out = cfg->Kp_out,
                         .Ki_out = cfg->Ki_out,
                         .Kp_in = cfg->Kp_in,
                         .T_f_s = cfg->T_f,
                         .u_max = rotor ? cfg->domega_att_max_rad_s : cfg->u_max_m,
                         .T_s = cfg->T_s};
  ctl_attitude_init(&c->att[0], &ac);
  ctl_attitude_init(&c->att[1], &ac);
  ctl_height_cfg hc = {.Kp_z = cfg->Kp_z,
                       .Ki_z = cfg->Ki_z,
                       .Kd_z = cfg->Kd_z,
                       .Kp_vz = cfg->Kp_vz,
                       .Ki_vz = cfg->Ki_vz,
                       .Kd_vz = cfg->Kd_vz,
                       .T_d_s = cfg->T_d_vz_s,
                       .vz_max_m_s = cfg->vz_max_m_s,
                       .domega_max_rad_s = cfg->domega_z_max_rad_s,
                       .omega_hover_rad_s = cfg->omega_hover_rad_s,
                       .tilt_cos_min = cfg->tilt_cos_min,
                       .T_s = cfg->T_s};
  ctl_height_init(&c->height, &hc);
  ctl_yaw_cfg yc = {.Kp_yaw = cfg->Kp_yaw,
                    .Kd_yaw = cfg->Kd_yaw,
                    .Kp_yaw_rate = cfg->Kp_yaw_rate,
                    .domega_max_rad_s = cfg->domega_yaw_max_rad_s};
  ctl_yaw_init(&c->yaw, &yc);
  ctl_mixer_cfg mc = {.rotor_attitude = rotor, .omega_max_rad_s = cfg->omega_max_rad_s};
  ctl_mixer_init(&c->mixer, &mc);
  ctl_hybrid_cfg yh = {.K_h = cfg->K_h, .K_o = cfg->K_o, .domega_max_rad_s = cfg->domega_att_max_rad_s, .T_s = cfg->T_s};
  ctl_hybrid_init(&c->hybrid[0], &yh);
  ctl_hybrid_init(&c->hybrid[1], &yh);
  ctl_adapt_init(&c->adapt[0], &cfg->adapt[0]);
  ctl_adapt_init(&c->adapt[1], &cfg->adapt[1]);
  ctl_flight_reset(c);
}

void ctl_flight_reset(ctl_flight* c) {
  ctl_attitude_reset(&c->att[0]);
  ctl_attitude_reset(&c->att[1]);
  ctl_height_reset(&c->height);
  ctl_yaw_reset(&c->yaw);
  ctl_position_reset(&c->position);
  ctl_mixer_reset(&c->mixer);
  ctl_hybrid_reset(&c->hybrid[0]);
  ctl_hybrid_reset(&c->hybrid[1]);
  ctl_adapt_reset(&c->adapt[0]);
  ctl_adapt_reset(&c->adapt[1]);
  if (c->mode == CTL_ATT_ADAPTIVE)
    for (int ax = 0; ax < 2; ax++) ctl_attitude_set_Kp_in(&c->att[ax], c->adapt[ax].Kp_in);
}

void ctl_flight_step(ctl_flight* c, const ctl_flight_input* in, ctl_flight_output* out) {
  ctl_mixer_input mi;
  double att_ref[2] = {in->ref_euler_rad[0], in->ref_euler_rad[1]};
  if (c->position_enabled) {
    ctl_position_step(&c->position, in->pos_w_m, in->vel_w_m_s, in->ref_xy_m, in->ref_vel_xy_m_s,
                      in->ref_acc_xy_m_s2, in->euler_rad[2], att_ref);
    for (int i = 0; i < 2; i++) {
      out->euler_ref_rad[i] = att_ref[i];
      out->vel_ref_xy_m_s[i] = c->position.vel_ref_m_s[i];
    }
  } else {
    for (int i = 0; i < 2; i++) out->euler_ref_rad[i] = out->vel_ref_xy_m_s[i] = 0.0;
  }
  if (c->mode == CTL_ATT_ADAPTIVE) {
    double x[2] = {-0.5 * (in->mass_pos_m[1] + in->mass_pos_m[3]), 0.5 * (in->mass_pos_m[0] + in->mass_pos_m[2])};
    for (int ax = 0; ax < 2; ax++)
      ctl_attitude_set_Kp_in(&c->att[ax], ctl_adapt_step(&c->adapt[ax], in->rate_b_rad_s[ax], x[ax]));
  }
  for (int ax = 0; ax < 2; ax++) {
    out->u_att[ax] = ctl_attitude_step(&c->att[ax], att_ref[ax], in->euler_rad[ax],
                                       in->rate_b_rad_s[ax], in->u_att_add[ax]);
    out->rate_ref_rad_s[ax] = c->att[ax].rate_ref_rad_s;
  }
  mi.u_phi = out->u_att[0];
  mi.u_theta = out->u_att[1];
  for (int ax = 0; ax < 2; ax++)
    out->domega_att_rad_s[ax] = c->mode == CTL_ATT_HYBRID ? ctl_hybrid_step(&c->hybrid[ax], out->u_att[ax], c->att[ax].u_unsat) : 0.0;
  mi.domega_phi_rad_s = out->domega_att_rad_s[0];
  mi.domega_theta_rad_s = out->domega_att_rad_s[1];

  if (c->height_enabled) {
    mi.collective_rad_s = ctl_height_step(&c->height, in->ref_height_m, in->height_m, in->vz_m_s,
                                          in->euler_rad[0], in->euler_rad[1]);
    out->vz_ref_m_s = c->height.vz_ref_m_s;
  } else {
    mi.collective_rad_s = c->height.cfg.omega_hover_rad_s;
    out->vz_ref_m_s = 0.0;
  }

  if (c->yaw_enabled) {
    mi.domega_yaw_rad_s =
        ctl_yaw_step(&c->yaw, in->ref_euler_rad[2], in->euler_rad[2], in->rate_b_rad_s[2]);
    out->yaw_rate_ref_rad_s = c->yaw.rate_ref_rad_s;
  } else {
    mi.domega_yaw_rad_s = 0.0;
    out->yaw_rate_ref_rad_s = 0.0;
  }

  ctl_mixer_output mo;
  ctl_mixer_step(&c->mixer, &mi, &mo);
  for (int i = 0; i < 4; i++) {
    out->mass_ref_m[i] = mo.mass_ref_m[i];
    out->omega_ref_rad_s[i] = mo.omega_ref_rad_s[i];
  }
  out->collective_rad_s = mi.collective_rad_s;
  out->domega_yaw_rad_s = mi.domega_yaw_rad_s;
  out->n_rotor_clamped = mo.n_clamped;
}

static int axis_ok(int axis) { return axis == CTL_AXIS_ROLL || axis == CTL_AXIS_PITCH; }

int ctl_flight_set_Kp_out(ctl_flight* c, int axis, double Kp_out) {
  return axis_ok(axis) ? ctl_attitude_set_Kp_out(&c->att[axis], Kp_out) : -1;
}

int ctl_flight_set_Ki_out(ctl_flight* c, int axis, double Ki_out) {
  return axis_ok(axis) ? ctl_attitude_set_Ki_out(&c->att[axis], Ki_out) : -1;
}

int ctl_flight_set_Kp_in(ctl_flight* c, int axis, double Kp_in) {
  return axis_ok(axis) ? ctl_attitude_set_Kp_in(&c->att[axis], Kp_in) : -1;
}

/* the getters read the owners, the fields ctl_flight_step uses */
double ctl_flight_Kp_out(const ctl_flight* c, int axis) {
  return axis_ok(axis) ? c->att[axis].outer.cfg.Kp : NAN;
}

double ctl_flight_Ki_out(const ctl_flight* c, int axis) {
  return axis_ok(axis) ? c->att[axis].outer.cfg.Ki : NAN;
}

double ctl_flight_Kp_in(const ctl_flight* c, int axis) {
  return axis_ok(axis) ? c->att[axis].cfg.Kp_in : NAN;
}

int ctl_flight_set_angle_loop_open(ctl_flight* c, int axis, int open) {
  if (!axis_ok(axis)) return -1;
  ctl_attitude_set_outer_open(&c->att[axis], open);
  return 0;
}

int ctl_flight_angle_loop_open(const ctl_flight* c, int axis) {
  return axis_ok(axis) ? c->att[axis].outer_open : -1;
}

double ctl_flight_u_add_for_rate(const ctl_flight* c, int axis, double rate_ref_rad_s) {
  return axis_ok(axis) ? c->att[axis].cfg.Kp_in * rate_ref_rad_s : NAN;
}

void ctl_flight_set_height_enabled(ctl_flight* c, int enabled) {
  enabled = enabled != 0;
  if (enabled && !c->height_enabled) ctl_height_reset(&c->height);
  c->height_enabled = enabled;
}

void ctl_flight_set_yaw_enabled(ctl_flight* c, int enabled) {
  enabled = enabled != 0;
  if (enabled && !c->yaw_enabled) ctl_yaw_reset(&c->yaw);
  c->yaw_enabled = enabled;
}

int ctl_flight_height_enabled(const ctl_flight* c) { return c->height_enabled; }

int ctl_flight_yaw_enabled(const ctl_flight* c) { return c->yaw_enabled; }

/* ---- the four built-in control laws (ctl_law.h): the flight controller in each mode ---- */

static void law_init(void* state, const mmc_params* p, const ctl_law_env* env, ctl_att_mode mode) {
  ctl_flight_cfg cfg;
  ctl_flight_cfg_from_params(p, mode, &cfg);
  if (env && env->height_locked) cfg.height_enabled = 0;
  if (env && env->yaw_locked) cfg.yaw_enabled = 0;
  if (env && env->position && !env->height_locked) cfg.position_enabled = 1;
  ctl_flight_init(state, &cfg);
}
static void law_init_mmc(void* state, const mmc_params* p, const ctl_law_env* env) {
  law_init(state, p, env, CTL_ATT_MMC);
}
static void law_init_rotor(void* state, const mmc_params* p, const ctl_law_env* env) {
  law_init(state, p, env, CTL_ATT_ROTOR);
}
static void law_init_hybrid(void* state, const mmc_params* p, const ctl_law_env* env) {
  law_init(state, p, env, CTL_ATT_HYBRID);
}
static void law_init_adaptive(void* state, const mmc_params* p, const ctl_law_env* env) {
  law_init(state, p, env, CTL_ATT_ADAPTIVE);
}
static void law_reset(void* state) { ctl_flight_reset(state); }
static void law_step(void* state, const ctl_flight_input* in, ctl_flight_output* out) {
  ctl_flight_step(state, in, out);
}

const ctl_law ctl_law_mmc = {"mmc", "roll/pitch by moving masses (the paper's cascade, Kp_out, Kp_in)",
                             CTL_U_MASS_M, sizeof(ctl_flight), 1, law_init_mmc, law_reset, law_step, NULL, NULL, NULL};
const ctl_law ctl_law_rotor = {"rotor", "roll/pitch by differential rotor speeds (Kp_out_rotor, Kp_in_rotor)",
                               CTL_U_ROTOR_RAD_S, sizeof(ctl_flight), 1, law_init_rotor, law_reset, law_step, NULL, NULL, NULL};
const ctl_law ctl_law_hybrid = {"hybrid",
                                "roll/pitch by the masses (Kp_out, Kp_in), their steady part handed to rotor differentials (omega_h)",
                                CTL_U_MASS_M, sizeof(ctl_flight), 1, law_init_hybrid, law_reset, law_step, NULL, NULL, NULL};
const ctl_law ctl_law_adaptive = {"adaptive",
                                  "roll/pitch by the masses, Kp_in scheduled on an RLS estimate of I and z_m (gain margin kept)",
                                  CTL_U_MASS_M, sizeof(ctl_flight), 1, law_init_adaptive, law_reset, law_step, NULL, NULL, NULL};
