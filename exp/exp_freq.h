/* exp_freq: kind frequency_response: sinusoids of the plant input u in hover, G(jw) = Y/U by DFT over
 * whole periods, the crossover |G| = 1, against the analytical plant of the same parameters and a
 * linearisation of the MuJoCo model itself (exp_lin.h).
 *
 *   frequency_response: {axis: pitch, amplitude: 0.005, w_rad_s: [1, 2, 4, 8], settle_s: 6,
 *                        periods: 3, refine: 2}
 * amplitude in m (a mass law) or rad/s (a rotor law); refine: extra runs at the interpolated
 * crossover (secant steps).  Files: DIR/frequency_response.csv. */
#ifndef EXP_FREQ_H
#define EXP_FREQ_H

#include "exp.h"

typedef struct exp_freq_cfg {
  int axis;                     /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double amplitude;             /* excitation of u: m (mmc) or rad/s (rotor) */
  int n_w;                      /* frequencies in w_rad_s[] */
  double w_rad_s[EXP_LIST_MAX]; /* excitation frequencies, rad/s */
  double settle_s;              /* transient before the DFT window, s */
  int periods;                  /* whole periods in the DFT window */
  int refine;                   /* extra runs at the interpolated crossover (secant steps) */
} exp_freq_cfg;

extern const sim_block exp_freq_block;

typedef struct exp_freq_point {
  double w_rad_s;      /* excitation frequency actually used (whole periods on the tick grid) */
  double mag;          /* |G| simulated (ZOH half-sample corrected to the continuous plant) */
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
  int rotor;                    /* 1: the law's input is a rotor differential (ctl_law.u_kind) */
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

int exp_freq(const exp_ctx* c, exp_freq_result* r, mmc_err* e);
void exp_freq_print(FILE* f, const exp_freq_result* r);
int exp_freq_csv(const exp_freq_result* r, const char* out_dir, mmc_err* e);
cJSON* exp_freq_json(const exp_freq_result* r);

#endif
