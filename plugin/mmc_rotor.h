/* mmc_rotor: the rotor (engine) law of the MMC vehicle, pure C, no MuJoCo.
 *
 * MODEL.md section 2, eqs (16), (17), (27):
 *   T_r dOmega/dt + Omega = Omega_ref,  Omega_ref clamped to [0, omega_max]
 *   F   = b_f Omega^2                    thrust along body +z
 *   M_d = zeta_j b_m b_f Omega^2         drag moment about body +z, zeta = +1 rotors 1, 3; -1 rotors 2, 4
 *
 * In the simulation MuJoCo integrates the speed itself (filter dynamics, act = Omega, tau = T_r); the
 * plugin takes the thrust gain and the drag sign from here, so the law has one home.
 *
 * Rotor drag in forward flight (MODEL.md section 2; RotorS's motor model, rotor_drag_coefficient):
 *   H = -k_H |Omega| v_perp               in the rotor plane (body x, y), at the rotor hub
 * v_perp the hub's velocity relative to the air projected on the rotor plane: an H-force opposing
 * the in-plane air velocity, proportional to the rotor speed and to that velocity (blade flapping
 * and profile drag, linear at advance ratios mu = v / (Omega R) << 1).  The simulation applies it
 * where a `wind:` block asks for it (sim/sim_wind.h). */
#ifndef MMC_ROTOR_H
#define MMC_ROTOR_H

#include "mmc_params.h"

typedef struct mmc_rotor_cfg {
  double T_r_s;           /* speed time constant, s */
  double omega_max_rad_s; /* largest speed, rad/s (the speed range is [0, this]) */
  double b_f_kg_m;        /* thrust constant, F = b_f Omega^2 */
  double b_m_m;           /* drag-moment constant, M_d = b_m F */
} mmc_rotor_cfg;

void mmc_rotor_cfg_from_params(const mmc_params* p, mmc_rotor_cfg* cfg);

/* Drag sign of rotor j (0-based: j = 0 is rotor 1): +1 for rotors 1, 3; -1 for rotors 2, 4. */
double mmc_rotor_zeta(int j);

/* A speed clamped to [0, omega_max]. */
double mmc_rotor_clamp(const mmc_rotor_cfg* cfg, double omega_rad_s);

/* dOmega/dt = (clamp(Omega_ref) - Omega) / T_r, rad/s^2. */
double mmc_rotor_speed_dot(const mmc_rotor_cfg* cfg, double omega_ref_rad_s, double omega_rad_s);

/* Thrust b_f Omega^2, N. */
double mmc_rotor_thrust_n(const mmc_rotor_cfg* cfg, double omega_rad_s);

/* Drag moment about body z of rotor j (0-based), zeta_j b_m b_f Omega^2, N m. */
double mmc_rotor_drag_moment_nm(const mmc_rotor_cfg* cfg, int j, double omega_rad_s);

/* The H-force of one rotor, body frame: h_b[0..1] = -k_H |Omega| v_perp_b[0..1] (N); the force along
 * the rotor axis (thrust) is not this law's.  k_H in N / ((rad/s) (m/s)). */
void mmc_rotor_h_force(double k_H, double omega_rad_s, const double v_perp_b_m_s[2], double h_b_n[2]);

#endif
