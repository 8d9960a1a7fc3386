/* ana_compare: a fair comparison of the two attitude actuators (docs/MODEL.md section 6.4), each
 * path tuned for the same margins, as a function of the engine lag T_r. */
#ifndef ANA_COMPARE_H
#define ANA_COMPARE_H

#include "ana_engine.h"
#include "ana_tf.h"
#include "mmc_params.h"

/* ---- The fair comparison (docs/MODEL.md section 6.4): each attitude path tuned for the same margins ----
 * The tuning rule, the same for both paths: the inner (rate) P gain is the largest with the inner
 * loop's phase margin >= ANA_TUNE_PM_DEG and gain margin >= ANA_TUNE_GM; with that loop closed, the
 * outer (angle) P gain is the largest with the outer loop's margins the same.  (Where a loop cannot
 * reach the phase margin at any gain, its gain is the one of the largest phase margin, GM held.)
 * What each reaches: the closed loop's bandwidth (|theta / theta_ref| = 1/sqrt 2, the first
 * frequency it falls there) and the exact cascade's angle step (rise 10-90 %, overshoot, 2 %
 * settling).  The mass path's plant (38) (free-flight servo) has no T_r; the rotor path's is the
 * near-hover rotor plant with T_r and T_dead. */
#define ANA_TUNE_PM_DEG 60.0
#define ANA_TUNE_GM 2.0

typedef struct ana_tuned {
  double Kp_in, Kp_out;         /* the tuned gains */
  ana_cascade_margins m;        /* the margins they give */
  int inner_pm_bound, outer_pm_bound; /* 1: the phase margin set the gain, 0: the gain margin */
  double bandwidth_rad_s;       /* -3 dB of the closed angle loop */
  ana_step_info step;           /* the exact cascade's unit angle step */
} ana_tuned;

/* Tune the cascade on plant_c (continuous rate plant) at T_s with dead time tau_s.  0, or -1. */
int ana_tune_cascade(const ana_tf* plant_c, double T_s, double tau_s, ana_tuned* t);

typedef struct ana_compare {
  ana_tuned mmc;                      /* the masses: no T_r */
  int n;
  double T_r_s[ANA_ENGINE_NT];
  ana_tuned rotor[ANA_ENGINE_NT];     /* the rotors at each T_r of the study */
  /* where the rotor path's curve meets the mass path's constant (NAN: no crossing in
   * [ANA_COMPARE_T_LO_S, ANA_COMPARE_T_HI_S]): the engine lag below which the rotors are faster */
  double cross_bandwidth_T_r_s, cross_rise_T_r_s;
} ana_compare;
#define ANA_COMPARE_T_LO_S 0.005
#define ANA_COMPARE_T_HI_S 2.0

int ana_compare_compute(const mmc_params* p, ana_compare* c);

#endif
