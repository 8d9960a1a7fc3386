/* sim_step_check: is a physics step fine enough for the fast dynamics it integrates?  The mass servo
 * (the plugin's explicit PD force and its speed-torque curve, under MuJoCo's Euler or RK4 step) and
 * the rotor lag (MuJoCo's filter actuator, explicit).  A step beyond either limit makes the run
 * chatter or overshoot, bounded, and end "ok" with a meaningless result: it is refused at open. */
#ifndef SIM_STEP_CHECK_H
#define SIM_STEP_CHECK_H

#include "mmc_err.h"
#include "mmc_params.h"

/* 0, or -1 with an input error naming where (the scenario, or NULL), the limit and what to change.
 * integrator: SIM_INTEGRATOR_* (sim_scenario.h). */
int sim_step_check(const char* where, double timestep_s, int integrator, const mmc_params* p, mmc_err* e);

#endif
