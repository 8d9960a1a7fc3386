/* ctl_height, directly: the P outer loop and its bound, the climb-rate PID (P, the
 * integral's growth per tick, the filtered derivative on the measurement), the
 * collective around the hover speed, the tilt compensation and its bound, the
 * saturation and anti-windup, the setters; and closed loop around the vertical
 * dynamics of the vehicle (rotor lag, thrust b_f W^2, weight). */
#include <math.h>
#include <string.h>

#include "ctl_flight.h"
#include "ctl_height.h"
#include "ctl_test_params.h"
#include "test_util.h"

/* The nominal height controller: the cfg ctl_flight builds from the parameters. */
static ctl_height_cfg nominal(const mmc_params* p) {
  ctl_flight_cfg f;
  ctl_flight_cfg_from_params(p, CTL_ATT_MMC, &f);
  ctl_height_cfg c = {.Kp_z = f.Kp_z,
                      .Kp_vz = f.Kp_vz,
                      .Ki_vz = f.Ki_vz,
                      .Kd_vz = f.Kd_vz,
                      .T_d_s = f.T_d_vz_s,
                      .vz_max_m_s = f.vz_max_m_s,
                      .domega_max_rad_s = f.domega_z_max_rad_s,
                      .omega_hover_rad_s = f.omega_hover_rad_s,
                      .tilt_cos_min = f.tilt_cos_min,
                      .T_s = f.T_s};
  return c;
}

/* Vertical dynamics, the attitude held at (phi, theta):
 *   rotors  T_r W' + W = W_ref        (17), the four rotors alike
 *   M_true z'' = 4 b_f W^2 cos(phi) cos(theta) - M_true g     (16)
 * semi-implicit Euler, 10 substeps per tick, W_ref held over the tick (ZOH). */
typedef struct vert {
  double W, z, vz;
} vert;

static void vert_run(vert* s, const mmc_params* p, double M_true, double cc, double W_ref) {
  const int n = 10;
  const double dt = p->T_s / n;
  for (int i = 0; i < n; i++) {
    double az = 4.0 * p->b_f * s->W * s->W * cc / M_true - p->g;
    s->W += (W_ref - s->W) / p->T_r * dt;
    s->vz += az * dt;
    s->z += s->vz * dt;
  }
}

/* Closed loop from hover at z = 0 (rotors at the nominal hover speed) to ref_m for
 * t_end_s; vz_mid gets the climb rate at t_mid_s. */
