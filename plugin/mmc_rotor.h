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

#include <stdint.h>

#include "mmc_params.h"
#include "mmc_rng.h"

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

/* ---- Engine dynamics beyond the paper (MODEL.md section 2, "Engine dynamics"), one rotor ----
 *
 * On when any of T_r_down, T_r_exp, T_dead, omega_ripple_std, omega_quant is non-zero (mmc_engine_on);
 * the simulation then integrates the speed here, one physics step dt at a time, and MuJoCo holds it
 * (plugin/mmc_attach.c).  Per step k (t_k = k dt), command u_k (the controller's Omega_ref, held):
 *   dead time      r_k = clamp(u_{k-N}),  N = round(T_dead / dt)      (a ring buffer of N commands)
 *   the lag        T_k = T_dir (omega_0 / max(Omega_k, omega_0 / 10))^n,
 *                  T_dir = T_r while r_k >= Omega_k (speeding up), T_r_down (or T_r when 0) below
 *                  Omega_{k+1} = r_k + (Omega_k - r_k) exp(-dt / T_k)   (exact for T held over the step)
 *   ripple         x_{k+1} = a x_k + sigma sqrt(1 - a^2) w_k,  a = exp(-2 pi f_c dt),  w_k ~ N(0, 1):
 *                  the exact sampling of first-order filtered white noise of std sigma (stationary)
 *                  and corner frequency f_c = omega_ripple_bw; autocorrelation exp(-2 pi f_c |tau|)
 *   output         Omega_out = clamp(q round((Omega_{k+1} + x_{k+1}) / q)),  q = omega_quant (none: 0)
 *                  clamp to [0, omega_max]: the thrust ceiling b_f omega_max^2 holds for the rippled
 *                  speed too.
 * The output is the speed that makes thrust and drag moment (and the log's omega columns). */
typedef struct mmc_engine_cfg {
  double T_up_s, T_down_s;  /* time constants at omega_0, speeding up / slowing down */
  double T_exp;             /* speed exponent n (0: constant) */
  double omega_0_rad_s;     /* the speed at which T_up_s, T_down_s hold */
  double omega_max_rad_s;   /* ceiling of the command and of the output */
  int n_dead;               /* dead time in steps */
  double ripple_std_rad_s;  /* sigma */
  double ripple_bw_hz;      /* f_c */
  double quant_rad_s;       /* q (0: none) */
  double dt_s;              /* the step */
} mmc_engine_cfg;

typedef struct mmc_engine {
  mmc_engine_cfg cfg;
  double a_ripple, s_ripple; /* AR(1) coefficient and innovation std of the ripple */
  double* cmd;               /* the dead time's ring buffer, n_dead commands (NULL when 0) */
  int head;                  /* the oldest command */
  double omega_rad_s;        /* the lag's state */
  double ripple_rad_s;       /* the ripple's state */
  mmc_rng rng;
} mmc_engine;

/* Is any engine effect on in p? */
int mmc_engine_on(const mmc_params* p);
/* The configuration of p at the physics step dt_s (> 0). */
void mmc_engine_cfg_from_params(const mmc_params* p, double dt_s, mmc_engine_cfg* cfg);
/* The lag's time constant T_k at speed omega toward the (clamped) command r, s. */
double mmc_engine_time_const(const mmc_engine_cfg* cfg, double r_rad_s, double omega_rad_s);
/* Allocates the ring buffer.  0, or -1 (out of memory). */
int mmc_engine_init(mmc_engine* en, const mmc_engine_cfg* cfg);
/* At rest at omega (the dead time's buffer full of omega, no ripple), the ripple's stream seeded. */
void mmc_engine_reset(mmc_engine* en, double omega_rad_s, uint64_t seed);
/* One step with command u (rad/s): the output speed at the step's end, rad/s. */
double mmc_engine_step(mmc_engine* en, double u_rad_s);
void mmc_engine_free(mmc_engine* en);

#endif
