#include "sim_metrics.h"

#include "mmc_units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double at(const double* base, size_t stride, size_t i) {
  double v;
  memcpy(&v, (const char*)base + i * stride, sizeof v);
  return v;
}

void sim_step_acc_begin(sim_step_acc* a, double target) {
  memset(a, 0, sizeof *a);
  a->target = target;
  a->t10 = a->t90 = NAN;
  a->smax = -INFINITY;
  a->smin = INFINITY;
}

/* The first time s reaches level (s increasing through it), interpolated between the samples. */
static void crossing(const sim_step_acc* a, double t, double s, double level, double* t_cross) {
  if (!isnan(*t_cross) || !(s >= level)) return;
  if (a->n == 0) {
    *t_cross = 0.0;
    return;
  }
  *t_cross = (a->t_prev + (level - a->s_prev) / (s - a->s_prev) * (t - a->t_prev)) - a->t0;
}

void sim_step_acc_add(sim_step_acc* a, double t, double y) {
  if (a->n == 0) {
    a->t0 = t;
    a->y0 = y;
    a->A = a->target - y;
    a->band = 0.02 * fabs(a->A);
    a->t_smax = t; /* the first sample, unless a later one is higher */
  }
  double s = (y - a->y0) / a->A; /* A == 0: NaN, and sim_step_acc_end refuses */
  crossing(a, t, s, 0.1, &a->t10);
  crossing(a, t, s, 0.9, &a->t90);
  if (s > a->smax) {
    a->smax = s;
    a->t_smax = t;
  }
  if (s < a->smin) a->smin = s;
  double err = fabs(y - a->target);
  if (err > a->band) { /* settling: the last sample outside the band, then the one after it */
    a->outside = 1;
    a->after = 0;
    a->ta = t;
    a->ea = err;
  } else if (a->outside && !a->after) {
    a->after = 1;
    a->tb = t;
    a->eb = err;
  }
  a->t_prev = t;
  a->s_prev = s;
  a->y_last = y;
  a->n++;
}

int sim_step_acc_end(const sim_step_acc* a, sim_step_response* out) {
  if (a->n < 2 || a->A == 0.0) return -1;
  memset(out, 0, sizeof *out);
  out->amplitude = a->A;
  out->t10_s = a->t10;
  out->t90_s = a->t90;
  out->rise_time_s = out->t90_s - out->t10_s; /* NaN propagates */
  out->overshoot_pct = a->smax > 1.0 ? (a->smax - 1.0) * 100.0 : 0.0;
  out->peak_time_s = a->t_smax - a->t0;
  out->undershoot = a->smin < 0.0 ? -a->smin * fabs(a->A) : 0.0;
  out->undershoot_pct = a->smin < 0.0 ? -a->smin * 100.0 : 0.0;
  if (!a->outside) {
    out->settling_time_s = 0.0;
  } else if (!a->after) {
    out->settling_time_s = NAN; /* still outside at the end */
  } else {
    double f = a->ea > a->eb ? (a->ea - a->band) / (a->ea - a->eb) : 1.0;
    out->settling_time_s = a->ta + f * (a->tb - a->ta) - a->t0;
  }
  out->ss_error = a->target - a->y_last;
  return 0;
}

int sim_step_response_compute(const double* t, size_t ts, const double* y, size_t ys, size_t n, double target,
                              sim_step_response* out) {
  sim_step_acc a;
  sim_step_acc_begin(&a, target);
  for (size_t i = 0; i < n; i++) sim_step_acc_add(&a, at(t, ts, i), at(y, ys, i));
  return sim_step_acc_end(&a, out);
}

const char* sim_axis_name(int axis) {
  static const char* const names[SIM_AXIS_COUNT] = {"roll", "pitch", "yaw", "height", "x", "y"};
  return axis >= 0 && axis < SIM_AXIS_COUNT ? names[axis] : "?";
}