static vert fly(const mmc_params* p, const ctl_height_cfg* cfg, double M_true, double phi, double theta,
                double ref_m, double t_end_s, double t_mid_s, double* vz_mid, ctl_height* h) {
  ctl_height_init(h, cfg);
  vert s = {.W = cfg->omega_hover_rad_s, .z = 0.0, .vz = 0.0};
  double cc = cos(phi) * cos(theta);
  long n = lround(t_end_s / p->T_s), n_mid = lround(t_mid_s / p->T_s);
  for (long k = 0; k < n; k++) {
    double w = ctl_height_step(h, ref_m, s.z, s.vz, phi, theta);
    vert_run(&s, p, M_true, cc, w);
    if (k + 1 == n_mid && vz_mid) *vz_mid = s.vz;
  }
  return s;
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  const double w_h = sqrt(p.M * p.g / (4.0 * p.b_f)); /* hover: 4 b_f w_h^2 = M g, 427.62 rad/s */
  const ctl_height_cfg nom = nominal(&p);
  ctl_height h;

  /* ---- at the reference, level, at rest: the collective is the hover speed, exactly
   * (every term is 0; the tilt factor is 1 / sqrt(1) = 1) ---- */
  ctl_height_init(&h, &nom);
  for (int k = 0; k < 5; k++) CHECK(ctl_height_step(&h, 2.0, 2.0, 0.0, 0.0, 0.0) == nom.omega_hover_rad_s);
  CHECK_REL(nom.omega_hover_rad_s, w_h, 1e-15); /* the same formula: rounding only */

  /* ---- outer P: vz_ref = Kp_z (h_ref - h), bounded to +-vz_max.  Below the bound the
   * product is the one the controller forms, so ==; beyond it the bound itself. ---- */
  ctl_height_cfg c = nom;
  c.Kp_z = 0.7;
  ctl_height_init(&h, &c);
  ctl_height_step(&h, 1.3, 1.0, 0.0, 0.0, 0.0);
  CHECK(h.vz_ref_m_s == 0.7 * (1.3 - 1.0));
  ctl_height_step(&h, 0.0, 0.5, 0.0, 0.0, 0.0);
  CHECK(h.vz_ref_m_s == 0.7 * (0.0 - 0.5)); /* above the reference: descend */
  ctl_height_step(&h, 10.0, 0.0, 0.0, 0.0, 0.0); /* 7 m/s asked */
  CHECK(h.vz_ref_m_s == nom.vz_max_m_s);
  ctl_height_step(&h, -10.0, 0.0, 0.0, 0.0, 0.0);
  CHECK(h.vz_ref_m_s == -nom.vz_max_m_s);
  /* just at the edge: error vz_max / Kp_z is not clamped (to rounding of the division,
   * 1 ulp of 1 m/s = 2.2e-16) */
  ctl_height_step(&h, nom.vz_max_m_s / 0.7, 0.0, 0.0, 0.0, 0.0);
  CHECK_NEAR(h.vz_ref_m_s, nom.vz_max_m_s, 4.4e-16);

  /* ---- first tick, P only acts (integral 0, no derivative on the first tick):
   * w = w_h + Kp_vz (vz_ref - vz) = 427.62 + 40 (0.2 - (-0.1)) = 439.62 rad/s.
   * Tolerance: a few roundings of numbers of size 440, 1e-12 rad/s. ---- */
  ctl_height_init(&h, &nom);
  CHECK_NEAR(ctl_height_step(&h, 0.2, 0.0, -0.1, 0.0, 0.0), w_h + p.Kp_vz * (p.Kp_z * 0.2 + 0.1), 1e-12);
  CHECK_NEAR(h.domega_rad_s, p.Kp_vz * 0.3, 1e-12);
  CHECK(h.tilt_factor == 1.0);

  /* ---- integral: forward Euler, I_{k+1} = I_k + Ki T_s e: with a constant climb-rate
   * error e = 0.2 m/s (h_ref - h = 0.2 m, vz = 0), tick n (0-based) gives
   *   w = w_h + Kp_vz e + Ki_vz T_s e n      (Ki_vz T_s e = 0.02 rad/s per tick).
   * Tolerance: n <= 200 additions of 0.02 in I (error < 200 ulp(4) = 2e-13) and the sum
   * with w_h (ulp(430) = 6e-14): 1e-11 rad/s. ---- */
  ctl_height_init(&h, &nom);
  for (int n = 0; n < 200; n++) {
    double w = ctl_height_step(&h, 0.2, 0.0, 0.0, 0.0, 0.0);
    CHECK_NEAR(w, w_h + p.Kp_vz * 0.2 + p.Ki_vz * p.T_s * 0.2 * n, 1e-11);
  }
  CHECK_NEAR(h.vz_pid.integ, p.Ki_vz * 0.2 * 200 * p.T_s, 1e-12); /* Ki e t after t = 2 s */

  /* ---- derivative on the measured climb rate, through its PT1 (T_d = 5 T_s, as
   * ctl_flight sets it): Kp_vz = Ki_vz = 0, Kd_vz = 2; the climb rate ramps with a
   * constant acceleration a = 0.5 m/s^2 (vz_k = a T_s k).  The raw derivative is
   * -Kd (vz_k - vz_{k-1}) / T_s = -Kd a from the second tick on (none on the first),
   * so the filtered one after n such ticks is -Kd a (1 - (1 - alpha)^n),
   * alpha = 1 - exp(-T_s / T_d).  The collective is w_h plus that.  Tolerance: the
   * difference vz_k - vz_{k-1} of numbers up to 0.25 carries ~1e-16 absolute, i.e.
   * 2e-14 rad/s after the 2 / T_s = 200 gain, plus ulp(430): 1e-12 rad/s. ---- */
  c = nom;
  c.Kp_vz = 0.0;
  c.Ki_vz = 0.0;
  c.Kd_vz = 2.0;
  ctl_height_init(&h, &c);
  {
    const double a = 0.5, alpha = 1.0 - exp(-p.T_s / c.T_d_s);
    CHECK(ctl_height_step(&h, 0.0, 0.0, 0.0, 0.0, 0.0) == w_h); /* first tick: no kick */
    for (int n = 1; n <= 50; n++) {
      double w = ctl_height_step(&h, 0.0, 0.0, a * p.T_s * n, 0.0, 0.0);
      CHECK_NEAR(w, w_h - c.Kd_vz * a * (1.0 - pow(1.0 - alpha, n)), 1e-12);
    }
    /* a measured acceleration is opposed: positive a, negative correction */
    CHECK(h.domega_rad_s < 0.0);
  }
  /* the derivative is on the measurement, not the error: a step of the height
   * reference moves the collective by Kp_vz Kp_z dh only (no derivative kick).
   * Kd_vz = 2, Kp_vz = 40, Ki = 0; a reference step of 0.1 m at rest: 40 * 0.1 = 4 rad/s.
   * Tolerance: rounding at 430 rad/s, 1e-12. */
  c = nom;
  c.Ki_vz = 0.0;
  c.Kd_vz = 2.0;
  ctl_height_init(&h, &c);
  ctl_height_step(&h, 0.0, 0.0, 0.0, 0.0, 0.0);
  CHECK_NEAR(ctl_height_step(&h, 0.1, 0.0, 0.0, 0.0, 0.0), w_h + c.Kp_vz * c.Kp_z * 0.1, 1e-12);
  /* after reset the first tick has no derivative either, whatever the old climb rate */
  ctl_height_reset(&h);
  CHECK_NEAR(ctl_height_step(&h, 0.0, 0.0, 3.0, 0.0, 0.0), w_h - c.Kp_vz * 3.0, 1e-12);

  /* ---- tilt compensation: w = (w_h + dO_z) / sqrt(cos(phi) cos(theta)), so the
   * vertical thrust 4 b_f w^2 cos(phi) cos(theta) stays M g.  At the reference and at
   * rest dO_z = 0.  Tolerances: cos and sqrt are within an ulp, so 1e-14 relative
   * for the speed and 1e-13 for the thrust (its square, times the cosines). ---- */
  {
    const double ang[][2] = {{0.3, -0.2}, {-0.3, 0.2}, {0.0, 0.5}, {0.8, 0.5}};
    for (int i = 0; i < 4; i++) {
      ctl_height_init(&h, &nom);
      double phi = ang[i][0], th = ang[i][1], cc = cos(phi) * cos(th);
      CHECK(cc > nom.tilt_cos_min); /* inside the bound */
      double w = ctl_height_step(&h, 1.0, 1.0, 0.0, phi, th);
      CHECK_REL(w, w_h / sqrt(cc), 1e-14);
      CHECK_REL(4.0 * p.b_f * w * w * cc, p.M * p.g, 1e-13);
      CHECK_REL(h.tilt_factor, 1.0 / sqrt(cc), 1e-15);
    }
    /* the factor multiplies the corrected collective, not just the hover part:
     * phi = 0.3, first tick with a 0.2 m error: (w_h + Kp_vz Kp_z 0.2) / sqrt(cos 0.3) */
    ctl_height_init(&h, &nom);
    CHECK_REL(ctl_height_step(&h, 0.2, 0.0, 0.0, 0.3, 0.0), (w_h + p.Kp_vz * p.Kp_z * 0.2) / sqrt(cos(0.3)),
              1e-14);
  }
  /* lower bound tilt_cos_min = 0.5: beyond it (phi = 1.2: cos = 0.36; upside down:
   * cos < 0; a NaN angle) the factor is 1 / sqrt(0.5) = sqrt(2): at most 2 M g of
   * thrust.  Tolerance: 1 / sqrt(0.5) against sqrt(2), 1 ulp = 2.2e-16. */
  CHECK(nom.tilt_cos_min == 0.5);
  CHECK_NEAR(ctl_tilt_factor(1.2, 0.0, 0.5), sqrt(2.0), 4.4e-16);
  CHECK_NEAR(ctl_tilt_factor(2.5, 0.0, 0.5), sqrt(2.0), 4.4e-16);
  CHECK_NEAR(ctl_tilt_factor(0.9, 0.9, 0.5), sqrt(2.0), 4.4e-16); /* cos^2 0.9 = 0.386 */
  CHECK_NEAR(ctl_tilt_factor(NAN, 0.0, 0.5), sqrt(2.0), 4.4e-16);
  ctl_height_init(&h, &nom);
  CHECK_NEAR(ctl_height_step(&h, 0.0, 0.0, 0.0, 1.2, 0.0), w_h * sqrt(2.0), 1e-12);
  /* tilt_cos_min = 1 switches the compensation off at any tilt */
  CHECK(ctl_tilt_factor(0.4, -0.3, 1.0) == 1.0);

  /* ---- saturation of dO_z to +-domega_max (168.3 rad/s in MMC mode) and anti-windup.
   * Falling at 5 m/s with a 10 m height error: vz_ref = +1, P alone 40 * 6 = 240 >
   * 168.3: w = w_h + domega_max from the first tick, and the integrator never moves
   * (a naive one would collect Ki e t = 10 * 6 * 10 = 600 rad/s in 10 s).  At the
   * reference climb rate the correction is 0 at once: w = w_h.  Symmetric downwards.
   * Tolerance: the sum w_h + 168.3 rounds to an ulp of 600, 1e-12 rad/s. ---- */
  for (int sgn = 1; sgn >= -1; sgn -= 2) {
    ctl_height_init(&h, &nom);
    double w = 0.0;
    for (int k = 0; k < 1000; k++) {
      w = ctl_height_step(&h, sgn * 10.0, 0.0, -sgn * 5.0, 0.0, 0.0);
      if (k == 0) CHECK(h.vz_pid.sat == sgn);
    }
    CHECK_NEAR(w, w_h + sgn * nom.domega_max_rad_s, 1e-12);
    CHECK(h.vz_pid.sat == sgn);
    CHECK(h.vz_pid.integ == 0.0);
    CHECK(ctl_height_step(&h, sgn * 10.0, 0.0, sgn * 1.0, 0.0, 0.0) == w_h);
  }
  /* the integrator stops where the output saturates: with e = 0.1 m/s (P = 4 rad/s,
   * I grows 0.01 rad/s per tick) the sum P + I reaches domega_max after about
   * (168.3 - 4) / 0.01 = 16430 ticks; then the integrator is held, so it ends in
   * [domega_max - Kp e, domega_max - Kp e + Ki T_s e] (the last increment may pass the
   * bound), not growing further; tolerance of the bracket: rounding of 1.6e4 sums, 1e-9. */
  ctl_height_init(&h, &nom);
  {
    double w = 0.0;
    for (int k = 0; k < 30000; k++) w = ctl_height_step(&h, 0.1, 0.0, 0.0, 0.0, 0.0);
    double lo = nom.domega_max_rad_s - p.Kp_vz * 0.1, step = p.Ki_vz * p.T_s * 0.1;
    CHECK(h.vz_pid.integ >= lo - 1e-9 && h.vz_pid.integ <= lo + step + 1e-9);
    CHECK_NEAR(w, w_h + nom.domega_max_rad_s, 1e-12);
    /* the error turns: the output leaves the bound on that very tick, P -4 plus I */
    double I = h.vz_pid.integ;
    w = ctl_height_step(&h, -0.1, 0.0, 0.0, 0.0, 0.0);
    CHECK_NEAR(w, w_h - p.Kp_vz * 0.1 + I, 1e-12);
    CHECK(w < w_h + nom.domega_max_rad_s);
  }

  /* ---- reset: state cleared, cfg kept ---- */
  ctl_height_cfg before = h.cfg;
  ctl_height_reset(&h);
  CHECK(memcmp(&before, &h.cfg, sizeof before) == 0);
  CHECK(h.vz_pid.integ == 0.0 && h.vz_pid.started == 0 && h.vz_ref_m_s == 0.0 && h.tilt_factor == 1.0);

  /* ---- setters: gains set on a running controller give the same numbers, bit for
   * bit, as a controller initialised with them (both from reset; a fixed input
   * sequence with saturation, tilt and derivative action); mirrors follow. ---- */
  {
    ctl_height_cfg g = nom;
    g.Kp_z = 0.6;
    g.Kp_vz = 55.0;
    g.Ki_vz = 4.0;
    g.Kd_vz = 1.5;
    ctl_height a, b;
    ctl_height_init(&a, &g);
    ctl_height_init(&b, &nom);
    CHECK(ctl_height_set_Kp_z(&b, g.Kp_z) == 0);
    CHECK(ctl_height_set_Kp_vz(&b, g.Kp_vz) == 0);
    CHECK(ctl_height_set_Ki_vz(&b, g.Ki_vz) == 0);
    CHECK(ctl_height_set_Kd_vz(&b, g.Kd_vz) == 0);
    CHECK(memcmp(&a.cfg, &b.cfg, sizeof a.cfg) == 0);
    CHECK(a.vz_pid.cfg.Kp == b.vz_pid.cfg.Kp && a.vz_pid.cfg.Ki == b.vz_pid.cfg.Ki &&
          a.vz_pid.cfg.Kd == b.vz_pid.cfg.Kd); /* field by field: ctl_pid_cfg has padding */
    int same = 1;
    for (int k = 0; k < 3000; k++) {
      double t = k * p.T_s;
      double ref = 3.0 * sin(0.4 * t), z = 2.5 * sin(0.37 * t + 0.3), vz = 1.2 * cos(1.1 * t);
      double phi = 0.9 * sin(0.2 * t), th = 0.6 * cos(0.13 * t);
      if (ctl_height_step(&a, ref, z, vz, phi, th) != ctl_height_step(&b, ref, z, vz, phi, th)) same = 0;
    }
    CHECK(same);
    /* a new Ki keeps the integrator: the output of the tick after the change is the
     * same (I is in rad/s), the one after differs by the new increment only */
    ctl_height_init(&a, &nom);
    ctl_height_init(&b, &nom);
    for (int k = 0; k < 50; k++) {
      ctl_height_step(&a, 0.3, 0.0, 0.0, 0.0, 0.0);
      ctl_height_step(&b, 0.3, 0.0, 0.0, 0.0, 0.0);
    }
    CHECK(ctl_height_set_Ki_vz(&b, 3.0 * nom.Ki_vz) == 0);
    CHECK(ctl_height_step(&a, 0.3, 0.0, 0.0, 0.0, 0.0) == ctl_height_step(&b, 0.3, 0.0, 0.0, 0.0, 0.0));
    double wa = ctl_height_step(&a, 0.3, 0.0, 0.0, 0.0, 0.0), wb = ctl_height_step(&b, 0.3, 0.0, 0.0, 0.0, 0.0);
    /* b's last increment Ki' T_s e is 2 Ki T_s e = 0.06 rad/s larger; rounding 1e-12 */
    CHECK_NEAR(wb - wa, 2.0 * nom.Ki_vz * p.T_s * 0.3, 1e-12);
    /* invalid gains are refused and change nothing */
    ctl_height snap;
    memcpy(&snap, &b, sizeof b); /* bytes, padding included, for the memcmp below */
    CHECK(ctl_height_set_Kp_z(&b, -1.0) == -1);
    CHECK(ctl_height_set_Kp_vz(&b, NAN) == -1);
    CHECK(ctl_height_set_Ki_vz(&b, INFINITY) == -1);
    CHECK(ctl_height_set_Kd_vz(&b, -0.5) == -1);
    CHECK(memcmp(&snap, &b, sizeof b) == 0);
  }

  /* ---- closed loop around the vertical dynamics.
   * Linearised about hover the climb rate obeys vz / dO = K / (s (T_r s + 1)),
   * K = 8 b_f w_h / M = 0.0459 (m/s^2)/(rad/s); with the PI-P cascade the closed loop
   * T_r s^4 + s^3 + K Kp_vz s^2 + K (Kp_vz Kp_z + Ki_vz) s + K Ki_vz Kp_z has its
   * roots at -3.18, -0.79 +- 1.54 j, -0.24 (rad/s); the slowest decays by
   * e^(-0.24 * 100) = 4e-11 in 100 s.  Equilibria are exact whatever the sampling. */
  {
    double vz_mid = 0.0;
    /* (a) a 0.2 m step, nominal mass: no height error, and at rest the hover speed
     * carries the weight, so the integrator returns to 0.  Tolerance 1e-9 m, m/s,
     * rad/s: 4e-11 of the 0.2 m step is 1e-11, and a factor 100 covers the poles that
     * sampling moves (ctl_flight.h: a 1.5 T_s delay costs < 3 deg of margin). */
    vert s = fly(&p, &nom, p.M, 0.0, 0.0, 0.2, 100.0, 1.0, &vz_mid, &h);
    CHECK_NEAR(s.z, 0.2, 1e-9);
    CHECK_NEAR(s.vz, 0.0, 1e-9);
    CHECK_NEAR(h.vz_pid.integ, 0.0, 1e-9);
    CHECK(vz_mid > 0.0); /* it climbs */
    /* (b) 5 % heavier than the controller assumes: the integrator carries the missing
     * thrust, w_true - w_h = w_h (sqrt(1.05) - 1) = 10.55 rad/s, with no height error */
    const double M_true = 1.05 * p.M, w_true = sqrt(M_true * p.g / (4.0 * p.b_f));
    s = fly(&p, &nom, M_true, 0.0, 0.0, 0.2, 100.0, 1.0, &vz_mid, &h);
    CHECK_NEAR(s.z, 0.2, 1e-9); /* as in (a) */
    /* 4e-11 of the 10.55 rad/s the integrator has to build is 4e-10; a factor 25: */
    CHECK_NEAR(h.vz_pid.integ, w_true - w_h, 1e-8);
    CHECK_NEAR(s.W, w_true, 1e-8);
    /* (c) the same with P-P (Ki_vz = 0): the proportional path must supply w_true - w_h,
     * w = w_h + Kp_vz Kp_z e, so the vehicle settles e = (w_true - w_h) / (Kp_vz Kp_z)
     * = 0.264 m below the reference.  Poles -1.03 +- 1.44 j, -2.94: after 30 s e^-31
     * = 3e-14 of the transient is left, below the rounding of 3e5 Euler substeps
     * (~1e-12 m); tolerance 1e-10 m. */
    ctl_height_cfg pp = nom;
    pp.Ki_vz = 0.0;
    s = fly(&p, &pp, M_true, 0.0, 0.0, 0.2, 30.0, 1.0, &vz_mid, &h);
    CHECK_NEAR(0.2 - s.z, (w_true - w_h) / (p.Kp_vz * p.Kp_z), 1e-10);
    /* (d) P-P, nominal mass, held at phi = 0.3, theta = -0.2: the tilt compensation
     * keeps the vertical thrust at M g, so no height error either (tolerances as in
     * (c): 1e-10 m, and 1e-10 relative for the rotor speed) */
    s = fly(&p, &pp, p.M, 0.3, -0.2, 0.2, 30.0, 1.0, &vz_mid, &h);
    CHECK_NEAR(s.z, 0.2, 1e-10);
    CHECK_REL(s.W, w_h / sqrt(cos(0.3) * cos(-0.2)), 1e-10);
    /* (e) a 40 m step: the climb-rate reference is held at vz_max = 1 m/s while the
     * error exceeds vz_max / Kp_z = 1 m, so the vehicle climbs at 1 m/s.  The inner
     * loop T_r s^3 + s^2 + K Kp_vz s + K Ki_vz has roots -2.35 +- 1.50 j, -0.29; at
     * t = 30 s (z ~ 29 m, still saturated) the slowest has decayed by e^-8.8 = 1.5e-4
     * of the 1 m/s step (and its residue is small: it sits next to the PI zero
     * -Ki/Kp = -0.25): tolerance 1e-3 m/s.  The reference is reached at about 40 s;
     * 110 s later the slowest closed-loop mode (-0.24, see above) is down by e^-26 =
     * 5e-12 of the last metre: tolerance 1e-9 m as in (a). */
    s = fly(&p, &nom, p.M, 0.0, 0.0, 40.0, 150.0, 30.0, &vz_mid, &h);
    CHECK_NEAR(vz_mid, nom.vz_max_m_s, 1e-3);
    CHECK_NEAR(s.z, 40.0, 1e-9);
  }
  /* the height PID (the Gazebo set's Kp_z 0.5, Ki_z 0.01, Kd_z 0.75): a held error e integrates by
   * Ki_z T_s e per tick (ctl_pid's forward Euler: tick k gives Kp_z e + k Ki_z T_s e), the D term acts on
   * the measured height's change (none while it is held), the bound vz_max */
  {
    ctl_height_cfg c = nom;
    c.Kp_z = 0.5, c.Ki_z = 0.01, c.Kd_z = 0.75, c.vz_max_m_s = 5.0;
    ctl_height_init(&h, &c);
    for (int k = 0; k < 50; k++) {
      ctl_height_step(&h, 3.0, 2.0, 0.0, 0.0, 0.0);
      CHECK_NEAR(h.vz_ref_m_s, 0.5 * 1.0 + k * 0.01 * c.T_s * 1.0, 1e-12);
    }
    ctl_height_init(&h, &c);
    ctl_height_step(&h, 30.0, 2.0, 0.0, 0.0, 0.0);
    CHECK(h.vz_ref_m_s == 5.0); /* 0.5 * 28 = 14 beyond the bound */
  }
  return TEST_SUMMARY();
}
