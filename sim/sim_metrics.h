/* sim_metrics: step-response metrics of a logged run, per reference step, computed online (row by
 * row, fixed memory) or from kept rows (the same code).
 *
 * Definitions (y sampled at times t, a step at t0 from the measured value
 * y0 = y(t0) to the target r, amplitude A = r - y0, s = (y - y0) / A):
 *   rise time       t(s first reaches 0.9) - t(s first reaches 0.1), linear
 *                   interpolation between samples; NaN if not reached
 *   overshoot       max(0, max s - 1) * 100 %
 *   peak time       time of max s after t0
 *   settling time   time after t0 from which |y - r| <= 2 % |A| until the window ends
 *                   (crossing interpolated); NaN if still outside at the end
 *   steady error    r - y at the window's last sample
 *   undershoot      the largest excursion opposite to the step, max(0, -min s) |A|
 *                   (same unit as y) and max(0, -min s) * 100 % of the step
 * The window of a step runs from its schedule time to the next schedule entry
 * (or the end of the run).  Pure C, no MuJoCo.
 */
#ifndef SIM_METRICS_H
#define SIM_METRICS_H

#include <stddef.h>

#include "sim_log.h"
#include "sim_scenario.h"

typedef struct sim_step_response {
  double amplitude;       /* A = r - y0 */
  double t10_s, t90_s;    /* crossing times after t0, s */
  double rise_time_s;     /* 10-90 %, s */
  double overshoot_pct;   /* % of |A| */
  double peak_time_s;     /* s after t0 */
  double settling_time_s; /* 2 % band, s after t0 */
  double ss_error;        /* r - y(end), unit of y */
  double undershoot;      /* wrong-way excursion, unit of y, >= 0 */
  double undershoot_pct;  /* % of |A| */
} sim_step_response;

/* Metrics of one step response.  t and y are read with strides in bytes
 * (sizeof(double) for plain arrays, sizeof(sim_log_row) for a log); t[0] is the
 * step time, y[0] the value there.  Returns 0, or -1 if n < 2 or A == 0. */
int sim_step_response_compute(const double* t, size_t t_stride, const double* y, size_t y_stride, size_t n,
                              double target, sim_step_response* out);

/* The metrics of one reference step of a run. */
typedef struct sim_step_metrics {
  int axis;                 /* RUN_AXIS_* that steps */
  int entry;                /* schedule entry index */
  double t_step_s, t_end_s; /* window, s */
  double ref_from, ref_to;  /* references before and after (deg or m) */
  sim_step_response resp;
  int cross_axis;           /* the attitude axis held meanwhile (RUN_AXIS_*), -1 if none */
  double cross_dev_deg;     /* peak |angle - ref| of the held axis (NaN if none) */
  double altitude_dev_m;    /* peak |height - height ref| in the window */
  int mass_at_stop;         /* 1 if any mass came within 1 mm of +-dl */
  double mass_stop_t_s;     /* first time it did (absolute), NaN if never */
  /* the decay test of the sweep's response.stable: peak |y - r| over the rows with t in the window's
   * third quarter [t0 + W/2, t0 + 3W/4) and in its last [t0 + 3W/4, t_end] (W = t_end - t0), and how
   * many rows each had */
  double err_mid, err_late;
  long n_mid, n_late;
} sim_step_metrics;

/* The hold axes: those of the hold and tracking metrics (roll, pitch, yaw, height: SIM_AXIS_ROLL ..
 * SIM_AXIS_HEIGHT). */
enum { SIM_HOLD_AXES = 4 };

/* Whole-run metrics of a run.  hold.*_dev_*: how well each reference is held, its steps' transients
 * left out; tracking.*: the same deviation over every row. */