static const size_t k_val_off[SIM_AXIS_COUNT] = {offsetof(sim_log_row, roll_deg), offsetof(sim_log_row, pitch_deg),
                                                 offsetof(sim_log_row, yaw_deg),  offsetof(sim_log_row, pos_z_m),
                                                 offsetof(sim_log_row, pos_x_m),  offsetof(sim_log_row, pos_y_m)};
static const size_t k_ref_off[SIM_AXIS_COUNT] = {offsetof(sim_log_row, roll_ref_deg),
                                                 offsetof(sim_log_row, pitch_ref_deg),
                                                 offsetof(sim_log_row, yaw_ref_deg), offsetof(sim_log_row, height_ref_m),
                                                 offsetof(sim_log_row, x_ref_m),     offsetof(sim_log_row, y_ref_m)};

static double field(const sim_log_row* r, size_t off) {
  double v;
  memcpy(&v, (const char*)r + off, sizeof v);
  return v;
}

/* |value - ref| of hold axis ax in row r (yaw wrapped to [-180, 180)). */
static double hold_dev(const sim_log_row* r, int ax) {
  double d = field(r, k_val_off[ax]) - field(r, k_ref_off[ax]);
  if (ax == SIM_AXIS_YAW) d = fmod(d + 540.0, 360.0) - 180.0;
  return fabs(d);
}

/* ---- the run, row by row ---- */

void sim_metrics_begin(sim_metrics_acc* a, const sim_scenario* sc, double dl_m, sim_step_metrics* out, int max) {
  memset(a, 0, sizeof *a);
  a->sc = sc;
  a->dl_m = dl_m;
  a->out = out;
  a->max = max;
  a->entry = -1;
  a->t_tail_s = 0.9 * sc->duration_s;
  a->t_osc_s[0] = 0.75 * sc->duration_s;
  a->t_osc_s[1] = 0.875 * sc->duration_s;
  a->prev_ref[0] = sc->init_euler_deg[0];
  a->prev_ref[1] = sc->init_euler_deg[1];
  a->prev_ref[2] = sc->init_euler_deg[2];
  a->prev_ref[3] = sc->init_height_m;
  a->prev_ref[4] = sc->init_xy_m[0];
  a->prev_ref[5] = sc->init_xy_m[1];
}

/* Open entry e's window: a step (out[]) for every axis whose reference changes there. */
static void window_open(sim_metrics_acc* a, int e) {
  const sim_scenario* sc = a->sc;
  const sim_ref_point* pt = &sc->schedule[e];
  double t_end = e + 1 < sc->n_schedule ? sc->schedule[e + 1].t_s : sc->duration_s;
  a->entry = e;
  a->t_step_s = pt->t_s;
  /* window rows: t in [t_step, t_end), the last one to the end of the run inclusive (tick times carry
   * rounding, hence 1e-9) */
  a->t_last_s = e + 1 < sc->n_schedule ? t_end - 1e-9 : t_end + 1e-9;
  a->n_open = 0;
  int stepping[SIM_AXIS_COUNT];
  for (int ax = 0; ax < SIM_AXIS_COUNT; ax++) stepping[ax] = pt->ref[ax] != a->prev_ref[ax];
  for (int ax = 0; ax < SIM_AXIS_COUNT && a->count < a->max; ax++) {
    if (!stepping[ax]) continue;
    sim_step_metrics* m = &a->out[a->count];
    memset(m, 0, sizeof *m);
    m->axis = ax;
    m->entry = e;
    m->t_step_s = pt->t_s;
    m->t_end_s = t_end;
    m->ref_from = a->prev_ref[ax];
    m->ref_to = pt->ref[ax];
    /* the attitude axis held meanwhile (roll <-> pitch); none if both step */
    m->cross_axis = -1;
    if (ax == SIM_AXIS_ROLL && !stepping[SIM_AXIS_PITCH]) m->cross_axis = SIM_AXIS_PITCH;
    if (ax == SIM_AXIS_PITCH && !stepping[SIM_AXIS_ROLL]) m->cross_axis = SIM_AXIS_ROLL;
    m->cross_dev_deg = m->cross_axis >= 0 ? 0.0 : NAN;
    m->mass_stop_t_s = NAN;
    sim_step_acc_begin(&a->resp[a->n_open], pt->ref[ax]);
    a->dev_settled[a->n_open] = a->dev_window[a->n_open] = 0.0;
    a->open_idx[a->n_open++] = a->count++;
  }
  for (int ax = 0; ax < SIM_AXIS_COUNT; ax++) a->prev_ref[ax] = pt->ref[ax];
}

