/* ana_report: every linear result of the paper (MODEL.md section 6, A1-A10) for
 * one parameter set, computed once, for the table, the JSON and the plot data. */
#ifndef ANA_REPORT_H
#define ANA_REPORT_H

#include <cjson/cJSON.h>

#include "ana_compare.h"
#include "ana_design.h"
#include "ana_hybrid.h"
#include "ana_engine.h"
#include "ana_tf.h"
#include "ana_vehicle.h"
#include "mmc_paper.h"
#include "mmc_params.h"

/* Study conditions the paper states, from its table (params/mmc_paper.h; none is copied here).
 * A4, Fig. 7: the servo damping, the inertia at which the minimum omega_mm is read, the gain- and
 * phase-margin limits, the omega_mm range of the sweep, and the inertias of its family of curves. */
#define ANA_A4_ZETA (mmc_paper(MMC_PAPER_A4_ZETA_MM))
#define ANA_A4_I_YY (mmc_paper(MMC_PAPER_A4_I_YY_KGM2))
#define ANA_A4_GM_MIN (mmc_paper(MMC_PAPER_A4_GAIN_MARGIN_MIN))
#define ANA_A4_PM_MIN_DEG (mmc_paper(MMC_PAPER_A4_PHASE_MARGIN_MIN_DEG))
#define ANA_A4_W_LO (mmc_paper(MMC_PAPER_A4_OMEGA_MM_LO_RAD_S))
#define ANA_A4_W_HI (mmc_paper(MMC_PAPER_A4_OMEGA_MM_HI_RAD_S))
#define ANA_A4_I_LO (mmc_paper(MMC_PAPER_A4_I_YY_LO_KGM2))
#define ANA_A4_I_HI (mmc_paper(MMC_PAPER_A4_I_YY_HI_KGM2))
/* A8, Fig. 13: the rate-loop P gain designed for z_m = MMC_PAPER_A8_Z_M_DESIGN_M, run at the z_m where
 * the paper finds it stable, at that design z_m, and at its stability boundary (ana_results.a8_z_m). */
#define ANA_A8_KP (mmc_paper(MMC_PAPER_A8_RATE_KP))
enum { ANA_A6_NZ = 4, ANA_A7_NZ = 9, ANA_A8_NZ = 3 };
/* Step-response horizon of the cascade and rate-loop steps, s. */
#define ANA_STEP_HORIZON_S 10.0
/* Horizon of the position loop's disturbance response, s. */
#define ANA_POSITION_HORIZON_S 60.0

