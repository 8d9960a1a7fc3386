/* exp_presets: two parameter sets side by side (`mmcsim analyze --gazebo`, block G1; --json `presets`):
 * Table 1 (scenarios/pitch_step_table1.yaml, models/mmc_quad.xml) against the authors' released Gazebo
 * simulator's set (scenarios/pitch_step_gazebo.yaml, models/morus_gazebo.xml) and against the Gazebo
 * vehicle and servo under Table 1's cascade gains (pitch_step_gazebo_t1gains.yaml: the servo's effect
 * alone, docs/MODEL.md 7.1), each
 *   - the mass properties check-model measures on its model (M, I_xx, I_yy, I_zz about the CoG),
 *   - its loops as it flies (analysis/ana_loops.h: its servo law, its angle PI): the plant's unit-gain
 *     crossover, the rate and angle loops' crossover, margins and critical gains, the angle's step,
 *   - the same step flown (the scenario: one pitch step, the flight kind): rise, overshoot, settling,
 *     the masses' peak.
 * The parameters are each scenario's (its model's numerics, its params:), then the caller's overrides. */
#ifndef EXP_PRESETS_H
#define EXP_PRESETS_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "ana_loops.h"
#include "mmc_err.h"
#include "sim_metrics.h"
#include "sim_setup.h"

enum { EXP_PRESETS_N = 3, EXP_PRESETS_TRAJ_MAX = 4096 };

typedef struct exp_preset {
  const char* name;                  /* "table1", "gazebo", "gazebo_t1gains" */
  char scenario[1024], model[1024];  /* the paths flown */
  mmc_params p;                      /* the set */
  double mass_kg, inertia_kgm2[3];   /* check-model: the compiled model's */
  ana_loops lin;                     /* the analysis */
  double step_deg;                   /* the flown pitch step */
  sim_step_response sim;             /* its response in the simulation */
  double sim_mass_max_m;             /* the masses' peak displacement there */
  int sim_limit_cycle;               /* a limit cycle: masses swinging stop to stop, or without decay short of
                                        the stops (sim_hold_metrics.limit_cycle) */
  double t_step_s;                   /* when the step came */
  int n_traj;                        /* the flight's pitch at every tick: t (from the run's start), deg */
  double traj_t_s[EXP_PRESETS_TRAJ_MAX], traj_pitch_deg[EXP_PRESETS_TRAJ_MAX];
} exp_preset;

typedef struct exp_presets {
  exp_preset set[EXP_PRESETS_N];
} exp_presets;

/* scenarios[i]: the three pitch-step scenarios (in the order above); ov: overrides for both (NULL: none).
 * 0, or -1 with e (a scenario or model that does not load, a run that fails). */
int exp_presets_run(const char* const scenarios[EXP_PRESETS_N], const sim_overrides* ov, exp_presets* r, mmc_err* e);
void exp_presets_print(FILE* f, const exp_presets* r);
/* path: CSV of the steps, one row per tick from the step on: t_s (from the step), then for each set
 * NAME_sim_deg (flown) and NAME_ana_deg (the analysis' exact sampled step, NaN when unstable), the
 * pitch change from its value at the step.  0, or -1 with err. */
int exp_presets_write_steps(const exp_presets* r, const char* path, char* err, size_t errsz);
cJSON* exp_presets_json(const exp_presets* r);

#endif
