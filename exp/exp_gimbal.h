/* run_gimbal: what `mmcsim run` adds for kind gimbal_steps [issue 5]: the same scenario flown again with
 * the angle integrator switched the other way (Ki_out = 0 if the run had one, else the testbed's 1), and
 * per step the static error of both runs beside the testbed's statics for P only,
 *     e = -(k r + tau_off) / (K - k)  within +- f / (K - k),
 *     K = 2 m g Kp_in Kp_out,  k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2,
 *     tau_off = M g x_b (pitch), -M g y_b (roll),  f = gimbal_friction
 * (tests/exp/exp_gimbal_test.c checks it; sensor bias and noise are not in it). */
#ifndef EXP_GIMBAL_H
#define EXP_GIMBAL_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "sim_summary.h"

/* P-only static error (deg) of an attitude step to r_deg on the testbed, and its friction band (deg). */
void exp_gimbal_static_error(const mmc_params* p, int axis, double r_deg, double* e_deg, double* band_deg);

/* Fly sc again with the integrator the other way, print the comparison on table, return it as JSON
 * (NULL on failure, with a message on stderr). */
cJSON* exp_gimbal_compare(const sim_scenario* sc, const char* const* sets, int n_sets, const sim_summary* sum,
                          FILE* table);

#endif
