/* ana_design: the paper's design studies (MODEL.md section 6, A3-A5), from the
 * canonical parameters.  Pure C + GSL. */
#ifndef ANA_DESIGN_H
#define ANA_DESIGN_H

#include "ana_tf.h"
#include "mmc_params.h"

/* ---- A3: the paper's arm-length design, (50)-(57) (docs/MODEL.md section 6.1) ----
 * Pitch inertia (52) = I_b,yy + 2 I_ma1 + 2 I_ma2 + I_m1 + I_m3 with the arms (53)-(54)
 *   I_ma2 = I_ma4 = kappa_1 L,  I_ma1 = I_ma3 = lambda_3 L^3 + lambda_1 L
 * and the pitch masses as points at x from mid-arm (55), mu = m / M (M held at its parameter value)
 *   I_m1 + I_m3 = m (L/2 + (1 - 2 mu) x)^2 + m (-L/2 + (1 - 2 mu) x)^2.
 * Steady angular acceleration of (38) for both masses at x (50)-(51): 2 m g x / I_yy(m, L, x);
 * (56) is it at x = L/2, the largest displacement when the masses rest at mid-arm. */
double ana_a3_inertia_yy(const mmc_params* p, double I_b_yy, double m_kg, double L_m, double x_m);
double ana_a3_ang_acc(const mmc_params* p, double I_b_yy, double m_kg, double L_m, double x_m);
/* (56): ana_a3_ang_acc at x = L/2. */
double ana_a3_max_ang_acc(const mmc_params* p, double I_b_yy, double m_kg, double L_m);
/* I_b,yy, which the paper does not print, solved from (57): the value that makes (56) equal the
 * printed 0.93 rad/s^2 at the paper's design point (1 kg, 0.84 m). */
double ana_a3_body_inertia_yy(const mmc_params* p);
/* The arm length maximising (56) for mass m: d/dL (L / I) = 0 is the cubic
 *   4 lambda_3 L^3 + m ((1 - mu)^2 + mu^2) L^2 - I_b,yy = 0,
 * whose one positive root (GSL gsl_poly_solve_cubic) is L_e.  0, or -1 when none. */
int ana_a3_optimal_arm_length(const mmc_params* p, double I_b_yy, double m_kg, double* L_m);

/* The rigid body's inertia by the parameter nu (nu I_yy), and by subtracting the four point masses at
 * mid-arm from I_yy (2 m (L/2)^2 + 4 m z_m^2): two other readings of I_b,yy, printed beside (57)'s. */
double ana_rigid_inertia_yy(const mmc_params* p);
double ana_rigid_inertia_yy_points(const mmc_params* p);

/* ---- A4: margins of the continuous G_mm (38) against omega_mm ---- */
typedef struct ana_sweep_point {
  double omega_mm_rad_s, I_yy;
  double gm, pm_deg, gc_rad_s; /* gain margin (absolute; INFINITY if none), phase margin, crossover */
} ana_sweep_point;

/* Margins of (38) with omega_mm, zeta_mm and I_yy replaced (continuous loop, unit gain). */
int ana_omega_mm_point(const mmc_params* p, double I_yy, double omega_mm, double zeta_mm,
                       ana_sweep_point* out);
/* Smallest omega_mm in [w_lo, w_hi] from which on gm >= gm_min and pm >= pm_min_deg
 * (margins grow with omega_mm); grid of 0.05 rad/s then GSL Brent on
 * min(ln(gm/gm_min), (pm - pm_min)/pm_min).  NAN if the criteria never hold. */
int ana_omega_mm_min(const mmc_params* p, double I_yy, double zeta_mm, double gm_min,
                     double pm_min_deg, double w_lo, double w_hi, double* omega_mm_min);

/* ---- A5: servo speed-torque demand (58)-(59) for a step of the mass position ----
 * The PT2S (29) step response of amplitude step_m, exact (ZOH of the state
 * space): torque = m a r, speed = v / r.  n samples at dt_s, from t = 0+. */
typedef struct ana_servo_demand {
  double peak_torque_nm;   /* max |m a r| (at t = 0+ for a PT2S: m omega_mm^2 step r) */
  double peak_speed_rad_s; /* max |v| / r */
  int inside;              /* 1 if every (speed, torque) lies under the linear curve
                              servo_torque_max (1 - speed / servo_speed_max) */
} ana_servo_demand;
int ana_servo_demand_compute(const mmc_params* p, double step_m, int n, double dt_s, double* t_s,
                             double* speed_rad_s, double* torque_nm, ana_servo_demand* out);

#endif
