/* exp_flight: the kinds that fly the scenario's schedule once and summarise every reference step.
 *
 *   flight        free flight (models/mmc_quad.xml): DIR/log.csv, the step summary (sim_summary.h)
 *                 with a `compare: {controller: NAME}` block, flown again with that built-in controller
 *                 (no log): the two runs' ends side by side (hold.final_*), summary.json's `compare`
 *   gimbal_steps  the same on the gimbal testbed (models/mmc_gimbal.xml, Figs. 22, 23), then flown
 *                 again with the angle integrator switched the other way (Ki_out = 0 if the run had
 *                 one, else the testbed's 1), and per step the static error of both runs beside the
 *                 testbed's statics for P only,
 *                     e = -(k r + tau_off) / (K - k)  within +- f / (K - k),
 *                     K = 2 m g Kp_in Kp_out,  k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2,
 *                     tau_off = M g x_b (pitch), -M g y_b (roll),  f = gimbal_friction
 *                 (tests/exp/exp_gimbal_test.c checks it; sensor bias and noise are not in it).
 *
 * The sweep's case document of a flight (exp_kind.sweep_doc) is the run's JSON summary without its
 * wall times, plus two objects of ours:
 *   response.*  of the last reference step (the stability verdict): err_mid, err_late = peak |y - ref|
 *               of the stepped axis in the third and fourth quarter of its window; decay_ratio =
 *               err_late / err_mid; stable = not diverged and (decay_ratio < 0.95 or err_late <
 *               1e-3 |step|) and no limit cycle (hold.limit_cycle: a mass swinging stop to stop 4 or
 *               more times in the run's last quarter, or swinging without decay short of the stops,
 *               sim_metrics.h; also given as limit_cycle).  A stable loop's
 *               error envelope shrinks from one quarter to the next; a loop beyond its critical gain
 *               grows until the masses saturate and then holds a limit cycle (ratio ~1), so the 5 %
 *               margin separates the two, and the rail swings say it outright.
 *   analysis.*  the linear prediction for the same parameters (only when a metric asks for it):
 *               kp_out_crit = critical Kp_out of the exact sampled cascade
 *               (ana_cascade_exact_critical_gain) at the case's Kp_in, its spectral_radius at
 *               (Kp_in, Kp_out) and stable = spectral_radius < 1. */
#ifndef EXP_FLIGHT_H
#define EXP_FLIGHT_H

#include "exp.h"
#include "sim_summary.h"

/* The adaptive controller's state at the end of a flight (controller: adaptive; have 0 otherwise). */
typedef struct exp_flight_adapt {
  int have;
  double I_kgm2[2], z_m[2];   /* the RLS estimates, roll then pitch */
  double Kp_in[2], Kp_in0[2]; /* the scheduled and the design gain */
  long n_updates[2];
} exp_flight_adapt;

typedef struct exp_flight_result {
  sim_summary sum;     /* the run's summary */
  sim_result res;      /* its result: status, counts, metrics (no rows: the log streams to its file) */
  int compared;        /* gimbal_steps: 1 when the run with the integrator the other way was flown;
                          flight: 1 when the compare: block's controller was flown */
  sim_summary* other;  /* that run's summary (owned) */
  sim_scenario* other_sc; /* flight: the scenario with the compare: controller (owned, a shallow copy) */
  char note[1100];     /* why the comparison is missing, "" otherwise */
  exp_flight_adapt adapt; /* flight: the adaptive controller's end */
} exp_flight_result;

/* For an adaptive flight's summary: the rate loop's gain margin kp_in_crit / Kp_in (exact ZOH, the
 * phase's plant, exp_plant.h) of the first phase with the design gain (*gm_design) and of the last
 * phase with the scheduled gain (*gm_end), and the last phase's I and z = (1 - 4 m / M') z_m for the
 * axis.  0, or -1. */
int exp_flight_adapt_margins(const sim_summary* sum, const exp_flight_adapt* ad, int axis, double* gm_design,
                             double* gm_end, double* I_true, double* z_true);

/* A flight flown by its caller (mmcsim view: exp_open, then its own sim_begin, ticks, sim_end) made
 * the kind flight's result, as `mmcsim run` makes it: exp_flight_take after sim_end (r->res set by
 * the caller, r's other fields zero; s not yet closed): the summary (the log in c->out_dir) and the
 * adaptive controller's end; then exp_flight_compare (s closed or not): the scenario's compare:
 * block's run flown headless, its log c->out_dir/compare/log.csv (nothing without the block or after
 * a stop request).  The kind's print and json (exp_kind_flight) then give run's table and summary;
 * exp_result_free(&exp_kind_flight, r) frees it.  exp_flight_compare: 0, or -1 with e. */
void exp_flight_take(const exp_ctx* c, sim* s, exp_flight_result* r);
int exp_flight_compare(const exp_ctx* c, exp_flight_result* r, mmc_err* e);

/* P-only static error (deg) of an attitude step to r_deg on the testbed, and its friction band (deg). */
void exp_gimbal_static_error(const mmc_params* p, int axis, double r_deg, double* e_deg, double* band_deg);

/* Fly sc once (kind flight or gimbal_steps without the comparison): the model loaded, the --set
 * strings applied, the log into out_dir (NULL: none), the summary into sum (large: heap or static).
 * 0 when the run completed or diverged (sum->diverged), -1 with e.  For tests and small programs;
 * the commands go through the kind table. */
int exp_fly(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, sim_summary* sum,
            mmc_err* e);

#endif