typedef struct sim_hold_metrics {
  /* peak |value - ref| of each axis over the rows in which its reference is held: a step of the axis
   * (sim_step_metrics) leaves out its window's rows up to its settling time (the last row outside the
   * 2 % band; the rows after it are held); a step that never settles into its band leaves out nothing
   * (its whole window counts) and is counted in unsettled_steps.  The other axes' steps leave the axis
   * held (their cross-coupling counts).  Yaw wrapped to [-180, 180). */
  double altitude_dev_m;    /* height, m */
  double roll_dev_deg;
  double pitch_dev_deg;
  double yaw_dev_deg;
  int unsettled_steps;      /* the hold axes' steps that never settled (their transients counted) */
  /* peak |value - ref| over the whole run, step transients included (the tracking error) */
  double altitude_err_max_m;
  double roll_err_max_deg;
  double pitch_err_max_deg;
  double yaw_err_max_deg;
  double horiz_drift_m;     /* peak horizontal distance from the start */
  double mass_max_m;        /* peak |mass displacement| */
  /* a bounded limit cycle: the largest number, over the four masses, of swings from one end stop to
   * the other (each within SIM_STOP_MARGIN_M of it) in the last quarter of the run's logged time;
   * rail_cycle when it reaches SIM_LIMIT_CYCLE_SWINGS (two periods of chatter between the rails) */
  int rail_swings;
  int rail_cycle;
  /* a sustained oscillation short of the stops (sim_osc below), of the mass osc_mass (1 to 4; 0 when
   * no mass made two half-periods in the last quarter), the one flagged with the largest swing or else
   * the one with the most swings: its swings in the run's last quarter, half its mean swing in the
   * last eighth (the amplitude, m), twice its mean half-period (the period, s), the mean swing of the
   * last eighth over that of the eighth before (decay ratio) and the half-periods' coefficient of
   * variation */
  int oscillating;
  int osc_mass;
  int osc_swings;
  double osc_amp_m, osc_period_s, osc_decay_ratio, osc_period_cv;
  int limit_cycle;          /* rail_cycle or oscillating: no settled response */
  /* mission metrics: the position error e = |(x, y, height) - (x_ref, y_ref, height_ref)| (3-D, to
   * the reference in force: a waypoint mission's moving reference, a hold's fixed point) */
  double pos_err_rms_m;     /* root mean square of e over the rows */
  double pos_err_max_m;     /* peak e */
  double pos_err_final_m;   /* e of the last row */
  double horiz_err_final_m; /* horizontal part of it, |(x, y) - (x_ref, y_ref)| */
  double settle_01_s;       /* settling into SIM_SETTLE_BAND_M: the last time e was outside it (e stays
                               within from the next row on; the first row's time when never outside; NaN
                               when the last row is outside) */
  double tilt_max_deg;      /* peak tilt acos(cos(roll) cos(pitch)), the angle of the thrust from vertical */
  double mass_stop_share;   /* share of the rows in which a mass was at its stop (within SIM_STOP_MARGIN_M) */
  /* the end of the run: means over the rows of its last tenth (t >= 0.9 duration_s; sim_metrics_hold:
   * 0.9 times the last row's time; NaN without rows
   * there), roll then pitch: the angle error (angle - ref), the masses' mean displacement of the axis
   * (roll: -(y2 + y4) / 2, pitch: (x1 + x3) / 2, the sign of u_phi, u_theta) and the rotor differential
   * of the axis (roll: (Omega_2 - Omega_4) / 2, pitch: (Omega_3 - Omega_1) / 2, the sign of rotor mode) */
  double final_err_deg[2];
  double final_mass_m[2];
  double final_domega_rad_s[2];
  double final_rate_rms_deg_s[2]; /* the body rate's RMS there (a settled axis ~ its noise; a limit cycle not) */
} sim_hold_metrics;

/* The band of the mission's settling time, m. */
#define SIM_SETTLE_BAND_M 0.1

/* Swings stop to stop in the last quarter of a run that make it a limit cycle: two full periods. */
#define SIM_LIMIT_CYCLE_SWINGS 4

/* A sustained oscillation of a mass short of its stops (a limit cycle the rails do not bound: the
 * rate loop beyond its critical gain saturates the servo's speed first).  A mass's swings are the
 * moves between its turning points, a turning point counted once the mass has come back from it by
 * SIM_OSC_SWING_DL * dl: 2 % of the travel 2 dl, the 2 % band of the step metrics applied to the
 * actuator's range (1 cm at dl = 0.25 m; the sensor noise of scenarios/hover_hold.yaml moves the
 * masses by 4 mm at most, wind_gust's turbulence by irregular swings).  A mass oscillates when, in
 * the run's last quarter split into two eighths,
 *   - it swings SIM_OSC_SWINGS_MIN times or more in each eighth (three periods: sustained),
 *   - its mean swing in the last eighth is at least SIM_OSC_DECAY_MIN of the one before (no decay:
 *     a mode of damping zeta omega decays by exp(-zeta omega T / 8) over an eighth of a run of T s;
 *     0.8 over the 8.5 s of flight_steps' eighth is zeta omega < 0.026 1/s, zeta < 0.002 at its
 *     2.3 Hz oscillation), and
 *   - it is periodic: the coefficient of variation of its half-periods over the quarter is at most
 *     SIM_OSC_PERIOD_CV_MAX (a limit cycle repeats its period: 0.07 to 0.13 measured at Kp_in = 5
 *     with flight_steps' reference steps in the quarter; a random response, turbulence or noise,
 *     swings irregularly: 0.30 and more at wind_gust). */
#define SIM_OSC_SWING_DL 0.04
#define SIM_OSC_SWINGS_MIN 6
#define SIM_OSC_DECAY_MIN 0.8
#define SIM_OSC_PERIOD_CV_MAX 0.2

