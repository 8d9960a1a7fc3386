/* ctl_hybrid: the rotor path of the hybrid attitude controller (controller: hybrid), one axis.
 *
 * The masses take the fast part of roll and pitch (the MMC cascade's command u, a mass reference in m,
 * saturated to +-dl; u_c the command before that saturation); a differential rotor speed dO takes
 * the slow part and what the masses cannot give:
 *
 *     dO_k = I_k + K_o (u_c,k - u_k),   I_{k+1} = I_k + T_s K_h u_k,   K_h = omega_h K_o
 *     K_o = k_m / k_r (mmc_params_mass_rotor_ratio): k_m = 2 m g, N m per m of mass reference
 *           ((38) at low frequency), k_r = 4 b_f w_h L, N m per rad/s of rotor differential ((48))
 *
 * The integral grows until the rotors carry every steady moment and the masses' mean returns to
 * mid-rail: while the masses are not saturated (u_c = u) the actuator the rate loop sees is
 * k_m u (1 + omega_h / (s (T_r s + 1))), the masses alone well above omega_h (docs/MODEL.md section 5;
 * analysis/ana_hybrid.h).  The overflow K_o (u_c - u) hands the part of the command beyond the rails
 * to the rotors at once (daisy-chain allocation), so that a moment larger than the masses' reach does
 * not wait for the integral.  |dO| <= dO_max; the integrator is clamped to that bound too.  Pure C. */
#ifndef CTL_HYBRID_H
#define CTL_HYBRID_H

typedef struct ctl_hybrid_cfg {
  double K_h;               /* (rad/s) per (m s): the integral's rate per metre of mass reference */
  double K_o;               /* (rad/s) per m: the overflow's differential per metre beyond the rails */
  double domega_max_rad_s;  /* bound of the differential */
  double T_s;               /* sample time, s */
} ctl_hybrid_cfg;

typedef struct ctl_hybrid {
  ctl_hybrid_cfg cfg;
  double integral_rad_s;    /* I_k */
  double domega_rad_s;      /* dO of the last tick */
} ctl_hybrid;

void ctl_hybrid_init(ctl_hybrid* h, const ctl_hybrid_cfg* cfg); /* reset included */
void ctl_hybrid_reset(ctl_hybrid* h);
/* The differential for this tick from the saturated command u_m and the command before the
 * saturation u_c_m; then the integral advanced by u_m. */
double ctl_hybrid_step(ctl_hybrid* h, double u_m, double u_c_m);

#endif
