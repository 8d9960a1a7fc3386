/* Unit tests of the pure laws (no MuJoCo): plugin/mmc_rotor and plugin/mmc_servo.
 * Expected values come from the formulas of MODEL.md section 2 and from integrating the laws'
 * differential equations and comparing with their closed-form solutions. */
#include <math.h>
#include <string.h>

#include "mmc_rotor.h"
#include "mmc_servo.h"
#include "test_pt2s.h"
#include "test_util.h"

/* Table 1 values used here (the physics fixes the expected results; the values only set the scale). */
#define M_KG 34.0
#define G 9.81
#define B_F 4.56e-4
#define B_M 0.01
#define T_R 0.2
#define W_MAX 656.0
#define W_MM 17.0
#define Z_MM 0.85
#define MASS 1.0
#define C_D 2.0
#define R_M 0.045
#define TAU_MAX 4.0
#define SPEED_MAX 300.0
#define DL 0.25

static void test_rotor(void) {
  mmc_rotor_cfg c = {T_R, W_MAX, B_F, B_M};
  /* drag signs (27): +1 rotors 1, 3; -1 rotors 2, 4 */
  CHECK(mmc_rotor_zeta(0) == 1.0 && mmc_rotor_zeta(2) == 1.0);
  CHECK(mmc_rotor_zeta(1) == -1.0 && mmc_rotor_zeta(3) == -1.0);
  /* clamping to [0, omega_max] */
  CHECK(mmc_rotor_clamp(&c, -5.0) == 0.0);
  CHECK(mmc_rotor_clamp(&c, 1000.0) == W_MAX);
  CHECK(mmc_rotor_clamp(&c, 300.0) == 300.0);
  CHECK(mmc_rotor_clamp(&c, NAN) == 0.0);
  /* (17): dOmega/dt = (ref - Omega) / T_r, with the clamped reference */
  CHECK_REL(mmc_rotor_speed_dot(&c, 400.0, 300.0), 100.0 / T_R, 1e-15); /* exact arithmetic */
  CHECK_REL(mmc_rotor_speed_dot(&c, 2000.0, 300.0), (W_MAX - 300.0) / T_R, 1e-15);
  CHECK_REL(mmc_rotor_speed_dot(&c, -10.0, 300.0), -300.0 / T_R, 1e-15);
  CHECK(mmc_rotor_speed_dot(&c, 300.0, 300.0) == 0.0);
  /* (16): at the hover speed sqrt(M g / (4 b_f)) one rotor carries M g / 4 */
  double wh = sqrt(M_KG * G / (4.0 * B_F));
  CHECK_REL(mmc_rotor_thrust_n(&c, wh), M_KG * G / 4.0, 1e-14); /* rounding only */
  /* 20 kg thrust at omega_max = 656 (our choice): b_f 656^2 / g = 19.6 kg, within 2.5% of 20 kg */
  CHECK_REL(mmc_rotor_thrust_n(&c, W_MAX) / G, 20.0, 0.025);
  /* (27): drag moment zeta_j b_m F */
  CHECK_REL(mmc_rotor_drag_moment_nm(&c, 0, wh), B_M * M_KG * G / 4.0, 1e-14);
  CHECK_REL(mmc_rotor_drag_moment_nm(&c, 1, wh), -B_M * M_KG * G / 4.0, 1e-14);
  /* integrating (17) with RK4 (h = 1e-4 s, error ~h^4/T^4 ~ 1e-13): 1 - 1/e of a step at t = T_r */
  double w = 0.0, h = 1e-4;
  for (int i = 0; i < (int)lround(T_R / h); i++) {
    double k1 = mmc_rotor_speed_dot(&c, 500.0, w);
    double k2 = mmc_rotor_speed_dot(&c, 500.0, w + 0.5 * h * k1);
    double k3 = mmc_rotor_speed_dot(&c, 500.0, w + 0.5 * h * k2);
    double k4 = mmc_rotor_speed_dot(&c, 500.0, w + h * k3);
    w += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  CHECK_REL(w / 500.0, 1.0 - exp(-1.0), 1e-9); /* RK4 truncation, far below */
}

static void test_servo_gains_and_bound(void) {
  mmc_servo_cfg s;
  mmc_servo_cfg_init(&s, W_MM, Z_MM, MASS, C_D, R_M, TAU_MAX, SPEED_MAX, DL);
  /* gains derived from the PT2S: kp = m w^2, kd = 2 z w m - c_d */
  CHECK_REL(s.kp_n_m, MASS * W_MM * W_MM, 1e-15);
  CHECK_REL(s.kd_n_s_m, 2.0 * Z_MM * W_MM * MASS - C_D, 1e-15);
  CHECK_REL(s.f_stall_n, TAU_MAX / R_M, 1e-15);
  CHECK_REL(s.v_max_m_s, R_M * SPEED_MAX, 1e-15);
  /* linear speed-torque curve: full at rest, half at half speed, zero at and beyond no-load speed */
  CHECK_REL(mmc_servo_force_max(&s, 0.0), TAU_MAX / R_M, 1e-15);
  CHECK_REL(mmc_servo_force_max(&s, -0.5 * R_M * SPEED_MAX), 0.5 * TAU_MAX / R_M, 1e-12);
  CHECK(mmc_servo_force_max(&s, R_M * SPEED_MAX) == 0.0);
  CHECK(mmc_servo_force_max(&s, 2.0 * R_M * SPEED_MAX) == 0.0);
  /* inside the bound the force is the PD law */
  CHECK_REL(mmc_servo_force(&s, 0.01, 0.0, 0.1), s.kp_n_m * 0.01 - s.kd_n_s_m * 0.1, 1e-14);
  /* a large error saturates at F_max(v), with the error's sign */
  CHECK_REL(mmc_servo_force(&s, 0.25, -0.25, 1.0), (TAU_MAX / R_M) * (1.0 - 1.0 / (R_M * SPEED_MAX)), 1e-12);
  CHECK_REL(mmc_servo_force(&s, -0.25, 0.25, 0.0), -TAU_MAX / R_M, 1e-15);
  /* the reference is clamped to +-dl: a 1 m reference acts like dl */
  CHECK(mmc_servo_force(&s, 1.0, 0.2, 0.0) == mmc_servo_force(&s, DL, 0.2, 0.0));
  CHECK(mmc_servo_force(&s, -1.0, -0.2, 0.0) == mmc_servo_force(&s, -DL, -0.2, 0.0));
  CHECK_REL(mmc_servo_force(&s, 1.0, 0.2, 0.0), s.kp_n_m * (DL - 0.2), 1e-14);
  /* a NaN reference holds the mass (no force at rest) instead of returning NaN */
  CHECK(mmc_servo_force(&s, NAN, 0.1, 0.0) == 0.0);
}

/* m x'' = f_servo(x_ref, x, v) - c_d v must be the PT2S (29): integrate it (RK4, h = 1e-5 s) for a
 * small step, where no bound is active, and compare with the closed form. */
static void test_servo_closed_loop_is_pt2s(void) {
  mmc_servo_cfg s;
  mmc_servo_cfg_init(&s, W_MM, Z_MM, MASS, C_D, R_M, TAU_MAX, SPEED_MAX, DL);
  const double xr = 0.01, h = 1e-5;
  double x = 0.0, v = 0.0, max_err = 0.0;
  for (int i = 1; i <= 100000; i++) { /* 1 s, > 15 time constants 1/(z w) */
#define ACC(xx, vv) ((mmc_servo_force(&s, xr, (xx), (vv)) - C_D * (vv)) / MASS)
    double k1x = v, k1v = ACC(x, v);
    double k2x = v + 0.5 * h * k1v, k2v = ACC(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    double k3x = v + 0.5 * h * k2v, k3v = ACC(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    double k4x = v + h * k3v, k4v = ACC(x + h * k3x, v + h * k3v);
#undef ACC
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    double e = fabs(x - xr * test_pt2s_step(i * h, W_MM, Z_MM));
    if (e > max_err) max_err = e;
  }
  /* RK4 global error ~ (w h)^4 ~ 1e-12 of the step; 1e-9 of the step is a generous bound */
  CHECK_NEAR(max_err, 0.0, 1e-9 * xr);
}

/* Our servo_torque_max / servo_speed_max are chosen so that a full 0.25 m PT2S step is not
 * force-limited (A5, eqs 58-59): along the closed-form trajectory the PD force (= m a + c_d v) stays
 * inside F_max(v), so the law returns the unclamped PD force everywhere. */
static void test_quarter_metre_step_not_limited(void) {
  mmc_servo_cfg s;
  mmc_servo_cfg_init(&s, W_MM, Z_MM, MASS, C_D, R_M, TAU_MAX, SPEED_MAX, DL);
  const double step = 0.25;
  double worst_ratio = 0.0;
  for (int i = 0; i <= 2000; i++) {
    double t = i * 1e-3;
    double x = step * test_pt2s_step(t, W_MM, Z_MM), v = step * test_pt2s_step_dot(t, W_MM, Z_MM);
    double need = MASS * step * test_pt2s_step_ddot(t, W_MM, Z_MM) + C_D * v;
    double pd = s.kp_n_m * (step - x) - s.kd_n_s_m * v;
    CHECK_NEAR(pd, need, 1e-9 * s.f_stall_n); /* the PD law is exactly what the PT2S needs */
    double ratio = fabs(need) / mmc_servo_force_max(&s, v);
    if (ratio > worst_ratio) worst_ratio = ratio;
  }
  /* the peak demand is m w^2 0.25 = 72.25 N at t = 0 against 88.9 N available: 0.81 of the bound */
  CHECK(worst_ratio < 1.0);
  CHECK_NEAR(worst_ratio, MASS * W_MM * W_MM * step / (TAU_MAX / R_M), 0.01); /* peak is at t = 0 */
}

/* The Gazebo servo (servo_law 1): the PID's integral takes a constant load on the mass (a force a
 * tilted rail or an acceleration puts on it) and holds the reference without error, I -> F_load; past
 * the integral's clamp i_max the rest stands as a position error (F_load - i_max) / K_p.  Mass on a rail
 * with the joint damping, semi-implicit Euler at h = 1e-4 s, the integral stepped as the simulation does. */
static double pid_hold(double f_load, double* i_end) {
  mmc_params p;
  memset(&p, 0, sizeof p);
  p.m = MASS, p.c_d = 10.0, p.r = R_M, p.servo_torque_max = 1e3, p.servo_speed_max = 1e4, p.dl = DL;
  p.omega_mm = W_MM, p.zeta_mm = Z_MM;
  p.servo_law = 1.0, p.servo_Kp = 80.0, p.servo_Ki = 100.0, p.servo_Kd = 8.0, p.servo_i_max = 100.0;
  mmc_servo_cfg s;
  mmc_servo_cfg_from_params(&p, &s);
  const double xr = 0.1, h = 1e-4;
  double x = 0.0, v = 0.0, in = 0.0;
  for (int i = 0; i < 600000; i++) { /* 60 s: the slowest pole (m = 1: -2.23 1/s) has decayed e^-130 */
    in = mmc_servo_integrate(&s, in, xr, x, h);
    double a = (mmc_servo_force_law(&s, xr, x, v, in) - p.c_d * v - f_load) / p.m;
    v += h * a;
    x += h * v;
  }
  *i_end = in;
  return x - xr;
}

static void test_servo_pid(void) {
  double in, err = pid_hold(30.0, &in);
  CHECK_NEAR(err, 0.0, 1e-9);   /* no steady error under a load inside the clamp */
  CHECK_NEAR(in, 30.0, 1e-6);   /* the integral carries the load */
  err = pid_hold(150.0, &in);
  CHECK_NEAR(in, 100.0, 0.0);   /* clamped */
  CHECK_NEAR(err, -(150.0 - 100.0) / 80.0, 1e-9);
  /* the D on the error: a reference change gives Kd dx_ref / h for the step after it (the clamped
   * references' change), nothing while the reference holds, nothing from a NaN reference */
  mmc_servo_cfg g;
  mmc_params q;
  memset(&q, 0, sizeof q);
  q.m = MASS, q.c_d = 10.0, q.r = R_M, q.servo_torque_max = 1e3, q.servo_speed_max = 1e4, q.dl = DL;
  q.servo_law = 1.0, q.servo_Kp = 80.0, q.servo_Ki = 100.0, q.servo_Kd = 8.0, q.servo_i_max = 100.0;
  mmc_servo_cfg_from_params(&q, &g);
  CHECK_REL(mmc_servo_d_kick(&g, 0.1, 0.04, 1e-3), 8.0 * 0.06 / 1e-3, 1e-12);
  CHECK(mmc_servo_d_kick(&g, 0.1, 0.1, 1e-3) == 0.0);
  CHECK_REL(mmc_servo_d_kick(&g, 5.0, 0.0, 1e-3), 8.0 * DL / 1e-3, 1e-12);
  CHECK(mmc_servo_d_kick(&g, NAN, 0.0, 1e-3) == 0.0 && mmc_servo_d_kick(&g, 0.1, NAN, 1e-3) == 0.0);
  /* the PT2S law ignores the integral argument */
  mmc_servo_cfg s;
  mmc_servo_cfg_init(&s, W_MM, Z_MM, MASS, C_D, R_M, TAU_MAX, SPEED_MAX, DL);
  CHECK(mmc_servo_force_law(&s, 0.1, 0.0, 0.0, 55.0) == mmc_servo_force(&s, 0.1, 0.0, 0.0));
}

int main(void) {
  test_servo_pid();
  test_rotor();
  test_servo_gains_and_bound();
  test_servo_closed_loop_is_pt2s();
  test_quarter_metre_step_not_limited();
  return TEST_SUMMARY();
}
