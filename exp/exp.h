/* run_exp: the paper's experiments on the nonlinear simulation (issue 4),
 * each checked against the linear analysis (analysis/, the same mmc_params of
 * the run) and against a linearisation of the MuJoCo model itself.
 *
 * Kinds (sim_scenario.h, blocks of the same name):
 *   frequency_response  exp_freq.c  sinusoids of the plant input u in hover,
 *                       G(jw) = Y/U by DFT over whole periods, crossover |G| = 1
 *   gain_ramp           exp_gain.c  Kp_out rising in steps until sustained oscillation
 *   critical_gain       exp_gain.c  fixed-gain runs, stable/unstable, bisected
 *   rate_steps          exp_rate.c  rate-loop P steps over z_m (Fig. 13)
 *   linearize           exp_lin.c   mjd_transitionFD about hover -> pitch TF
 *
 * Every experiment: a table (quantity, paper, analytical, simulated,
 * linearised, relative differences) on `table`, the CSV of its figure in
 * out_dir (NULL: none), and a cJSON object.  The in-process functions fill a
 * result struct so tests can check the numbers.
 *
 * Measured (Table 1 unless said; sim = MuJoCo, ana = analysis/, lin = the
 * MuJoCo linearisation; tests/runner/run_exp_*_test.c check them):
 *   crossover, mmc (38)       ana 3.1018  sim 3.0926 (-0.30 %)  lin 3.0942   paper 2.68
 *     z_m = -0.1              ana 2.7756  sim 2.7737 (-0.07 %)
 *     I_yy = 4                ana 5.2739  sim 5.2339 (-0.76 %)
 *     roll (I_xx)             ana 2.9579  sim 2.9501
 *   crossover, rotor          ana 0.10078 sim 0.10073 (-0.04 %) lin 0.10073  paper 0.12
 *     (the whole vehicle, inertia I_yy: (48) with nu = 1; (48) as printed, nu I_yy: 0.1095)
 *     z_m = -0.1 / I_yy = 4   +0.10 % / -0.07 %
 *   mmc / rotor crossover     30.7 (paper: > 10, 2.68 / 0.12 = 22)
 *   critical Kp_out, bisection to 1 %:  ana (exact sampled) 8.7155, sim 8.805 (+1.0 %),
 *     lin 8.762; z_m = -0.1: 8.909 / 8.992 (+0.9 %); I_yy = 4: 8.115 / 8.242 (+1.6 %);
 *     (61) convention 8.388, paper 8.2
 *   ramp (Fig. 17): onset at the 8.4 level (decay 0.76; 7.4: 0.36), linear prediction 8.4,
 *     exact critical 8.72 (-3.6 %), paper ~7.5; masses at their stops from 9.4 on (Fig. 18)
 *   rate steps, Kp 1.5 (Fig. 13): z_m = -0.2 stable (overshoot 9.6 %, ana 9.7 %);
 *     +0.2 at the edge (rate-loop critical gain 1.515 ana, 1.534 lin), wrong-way start
 *     0.96 of the step (ana 0.93, lin 0.96), envelope ratio 0.36 (lin 0.37, (38) 0.67)
 *   linearisation: DC slope 3.0171 vs 2 m g / I_yy = 3.0185; zeros -14.90, +14.92 vs
 *     +-14.91; servo poles -15.38 +- 8.42j (|p| 17.53, zeta 0.877) vs the PT2S
 *     -14.45 +- 8.96j (17, 0.85): in free flight the body recoils, the servo acts on the
 *     reduced mass 2 m (M - 2 m) / M, so omega and zeta grow by sqrt(M / (M - 2 m)) =
 *     1.031.  That, not the simulation, is why sim and (38) differ by ~1 % in the
 *     critical gain and by 2x in the envelope at the +0.2 stability edge.
 */
#ifndef EXP_H
#define EXP_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "ana_tf.h"
#include "sim.h"

enum { EXP_POINTS_MAX = EXP_LIST_MAX + 24 };

/* ---- frequency response ---- */
typedef struct exp_freq_point {
  double w_rad_s;      /* excitation frequency actually used (whole periods on the tick grid) */
  double mag;          /* |G| simulated (ZOH half-sample and sinc corrected to the continuous plant) */
  double phase_deg;    /* arg G simulated, deg */
  double mag_ana;      /* |G| of the matching analytical model */
  double phase_ana_deg;
  double mag_lin;      /* |G| of the MuJoCo linearisation (NAN if not computed) */
  double mag_tb;       /* |G| of the testbed model with its gravity stiffness, ana_g_testbed (NAN in flight) */
  double phase_tb_deg;
  int refine;          /* 1: a secant run at the estimated crossover, 0: a grid point */
} exp_freq_point;

typedef struct exp_freq_result {
  mmc_params p;                 /* the run's final parameters */
  int controller;               /* sim_controller */
  int axis;
  int n;                        /* points, sorted by w */
  exp_freq_point pt[EXP_POINTS_MAX];
  double crossover_rad_s;       /* simulated |G| = 1 (NAN if not bracketed) */
  double crossover_ana_rad_s;   /* the matching continuous analytical model */
  double crossover_printed_rad_s; /* the model as the paper prints it ((48) with nu; (38) for mmc) */
  double crossover_paper_rad_s; /* the paper's number (49) */
  double crossover_lin_rad_s;   /* the MuJoCo linearisation (NAN if failed) */
  int gimbal;                   /* 1: the gimbal testbed model */
  double crossover_tb_rad_s;    /* the testbed model with its gravity stiffness (NAN in flight) */
  double rel_diff;              /* (sim - ana) / ana */
  double rel_diff_lin;          /* (lin - ana) / ana */
  double max_u;                 /* largest |plant input| seen (linearity check) */
  double wall_s;
  char note[512];               /* which vehicle the analytical value describes */
} exp_freq_result;

