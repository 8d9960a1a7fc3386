/* mmc_servo: the moving-mass servo law, pure C, no MuJoCo.
 *
 * The servo pushes mass m along its rail with force f against the rail's viscous drag -c_d v
 * (MODEL.md section 2).  The law is PD on position,
 *   f = kp (x_ref - x) - kd v,   kp = m omega_mm^2,   kd = 2 zeta_mm omega_mm m - c_d,
 * so that with the drag, relative to a body held still, m x'' = m omega_mm^2 (x_ref - x)
 * - 2 zeta_mm omega_mm m x': exactly the PT2S (29) x/x_ref = 1 / (s^2/w^2 + 2 zeta s/w + 1).
 * The force is bounded by the stepper's linear speed-torque curve, force = torque / r:
 *   |f| <= F_max(v) = (tau_max / r) max(0, 1 - |v| / (r speed_max)),
 * and the reference is clamped to the travel +-dl (the joint limits are the hard stops).
 *
 * The second law (servo_law 1), the authors' Gazebo simulator's: a position PID on effort,
 *   f = Kp e + I - Kd v,   e = x_ref - x,   I_{k+1} = sat( I_k + Ki h e_k, +-i_max )  (every physics step h),
 * plus the D's reference part below, under the same force bound, the rail's damping c_d acting besides
 * (MuJoCo's joint damping).  D acts on the error as ros_controllers' effort position controller has it
 * for a position-only command (control_toolbox differences the error at the physics step):
 * Kd de/dt = -Kd v + Kd (x_ref,k - x_ref,k-1) / h, the speed part continuous (the plugin's bias), the
 * reference part a kick held through the physics step after each reference change (mmc_servo_d_kick).
 * The integral and the kick are updated once per physics step before the step and held through it:
 * states of the simulation (d->userdata), not of this law.  Relative to a body held still its closed
 * loop is
 *   x / x_ref = (Kd s^2 + Kp s + Ki) / (m s^3 + (c_d + Kd) s^2 + Kp s + Ki)   (docs/MODEL.md section 7.1). */
#ifndef MMC_SERVO_H
#define MMC_SERVO_H

#include "mmc_params.h"

typedef struct mmc_servo_cfg {
  double kp_n_m;    /* position gain m omega_mm^2, N/m */
  double kd_n_s_m;  /* velocity gain 2 zeta_mm omega_mm m - c_d, N s/m (negative if c_d over-damps) */
  double f_stall_n; /* force bound at rest, tau_max / r, N */
  double v_max_m_s; /* speed where the bound reaches 0, r speed_max, m/s */
  double x_max_m;   /* reference clamp, dl, m */
  int pid;          /* 1: the PID law below (servo_law 1), 0: PT2S */
  double pid_kp_n_m, pid_ki_n_m_s, pid_kd_n_s_m, pid_i_max_n; /* servo_Kp, servo_Ki, servo_Kd, servo_i_max */
} mmc_servo_cfg;

/* Derive the law's constants from the physical parameters (see above). */
void mmc_servo_cfg_init(mmc_servo_cfg* cfg, double omega_mm_rad_s, double zeta_mm, double m_kg,
                        double c_d_n_s_m, double r_m, double torque_max_nm, double speed_max_rad_s,
                        double dl_m);
void mmc_servo_cfg_from_params(const mmc_params* p, mmc_servo_cfg* cfg);

/* Force bound at mass speed v, N (>= 0). */
double mmc_servo_force_max(const mmc_servo_cfg* cfg, double v_m_s);

/* Servo force on the mass for reference x_ref (clamped to +-dl), position x and speed v: the PT2S law.
 * With cfg->pid, the PID law with the integral term i_n (ignored by PT2S). */
double mmc_servo_force(const mmc_servo_cfg* cfg, double x_ref_m, double x_m, double v_m_s);
double mmc_servo_force_law(const mmc_servo_cfg* cfg, double x_ref_m, double x_m, double v_m_s, double i_n);

/* The PID law's integral after a physics step of h_s from i_n (sat(i + Ki h e, +-i_max)). */
double mmc_servo_integrate(const mmc_servo_cfg* cfg, double i_n, double x_ref_m, double x_m, double h_s);
/* The PID's derivative of the reference over a physics step of h_s, Kd (x_ref - x_ref_prev) / h (both
 * clamped to +-dl), N: held through the step that follows the change; 0 if either is NaN. */
double mmc_servo_d_kick(const mmc_servo_cfg* cfg, double x_ref_m, double x_ref_prev_m, double h_s);

/* The PT2S that the law's position-and-speed part amounts to on a body held still, for the step checks:
 * PT2S: omega_mm, zeta_mm; PID: sqrt(Kp / m), (Kd + c_d) / (2 sqrt(Kp m)) (its integral is slower). */
void mmc_servo_equivalent(const mmc_params* p, double* omega_rad_s, double* zeta);

#endif
