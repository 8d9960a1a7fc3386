/* ana_vehicle: the MMC vehicle's linear models (MODEL.md sections 3, 4, 6),
 * built from the canonical parameters.  Continuous models have T_s = 0. */
#ifndef ANA_VEHICLE_H
#define ANA_VEHICLE_H

#include "ana_tf.h"
#include "mmc_params.h"

/* mu = m / M in free flight; 0 on the gimbal (its fixed point acts as an infinite mass, (47)). */
double ana_mu(const mmc_params* p, int gimbal);

/* (38) G_mm(s) = omega_y/u = (2 m g - 2 m (1 - 4 mu) z_m s^2) / (I_yy s (s^2/w^2 + 2 zeta s/w + 1));
 * gimbal != 0 gives (47) (mu = 0). */
int ana_g_mm(const mmc_params* p, int gimbal, ana_tf* g);
/* The free-flight servo: the PT2S law of (29) acts on the mass's coordinate relative to the body, and
 * the body recoils from the force it applies (both pitch masses move together, the rest of the
 * vehicle, M - 2 m, the other way), so its stiffness and damping act on m (1 - 2 mu):
 *   omega_mm' = omega_mm / sqrt(1 - 2 mu),  zeta_mm' = zeta_mm / sqrt(1 - 2 mu).
 * q = p with those two replaced (p itself on the gimbal, mu = 0).  The free-flight plant is then
 * ana_g_mm(q, 0, g): (38) with the servo the flying vehicle has. */
void ana_free_flight_servo(const mmc_params* p, mmc_params* q);
/* The same with a PT1 servo 1/(T_r s + 1) in place of the PT2S. */
int ana_g_mm_pt1(const mmc_params* p, int gimbal, ana_tf* g);
/* (48) G_r(s) = 4 b_f omega_0 L / (nu I_yy s (T_r s + 1)), classic rotor-speed control. */
int ana_g_r(const mmc_params* p, ana_tf* g);
/* (60) S_z(s) = -(1 - 4 mu) z_m s^2 / (g - (1 - 4 mu) z_m s^2), sensitivity of G_mm to z_m. */
int ana_s_z(const mmc_params* p, int gimbal, ana_tf* s);

/* The gimbal testbed's linear rate plant WITH its gravity stiffness, which (47) drops (the
 * finding: (47) is 29 % high at 1 rad/s on the testbed, this model within 0.5 % at 1..8 rad/s).
 * Linearised about the level attitude with (45) holding the point (x_b = 0):
 *     I_p theta'' = (2 m g - 2 m (z_m + z_b) s^2) u + k theta,
 *     k   = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2        [N m/rad]
 *           (the CoG of the mass plane and body above the point, and the masses pushed down their
 *           tilted rails against the servos' stiffness m omega_mm^2),
 *     I_p = I_yy + M (z_c + z_b)^2 + I_ring,  z_c = 4 m z_m / M  (parallel axis to the point),
 * the masses' reaction acting at their height z_m + z_b above the point, so
 *     G_tb(s) = omega_y / u = s (2 m g - 2 m (z_m + z_b) s^2) / ((I_p s^2 - k) PT2S(s)).
 * k > 0 is the unstable (inverted) pendulum.  With k = 0, I_p = I_yy and z_b = 0 it is (47) exactly. */
typedef struct {
  double I_p_kgm2;   /* pitch inertia about the rotation point */
  double k_nm_rad;   /* gravity stiffness (positive: destabilising) */
  double z_arm_m;    /* height of the masses above the rotation point, z_m + z_b */
  /* the same stiffness from (44) as printed, linearised about level: dM_g,y/dtheta =
   * -g (2 m z_m + m_b z_b), m_b = M - 4 m the rigid body: two masses, restoring (negative here), the
   * body's offset with m_b alone and no servo term.  For comparison only; the simulation and G_tb use
   * k_nm_rad (docs/MODEL.md section 4 derives it) */
  double k_printed_nm_rad;
} ana_testbed;

/* Ring inertia about the pitch axis of models/mmc_gimbal.xml's gimbal_ring (kg m^2). */
#define ANA_GIMBAL_RING_I_KGM2 0.002

/* k, I_p, z_arm from the parameters and the ring's inertia about the pitch axis (kg m^2). */
void ana_testbed_from_params(const mmc_params* p, double I_ring_kgm2, ana_testbed* tb);
/* G_tb(s) as above (continuous, normalised). */
int ana_g_testbed(const mmc_params* p, const ana_testbed* tb, ana_tf* g);

/* (61), the paper's convention: the rate loop closed with Kp_in around the
 * discrete plant gd, times the forward-Euler angle integrator T_s / (z - 1):
 * Kp_in gd / (1 + Kp_in gd) * T_s / (z - 1).  (Identified from (39) -> (61): the
 * numerator of (61) is Kp_in T_s num(39) to every printed digit.) */
int ana_outer_plant(const ana_tf* gd, double Kp_in, ana_tf* out);

/* The exact sampled-data cascade: the continuous plant from u to (omega_y, theta),
 * theta the exact integral of omega_y, discretised together by ZOH at T_s;
 * u_k = Kp_in (Kp_out (r_k - theta_k) - omega_k).  Fills the closed-loop
 * discrete system (state x = [plant states, theta], input r, output theta).
 * g must be proper and continuous; a biproper g (the PID servo's D on the error) is measured before
 * the input of the same instant acts: omega_k = C x_k + D u_(k-1), u_(k-1) one more state before theta. */
int ana_cascade_exact(const ana_tf* g, double T_s, double Kp_in, double Kp_out, ana_ss* cl);
/* Largest Kp_out with the exact cascade stable on (0, Kp_out] (scan + bisection, 1e-10 rel). */
int ana_cascade_exact_critical_gain(const ana_tf* g, double T_s, double Kp_in, double* k_crit);
/* Unit-step response (theta for r = 1) of a discrete closed-loop system, n samples. */
int ana_ss_step(const ana_ss* d, int n, double* y);

/* The horizontal position loop over the MMC attitude cascade, linear near hover (small tilt, a = g theta;
 * the controller asks for theta = atan(a / g), so g cancels), from plant p (its own Kp_in, Kp_out,
 * Kp_xy, Kp_vxy, Ki_vxy; (38) as p gives it: ana_free_flight_servo first for the flying vehicle):
 *   L_att = Kp_out T_rate / s, T_rate = Kp_in G / (1 + Kp_in G);  T_att = L_att / (1 + L_att)
 *   L_v   = (Kp_vxy + Ki_vxy / s) T_att / s;                      T_v = L_v / (1 + L_v)
 *   L_p   = Kp_xy T_v / s
 *   X_d   = x / d = 1 / (s^2 + (Kp_vxy + Ki_vxy / s) T_att (s + Kp_xy)): the position's response to a
 *           horizontal acceleration disturbance d = F / M (a wind's drag, a push), the point held. */
typedef struct ana_position_loops {
  ana_tf L_att, L_v, L_p, X_d; /* continuous */
} ana_position_loops;
int ana_position_loops_build(const mmc_params* p, ana_position_loops* out);

/* The largest |x| of X_d's response to a unit step of d (1 m/s^2, held), over t_end_s (sampled at
 * dt_s through the ZOH, exact at the samples): m per m/s^2, and when.  0, or -1. */
int ana_position_disturbance_peak(const ana_position_loops* pl, double dt_s, double t_end_s, double* peak_m,
                                  double* t_peak_s);

#endif
