/* exp_conv: kind convergence: the crossover (kind frequency_response) and the critical outer gain
 * (kind critical_gain) of the same scenario against the physics step and MuJoCo's integrators, with
 * the observed order of convergence.
 *
 *   convergence: {steps_s: [0.00025, 0.0005, 0.001, 0.002, 0.005, 0.01], integrators: [euler, rk4],
 *                 quantities: [crossover, critical_gain]}
 * Each (integrator, step) runs the scenario's frequency_response: and critical_gain: blocks as those
 * kinds do, with timestep_s and integrator replaced.  The reference of each quantity is RK4 at the
 * smallest step when RK4 is listed (else the first integrator's smallest step); the error of a run is
 * its relative difference from it, the observed order of an integrator the least-squares slope of
 * log |error| against log timestep_s over its runs whose |error| is above the floor (1e-10 for the
 * crossover, 1e-9 for the critical gain: what the measurements resolve, exp_conv.c), NAN with fewer
 * than two such runs.
 *
 * The critical gain of a run: the final bisection bracket [K_lo, K_hi] (stable, unstable) and the
 * log of the envelope ratio at its ends interpolated linearly to 0 (the ratio is exp(sigma t) of the
 * dominant pair, sigma linear in K near the boundary): resolved far below rel_tol, so the error
 * of small steps is not hidden by the bracket.  The bisection's own midpoint is kept beside it.
 * Files: DIR/convergence.csv (one row per run); JSON: the runs, the orders, the reference. */
#ifndef EXP_CONV_H
#define EXP_CONV_H

#include "exp.h"

enum { EXP_CONV_STEPS_MAX = 16, EXP_CONV_INTEGRATORS = 2 };

typedef struct exp_conv_cfg {
  int n_steps;
  double steps_s[EXP_CONV_STEPS_MAX]; /* physics steps, s (each divides T_s) */
  int n_integrators;
  int integrators[EXP_CONV_INTEGRATORS]; /* SIM_INTEGRATOR_EULER / _RK4 */
  int crossover;                         /* 1: the crossover is measured */
  int critical_gain;                     /* 1: the critical gain is measured */
} exp_conv_cfg;

extern const sim_block exp_conv_block;

typedef struct exp_conv_run {
  int integrator;
  double timestep_s;
  double crossover_rad_s;   /* NAN when not measured */
  double critical_gain;     /* interpolated in the final bracket (NAN when not measured) */
  double critical_mid;      /* the bisection's midpoint */
  double err_crossover;     /* relative to the reference */
  double err_critical;
  double physics_steps;     /* of the run's simulations */
  double wall_s;
} exp_conv_run;

typedef struct exp_conv_result {
  mmc_params p;
  int n_runs;
  exp_conv_run run[EXP_CONV_STEPS_MAX * EXP_CONV_INTEGRATORS];
  int n_integrators;
  int integrators[EXP_CONV_INTEGRATORS];
  double order_crossover[EXP_CONV_INTEGRATORS]; /* observed order per integrator (NAN: too few points) */
  double order_critical[EXP_CONV_INTEGRATORS];
  double expected_order[EXP_CONV_INTEGRATORS];  /* 1 for Euler, 4 for RK4 */
  double ref_crossover_rad_s, ref_critical_gain; /* the reference values */
  int ref_run;                                   /* its index in run[] */
  double ana_crossover_rad_s;                    /* the free-flight plant's, from the analysis */
  double ana_critical_gain;
  double floor_crossover, floor_critical;        /* the error floors of the order fits */
} exp_conv_result;

int exp_conv(const exp_ctx* c, exp_conv_result* r, mmc_err* e);
void exp_conv_print(FILE* f, const exp_conv_result* r);
int exp_conv_csv(const exp_conv_result* r, const char* out_dir, mmc_err* e);
cJSON* exp_conv_json(const exp_conv_result* r);

#endif
