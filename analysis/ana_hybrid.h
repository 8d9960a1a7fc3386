/* ana_hybrid: the linear analysis of the hybrid attitude controller (controller: hybrid,
 * controllers/ctl_hybrid.h; docs/MODEL.md section 5), one axis (pitch with I_yy; roll: pass I_xx as
 * I_yy).
 *
 * The rate plant seen by the cascade's command u (a mass reference, m), both paths sampled exactly:
 *     G_h(z) = G_mm(z) + K_h T_s / (z - 1) G_rv(z)
 *     G_mm(z)  ZOH of (38) with the free-flight servo (ana_free_flight_servo)
 *     G_rv(z)  ZOH of 4 b_f w_h L / (I_yy s (T_r s + 1)): (48) for the simulated vehicle (nu = 1, the
 *              hover speed w_h = sqrt(M g / (4 b_f)))
 *     K_h T_s / (z - 1)  the slow path's forward-Euler integrator (K_h = omega_h mmc_params_mass_rotor_ratio)
 * (the common pole z = 1 of the two paths cancelled, so G_h is minimal).  From it:
 *   handover_rad_s   where the rotor path's |K_h T_s/(z-1) G_rv| equals the masses' |G_mm|: below it
 *                    the rotors carry the moment (~ omega_h)
 *   rate, outer      margins of Kp_in G_h and of Kp_out (61) on G_h (ana_outer_plant), beside the
 *                    same for the masses alone (rate_mmc, outer_mmc)
 *   kp_in_crit, kp_out_crit   critical gains of those loops
 *   handover_pole_rad_s       the slowest real closed-loop pole of the cascade (61) closed with Kp_out:
 *                    the rate at which the masses' mean returns to mid-rail after a steady moment
 *                    appears, s = ln(z) / T_s (NAN when none is real)
 *   separation       outer.gc_rad_s / handover_rad_s: how far the attitude loop is above the handover */
#ifndef ANA_HYBRID_H
#define ANA_HYBRID_H

#include <cjson/cJSON.h>

#include "ana_tf.h"
#include "mmc_params.h"

typedef struct ana_hybrid {
  double K_h;                         /* (rad/s) per (m s) */
  double omega_h_rad_s;               /* the parameter */
  ana_tf g_h;                         /* G_h(z) */
  double handover_rad_s;
  ana_margins rate, rate_mmc;         /* Kp_in G_h(z), Kp_in G_mm(z) */
  ana_margins outer, outer_mmc;       /* Kp_out (61) on each */
  double kp_in_crit, kp_out_crit;     /* hybrid */
  double handover_pole_rad_s;
  double separation;
} ana_hybrid;

/* 0, or -1 when a transfer function cannot be formed (p valid, omega_h > 0). */
int ana_hybrid_compute(const mmc_params* p, ana_hybrid* h);
/* The object `hybrid` of `mmcsim analyze --json`. */
cJSON* ana_hybrid_json(const ana_hybrid* h);

#endif
