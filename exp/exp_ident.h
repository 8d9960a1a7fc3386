/* run_ident: the paper's identification experiments on the gimbal testbed (MODEL.md A12, A13), run on
 * the simulation and fitted by analysis/'s Nelder-Mead (ana_fit, GSL nmsimplex2).
 *
 * identify_inertia (A12), per axis (roll: masses 2, 4; pitch: masses 1, 3) and run:
 *   hold the vehicle level (the gimbal hinges clamped), drive the pair of masses to full displacement
 *   (+dl or -dl, alternating from run to run) for hold_s, release, record the measured angle (the
 *   seeded sensor model, sim_sensors) every T_s for window_s, fit the double integrator (62)
 *   theta = tau t^2 / (2 I) with the paper's torque tau = 2 m g dl.
 *   Truth: the inertia about the hinge axis in that configuration (mj_fullM's diagonal: it includes
 *   the displaced masses, 2 m dl^2 more than I_xx / I_yy, the CoG height, and the ring for pitch).
 *   The fit is also referred back to the paper's definition (about the CoG, masses at mid-arm) by
 *   subtracting the model's own difference.  Bias model: the exact linear response with the true
 *   moment at level (offset x_b / y_b changes it), the pendulum stiffness k = g M cz (cz: height of
 *   the CoG above the rotation point: z_b and the mass plane; > 0 destabilises) and the dry friction,
 *   fitted by (62) in the same way: that "predicted fit" explains a bias (or shows one unexplained).
 * identify_servo (A13), per mass: vehicle held, step of step_m on the mass' reference, its position
 *   recorded every physics step for window_s, PT2S (29) fitted: (omega, zeta) against omega_mm,
 *   zeta_mm; and whether omega_mm clears analyze's minimum (A4 criteria GM >= 5, PM >= 60 deg). */
#ifndef EXP_IDENT_H
#define EXP_IDENT_H

#include <stddef.h>
#include <stdio.h>

#include "exp.h"
#include "mmc_params.h"
#include "sim_sensors.h"

enum { EXP_IDENT_RUNS_MAX = 16 };

typedef struct exp_ident_inertia_cfg {
  int n_runs;             /* runs per axis, 1..EXP_IDENT_RUNS_MAX */
  double hold_s;          /* masses driven while held, s */
  double window_s;        /* fit window after the release, s */
  double timestep_s;      /* physics step, s (T_s a multiple of it) */
  int integrator;         /* SIM_INTEGRATOR_* (sim_scenario.h) */
  sim_sensors_cfg sensors; /* attitude noise etc.; T_s taken from p; run i uses seed + i */
  FILE* series;           /* NULL, or CSV rows of every run's measured and fitted angle (Figs. 20-21),
                             the header EXP_IDENT_INERTIA_CSV_HEADER first, rows as each run ends */
} exp_ident_inertia_cfg;

/* axis (0 roll, 1 pitch), run (1..), sign (+1/-1: the masses' side; the angle is multiplied by it), time
 * after the release, the measured angle, (62) with the fitted I, and the bias model's exact linear
 * response (the model's own moment, stiffness, friction and damping). */
#define EXP_IDENT_INERTIA_CSV_HEADER "axis,run,sign,t_s,theta_meas_rad,theta_fit_rad,theta_bias_model_rad\n"

typedef struct exp_ident_axis {
  double I_fit[EXP_IDENT_RUNS_MAX]; /* per run, kg m^2 */
  double rms_rad[EXP_IDENT_RUNS_MAX];
  int sign[EXP_IDENT_RUNS_MAX];     /* +1: masses to the side that gives a positive moment */
  double I_mean, I_std;             /* over the runs (std: sample, 0 for one run) */
  double I_axis;                    /* truth about the hinge axis in the experiment, kg m^2 */
  double I_param;                   /* the parameter set's I_xx / I_yy */
  double I_cog_est;                 /* I_mean - (I_axis - I_param): the fit in the paper's definition */
  double err_axis_rel;              /* I_mean / I_axis - 1 */
  double err_param_rel;             /* I_cog_est / I_param - 1 */
  double tau_assumed_nm;            /* 2 m g dl (the fit's torque) */
  double tau_true_nm[2];            /* the model's moment at level for sign +1, -1 */
  double stiffness_nm_rad;          /* g M cz: destabilising if > 0 */
  double cz_m;                      /* CoG height above the rotation point, m */
  double I_pred;                    /* (62) fitted to the bias model, mean over the signs used */
  char why[800];                    /* explanation of the bias */
} exp_ident_axis;

typedef struct exp_ident_inertia_result {
  exp_ident_axis axis[2]; /* roll (I_xx), pitch (I_yy) */
} exp_ident_inertia_result;

/* On the testbed model mdl with the final parameters p (sim_params_resolve). */
int exp_ident_inertia(const sim_model* mdl, const mmc_params* p, const exp_ident_inertia_cfg* cfg,
                      exp_ident_inertia_result* r, mmc_err* e);

typedef struct exp_ident_servo_cfg {
  double step_m;      /* reference step, m (|step| < dl: the stops would cut it) */
  double hold_s;      /* settling before the step, s */
  double window_s;    /* fit window, s */
  double timestep_s;  /* physics step, s */
  int integrator;     /* SIM_INTEGRATOR_* (sim_scenario.h) */
  FILE* series;       /* NULL, or CSV rows of each mass' measured and fitted step (Fig. 21), header
                         EXP_IDENT_SERVO_CSV_HEADER first */
} exp_ident_servo_cfg;

/* mass (1..4), time after the step, measured displacement from the rest position, the fitted PT2S (29)
 * step, and the PT2S with the configured omega_mm, zeta_mm. */
#define EXP_IDENT_SERVO_CSV_HEADER "mass,t_s,x_meas_m,x_fit_m,x_config_m\n"

typedef struct exp_ident_servo_result {
  double omega_fit[4], zeta_fit[4], rms_m[4]; /* per mass */
  double omega_mean, omega_std, zeta_mean, zeta_std;
  double omega_mm, zeta_mm;                   /* configured */
  double err_omega_rel, err_zeta_rel;         /* mean / configured - 1 */
  /* analyze's A4 minimum (I = 6, zeta 0.7, GM >= 5, PM >= 60 deg), at the set's z_m (NAN: never met,
   * see mmcsim analyze) and at z_m = 0; and for this vehicle (I_yy, the fitted zeta, z_m = 0) */
  double omega_min_a4, omega_min_a4_zm0, omega_min_vehicle;
  int clears_a4_zm0, clears_vehicle;          /* fitted omega >= that minimum */
} exp_ident_servo_result;

int exp_ident_servo(const sim_model* mdl, const mmc_params* p, const exp_ident_servo_cfg* cfg,
                    exp_ident_servo_result* r, mmc_err* e);

/* The identify: block of both kinds (identify_inertia, identify_servo):
 *   identify: {runs: 4, hold_s: 1, window_s: 0.8, step_m: 0.1}
 * window_s absent: 0.8 s for the inertia, 1 s for the servo.  Files: DIR/fit.csv, the measured and
 * fitted series (the report's Figs. 20-21). */
typedef struct exp_ident_block_cfg {
  int runs;        /* identify_inertia: runs per axis */
  double hold_s;   /* masses driven (inertia) or settled (servo) while the vehicle is held, s */
  double window_s; /* fit window, s (NAN: the kind's default) */
  double step_m;   /* identify_servo: reference step, m */
} exp_ident_block_cfg;

extern const sim_block exp_ident_block;

#endif
