/* exp_plant: the linear analysis of the plant each phase of a run simulated (sim.h's sim_phase: the
 * model's own mass properties, a payload's), so that the summary never analyses the nominal plant
 * when the simulated one differs.
 *
 * For each phase and axis (roll with I_xx, pitch with I_yy) the parameters of the run with the
 * plant's M, I_xx, I_yy, I_zz and z_m (exp_plant_params), then as `mmcsim analyze` does for the
 * free-flight plant (ana_free_flight_servo: mu = m / M' of the phase):
 *   G(z)         the ZOH of (38) with the free-flight servo at T_s
 *   kp_in_crit   the rate loop's critical gain (A7: ana_critical_gain of G(z)), and the margins of
 *                Kp_in G(z)
 *   kp_out_crit  the critical Kp_out of the exact sampled cascade at the run's Kp_in
 *                (ana_cascade_exact_critical_gain), and the margins of Kp_out times (61)
 * and a warning when the run's fixed Kp_in or Kp_out is at or beyond the critical value of that
 * plant (the paper's Fig. 13 point: a payload below the CoG raises z_m, the right-half-plane zero of
 * (38) moves in and the rate loop tolerates less gain). */
#ifndef EXP_PLANT_H
#define EXP_PLANT_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "ana_tf.h"
#include "sim_summary.h"

typedef struct exp_plant_axis {
  double kp_in_crit;    /* critical Kp_in of the rate loop (ZOH) */
  ana_margins rate;     /* margins of Kp_in G(z) */
  double kp_out_crit;   /* critical Kp_out of the exact cascade at Kp_in */
  ana_margins outer;    /* margins of Kp_out (61) */
  int beyond;           /* 1: Kp_in >= kp_in_crit or Kp_out >= kp_out_crit */
} exp_plant_axis;

typedef struct exp_plant_lin {
  exp_plant_axis axis[2]; /* roll, pitch */
} exp_plant_lin;

/* p with the plant's M, I_xx, I_yy, I_zz and z_m. */
void exp_plant_params(const mmc_params* p, const sim_plant* pl, mmc_params* out);
/* The analysis of the run's parameters p on plant pl; 0, or -1 when a transfer function fails. */
int exp_plant_analyse(const mmc_params* p, const sim_plant* pl, exp_plant_lin* out);

/* The phases' analysis as lines of the summary table, with the warnings (only when the plant is not
 * the parameters' own: sim_summary_plant_changed); and into the JSON summary doc, an "analysis"
 * object in each entry of doc.phases. */
void exp_plant_print(FILE* f, const sim_summary* s);
void exp_plant_json(cJSON* doc, const sim_summary* s);

#endif
