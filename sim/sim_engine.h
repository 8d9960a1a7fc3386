/* sim_engine: the engine dynamics beyond the paper (plugin/mmc_rotor.h, mmc_engine) in a run.
 *
 * When the run's parameters turn them on (mmc_engine_on: T_r_down, T_r_exp, T_dead, omega_ripple_std,
 * omega_quant), sim_open attaches one substep hook, the first: it steps each rotor's engine by the
 * physics step with the command d->ctrl of that rotor and writes the engine's output speed into the
 * rotor's d->act (MuJoCo holds it: mmc_model_engine_hold), so the force of the step, the next
 * tick's state and the log's omega columns are the engine's.  The ripple of rotor j is seeded by
 * the scenario's seed and j.  Off (the paper's lag, the default), nothing is attached and MuJoCo's
 * filter integrates the speed as before.  sim_open_bare's identifications keep MuJoCo's filter. */
#ifndef SIM_ENGINE_H
#define SIM_ENGINE_H

#include "mmc_err.h"

struct sim;

/* Nothing when the engine dynamics are off; else the hook.  MMC_ERR_NOMEM. */
int sim_engine_attach(struct sim* s, mmc_err* e);

#endif
