/* exp_lin: kind linearize: the MuJoCo model itself linearised about hover (mjd_transitionFD), the
 * pitch (or roll) mass input to the body rate, reduced to the states that connect them, against (38)
 * with the same parameters; also the third column of the other experiments (the same loop around
 * the linearisation).  The axis is the frequency_response: block's (exp_freq.h). */
#ifndef EXP_LIN_H
#define EXP_LIN_H

#include "ana_tf.h"
#include "exp.h"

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

/* Linearise the open simulation s about its hover state (sim_reset), pitch (or roll) mass input ->
 * body rate.  s's model step is lowered to h_s for the finite differences and restored. */
int exp_linearize_sim(sim* s, int axis, double h_s, exp_lin_result* r, mmc_err* e);
/* |G(jw)| of the full (unreduced) linearisation at w, for the frequency table (e may be NULL). */
int exp_lin_freq(sim* s, int axis, int rotor_input, double h_s, int n_w, const double* w_rad_s, double* mag,
                 double* phase_deg, mmc_err* e);
/* |G| = 1 of the full linearisation, bisected in [w_lo, w_hi] (|G(w_lo)| >= 1 > |G(w_hi)|). */
int exp_lin_crossover(sim* s, int axis, int rotor_input, double h_s, double w_lo, double w_hi, double* wc_rad_s,
                      mmc_err* e);
int exp_lin(const exp_ctx* c, exp_lin_result* r, mmc_err* e);
void exp_lin_print(FILE* f, const exp_lin_result* r);
cJSON* exp_lin_json(const exp_lin_result* r);

#endif
