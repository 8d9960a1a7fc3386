/* ana_engine: the loops that act through the rotors against the engine lag T_r (and a dead time),
 * and the mass loop (38), which does not contain T_r (docs/MODEL.md section 6.4).
 *
 * Every loop is the controller's: sampled at T_s with a zero-order hold, the plant discretised
 * exactly (ana_tf_c2d_zoh), the angle (or height) the exact integral of the rate (or climb rate).
 * Near-hover plants, the rotors linearised about the hover speed w_h = sqrt(M g / (4 b_f)):
 *   classic pitch rate  q / dO      = 4 b_f w_h L / (I_yy s (T_r s + 1))   ((48) for the flying
 *                                      vehicle: nu = 1, w_h; MODEL.md section 10)
 *   climb rate          vz / dO_z   = 8 b_f w_h / (M s (T_r s + 1))
 *   yaw rate            r / dO_psi  = 8 b_m b_f w_h / (I_zz s (T_r s + 1))
 *   MMC pitch rate      (38) with the free-flight servo (ana_free_flight_servo): no T_r in it
 * times the dead time's Pade approximant of order ANA_ENGINE_PADE_ORDER,
 *   e^(-s tau) ~ (1 - s tau/2 + (s tau)^2/10 - (s tau)^3/120) / (1 + s tau/2 + (s tau)^2/10 + (s tau)^3/120)
 * (phase error below 1 deg up to w tau = 2.4).  Inner controllers: P (attitude, yaw rate) or
 * PI (climb rate: Kp_vz + Ki_vz T_s / (z - 1), the forward-Euler integrator of ctl_pid; Kd_vz is
 * left out).  The outer loop, broken at the outer error:
 *   L_out(z) = Kp_out C(z) G_int(z) / (1 + C(z) G(z)),  G = ZOH[plant], G_int = ZOH[plant / s]. */
#ifndef ANA_ENGINE_H
#define ANA_ENGINE_H

#include "ana_tf.h"
#include "mmc_params.h"

enum { ANA_ENGINE_PADE_ORDER = 3 };
/* The study's engine lags: T_r = 0.05, 0.10, ..., 0.50 s. */
enum { ANA_ENGINE_NT = 10 };
#define ANA_ENGINE_T_R_LO_S 0.05
#define ANA_ENGINE_T_R_STEP_S 0.05

/* e^(-s tau), Pade order 3 (continuous); tau = 0 gives 1. */
int ana_pade_delay(double tau_s, ana_tf* g);

/* A sampled cascade on a continuous rate plant: margins of the inner loop C G and of the outer loop,
 * the inner loop's critical factor on C and the outer loop's critical Kp_out. */
typedef struct ana_cascade_margins {
  ana_margins inner, outer;
  double inner_crit_gain;  /* critical Kp_in (its gain margin times Kp_in; PI: both gains scaled) */
  double outer_crit_gain;  /* critical Kp_out: the outer loop's gain margin times Kp_out */
} ana_cascade_margins;

/* plant_c continuous, strictly proper; the dead time tau_s multiplied in (Pade); inner Kp_in + Ki_in
 * T_s / (z - 1), outer P Kp_out.  0, or -1 (numerical failure). */
int ana_cascade_margins_compute(const ana_tf* plant_c, double T_s, double tau_s, double Kp_in, double Ki_in,
                                double Kp_out, ana_cascade_margins* m);

/* The outer loop Kp_out C G_int / (1 + C G) of discrete C, G = ZOH[g], G_int = ZOH[g / s], with the
 * common factors removed (ana_engine.c).  0, or -1. */
int ana_outer_loop(const ana_tf* C, const ana_tf* G, const ana_tf* G_int, double Kp_out, ana_tf* L);

/* The near-hover plants above for parameters p (p->T_r the lag). */
int ana_plant_rotor_pitch(const mmc_params* p, ana_tf* g);
int ana_plant_climb(const mmc_params* p, ana_tf* g);
int ana_plant_yaw(const mmc_params* p, ana_tf* g);

typedef struct ana_engine_point {
  double T_r_s;
  ana_cascade_margins rotor; /* classic pitch: Kp_in_rotor, Kp_out_rotor */
  ana_cascade_margins height; /* climb rate PI Kp_vz, Ki_vz; height Kp_z */
  ana_cascade_margins yaw;   /* yaw rate Kp_yaw_rate; yaw Kp_yaw */
} ana_engine_point;

typedef struct ana_engine_study {
  double T_dead_s;              /* the dead time in every rotor loop (p->T_dead) */
  ana_cascade_margins mmc;      /* the mass loop: Kp_in, Kp_out on (38), free-flight servo; no T_r */
  int n;
  ana_engine_point pt[ANA_ENGINE_NT];
} ana_engine_study;

/* The rotor loops of p at the engine lag T_r_s (p's other values, its gains and T_dead held).  0, or -1. */
int ana_engine_point_compute(const mmc_params* p, double T_r_s, ana_engine_point* pt);
/* The mass cascade of p (Kp_in, Kp_out on (38), free-flight servo): no T_r, no dead time.  0, or -1. */
int ana_engine_mmc_compute(const mmc_params* p, ana_cascade_margins* m);

/* The study for p over T_r = 0.05 .. 0.5 s (p's other values, its gains and T_dead held). */
int ana_engine_study_compute(const mmc_params* p, ana_engine_study* st);

#endif
