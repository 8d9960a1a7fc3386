/* sim_modules: what a scenario file can add to every simulation, as one table.
 *
 * A module is a block of the scenario file (sim_scenario.h) and what it attaches to a simulation
 * when the file has the block: hooks of the hook table (sim.h) with a context of its own.  The
 * scenario loader offers every module's block in every file; sim_open attaches every module whose
 * block is present, in the table's order (sensors first: what the controller measures).
 *
 * A new module (a wind model, a force disturbance, a payload event): one file sim/sim_NAME.c that
 * defines its block and `const sim_module sim_module_NAME` (attach: allocate the context, add the
 * hooks, the context freed by the hook's close), one row in k_modules of sim/sim_modules.c, and the
 * file in sim/CMakeLists.txt. */
#ifndef SIM_MODULES_H
#define SIM_MODULES_H

#include "mmc_err.h"
#include "sim_scenario.h"

struct sim;

typedef struct sim_module {
  const sim_block* block;
  /* Attach to s, whose parameters and model are final: cfg is the block's configuration. */
  int (*attach)(struct sim* s, const void* cfg, mmc_err* e);
} sim_module;

int sim_module_count(void);
const sim_module* sim_module_at(int i);

#endif