static void hold_take(double* peak, double d) {
  if (d > *peak) *peak = d;
}

/* The held deviation of hold axis ax (sim_hold_metrics.*_dev_*). */
static double* held_peak(sim_hold_metrics* h, int ax) {
  double* const p[SIM_HOLD_AXES] = {&h->roll_dev_deg, &h->pitch_dev_deg, &h->yaw_dev_deg, &h->altitude_dev_m};
  return p[ax];
}

static void window_close(sim_metrics_acc* a) {
  for (int k = 0; k < a->n_open; k++) {
    sim_step_metrics* m = &a->out[a->open_idx[k]];
    if (sim_step_acc_end(&a->resp[k], &m->resp) != 0) m->resp.rise_time_s = m->resp.settling_time_s = NAN;
    if (m->axis >= SIM_HOLD_AXES || a->resp[k].n == 0) continue; /* no rows: nothing to hold */
    if (isnan(m->resp.settling_time_s)) { /* never settled: its transient counts, flagged */
      hold_take(held_peak(&a->hold, m->axis), a->dev_window[k]);
      a->hold.unsettled_steps++;
    } else {
      hold_take(held_peak(&a->hold, m->axis), a->dev_settled[k]);
    }
  }
  a->n_open = 0;
}

/* A row of the open window. */
static void window_add(sim_metrics_acc* a, const sim_log_row* r) {
  double mp[4] = {r->mass1_m, r->mass2_m, r->mass3_m, r->mass4_m};
  double dz = fabs(r->pos_z_m - r->height_ref_m);
  for (int k = 0; k < a->n_open; k++) {
    sim_step_metrics* m = &a->out[a->open_idx[k]];
    double y = field(r, k_val_off[m->axis]);
    sim_step_acc_add(&a->resp[k], r->t_s, y);
    if (m->axis < SIM_HOLD_AXES) { /* the held part starts after the last row outside the band */
      double d = hold_dev(r, m->axis);
      hold_take(&a->dev_window[k], d);
      if (fabs(y - a->resp[k].target) > a->resp[k].band)
        a->dev_settled[k] = 0.0;
      else
        hold_take(&a->dev_settled[k], d);
      a->row_stepping |= 1u << m->axis;
    }
    if (m->cross_axis >= 0) {
      double d = fabs(field(r, k_val_off[m->cross_axis]) - field(r, k_ref_off[m->cross_axis]));
      if (d > m->cross_dev_deg) m->cross_dev_deg = d;
    }
    if (dz > m->altitude_dev_m) m->altitude_dev_m = dz;
    for (int j = 0; j < 4; j++) {
      if (!m->mass_at_stop && fabs(mp[j]) >= a->dl_m - SIM_STOP_MARGIN_M) {
        m->mass_at_stop = 1;
        m->mass_stop_t_s = r->t_s;
      }
    }
  }
}

static int in_window(const sim_metrics_acc* a, double t) { return t >= a->t_step_s - 1e-9 && t <= a->t_last_s; }

/* err_mid / err_late of the steps whose windows' second half this row may be in. */
static void decay_add(sim_metrics_acc* a, const sim_log_row* r) {
  double t = r->t_s;
  while (a->live < a->count && t > a->out[a->live].t_end_s) a->live++;
  for (int k = a->live; k < a->count; k++) {
    sim_step_metrics* m = &a->out[k];
    double t0 = m->t_step_s, t1 = m->t_end_s, W = t1 - t0;
    if (t < t0 + 0.5 * W || t > t1) continue;
    double e = fabs(field(r, k_val_off[m->axis]) - m->ref_to);
    if (t < t0 + 0.75 * W) {
      if (e > m->err_mid) m->err_mid = e;
      m->n_mid++;
    } else {
      if (e > m->err_late) m->err_late = e;
      m->n_late++;
    }
  }
}

