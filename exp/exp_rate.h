/* exp_rate: kind rate_steps: rate-loop P steps over z_m with the angle loop open (A8, Fig. 13),
 * against the ZOH of (38) at each z_m and the same loop around the MuJoCo linearisation.
 *
 *   rate_steps: {axis: pitch, Kp_rate: 1.5, rate_deg_s: 1, z_m: [-0.2, 0, 0.2]}
 * Needs the flight controller (its angle loop is opened, ctl_flight.h).  Files: DIR/rate_steps.csv. */
#ifndef EXP_RATE_H
#define EXP_RATE_H

#include "exp.h"

typedef struct exp_rate_cfg {
  int axis;                 /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double Kp_rate;           /* rate-loop P gain, m per rad/s */
  double rate_deg_s;        /* rate reference step, deg/s */
  int n_z;                  /* values in z_m[] */
  double z_m[EXP_LIST_MAX]; /* mass-plane heights, m */
} exp_rate_cfg;

extern const sim_block exp_rate_block;

typedef struct exp_rate_case {
  double z_m;
  double undershoot_sim, undershoot_ana;   /* wrong-way start, fraction of the final value */
  double overshoot_sim_pct, overshoot_ana_pct;
  double growth_sim, growth_ana;           /* oscillation envelope, last third / first third */
  double critical_gain_ana;                /* discrete rate-loop critical gain at this z_m */
  double undershoot_lin, growth_lin;       /* the same loop around the MuJoCo linearisation */
  double critical_gain_lin;
  int diverged;
} exp_rate_case;

typedef struct exp_rate_result {
  mmc_params p;
  int n;
  exp_rate_case c[EXP_LIST_MAX];
  double wall_s;
} exp_rate_result;

int exp_rate(const exp_ctx* c, exp_rate_result* r, mmc_err* e);
void exp_rate_print(FILE* f, const exp_rate_result* r);
cJSON* exp_rate_json(const exp_rate_result* r);

#endif
