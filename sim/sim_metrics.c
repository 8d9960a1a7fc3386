#include "sim_metrics.h"

#include <math.h>
#include <string.h>

static double at(const double* base, size_t stride, size_t i) {
  double v;
  memcpy(&v, (const char*)base + i * stride, sizeof v);
  return v;
}

/* First time s reaches level (s increasing through it), interpolated; NaN if never. */
static double first_crossing(const double* t, size_t ts, const double* y, size_t ys, size_t n, double y0, double A,
                             double level) {
  double sp = (at(y, ys, 0) - y0) / A;
  if (sp >= level) return 0.0;
  for (size_t i = 1; i < n; i++) {
    double s = (at(y, ys, i) - y0) / A;
    if (s >= level) {
      double ta = at(t, ts, i - 1), tb = at(t, ts, i);
      return (ta + (level - sp) / (s - sp) * (tb - ta)) - at(t, ts, 0);
    }
    sp = s;
  }
  return NAN;
}

int sim_step_response_compute(const double* t, size_t ts, const double* y, size_t ys, size_t n, double target,
                              sim_step_response* out) {
  if (n < 2) return -1;
  double t0 = at(t, ts, 0), y0 = at(y, ys, 0);
  double A = target - y0;
  if (A == 0.0) return -1;
  memset(out, 0, sizeof *out);
  out->amplitude = A;
  out->t10_s = first_crossing(t, ts, y, ys, n, y0, A, 0.1);
  out->t90_s = first_crossing(t, ts, y, ys, n, y0, A, 0.9);
  out->rise_time_s = out->t90_s - out->t10_s; /* NaN propagates */

  double smax = -INFINITY, smin = INFINITY;
  size_t imax = 0;
  for (size_t i = 0; i < n; i++) {
    double s = (at(y, ys, i) - y0) / A;
    if (s > smax) {
      smax = s;
      imax = i;
    }
    if (s < smin) smin = s;
  }
  out->overshoot_pct = smax > 1.0 ? (smax - 1.0) * 100.0 : 0.0;
  out->peak_time_s = at(t, ts, imax) - t0;
  out->undershoot = smin < 0.0 ? -smin * fabs(A) : 0.0;
  out->undershoot_pct = smin < 0.0 ? -smin * 100.0 : 0.0;

  /* settling: the last sample outside the band, then the crossing into it */
  double band = 0.02 * fabs(A);
  size_t last_out = n; /* none */
  for (size_t i = n; i-- > 0;) {
    if (fabs(at(y, ys, i) - target) > band) {
      last_out = i;
      break;
    }
  }
  if (last_out == n)
    out->settling_time_s = 0.0;
  else if (last_out == n - 1)
    out->settling_time_s = NAN;
  else {
    double ea = fabs(at(y, ys, last_out) - target), eb = fabs(at(y, ys, last_out + 1) - target);
    double ta = at(t, ts, last_out), tb = at(t, ts, last_out + 1);
    double f = ea > eb ? (ea - band) / (ea - eb) : 1.0;
    out->settling_time_s = ta + f * (tb - ta) - t0;
  }
  out->ss_error = target - at(y, ys, n - 1);
  return 0;
}

const char* sim_axis_name(int axis) {
  static const char* const names[SIM_AXIS_COUNT] = {"roll", "pitch", "yaw", "height"};
  return axis >= 0 && axis < SIM_AXIS_COUNT ? names[axis] : "?";
}

static const size_t k_val_off[SIM_AXIS_COUNT] = {offsetof(sim_log_row, roll_deg), offsetof(sim_log_row, pitch_deg),
                                                 offsetof(sim_log_row, yaw_deg), offsetof(sim_log_row, pos_z_m)};
static const size_t k_ref_off[SIM_AXIS_COUNT] = {offsetof(sim_log_row, roll_ref_deg),
                                                 offsetof(sim_log_row, pitch_ref_deg),
                                                 offsetof(sim_log_row, yaw_ref_deg), offsetof(sim_log_row, height_ref_m)};

static double field(const sim_log_row* r, size_t off) {
  double v;
  memcpy(&v, (const char*)r + off, sizeof v);
  return v;
}

