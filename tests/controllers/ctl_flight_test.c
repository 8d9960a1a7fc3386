/* ctl_flight: parameters -> cfg, mixer signs in both modes, yaw signs and
 * wrap-around, hover and tilt compensation, reset, loops switched off, and the
 * whole controller closed around a small decoupled vehicle model. */
#include <math.h>
#include <string.h>

#include "mmc_units.h"
#include "ctl_flight.h"
#include "ctl_test_params.h"
#include "test_util.h"

static const double DEG = MMC_PI / 180.0;

static ctl_flight_input level_at(double h_m) {
  ctl_flight_input in;
  memset(&in, 0, sizeof(in));
  in.height_m = h_m;
  in.ref_height_m = h_m;
  return in;
}

/* Decoupled near-hover vehicle, for closed-loop checks of the whole controller:
 *   rotors  T_r W_i' + W_i = W_ref,i                               (17)
 *   masses  PT2S servo on each mass (29)
 *   roll    I_xx p' = L b_f (W2^2 - W4^2) - (T/M) m (y2 + y4)      (CoG shift, (32), (34))
 *   pitch   I_yy q' = L b_f (W3^2 - W1^2) + (T/M) m (x1 + x3)
 *   yaw     I_zz r' = b_m b_f (W1^2 - W2^2 + W3^2 - W4^2)          (27)
 *   height  M z''   = T cos(phi) cos(theta) - M g,  T = b_f sum W^2 (16)
 * angles integrate the rates (small angles); semi-implicit Euler, 10 substeps
 * per controller tick, commands held (ZOH). */
typedef struct vehicle {
  double W[4], x[4], v[4];
  double ang[3], rate[3];
  double z, vz;
} vehicle;

static void vehicle_hover(vehicle* s, const mmc_params* p) {
  memset(s, 0, sizeof(*s));
  for (int i = 0; i < 4; i++) s->W[i] = mmc_params_hover_omega(p);
}

static void vehicle_run(vehicle* s, const mmc_params* p, const ctl_flight_output* o, double T_s) {
  const int n = 10;
  const double dt = T_s / n, w = p->omega_mm, zt = p->zeta_mm;
  for (int k = 0; k < n; k++) {
    double F[4], T = 0.0;
    for (int i = 0; i < 4; i++) {
      F[i] = p->b_f * s->W[i] * s->W[i];
      T += F[i];
    }
    double acc[3];
    acc[0] = (p->L * (F[1] - F[3]) - T / p->M * p->m * (s->x[1] + s->x[3])) / p->I_xx;
    acc[1] = (p->L * (F[2] - F[0]) + T / p->M * p->m * (s->x[0] + s->x[2])) / p->I_yy;
    acc[2] = p->b_m * (F[0] - F[1] + F[2] - F[3]) / p->I_zz;
    double az = T * cos(s->ang[0]) * cos(s->ang[1]) / p->M - p->g;
    for (int i = 0; i < 4; i++) {
      s->W[i] += (o->omega_ref_rad_s[i] - s->W[i]) / p->T_r * dt;
      double a = w * w * (o->mass_ref_m[i] - s->x[i]) - 2.0 * zt * w * s->v[i];
      s->v[i] += a * dt;
      s->x[i] += s->v[i] * dt;
    }
    for (int j = 0; j < 3; j++) {
      s->rate[j] += acc[j] * dt;
      s->ang[j] += s->rate[j] * dt;
    }
    s->vz += az * dt;
    s->z += s->vz * dt;
  }
}

static void sense(const vehicle* s, ctl_flight_input* in) {
  for (int j = 0; j < 3; j++) {
    in->euler_rad[j] = s->ang[j];
    in->rate_b_rad_s[j] = s->rate[j];
  }
  in->height_m = s->z;
  in->vz_m_s = s->vz;
}

/* Fly from hover at z = 0 to the references for t_end; returns the final state and
 * the largest climb rate seen. */