/* A turning point of a mass at (t, x): the swing from the last one, if it ends in the last quarter. */
static void osc_turn(const sim_metrics_acc* a, sim_osc* o, double t, double x) {
  if (o->have_p && t >= a->t_osc_s[0] - 1e-9) {
    int k = t >= a->t_osc_s[1] - 1e-9;
    double hp = t - o->t_p;
    o->n[k]++;
    o->amp_sum[k] += fabs(x - o->x_p);
    o->hp_sum += hp;
    o->hp2_sum += hp * hp;
  }
  o->have_p = 1;
  o->t_p = t;
  o->x_p = x;
}

/* The next row of a mass: its turning points, each once the mass has come back by h from it. */
static void osc_add(const sim_metrics_acc* a, sim_osc* o, double t, double x, double h) {
  if (!o->started) {
    o->started = 1;
    o->hi = o->lo = x;
    o->t_hi = o->t_lo = t;
  }
  if (o->dir >= 0 && x > o->hi) o->hi = x, o->t_hi = t;
  if (o->dir <= 0 && x < o->lo) o->lo = x, o->t_lo = t;
  if (o->dir >= 0 && o->hi - x >= h) { /* back from a maximum: falling */
    osc_turn(a, o, o->t_hi, o->hi);
    o->dir = -1;
    o->lo = x;
    o->t_lo = t;
  } else if (o->dir <= 0 && x - o->lo >= h) { /* back from a minimum: rising */
    osc_turn(a, o, o->t_lo, o->lo);
    o->dir = 1;
    o->hi = x;
    o->t_hi = t;
  }
}

/* The oscillation verdict of the four masses (sim_hold_metrics.oscillating, osc_*). */
static void osc_end(const sim_metrics_acc* a, sim_hold_metrics* h) {
  h->oscillating = 0;
  h->osc_mass = 0;
  h->osc_swings = 0;
  h->osc_amp_m = h->osc_period_s = h->osc_decay_ratio = h->osc_period_cv = NAN;
  double best_amp = -1.0;
  long best_n = 1; /* two half-periods at least to report a mass */
  for (int k = 0; k < 4; k++) {
    const sim_osc* o = &a->osc[k];
    long n = o->n[0] + o->n[1];
    if (n < 2) continue;
    double mean = o->hp_sum / (double)n;
    double var = fmax(0.0, o->hp2_sum / (double)n - mean * mean);
    double cv = mean > 0.0 ? sqrt(var) / mean : NAN;
    double amp0 = o->n[0] ? o->amp_sum[0] / (double)o->n[0] : 0.0;
    double amp1 = o->n[1] ? o->amp_sum[1] / (double)o->n[1] : 0.0;
    double ratio = amp0 > 0.0 ? amp1 / amp0 : NAN;
    int osc = o->n[0] >= SIM_OSC_SWINGS_MIN && o->n[1] >= SIM_OSC_SWINGS_MIN && ratio >= SIM_OSC_DECAY_MIN &&
              cv <= SIM_OSC_PERIOD_CV_MAX;
    /* the flagged mass with the largest swing; while none is flagged, the one with the most swings */
    int better = osc ? (!h->oscillating || amp1 > best_amp) : (!h->oscillating && n > best_n);
    if (!better) continue;
    h->oscillating |= osc;
    best_amp = amp1;
    best_n = n;
    h->osc_mass = k + 1;
    h->osc_swings = (int)n;
    h->osc_amp_m = 0.5 * amp1;
    h->osc_period_s = 2.0 * mean;
    h->osc_decay_ratio = ratio;
    h->osc_period_cv = cv;
  }
}