int sim_metrics_steps(const sim_scenario* sc, const sim_log_row* rows, size_t n, double dl_m,
                      sim_step_metrics* out, int max) {
  int count = 0;
  double prev[SIM_AXIS_COUNT] = {sc->init_euler_deg[0], sc->init_euler_deg[1], sc->init_euler_deg[2],
                                 sc->init_height_m};
  for (int e = 0; e < sc->n_schedule; e++) {
    const sim_ref_point* pt = &sc->schedule[e];
    double t_end = e + 1 < sc->n_schedule ? sc->schedule[e + 1].t_s : sc->duration_s;
    /* window rows: t in [t_step, t_end), the last one to the end of the run
     * inclusive (tick times carry rounding, hence 1e-9) */
    double t_last = e + 1 < sc->n_schedule ? t_end - 1e-9 : t_end + 1e-9;
    size_t i0 = 0;
    while (i0 < n && rows[i0].t_s < pt->t_s - 1e-9) i0++;
    size_t i1 = i0;
    while (i1 < n && rows[i1].t_s <= t_last) i1++;
    int stepping[SIM_AXIS_COUNT] = {0};
    for (int a = 0; a < SIM_AXIS_COUNT; a++) stepping[a] = pt->ref[a] != prev[a];
    for (int a = 0; a < SIM_AXIS_COUNT && count < max; a++) {
      if (!stepping[a]) continue;
      sim_step_metrics* m = &out[count];
      memset(m, 0, sizeof *m);
      m->axis = a;
      m->entry = e;
      m->t_step_s = pt->t_s;
      m->t_end_s = t_end;
      m->ref_from = prev[a];
      m->ref_to = pt->ref[a];
      if (i1 - i0 < 2 ||
          sim_step_response_compute(&rows[i0].t_s, sizeof(sim_log_row),
                                    (const double*)(const void*)((const char*)&rows[i0] + k_val_off[a]),
                                    sizeof(sim_log_row), i1 - i0, pt->ref[a], &m->resp) != 0) {
        m->resp.rise_time_s = m->resp.settling_time_s = NAN;
      }
      /* the attitude axis held meanwhile (roll <-> pitch); none if both step */
      m->cross_axis = -1;
      m->cross_dev_deg = NAN;
      if (a == SIM_AXIS_ROLL && !stepping[SIM_AXIS_PITCH]) m->cross_axis = SIM_AXIS_PITCH;
      if (a == SIM_AXIS_PITCH && !stepping[SIM_AXIS_ROLL]) m->cross_axis = SIM_AXIS_ROLL;
      m->mass_stop_t_s = NAN;
      double cross = 0.0, alt = 0.0;
      for (size_t i = i0; i < i1; i++) {
        if (m->cross_axis >= 0) {
          double d = fabs(field(&rows[i], k_val_off[m->cross_axis]) - field(&rows[i], k_ref_off[m->cross_axis]));
          if (d > cross) cross = d;
        }
        double dz = fabs(rows[i].pos_z_m - rows[i].height_ref_m);
        if (dz > alt) alt = dz;
        double mp[4] = {rows[i].mass1_m, rows[i].mass2_m, rows[i].mass3_m, rows[i].mass4_m};
        for (int k = 0; k < 4; k++) {
          if (!m->mass_at_stop && fabs(mp[k]) >= dl_m - SIM_STOP_MARGIN_M) {
            m->mass_at_stop = 1;
            m->mass_stop_t_s = rows[i].t_s;
          }
        }
      }
      if (m->cross_axis >= 0) m->cross_dev_deg = cross;
      m->altitude_dev_m = alt;
      count++;
    }
    for (int a = 0; a < SIM_AXIS_COUNT; a++) prev[a] = pt->ref[a];
  }
  return count;
}

void sim_metrics_hold(const sim_log_row* rows, size_t n, sim_hold_metrics* out) {
  memset(out, 0, sizeof *out);
  if (n == 0) return;
  double x0 = rows[0].pos_x_m, y0 = rows[0].pos_y_m;
  for (size_t i = 0; i < n; i++) {
    const sim_log_row* r = &rows[i];
    double d;
    if ((d = fabs(r->pos_z_m - r->height_ref_m)) > out->altitude_dev_m) out->altitude_dev_m = d;
    if ((d = fabs(r->roll_deg - r->roll_ref_deg)) > out->roll_dev_deg) out->roll_dev_deg = d;
    if ((d = fabs(r->pitch_deg - r->pitch_ref_deg)) > out->pitch_dev_deg) out->pitch_dev_deg = d;
    double dy = fmod(r->yaw_deg - r->yaw_ref_deg + 540.0, 360.0) - 180.0; /* wrap to [-180, 180) */
    if ((d = fabs(dy)) > out->yaw_dev_deg) out->yaw_dev_deg = d;
    if ((d = hypot(r->pos_x_m - x0, r->pos_y_m - y0)) > out->horiz_drift_m) out->horiz_drift_m = d;
    double mp[4] = {r->mass1_m, r->mass2_m, r->mass3_m, r->mass4_m};
    for (int k = 0; k < 4; k++)
      if ((d = fabs(mp[k])) > out->mass_max_m) out->mass_max_m = d;
  }
}