static vehicle fly(const mmc_params* p, const ctl_flight_cfg* cfg, const double ref_euler[3],
                   double ref_h, double t_end_s, double* vz_peak) {
  ctl_flight c;
  ctl_flight_init(&c, cfg);
  vehicle s;
  vehicle_hover(&s, p);
  ctl_flight_input in = level_at(0.0);
  for (int j = 0; j < 3; j++) in.ref_euler_rad[j] = ref_euler[j];
  in.ref_height_m = ref_h;
  ctl_flight_output o;
  *vz_peak = 0.0;
  int n = (int)lround(t_end_s / p->T_s);
  for (int k = 0; k < n; k++) {
    sense(&s, &in);
    ctl_flight_step(&c, &in, &o);
    vehicle_run(&s, p, &o, p->T_s);
    if (fabs(s.vz) > *vz_peak) *vz_peak = fabs(s.vz);
  }
  return s;
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  const double w_h = sqrt(p.M * p.g / (4.0 * p.b_f)); /* 427.62 rad/s */

  /* ---- parameters -> cfg ---- */
  ctl_flight_cfg cm, cr;
  ctl_flight_cfg_from_params(&p, CTL_ATT_MMC, &cm);
  ctl_flight_cfg_from_params(&p, CTL_ATT_ROTOR, &cr);
  CHECK_REL(cm.omega_hover_rad_s, w_h, 1e-15); /* same formula: rounding only */
  CHECK(cm.Kp_out == p.Kp_out && cm.Kp_in == p.Kp_in && cm.Ki_out == p.Ki_out && cm.T_f == p.T_f);
  CHECK(cr.Kp_out == p.Kp_out_rotor && cr.Kp_in == p.Kp_in_rotor && cr.Ki_out == 0.0);
  CHECK(cm.u_max_m == p.dl && cm.T_s == p.T_s && cm.omega_max_rad_s == p.omega_max);
  CHECK(cm.Kp_z == p.Kp_z && cm.Kp_vz == p.Kp_vz && cm.Ki_vz == p.Ki_vz && cm.Kd_vz == p.Kd_vz);
  CHECK(cm.Kp_yaw == p.Kp_yaw && cm.Kp_yaw_rate == p.Kp_yaw_rate);
  CHECK(cm.vz_max_m_s == 1.0 && cm.domega_yaw_max_rad_s == 60.0 && cr.domega_att_max_rad_s == 100.0);
  CHECK(cm.height_enabled && cm.yaw_enabled);
  /* the bounds keep every rotor reference in [0, omega_max] near level: hover plus
   * or minus the sum of the collective, yaw and (rotor mode) attitude bounds */
  for (int mode = 0; mode < 2; mode++) {
    const ctl_flight_cfg* c = mode ? &cr : &cm;
    double att = mode ? c->domega_att_max_rad_s : 0.0;
    double span = c->domega_z_max_rad_s + c->domega_yaw_max_rad_s + att;
    CHECK(c->domega_z_max_rad_s > 0.0);
    CHECK(w_h + span <= p.omega_max * (1.0 + 1e-12));
    CHECK(w_h - span >= 0.0);
  }
  /* in rotor mode the collective gets omega_max - w_h - 60 - 100 = 68.3 rad/s, enough
   * for the climb-rate P term at the bounded reference (Kp_vz * vz_max = 40 rad/s) */
  CHECK_NEAR(cr.domega_z_max_rad_s, p.omega_max - w_h - 160.0, 1e-9);
  CHECK(cr.domega_z_max_rad_s > p.Kp_vz * cr.vz_max_m_s);

  ctl_flight c;
  ctl_flight_output o;
  ctl_flight_input in;

  /* ---- hover: at the reference and level the collective is the hover speed exactly ---- */
  ctl_flight_init(&c, &cm);
  in = level_at(2.0);
  for (int k = 0; k < 3; k++) {
    ctl_flight_step(&c, &in, &o);
    for (int i = 0; i < 4; i++) {
      CHECK(o.omega_ref_rad_s[i] == cm.omega_hover_rad_s);
      CHECK(o.mass_ref_m[i] == 0.0);
    }
  }

  /* ---- climb-rate reference bounded to +-vz_max: a 10 m height error asks for
   * Kp_z * 10 = 10 m/s, held to 1 m/s; first tick (I = 0, no D): w = w_h + Kp_vz * 1 ---- */
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.ref_height_m = 10.0;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.vz_ref_m_s == 1.0);
  CHECK_NEAR(o.collective_rad_s, w_h + p.Kp_vz * 1.0, 1e-9);
  ctl_flight_reset(&c);
  in.ref_height_m = -10.0;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.vz_ref_m_s == -1.0);
  CHECK_NEAR(o.collective_rad_s, w_h - p.Kp_vz * 1.0, 1e-9);
  /* a small error stays linear: 0.2 m -> 0.2 m/s */
  ctl_flight_reset(&c);
  in.ref_height_m = 0.2;
  ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(o.vz_ref_m_s, p.Kp_z * 0.2, 1e-15);
  /* the collective correction saturates at +-domega_z_max and its integrator does not
   * wind up: climbing at -5 m/s against a +1 m/s reference for 10 s, then at the
   * reference (vz = 1 m/s, height error still large): the PID leaves saturation at
   * once (a naive integrator would hold 10 * 6 * 10 = 600 rad/s) */
  ctl_flight_reset(&c);
  in.ref_height_m = 10.0;
  in.vz_m_s = -5.0;
  for (int k = 0; k < 1000; k++) ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(o.collective_rad_s, w_h + cm.domega_z_max_rad_s, 1e-9);
  /* saturated from the first tick (P alone is 40 * 6 = 240 > 168 rad/s), so the
   * integrator never moved: at zero climb-rate error the collective is hover */
  CHECK_NEAR(c.height.vz_pid.integ, 0.0, 1e-12);
  in.vz_m_s = 1.0;
  ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(o.collective_rad_s, w_h, 1e-9);

  /* ---- tilt compensation: w = w_h / sqrt(cos(phi) cos(theta)) at the references
   * (rate 0, so no attitude command is involved beyond the mass references) ---- */
  in = level_at(2.0);
  in.euler_rad[0] = in.ref_euler_rad[0] = 0.3;
  in.euler_rad[1] = in.ref_euler_rad[1] = -0.2;
  ctl_flight_reset(&c);
  ctl_flight_step(&c, &in, &o);
  CHECK_REL(o.collective_rad_s, w_h / sqrt(cos(0.3) * cos(-0.2)), 1e-14);
  /* the vertical thrust is then the weight: 4 b_f w^2 cos cos = M g */
  CHECK_REL(4.0 * p.b_f * o.collective_rad_s * o.collective_rad_s * cos(0.3) * cos(0.2), p.M * p.g, 1e-13);
  /* beyond the bound cos(phi) cos(theta) >= 0.5 the factor stays sqrt(2) */
  CHECK_NEAR(ctl_tilt_factor(1.4, 0.0, 0.5), sqrt(2.0), 1e-15);
  CHECK_NEAR(ctl_tilt_factor(0.0, 0.0, 0.5), 1.0, 0.0);

  /* ---- MMC mode signs ---- */
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.ref_euler_rad[1] = 0.1; /* positive pitch error */
  ctl_flight_step(&c, &in, &o);
  CHECK(o.u_att[1] > 0.0);
  CHECK(o.mass_ref_m[0] == o.u_att[1] && o.mass_ref_m[2] == o.u_att[1]);
  CHECK_NEAR(o.u_att[1], p.Kp_in * p.Kp_out * 0.1, 1e-15); /* rate 0: u = Kp_in Kp_out e */
  CHECK(o.mass_ref_m[1] == 0.0 && o.mass_ref_m[3] == 0.0);
  for (int i = 0; i < 4; i++) CHECK(o.omega_ref_rad_s[i] == cm.omega_hover_rad_s);
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.ref_euler_rad[0] = 0.1; /* positive roll error */
  ctl_flight_step(&c, &in, &o);
  CHECK(o.u_att[0] > 0.0);
  CHECK(o.mass_ref_m[1] < 0.0 && o.mass_ref_m[1] == o.mass_ref_m[3] && o.mass_ref_m[1] == -o.u_att[0]);
  CHECK(o.mass_ref_m[0] == 0.0 && o.mass_ref_m[2] == 0.0);
  /* additive input and the saturation at +-dl */
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.u_att_add[1] = 0.02;
  ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(o.mass_ref_m[0], 0.02, 1e-15);
  in.u_att_add[1] = 0.0;
  in.ref_euler_rad[1] = 2.0;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.mass_ref_m[0] == p.dl && o.mass_ref_m[2] == p.dl);

  /* ---- classic rotor mode signs ---- */
  ctl_flight_init(&c, &cr);
  in = level_at(0.0);
  in.ref_euler_rad[1] = 0.1;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.omega_ref_rad_s[2] > o.omega_ref_rad_s[0]); /* Omega_3 > Omega_1 */
  CHECK_NEAR(o.omega_ref_rad_s[2] - o.omega_ref_rad_s[0], 2.0 * p.Kp_in_rotor * p.Kp_out_rotor * 0.1, 1e-12);
  CHECK(o.omega_ref_rad_s[1] == o.omega_ref_rad_s[3]);
  for (int i = 0; i < 4; i++) CHECK(o.mass_ref_m[i] == 0.0);
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.ref_euler_rad[0] = 0.1;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.omega_ref_rad_s[1] > o.omega_ref_rad_s[3]); /* Omega_2 > Omega_4 */
  CHECK(o.omega_ref_rad_s[0] == o.omega_ref_rad_s[2]);
  /* saturation at +-100 rad/s, and the total stays inside [0, omega_max] */
  ctl_flight_reset(&c);
  in.ref_euler_rad[0] = 3.0;
  in.rate_b_rad_s[0] = -5.0; /* 20 (0.8 * 3 + 5) = 148 rad/s > 100 */
  ctl_flight_step(&c, &in, &o);
  CHECK(o.u_att[0] == 100.0);
  CHECK_NEAR(o.omega_ref_rad_s[1] - o.omega_ref_rad_s[3], 200.0, 1e-9);
  CHECK(o.n_rotor_clamped == 0);

  /* everything saturated at once in rotor mode, tilted: the mixer still clamps every
   * rotor reference into [0, omega_max] and reports it */
  ctl_flight_reset(&c);
  in = level_at(0.0);
  in.ref_height_m = 50.0;
  in.euler_rad[0] = in.euler_rad[1] = 0.7; /* tilt factor 1/cos(0.7) = 1.31 */
  in.ref_euler_rad[0] = 3.0;
  in.ref_euler_rad[2] = 3.0;
  in.vz_m_s = -5.0;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.n_rotor_clamped > 0);
  for (int i = 0; i < 4; i++) CHECK(o.omega_ref_rad_s[i] >= 0.0 && o.omega_ref_rad_s[i] <= p.omega_max);

  /* ---- yaw signs: positive error -> Omega_1,3 up, Omega_2,4 down by
   * Kp_yaw_rate Kp_yaw e (rate 0) ---- */
  ctl_flight_init(&c, &cm);
  in = level_at(0.0);
  in.ref_euler_rad[2] = 0.1;
  ctl_flight_step(&c, &in, &o);
  double d = p.Kp_yaw_rate * p.Kp_yaw * 0.1; /* 8 rad/s */
  CHECK_NEAR(o.omega_ref_rad_s[0], w_h + d, 1e-9);
  CHECK_NEAR(o.omega_ref_rad_s[2], w_h + d, 1e-9);
  CHECK_NEAR(o.omega_ref_rad_s[1], w_h - d, 1e-9);
  CHECK_NEAR(o.omega_ref_rad_s[3], w_h - d, 1e-9);
  /* wrap-around: ref -179 deg, yaw +179 deg: the short way is +2 deg (through 180);
   * ref +179, yaw -179: -2 deg.  Tolerance: rounding of the degree conversion. */
  in.ref_euler_rad[2] = -179.0 * DEG;
  in.euler_rad[2] = 179.0 * DEG;
  ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(c.yaw.err_rad, 2.0 * DEG, 1e-12);
  CHECK(o.domega_yaw_rad_s > 0.0 && o.omega_ref_rad_s[0] > o.omega_ref_rad_s[1]);
  in.ref_euler_rad[2] = 179.0 * DEG;
  in.euler_rad[2] = -179.0 * DEG;
  ctl_flight_step(&c, &in, &o);
  CHECK_NEAR(c.yaw.err_rad, -2.0 * DEG, 1e-12);
  CHECK(o.domega_yaw_rad_s < 0.0);
  CHECK_NEAR(ctl_wrap_pi(3.0 * MMC_PI + 0.1), -MMC_PI + 0.1, 1e-12);
  CHECK_NEAR(ctl_wrap_pi(-0.3), -0.3, 0.0);
  /* yaw differential bound */
  in.ref_euler_rad[2] = 3.0;
  in.euler_rad[2] = 0.0;
  in.rate_b_rad_s[2] = -5.0;
  ctl_flight_step(&c, &in, &o);
  CHECK(o.domega_yaw_rad_s == 60.0);

  /* ---- loops switched off ---- */
  ctl_flight_cfg off = cm;
  off.height_enabled = 0;
  off.yaw_enabled = 0;
  ctl_flight_init(&c, &off);
  in = level_at(0.0);
  in.ref_height_m = 5.0;
  in.ref_euler_rad[2] = 1.0;
  in.euler_rad[0] = 0.3; /* no tilt compensation either: the collective is held */
  ctl_flight_step(&c, &in, &o);
  CHECK(o.omega_ref_rad_s[1] == o.omega_ref_rad_s[0]); /* no yaw differential */
  CHECK(o.omega_ref_rad_s[0] == cm.omega_hover_rad_s);

  /* ---- reset: state cleared, gains kept ---- */
  ctl_flight_init(&c, &cm);
  in = level_at(0.0);
  in.ref_height_m = 1.0;
  in.ref_euler_rad[0] = 0.1; /* small enough not to saturate (0.098 m < dl) */
  in.ref_euler_rad[1] = 0.5;
  in.rate_b_rad_s[1] = 0.2;
  for (int k = 0; k < 200; k++) ctl_flight_step(&c, &in, &o);
  CHECK(c.height.vz_pid.integ != 0.0 && c.att[0].outer.integ != 0.0);
  ctl_attitude_cfg before_att = c.att[1].cfg;
  ctl_height_cfg before_h = c.height.cfg;
  ctl_yaw_cfg before_y = c.yaw.cfg;
  ctl_flight_reset(&c);
  CHECK(memcmp(&before_att, &c.att[1].cfg, sizeof(before_att)) == 0);
  CHECK(memcmp(&before_h, &c.height.cfg, sizeof(before_h)) == 0);
  CHECK(memcmp(&before_y, &c.yaw.cfg, sizeof(before_y)) == 0);
  CHECK(ctl_flight_Kp_out(&c, 1) == p.Kp_out && ctl_flight_Ki_out(&c, 1) == p.Ki_out);
  CHECK(ctl_flight_height_enabled(&c) && ctl_flight_yaw_enabled(&c));
  CHECK(c.height.vz_pid.integ == 0.0 && c.att[0].outer.integ == 0.0 && c.att[1].rate_filter.y == 0.0);
  CHECK(c.att[1].cfg.Kp_in == p.Kp_in && c.height.vz_pid.cfg.Ki == p.Ki_vz);
  in = level_at(0.0);
  ctl_flight_step(&c, &in, &o);
  for (int i = 0; i < 4; i++) CHECK(o.omega_ref_rad_s[i] == cm.omega_hover_rad_s);

  /* ---- closed loop, both modes: roll 0.1, pitch -0.1, yaw 0.3 rad, height 1 m from
   * hover.  Every loop has a free integrator in the plant (angle, height), so the
   * equilibrium has zero error whatever the proportional gains; the slowest loop is
   * yaw (crossover 0.19 rad/s, time constant ~5 s, see ctl_flight.h), so 80 s is 15
   * time constants: residual below 0.3 rad e^-15 ~ 1e-7; tolerance 1e-6 rad / m.
   * The climb-rate reference is bounded by 1 m/s; the inner climb-rate loop (PM 63
   * deg) overshoots it by well under 30 %. ---- */
  const double ref[3] = {0.1, -0.1, 0.3};
  for (int mode = 0; mode < 2; mode++) {
    double vz_peak;
    vehicle s = fly(&p, mode ? &cr : &cm, ref, 1.0, 80.0, &vz_peak);
    for (int j = 0; j < 3; j++) CHECK_NEAR(s.ang[j], ref[j], 1e-6);
    CHECK_NEAR(s.z, 1.0, 1e-6);
    CHECK(vz_peak < 1.3 * cm.vz_max_m_s);
    CHECK(vz_peak > 0.3); /* it did climb at a speed of the order of the bound */
  }

  /* ---- tilt compensation in closed loop: height only, held at a fixed roll of 0.2 rad
   * (attitude loops off: the model's angles are not integrated here), Ki_vz = 0 so
   * only the proportional path holds the weight.  With compensation the height error
   * is zero; without it (tilt_cos_min = 1), equilibrium 4 b_f w^2 cos(phi) = M g and
   * w = w_h + Kp_vz Kp_z e give e = w_h (1/sqrt(cos phi) - 1) / (Kp_vz Kp_z) = 0.108 m. */
  for (int comp = 1; comp >= 0; comp--) {
    ctl_flight_cfg hc = cm;
    hc.Ki_vz = 0.0;
    hc.yaw_enabled = 0;
    if (!comp) hc.tilt_cos_min = 1.0;
    ctl_flight_init(&c, &hc);
    vehicle s;
    vehicle_hover(&s, &p);
    s.ang[0] = 0.2;
    in = level_at(0.0);
    in.ref_height_m = 0.0;
    in.ref_euler_rad[0] = 0.2;
    for (int k = 0; k < 3000; k++) {
      in.height_m = s.z;
      in.vz_m_s = s.vz;
      in.euler_rad[0] = 0.2;
      ctl_flight_step(&c, &in, &o);
      for (int i = 0; i < 4; i++) o.mass_ref_m[i] = 0.0; /* attitude held fixed */
      vehicle_run(&s, &p, &o, p.T_s);
      s.ang[0] = 0.2;
      s.ang[1] = s.ang[2] = 0.0;
      for (int j = 0; j < 3; j++) s.rate[j] = 0.0;
    }
    double e_expect = comp ? 0.0 : w_h * (1.0 / sqrt(cos(0.2)) - 1.0) / (p.Kp_vz * p.Kp_z);
    /* 30 s against a height loop of crossover ~1 rad/s: settled; 1e-5 m */
    CHECK_NEAR(0.0 - s.z, e_expect, 1e-5);
  }
  return TEST_SUMMARY();
}
