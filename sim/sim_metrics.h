/* run_metrics: step-response metrics of a logged run, per reference step.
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
} sim_step_metrics;

/* Whole-run hold metrics (for hover): peak deviations from the references. */
typedef struct sim_hold_metrics {
  double altitude_dev_m;    /* peak |height - ref| */
  double roll_dev_deg;      /* peak |roll - ref| */
  double pitch_dev_deg;
  double yaw_dev_deg;
  double horiz_drift_m;     /* peak horizontal distance from the start */
  double mass_max_m;        /* peak |mass displacement| */
} sim_hold_metrics;

/* A mass "at its stop": within this of +-dl (MuJoCo's joint limit is soft, the
 * servo may settle a fraction of a mm short; a commanded but unsaturated mass
 * stays centimetres away). */
#define SIM_STOP_MARGIN_M 1e-3

/* One sim_step_metrics per (schedule entry, axis whose reference changes).
 * Returns the count (at most max). */
int sim_metrics_steps(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m,
                      sim_step_metrics* out, int max);

void sim_metrics_hold(const sim_log_row* rows, size_t n, sim_hold_metrics* out);

const char* sim_axis_name(int axis);

#endif
