/* exp_gain: the critical outer gain on the nonlinear simulation (A10, Figs. 17, 18), two kinds.
 *
 *   gain_ramp: {axis: pitch, k_start: 1.4, k_step: 1, period_s: 10, ref_deg: 1}
 *     the paper's experiment: Kp_out of one axis rises by k_step every period_s; DIR/gain_ramp.csv,
 *     DIR/log.csv
 *   critical_gain: {axis: pitch, k_lo: 4, k_hi: 16, rel_tol: 0.01, ref_deg: 0.2, window_s: 30}
 *     fixed-gain runs classified stable / unstable, bisected
 * Both need the flight controller (its Kp_out setter, ctl_flight.h).  Details in exp_gain.c. */
#ifndef EXP_GAIN_H
#define EXP_GAIN_H

#include "exp.h"

typedef struct exp_gain_cfg {
  int axis;             /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double k_start;       /* ramp: first Kp_out, 1/s */
  double k_step;        /* ramp: Kp_out added every period_s, 1/s */
  double period_s;      /* ramp: time per gain level, s */
  double ref_deg;       /* small reference step (ramp: sign alternates each level), deg */
  double k_lo, k_hi;    /* bisection bracket of Kp_out, 1/s */
  double rel_tol;       /* bisection stops when (k_hi - k_lo) / k_lo < rel_tol */
  double window_s;      /* critical_gain: length of each fixed-gain run, s */
} exp_gain_cfg;

extern const sim_block exp_gain_ramp_block, exp_critical_gain_block;
extern const exp_kind exp_kind_gain_ramp, exp_kind_critical_gain;

enum { EXP_GAIN_LEVELS_MAX = 64, EXP_GAIN_TRIALS_MAX = 64 };

typedef struct exp_gain_level {
  double Kp_out;        /* gain of this level, 1/s */
  double t0_s;          /* start of the level */
  double decay;         /* oscillation amplitude, second half / first half of the level */
  double amp_deg;       /* peak-to-peak angle in the level's second half, deg */
  int mass_at_stop;     /* a mass reached +-dl in this level */
} exp_gain_level;

/* A trial whose last third swings by more than this times |ref_deg| peak to peak has left the linear
 * regime: unstable whatever its envelope ratio (exp_gain.c). */
#define EXP_GAIN_LINEAR_P2P 4.0

typedef struct exp_gain_trial {
  double Kp_out;
  int stable;           /* 1 stable, 0 unstable */
  double ratio;         /* envelope ratio: peak-to-peak angle of the last third / of the middle third */
  double p2p_end_deg;   /* the last third's peak-to-peak angle, deg (inf: diverged) */
  int beyond_linear;    /* 1: p2p_end_deg > EXP_GAIN_LINEAR_P2P |ref_deg| */
} exp_gain_trial;

typedef struct exp_gain_result {
  mmc_params p;
  int axis;
  int ramp;                       /* 1: gain_ramp, 0: critical_gain */
  int n_levels;
  exp_gain_level level[EXP_GAIN_LEVELS_MAX];
  double onset_gain;              /* ramp: gain of the first level with sustained oscillation (NAN if none) */
  double onset_t_s;
  int onset_mass_at_stop;         /* masses hit their stops at or after onset */
  int n_trials;
  exp_gain_trial trial[EXP_GAIN_TRIALS_MAX];
  double predicted_onset_gain;    /* ramp: the linear prediction of the onset level (see exp_gain.c) */
  double critical_gain;           /* bisection: midpoint of the final bracket (NAN for the ramp) */
  double bracket_lo, bracket_hi;
  int rotor;                      /* 1: the classic rotor cascade (controller rotor): the analytical columns are
                                   * its sampled cascade on the near-hover rotor plant (analysis/ana_engine.h,
                                   * with T_r and T_dead), the paper's and the linearisation's NAN */
  double analytical_exact;        /* exact sampled cascade on the free-flight plant (analyze's free_flight) */
  double analytical_printed;      /* the same on (38) as printed (analyze's outer_critical_gain_exact) */
  double analytical_paper_conv;   /* outer_critical_gain, (61) convention */
  double linearised_exact;        /* exact sampled cascade around the MuJoCo linearisation (A10, 3rd column) */
  double paper_root_locus;        /* the paper's 8.2 (params/mmc_paper.h) */
  double paper_sim;               /* the paper's ~7.5 */
  double rel_diff;                /* (critical or onset - exact) / exact */
  double wall_s;
} exp_gain_result;

/* The kind of c's scenario (gain_ramp or critical_gain). */
int exp_gain(const exp_ctx* c, exp_gain_result* r, mmc_err* e);
void exp_gain_print(FILE* f, const exp_gain_result* r);
cJSON* exp_gain_json(const exp_gain_result* r);

#endif
