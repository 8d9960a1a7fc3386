/* The physics step against the fast dynamics it integrates (sim_step_check.h). */
#include "sim_step_check.h"

#include "mmc_servo.h"

#include <math.h>

#include "mmc_parse.h"
#include "sim_scenario.h"

/* |R(z)| of the classic Runge-Kutta step on x' = lambda x, z = lambda dt = zr + i zi:
 * R = 1 + z (1 + z/2 (1 + z/3 (1 + z/4))), Horner in complex arithmetic. */
static double rk4_gain(double zr, double zi) {
  double ar = 1.0, ai = 0.0;
  for (int k = 4; k >= 1; k--) { /* a <- 1 + (z / k) a */
    double br = (zr * ar - zi * ai) / k, bi = (zr * ai + zi * ar) / k;
    ar = 1.0 + br;
    ai = bi;
  }
  return hypot(ar, ai);
}

/* The largest h = w dt at which RK4 is stable on x'' = -w^2 x - 2 zeta w x' (poles w (-zeta +- sqrt(zeta^2 - 1)),
 * a conjugate pair or two real ones): bisection of |R(h p)| < 1 on (0, 3) (RK4's region reaches 2.785 on the
 * real axis, 2.83 on the imaginary; it is a connected region around the origin's left). */
static double rk4_servo_h_max(double zeta) {
  double d = zeta * zeta - 1.0;
  double p1r = d >= 0 ? -zeta + sqrt(d) : -zeta, p1i = d >= 0 ? 0.0 : sqrt(-d);
  double p2r = d >= 0 ? -zeta - sqrt(d) : -zeta, p2i = d >= 0 ? 0.0 : -sqrt(-d);
  double lo = 0.0, hi = 3.0;
  for (int i = 0; i < 60; i++) {
    double h = 0.5 * (lo + hi);
    if (rk4_gain(h * p1r, h * p1i) < 1.0 && rk4_gain(h * p2r, h * p2i) < 1.0)
      lo = h;
    else
      hi = h;
  }
  return lo;
}

/* The mass servo (the plugin's PD force, explicit) on x'' = -w^2 x - 2 zeta w x' with h = w dt.  Under
 * MuJoCo's Euler step (velocity, then position with the new velocity) the step matrix has det
 * 1 - 2 zeta h and trace 2 - h^2 - 2 zeta h, stable (Jury) iff h < 2 (sqrt(zeta^2 + 1) - zeta) (0.925
 * at zeta 0.85); under RK4 iff |R(h p)| < 1 at both poles p (h < 2.83 at zeta 0.85).  Beyond it the masses
 * chatter between their rails, bounded by the force limit, and the run would end "ok" with a
 * meaningless result: refuse it.  where: the scenario, or NULL. */
static int check_servo_step(const char* where, double timestep_s, int integrator, const mmc_params* p, mmc_err* e) {
  double w, z; /* the PID servo (servo_law 1): the PT2S of its position-and-speed part */
  mmc_servo_equivalent(p, &w, &z);
  double h = w * timestep_s;
  int rk4 = integrator == SIM_INTEGRATOR_RK4;
  double h_max = rk4 ? rk4_servo_h_max(z) : 2.0 * (sqrt(z * z + 1.0) - z);
  /* The speed-torque curve is a drag of its own on a saturated mass, m v' = F (1 - v / v_max), F =
   * servo_torque_max / r, v_max = r servo_speed_max: rate F / (m v_max), the explicit step's factor
   * 1 - timestep_s F / (m v_max), which must not be negative (else one step overshoots the no-load
   * speed, the torque curve no longer bounds the mass's speed) */
  double f_n = p->servo_torque_max / p->r, v_max = p->r * p->servo_speed_max;
  double h_curve = timestep_s * f_n / (p->m * v_max);
  double h_curve_max = rk4 ? 2.785 : 1.0; /* RK4: R(-x) in (0, 1) for 0 < x < 2.785, never overshooting */
  if (h < h_max && h_curve <= h_curve_max) {
    return 0;
  } else if (h < h_max) {
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s%stimestep_s = %g s is too coarse for the servo's speed-torque curve: timestep_s "
                       "servo_torque_max / (r^2 m servo_speed_max) = %.4g > %g (one %s step would take the mass past "
                       "its no-load speed r servo_speed_max = %g m/s); use timestep_s <= %.3g s, or a larger "
                       "servo_speed_max (>= %.4g rad/s) or smaller servo_torque_max (<= %.4g N m)",
                       where ? where : "", where ? ": " : "", timestep_s, h_curve, h_curve_max, rk4 ? "RK4" : "Euler",
                       v_max, h_curve_max * timestep_s / h_curve, p->servo_speed_max * h_curve / h_curve_max,
                       p->servo_torque_max * h_curve_max / h_curve);
  }
  return mmc_err_set(e, MMC_ERR_INPUT,
                     "%s%stimestep_s = %g s is too coarse for the mass servo: omega_mm * timestep_s = %g >= %.4g, the "
                     "stability limit of MuJoCo's %s step on it (zeta_mm = %g); use timestep_s < %.3g s%s",
                     where ? where : "", where ? ": " : "", timestep_s, h, h_max,
                     rk4 ? "RK4" : "Euler (2 (sqrt(zeta_mm^2 + 1) - zeta_mm))", z, h_max / w,
                     rk4 ? "" : " or integrator: rk4");
}

/* The rotor lag T_r Omega' = Omega_ref - Omega is MuJoCo's filter actuator, integrated by the explicit
 * Euler step: Omega <- Omega + (dt / T_r) (Omega_ref - Omega), the factor 1 - dt / T_r per step.  For
 * dt > T_r it is negative, the rotor speed overshoots and alternates around its reference every step
 * (and blows up beyond dt = 2 T_r): a first-order lag never does that, so refuse it. */
static int check_rotor_step(const char* where, double timestep_s, const mmc_params* p, mmc_err* e) {
  if (timestep_s <= p->T_r) return 0;
  return mmc_err_set(e, MMC_ERR_INPUT,
                     "%s%sT_r = %s s is shorter than the physics step timestep_s = %g s: the explicit step "
                     "integrates the rotor lag with the factor 1 - timestep_s / T_r = %.3g per step, which must "
                     "not be negative; use T_r >= %g s or timestep_s <= %s s",
                     where ? where : "", where ? ": " : "", mmc_num_str(p->T_r).s, timestep_s,
                     1.0 - timestep_s / p->T_r, timestep_s, mmc_num_str(p->T_r).s);
}

int sim_step_check(const char* where, double timestep_s, int integrator, const mmc_params* p, mmc_err* e) {
  return check_servo_step(where, timestep_s, integrator, p, e) != 0 || check_rotor_step(where, timestep_s, p, e) != 0
             ? -1
             : 0;
}
