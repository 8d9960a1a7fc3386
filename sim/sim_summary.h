/* sim_summary: the per-step summary of a run, as a table and as JSON (cJSON).
 * The JSON carries the same numbers as the table (NaN -> null), plus the final
 * parameters, the whole-run hold metrics, the status and the log's path. */
#ifndef SIM_SUMMARY_H
#define SIM_SUMMARY_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "mmc_params.h"
#include "sim.h"
#include "sim_metrics.h"
#include "sim_scenario.h"

enum { SIM_STEPS_MAX = 4 * SIM_SCHEDULE_MAX };

typedef struct sim_summary {
  const sim_scenario* sc;
  mmc_params params;          /* the run's final parameters */
  char status[320];           /* "ok" or the divergence message */
  int diverged;
  double t_end_s;             /* last logged time, s */
  char log_path[1100];        /* "" when no log was written */
  double wall_s;              /* wall-clock time of the loop, s */
  long physics_steps;
  int integrator;             /* SIM_INTEGRATOR_EULER or _RK4 */
  sim_hold_metrics hold;
  int n_phases;               /* the plant's phases (sim.h: a payload's), each with its plant and peaks */
  sim_phase phase[SIM_PHASES_MAX];
  int n_steps;
  sim_step_metrics steps[SIM_STEPS_MAX];
} sim_summary;

void sim_summary_print(FILE* f, const sim_summary* s);

/* 1 when the run's plant is not the one its parameters describe: phases (a payload), or a model whose
 * mass, I_xx, I_yy, I_zz or z_m differ from p's by more than 1e-9 relative (a body added to it). */
int sim_summary_plant_changed(const sim_summary* s);

/* A new cJSON object (caller frees with cJSON_Delete), or NULL on OOM. */
cJSON* sim_summary_json(const sim_summary* s);

/* The summary of a finished run (sum is cleared first): p its parameters, the status and times of
 * res, the hold and step metrics of its rows; log_path out_dir/log.csv when out_dir. */
struct sim_result;
void sim_summary_from_result(sim_summary* sum, const sim_scenario* sc, const mmc_params* p,
                             const struct sim_result* res, const char* out_dir);

#endif