static void hold_add(sim_metrics_acc* a, const sim_log_row* r) {
  sim_hold_metrics* h = &a->hold;
  if (a->n_rows == 0) {
    a->x0_m = r->pos_x_m;
    a->y0_m = r->pos_y_m;
    a->t_first_s = r->t_s;
  }
  a->t_last_row_s = r->t_s;
  double* const err_max[SIM_HOLD_AXES] = {&h->roll_err_max_deg, &h->pitch_err_max_deg, &h->yaw_err_max_deg,
                                          &h->altitude_err_max_m};
  for (int ax = 0; ax < SIM_HOLD_AXES; ax++) {
    double dev = hold_dev(r, ax);
    hold_take(err_max[ax], dev);
    if (!(a->row_stepping & (1u << ax))) hold_take(held_peak(h, ax), dev); /* held: no step of its own open */
  }
  double d;
  if ((d = hypot(r->pos_x_m - a->x0_m, r->pos_y_m - a->y0_m)) > h->horiz_drift_m) h->horiz_drift_m = d;
  double ex = r->pos_x_m - r->x_ref_m, ey = r->pos_y_m - r->y_ref_m, ez = r->pos_z_m - r->height_ref_m;
  double e = sqrt(ex * ex + ey * ey + ez * ez);
  a->err2_sum_m2 += e * e;
  if (e > h->pos_err_max_m) h->pos_err_max_m = e;
  h->pos_err_final_m = e;
  h->horiz_err_final_m = hypot(ex, ey);
  if (a->n_rows == 0) a->t_out_s = -INFINITY;
  if (!(e <= SIM_SETTLE_BAND_M)) a->t_out_s = r->t_s;
  double tilt = acos(fmin(1.0, cos(r->roll_deg / MMC_DEG_PER_RAD) * cos(r->pitch_deg / MMC_DEG_PER_RAD)));
  if ((d = tilt * MMC_DEG_PER_RAD) > h->tilt_max_deg) h->tilt_max_deg = d;
  double mp[4] = {r->mass1_m, r->mass2_m, r->mass3_m, r->mass4_m};
  int at_stop = 0;
  for (int k = 0; k < 4; k++) {
    osc_add(a, &a->osc[k], r->t_s, mp[k], SIM_OSC_SWING_DL * a->dl_m);
    if ((d = fabs(mp[k])) > h->mass_max_m) h->mass_max_m = d;
    at_stop |= fabs(mp[k]) >= a->dl_m - SIM_STOP_MARGIN_M;
    int side = fabs(mp[k]) >= a->dl_m - SIM_STOP_MARGIN_M ? (mp[k] > 0.0 ? 1 : -1) : 0;
    if (side == 0) continue;
    if (a->side[k] != 0 && side != a->side[k]) a->swing_t_s[k][a->n_swings[k]++ % SIM_SWING_RING] = r->t_s;
    a->side[k] = side;
  }
  a->n_at_stop += at_stop;
  if (r->t_s >= a->t_tail_s - 1e-9) {
    double v[8] = {r->roll_deg - r->roll_ref_deg,   r->pitch_deg - r->pitch_ref_deg,
                   -0.5 * (r->mass2_m + r->mass4_m), 0.5 * (r->mass1_m + r->mass3_m),
                   0.5 * (r->omega2_rad_s - r->omega4_rad_s), 0.5 * (r->omega3_rad_s - r->omega1_rad_s),
                   r->p_deg_s * r->p_deg_s, r->q_deg_s * r->q_deg_s};
    for (int k = 0; k < 8; k++) a->tail_sum[k] += v[k];
    a->n_tail++;
  }
}

void sim_metrics_add(sim_metrics_acc* a, const sim_log_row* r) {
  const sim_scenario* sc = a->sc;
  double t = r->t_s;
  a->row_stepping = 0;
  if (a->entry >= 0 && in_window(a, t)) window_add(a, r);
  while (a->entry + 1 < sc->n_schedule && t >= sc->schedule[a->entry + 1].t_s - 1e-9) {
    window_close(a);
    window_open(a, a->entry + 1);
    if (in_window(a, t)) window_add(a, r);
  }
  decay_add(a, r);
  hold_add(a, r);
  a->n_rows++;
}

