/* ana_loops: one parameter set's attitude loops as the vehicle flies them, whatever its mass servo
 * (servo_law 0, the paper's PT2S; 1, the PID on effort of the authors' Gazebo simulator) and with the
 * angle loop's integral Ki_out: what `mmcsim analyze --gazebo` puts side by side for Table 1 and the
 * Gazebo set (docs/MODEL.md section 7.1).
 *
 * The free-flight rate plant (pitch; roll the same with I_xx):
 *   G(s) = S(s) (2 m g - 2 m (1 - 4 mu) z_m s^2) / (I_yy s),     mu = m / M
 * with S the servo's x / x_ref acting on the mass's coordinate relative to the recoiling body, on the
 * reduced mass m_e = m (1 - 2 mu) (ana_free_flight_servo):
 *   PT2S  S = 1 / (s^2 / w'^2 + 2 z' s / w' + 1),  w' = omega_mm / sqrt(1 - 2 mu), z' = zeta_mm / sqrt(1 - 2 mu)
 *   PID   S = (K_d s^2 + K_p s + K_i) / (m_e s^3 + (c_d + K_d) s^2 + K_p s + K_i)
 * (the PID's force f = K_p e + K_i int e + K_d e', D on the error as ros_controllers has it, and the
 * rail's damping c_d on m_e x'' = f - c_d x').
 * The loops, sampled exactly at T_s (ZOH of G for the rate, of G / s for the angle):
 *   rate   L_in(z)  = Kp_in G(z)
 *   angle  L_out(z) = (Kp_out + Ki_out T_s / (z - 1)) Kp_in G_int(z) / (1 + Kp_in G(z))
 * (ctl_attitude's forward-Euler integral), and the angle's closed-loop step theta / theta_ref. */
#ifndef ANA_LOOPS_H
#define ANA_LOOPS_H

#include "ana_tf.h"
#include "mmc_params.h"

/* G(s) above for p's servo law (continuous, normalised).  0, or -1. */
int ana_g_flight(const mmc_params* p, ana_tf* g);

typedef struct ana_loops {
  double plant_gc_rad_s; /* |G(j w)| = 1: the frequency_response kind's crossover */
  ana_margins rate;      /* Kp_in G(z) */
  double kp_in_crit;     /* critical Kp_in of the rate loop */
  ana_margins angle;     /* L_out(z) */
  double kp_out_crit;    /* critical Kp_out of the angle loop, Ki_out held: the upper end of the stable
                            interval that holds the set's Kp_out */
  int stable;            /* the cascade at the set's gains: Kp_in < kp_in_crit and Kp_out < kp_out_crit */
  ana_step_info step;    /* the angle's unit step, exact at the samples (30 s); NAN when unstable */
} ana_loops;

/* 0, or -1 with a message in err. */
int ana_loops_compute(const mmc_params* p, ana_loops* r, char* err, size_t errsz);

/* The angle loop's closed-loop step theta / theta_ref at the samples k T_s, k = 0..n-1.  0, or -1. */
int ana_loops_step(const mmc_params* p, int n, double* y);

#endif