typedef struct ana_results {
  mmc_params p;
  int gimbal;                 /* 1: G_gb (47) in place of G_mm (38) */
  ana_tf plant_c, plant_d;    /* G_mm (or G_gb), continuous and ZOH */
  ana_tf pt1_c, pt1_d;        /* the same with a PT1 servo (T_r) */
  ana_tf rotor_c, rotor_d;    /* G_r (48) */
  ana_tf outer;               /* (61), paper's convention */
  ana_margins m_mmc, m_pt1, m_rotor;        /* discrete ZOH loops (unit gain) */
  ana_margins mc_mmc, mc_pt1, mc_rotor;     /* continuous loops */
  double inner_critical_gain;               /* discrete rate loop, P on ZOH plant */
  double outer_critical_gain;               /* (61) with its integrator */
  double outer_critical_gain_exact;         /* exact sampled-data cascade */
  /* (38) with the free-flight servo (ana_free_flight_servo): what the flying vehicle is; NANs on the
   * gimbal, where (47) already is the plant */
  double ff_omega_mm_rad_s, ff_zeta_mm;
  ana_tf ff_c, ff_d;
  ana_margins m_ff, mc_ff;
  double ff_inner_critical_gain, ff_outer_critical_gain_exact;
  /* the horizontal position loop on that plant (ana_position_loops_build): the margins of its
   * attitude, velocity and position loops, and the largest displacement a held 1 m/s^2 horizontal
   * disturbance (F = M x 1 N) gives, and when (over ANA_POSITION_HORIZON_S); NANs on the gimbal */
  ana_margins pos_att, pos_vel, pos_pos;
  double pos_dist_peak_m_per_m_s2, pos_dist_peak_t_s;
  ana_step_info cascade_step;               /* theta step, (61) closed with Kp_out */
  ana_step_info cascade_step_exact;         /* the exact cascade */
  /* A3, the paper's (50)-(57) for the configured m and L: I_b,yy solved from (57); (56) at (m, L);
   * the optimal arm L_e for m and (56) there; (50) with the masses at the configured travel dl
   * instead of L/2 (what this rail gives); I_b,yy by nu and by point masses, for comparison */
  double I_b_yy, max_ang_acc_rad_s2, optimal_arm_length_m, max_ang_acc_opt_rad_s2, ang_acc_rail_rad_s2;
  double I_b_yy_nu, I_b_yy_points;
  double omega_mm_min_rad_s;                /* A4 with the parameter set's z_m (NAN: never met) */
  double omega_mm_min_zm0_rad_s;            /* A4 with z_m = 0 */
  ana_servo_demand servo;                   /* A5, step of dl */
  double a7_z_m[ANA_A7_NZ], a7_critical_gain[ANA_A7_NZ]; /* A7: rate-loop critical gain vs z_m (ZOH);
                                                            z_m over the paper's range of Figs. 10-12 */
  double a7_critical_gain_continuous[ANA_A7_NZ];         /* the same loop without sampling */
  double a6_z_m[ANA_A6_NZ], a6_peak_rad_s[ANA_A6_NZ];    /* A6: frequency of the |S_z| peak (its poles
                                                            on s = jw; NAN when S_z has none) */
  double a8_z_m[ANA_A8_NZ];
  ana_step_info a8_step[ANA_A8_NZ];         /* A8: rate-loop steps with Kp = ANA_A8_KP */
  double a8_critical_gain[ANA_A8_NZ];
  /* the hybrid controller's loop (ana_hybrid.h), pitch; has_hybrid 0 on the gimbal or with omega_h = 0 */
  int has_hybrid;
  ana_hybrid hybrid;
  ana_engine_study engine;                  /* the loops through the rotors vs T_r (n = 0 on the gimbal) */
  int has_compare;                          /* 1: compare filled (ana_results_compare) */
  ana_compare compare;                      /* the two actuators tuned for the same margins vs T_r */
} ana_results;

/* Compute everything.  p must be valid (mmc_params_validate). 0, or -1 with a message. */
int ana_results_compute(const mmc_params* p, int gimbal, ana_results* r, char* err, size_t errsz);
/* The fair comparison of the actuators (ana_compare.h) into r->compare, after ana_results_compute: what
 * `analyze` prints and writes (about 0.5 s of tuning; the kinds that take ana_results for one number go
 * without it).  Nothing on the gimbal (no thrust); 0, or -1 with a message. */
int ana_results_compare(ana_results* r, char* err, size_t errsz);

/* The plot data of Figs. 4, 5, 7, 8, 9, 10-12, 13, 14 as CSV files in dir (created
 * if missing).  0, or -1 with a message naming the file. */
/* The testbed's plant with its gravity stiffness (ana_g_testbed): what (47) drops, for the gimbal's A2t. */
typedef struct ana_testbed_plant {
  ana_testbed tb;
  ana_tf g;              /* G_tb, continuous */
  double gc_rad_s;       /* its crossover |G_tb| = 1 */
  double ratio_1_rad_s;  /* |G_tb| / |G_gb (47)| at 1 rad/s */
} ana_testbed_plant;
/* 0, or -1 when it cannot be formed. */
int ana_testbed_plant_compute(const ana_results* r, ana_testbed_plant* t);

/* Every result as one JSON object (params, plant, margins, critical gains, steps, studies, and the
 * paper's printed values in "paper"): what `mmcsim analyze --json` prints.  Caller frees with
 * cJSON_Delete; NULL on OOM. */
cJSON* ana_results_json(const ana_results* r);

int ana_plot_data_write(const ana_results* r, const char* dir, char* err, size_t errsz);

#endif
