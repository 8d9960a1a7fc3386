/* ctl_position: the law derived by hand.
 *   - signs and values at yaw 0: an x error e gives v_ref = Kp_xy e, a = Kp_vxy v_ref (first tick, no
 *     integral yet) and pitch = atan(a / g) (a positive pitch tilts the thrust to +x, MODEL.md
 *     section 8); a y error gives roll = atan(-a / g) (a positive roll tilts it to -y);
 *   - the rotation by yaw: at psi = 90 deg the heading is +y, so an x error (to the right) is a
 *     positive roll;
 *   - the bounds: |v_ref| <= v_max with the direction kept, |a| <= g tan(tilt_max);
 *   - anti-windup: held at the tilt bound for 100 s the integrator stays within the bound, and the
 *     output leaves the bound at the first tick the error reverses;
 *   - closed loop around the ideal attitude (the thrust tilted exactly as asked: x'' = g tan(pitch) + d)
 *     with a constant disturbance d: the velocity integral removes the steady position error (P-P would
 *     leave d / (Kp_xy Kp_vxy)). */
#include <math.h>
#include <string.h>

#include "ctl_position.h"
#include "mmc_units.h"
#include "test_util.h"

static const ctl_position_cfg k_cfg = {.Kp_xy = 0.2, .Kp_vxy = 0.7, .Ki_vxy = 0.05, .v_max_m_s = 2.0,
                                       .tilt_max_rad = 15.0 / MMC_DEG_PER_RAD, .g = 9.81, .T_s = 0.01};

static void one_tick(const double ref[2], double yaw, double att[2]) {
  ctl_position c;
  ctl_position_init(&c, &k_cfg);
  const double zero[2] = {0.0, 0.0};
  ctl_position_step(&c, zero, zero, ref, NULL, NULL, yaw, att);
}

int main(void) {
  const double g = k_cfg.g, a1 = k_cfg.Kp_vxy * k_cfg.Kp_xy * 1.0; /* 0.14 m/s^2 for a 1 m error */
  double att[2];
  one_tick((double[2]){1.0, 0.0}, 0.0, att);
  CHECK_NEAR(att[1], atan(a1 / g), 1e-15);
  CHECK_NEAR(att[0], 0.0, 1e-15);
  one_tick((double[2]){0.0, 1.0}, 0.0, att);
  CHECK_NEAR(att[0], atan(-a1 / g), 1e-15);
  CHECK_NEAR(att[1], 0.0, 1e-15);
  one_tick((double[2]){1.0, 0.0}, 90.0 / MMC_DEG_PER_RAD, att); /* +x is to the right of a +y heading */
  CHECK_NEAR(att[0], atan(a1 / g), 1e-12);                     /* cos(pi/2) ~ 6e-17 leaves the rest */
  CHECK_NEAR(att[1], 0.0, 1e-12);

  /* the speed bound keeps the direction: a (30, 40) m error asks for v_max along (0.6, 0.8) */
  ctl_position c;
  ctl_position_init(&c, &k_cfg);
  const double zero[2] = {0.0, 0.0};
  ctl_position_step(&c, zero, zero, (double[2]){30.0, 40.0}, NULL, NULL, 0.0, att);
  CHECK_NEAR(c.vel_ref_m_s[0], 0.6 * k_cfg.v_max_m_s, 1e-12);
  CHECK_NEAR(c.vel_ref_m_s[1], 0.8 * k_cfg.v_max_m_s, 1e-12);
  CHECK(!c.saturated); /* Kp_vxy v_max = 1.4 m/s^2 < g tan(15 deg) = 2.63 */

  /* the tilt bound: a velocity error of 10 m/s asks for 7 m/s^2, bounded to g tan(15 deg); the
   * thrust's tilt (pitch here) is then exactly 15 deg */
  ctl_position_init(&c, &k_cfg);
  const double a_max = g * tan(k_cfg.tilt_max_rad);
  for (int k = 0; k < 10000; k++) /* 100 s at the bound */
    ctl_position_step(&c, zero, (double[2]){-10.0, 0.0}, zero, (double[2]){0.0, 0.0}, NULL, 0.0, att);
  CHECK(c.saturated);
  CHECK_NEAR(hypot(c.acc_ref_m_s2[0], c.acc_ref_m_s2[1]), a_max, 1e-12);
  CHECK_NEAR(att[1], k_cfg.tilt_max_rad, 1e-12);
  /* anti-windup: the integral did not run away (without it: 0.05 * 10 * 100 = 50 m/s^2) */
  CHECK(hypot(c.integ_m_s2[0], c.integ_m_s2[1]) <= a_max + 1e-12);
  /* the error reverses (the vehicle now 1 m/s too fast the other way): off the bound at once */
  ctl_position_step(&c, zero, (double[2]){1.0, 0.0}, zero, NULL, NULL, 0.0, att);
  CHECK(!c.saturated && att[1] < k_cfg.tilt_max_rad);

  /* closed loop on the ideal attitude with a constant disturbance d = 0.1 m/s^2 along x */
  ctl_position_init(&c, &k_cfg);
  double x[2] = {0.0, 0.0}, v[2] = {0.0, 0.0};
  const double d = 0.1, ref[2] = {1.0, -2.0};
  for (int k = 0; k < 40000; k++) { /* 400 s: the integral's slowest pole, ~Ki/(Kp_vxy) = 0.07 1/s, settles */
    ctl_position_step(&c, x, v, ref, NULL, NULL, 0.0, att);
    double ax = g * tan(att[1]) + d;
    double ay = -g * tan(att[0]) / cos(att[1]); /* the thrust direction of ZYX roll after pitch */
    v[0] += ax * k_cfg.T_s;
    v[1] += ay * k_cfg.T_s;
    x[0] += v[0] * k_cfg.T_s;
    x[1] += v[1] * k_cfg.T_s;
  }
  /* P-P would sit d / (Kp_xy Kp_vxy) = 0.71 m off; the integral leaves none (1 mm: the decay of
   * its slowest mode over 400 s, exp(-0.07 * 400) of the 0.71 m) */
  CHECK_NEAR(x[0], ref[0], 1e-3);
  CHECK_NEAR(x[1], ref[1], 1e-3);
  /* and the integrator holds the disturbance: the pitch asks for -d */
  CHECK_NEAR(g * tan(att[1]), -d, 1e-3);
  return TEST_SUMMARY();
}