/* One mass's swings (the turning points with the hysteresis above), in the run's last quarter. */
typedef struct sim_osc {
  int started;            /* a row seen */
  int dir;                /* +1 rising, -1 falling, 0 before the first turning point */
  double hi, t_hi, lo, t_lo; /* the extreme since the last turning point (both before the first) */
  int have_p;
  double t_p, x_p;        /* the last turning point */
  long n[2];              /* swings ending in the quarter's first and second eighth */
  double amp_sum[2];      /* their sizes |x - x_p|, m */
  double hp_sum, hp2_sum; /* their durations (half-periods), s, and squares */
} sim_osc;

/* A mass "at its stop": within this of +-dl (MuJoCo's joint limit is soft, the
 * servo may settle a fraction of a mm short; a commanded but unsaturated mass
 * stays centimetres away). */
#define SIM_STOP_MARGIN_M 1e-3

/* One sim_step_metrics per (schedule entry, axis whose reference changes), from a run's rows.
 * Returns the count (at most max).  The same as the online sim_metrics_acc below, fed every row. */
int sim_metrics_steps(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m,
                      sim_step_metrics* out, int max);

/* The whole-run hold metrics of a run's rows (rail swings and limit cycle with the dl given); the
 * steps' transients of sc's schedule left out of the held deviations (sc NULL: no schedule, every row
 * held). */
void sim_metrics_hold(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m, sim_hold_metrics* out);

/* ---- online: the same metrics a row at a time, so a run of any length needs fixed memory ---- */

/* One step response being measured, sample by sample (the definitions above). */
typedef struct sim_step_acc {
  double target;
  size_t n;                /* samples so far */
  double t0, y0, A, band;  /* from the first sample */
  double t_prev, s_prev;   /* the previous sample, for the interpolated crossings */
  double t10, t90;         /* crossing times after t0 (NaN until reached) */
  double smax, t_smax, smin;
  int outside;             /* a sample outside the 2 % band has been seen */
  int after;               /* tb, eb hold the sample after the last one outside */
  double ta, ea, tb, eb;   /* the last sample outside the band, and the one after it */
  double y_last;
} sim_step_acc;

void sim_step_acc_begin(sim_step_acc* a, double target);
void sim_step_acc_add(sim_step_acc* a, double t, double y);
/* 0 and out filled, or -1 (fewer than 2 samples, or no step: A == 0) with out untouched. */
int sim_step_acc_end(const sim_step_acc* a, sim_step_response* out);

enum { SIM_SWING_RING = 64 };

/* The metrics of a run fed row by row: the schedule's step windows (at most SIM_AXIS_COUNT open at
 * a time), the hold metrics, the rail swings (the last SIM_SWING_RING swing times of each mass). */
typedef struct sim_metrics_acc {
  const sim_scenario* sc;
  double dl_m;
  sim_step_metrics* out; /* the caller's, max entries */
  int max, count;
  int entry;             /* the schedule entry whose window is open, -1 before the first */
  double prev_ref[SIM_AXIS_COUNT];
  double t_step_s, t_last_s; /* the open window: rows with t_step - 1e-9 <= t <= t_last */
  int n_open;
  int open_idx[SIM_AXIS_COUNT]; /* out[] of the open window's steps */
  sim_step_acc resp[SIM_AXIS_COUNT];
  /* the held deviation of the open window's steps: peak |value - ref| since the last row outside the
   * step's band (the held part, if it settles), and over the whole window (if it does not) */
  double dev_settled[SIM_AXIS_COUNT], dev_window[SIM_AXIS_COUNT];
  unsigned row_stepping;   /* the hold axes whose open step took this row (bit per SIM_AXIS_*) */
  int live;              /* out[live..count) may still take rows for err_mid / err_late */
  size_t n_rows;
  double x0_m, y0_m, t_first_s, t_last_row_s;
  sim_hold_metrics hold;
  double err2_sum_m2;    /* sum of e^2 */
  long n_at_stop;        /* rows with a mass at its stop */
  double t_tail_s;       /* the last tenth's start: 0.9 duration_s (sim_metrics_hold: of the rows' last time) */
  long n_tail;           /* rows in the run's last tenth, and their sums for hold.final_* */
  double tail_sum[8];
  double t_out_s;        /* the last row's time with e outside the band (-inf: none) */
  double t_osc_s[2];     /* the last quarter's and the last eighth's start: 0.75, 0.875 duration_s
                            (sim_metrics_hold: of the rows' last time) */
  sim_osc osc[4];
  int side[4];           /* the stop each mass was last at: -1, +1, 0 none yet */
  long n_swings[4];
  double swing_t_s[4][SIM_SWING_RING];
} sim_metrics_acc;

void sim_metrics_begin(sim_metrics_acc* a, const sim_scenario* sc, double dl_m, sim_step_metrics* out, int max);
void sim_metrics_add(sim_metrics_acc* a, const sim_log_row* r);
/* Close the run: the steps' count (out[0..count), every entry's window, those no row reached too)
 * and the hold metrics. */
int sim_metrics_end(sim_metrics_acc* a, sim_hold_metrics* hold);

const char* sim_axis_name(int axis);

#endif