/* Run the frequency-response experiment of sc (kind frequency_response). */
int exp_freq(const sim_scenario* sc, const char* const* sets, int n_sets, exp_freq_result* r, char* err,
                 size_t errsz);
void exp_freq_print(FILE* f, const exp_freq_result* r);
int exp_freq_csv(const exp_freq_result* r, const char* out_dir, char* err, size_t errsz);
cJSON* exp_freq_json(const exp_freq_result* r);

/* ---- critical gain: ramp and bisection ---- */
enum { EXP_GAIN_LEVELS_MAX = 64, EXP_GAIN_TRIALS_MAX = 64 };

typedef struct exp_gain_level {
  double Kp_out;        /* gain of this level, 1/s */
  double t0_s;          /* start of the level */
  double decay;         /* oscillation amplitude, second half / first half of the level */
  double amp_deg;       /* peak-to-peak angle in the level's second half, deg */
  int mass_at_stop;     /* a mass reached +-dl in this level */
} exp_gain_level;

typedef struct exp_gain_trial {
  double Kp_out;
  int stable;           /* 1 stable, 0 unstable */
  double ratio;         /* envelope ratio, last third / first third of the error after the step */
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
  double analytical_exact;        /* outer_critical_gain_exact of analyze, same parameters */
  double analytical_paper_conv;   /* outer_critical_gain, (61) convention */
  double linearised_exact;        /* exact sampled cascade around the MuJoCo linearisation (A10, 3rd column) */
  double paper_root_locus;        /* 8.2 */
  double paper_sim;               /* ~7.5 */
  double rel_diff;                /* (critical or onset - exact) / exact */
  double wall_s;
} exp_gain_result;

int exp_gain(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir,
                 exp_gain_result* r, char* err, size_t errsz);
void exp_gain_print(FILE* f, const exp_gain_result* r);
cJSON* exp_gain_json(const exp_gain_result* r);

/* ---- rate-loop steps over z_m ---- */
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

int exp_rate(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir,
                 exp_rate_result* r, char* err, size_t errsz);
void exp_rate_print(FILE* f, const exp_rate_result* r);
cJSON* exp_rate_json(const exp_rate_result* r);

/* ---- linearisation of the simulation ---- */
typedef struct exp_lin_result {
  mmc_params p;
  int axis;
  int n_full;                  /* states of the transition matrix (2 nv + na) */
  int n_red;                   /* states of the reduced pitch channel */
  ana_tf g_lin;                /* reduced model, continuous (s = ln z / h) poles/zeros rebuilt */
  ana_tf g_ana;                /* (38) with the same parameters */
  int n_poles, n_zeros;
  double pole_re[ANA_POLY_CAP], pole_im[ANA_POLY_CAP];
  double zero_re[ANA_POLY_CAP], zero_im[ANA_POLY_CAP];
  int n_poles_ana, n_zeros_ana;
  double pole_ana_re[ANA_POLY_CAP], pole_ana_im[ANA_POLY_CAP];
  double zero_ana_re[ANA_POLY_CAP], zero_ana_im[ANA_POLY_CAP];
  double dc_slope_lin, dc_slope_ana; /* lim s->0 of s G(s), (rad/s^2) per m */
  double crossover_lin_rad_s, crossover_ana_rad_s;
  double h_s;                  /* physics step used for the finite differences */
} exp_lin_result;

/* Linearise the open simulation s about its hover state (sim_reset), pitch
 * (or roll) mass input -> body rate.  s's model step is lowered to h_s for the
 * finite differences and restored. */
int exp_linearize_sim(sim* s, int axis, double h_s, exp_lin_result* r, char* err, size_t errsz);
/* |G(jw)| of the full (unreduced) linearisation at w, for the frequency table. */
int exp_lin_freq(sim* s, int axis, int rotor_input, double h_s, int n_w, const double* w_rad_s,
                     double* mag, double* phase_deg, char* err, size_t errsz);
/* |G| = 1 of the full linearisation, bisected in [w_lo, w_hi] (|G(w_lo)| >= 1 > |G(w_hi)|). */
int exp_lin_crossover(sim* s, int axis, int rotor_input, double h_s, double w_lo, double w_hi,
                          double* wc_rad_s, char* err, size_t errsz);
int exp_lin(const sim_scenario* sc, const char* const* sets, int n_sets, exp_lin_result* r, char* err,
                size_t errsz);
void exp_lin_print(FILE* f, const exp_lin_result* r);
cJSON* exp_lin_json(const exp_lin_result* r);

/* 1 for the kinds exp_command runs (the issue-4 experiments). */
int exp_is_kind(sim_kind k);
/* Dispatch for `mmcsim run` of an experiment kind: table to `table`, CSV in
 * out_dir, JSON on stdout when json.  Returns an exit code (run_commands.h). */
int exp_command(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, int json,
                    FILE* table);

#endif