int sim_metrics_end(sim_metrics_acc* a, sim_hold_metrics* hold) {
  window_close(a);
  while (a->entry + 1 < a->sc->n_schedule) { /* entries no row reached (a run that stopped early) */
    window_open(a, a->entry + 1);
    window_close(a);
  }
  /* rail swings in the last quarter of the logged time */
  double t_q = a->t_first_s + 0.75 * (a->t_last_row_s - a->t_first_s);
  a->hold.rail_swings = 0;
  for (int k = 0; k < 4; k++) {
    long n = a->n_swings[k] < SIM_SWING_RING ? a->n_swings[k] : SIM_SWING_RING, late = 0;
    for (long i = 0; i < n; i++)
      if (a->swing_t_s[k][i] >= t_q) late++;
    if (late > a->hold.rail_swings) a->hold.rail_swings = (int)late;
  }
  a->hold.rail_cycle = a->hold.rail_swings >= SIM_LIMIT_CYCLE_SWINGS;
  osc_end(a, &a->hold);
  a->hold.limit_cycle = a->hold.rail_cycle || a->hold.oscillating;
  sim_hold_metrics* h = &a->hold;
  h->pos_err_rms_m = a->n_rows ? sqrt(a->err2_sum_m2 / (double)a->n_rows) : NAN;
  h->mass_stop_share = a->n_rows ? (double)a->n_at_stop / (double)a->n_rows : NAN;
  for (int k = 0; k < 2; k++) {
    double n = (double)a->n_tail;
    h->final_err_deg[k] = a->n_tail ? a->tail_sum[k] / n : NAN;
    h->final_mass_m[k] = a->n_tail ? a->tail_sum[2 + k] / n : NAN;
    h->final_domega_rad_s[k] = a->n_tail ? a->tail_sum[4 + k] / n : NAN;
    h->final_rate_rms_deg_s[k] = a->n_tail ? sqrt(a->tail_sum[6 + k] / n) : NAN;
  }
  /* settled from the row after the last one outside the band; NaN when the last row is outside */
  h->settle_01_s = !a->n_rows || a->t_out_s >= a->t_last_row_s ? NAN : a->t_out_s == -INFINITY ? a->t_first_s : a->t_out_s;
  if (hold) *hold = a->hold;
  return a->count;
}

int sim_metrics_steps(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m,
                      sim_step_metrics* out, int max) {
  sim_metrics_acc* a = malloc(sizeof *a);
  if (!a) return 0;
  sim_metrics_begin(a, sc, dl_m, out, max);
  for (size_t i = 0; i < n; i++) sim_metrics_add(a, &rows[i]);
  int count = sim_metrics_end(a, NULL);
  free(a);
  return count;
}

void sim_metrics_hold(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m, sim_hold_metrics* out) {
  static const sim_scenario k_none; /* no schedule: the hold metrics only */
  sim_metrics_acc* a = malloc(sizeof *a);
  int max = sc ? SIM_AXIS_COUNT * sc->n_schedule : 0;
  sim_step_metrics* steps = max > 0 ? calloc((size_t)max, sizeof *steps) : NULL;
  memset(out, 0, sizeof *out);
  if (!a || (max > 0 && !steps)) {
    free(a);
    free(steps);
    return;
  }
  sim_metrics_begin(a, sc ? sc : &k_none, dl_m, steps, max);
  if (n > 0) {
    a->t_tail_s = 0.9 * rows[n - 1].t_s;
    a->t_osc_s[0] = 0.75 * rows[n - 1].t_s;
    a->t_osc_s[1] = 0.875 * rows[n - 1].t_s;
  }
  for (size_t i = 0; i < n; i++) sim_metrics_add(a, &rows[i]);
  sim_metrics_end(a, out);
  free(a);
  free(steps);
}
