#include "sim_waypoints.h"

#include <math.h>
#include <string.h>

void sim_wp_init(sim_wp* w, const sim_wp_cfg* cfg, const double start_m[3], double yaw_deg) {
  memset(w, 0, sizeof *w);
  w->cfg = *cfg;
  for (int i = 0; i < 3; i++) w->carrot_m[i] = start_m[i];
  w->yaw_deg = yaw_deg;
  w->t_reached_s = NAN;
}

/* Move the carrot towards goal: its speed along the line rises and falls at most SIM_WP_ACC_M_S2
 * (so that it stops on the goal: at most sqrt(2 a d) at the distance d), up to speed, its vertical
 * part at most vz; the velocity of the move into w->vel_m_s.  1 when it is on the goal. */
static int move(sim_wp* w, const double goal[3], double speed, double vz) {
  double d[3], n = 0.0;
  for (int i = 0; i < 3; i++) {
    d[i] = goal[i] - w->carrot_m[i];
    n += d[i] * d[i];
  }
  n = sqrt(n);
  double v = fmin(speed, w->speed_m_s + SIM_WP_ACC_M_S2 * w->cfg.T_s);
  v = fmin(v, sqrt(2.0 * SIM_WP_ACC_M_S2 * n));
  if (n > 0.0 && fabs(d[2]) / n * v > vz) v = vz * n / fabs(d[2]);
  w->speed_m_s = v;
  double step = v * w->cfg.T_s;
  if (n <= step || n < 1e-9) {
    for (int i = 0; i < 3; i++) {
      w->vel_m_s[i] = d[i] / w->cfg.T_s;
      w->carrot_m[i] = goal[i];
    }
    w->speed_m_s = 0.0;
    return 1;
  }
  for (int i = 0; i < 3; i++) {
    double dx = d[i] / n * step;
    w->vel_m_s[i] = dx / w->cfg.T_s;
    w->carrot_m[i] += dx;
  }
  return 0;
}

void sim_wp_step(sim_wp* w, double t_s, const double pos_m[3], int contact, double ref_m[3], double* yaw_deg,
                 double ctl_m[3], double ff[4]) {
  const sim_wp_cfg* c = &w->cfg;
  double v_prev[3] = {w->vel_m_s[0], w->vel_m_s[1], w->vel_m_s[2]};
  for (int i = 0; i < 3; i++) w->vel_m_s[i] = 0.0;
  if (w->landed) {
  } else if (w->idx < c->n) {
    const sim_waypoint* p = &c->wp[w->idx];
    double speed = p->speed_m_s > 0.0 ? p->speed_m_s : c->v_default_m_s;
    if (p->has_yaw) w->yaw_deg = p->yaw_deg;
    if (p->land) {
      /* descend at the landing speed through the standing height until the gear touches */
      double below[3] = {p->pos_m[0], p->pos_m[1], p->pos_m[2] - SIM_WP_PRESS_M};
      move(w, below, speed, fmin(speed, c->vz_max_m_s));
      if (contact && w->carrot_m[2] < p->pos_m[2] + 0.5 * SIM_WP_PRESS_M) {
        w->landed = 1;
        w->t_landed_s = t_s;
        w->land_idx = w->idx;
        w->carrot_m[0] = pos_m[0];
        w->carrot_m[1] = pos_m[1];
        w->carrot_m[2] = p->pos_m[2] - SIM_WP_PRESS_M;
        w->idx = c->n;
      }
    } else {
      int on = move(w, p->pos_m, speed, c->vz_max_m_s);
      double e2 = 0.0;
      for (int i = 0; i < 3; i++) e2 += (pos_m[i] - p->pos_m[i]) * (pos_m[i] - p->pos_m[i]);
      if (on && isnan(w->t_reached_s) && sqrt(e2) <= p->radius_m) w->t_reached_s = t_s;
      if (!isnan(w->t_reached_s) && t_s - w->t_reached_s >= p->hold_s - 1e-9) {
        w->idx++;
        w->t_reached_s = NAN;
      }
    }
  }
  for (int i = 0; i < 3; i++) ref_m[i] = ctl_m[i] = w->carrot_m[i];
  const sim_waypoint* lw = w->landed ? &c->wp[w->land_idx] : w->idx < c->n && c->wp[w->idx].land ? &c->wp[w->idx] : NULL;
  if (lw) { /* landing: the log shows the point on the ground, the controller gets the carrot below it */
    if (w->landed)
      for (int i = 0; i < 2; i++) ref_m[i] = lw->pos_m[i];
    if (ref_m[2] < lw->pos_m[2]) ref_m[2] = lw->pos_m[2];
  }
  *yaw_deg = w->yaw_deg;
  for (int i = 0; i < 3; i++) w->acc_m_s2[i] = (w->vel_m_s[i] - v_prev[i]) / c->T_s;
  ff[0] = w->vel_m_s[0];
  ff[1] = w->vel_m_s[1];
  ff[2] = w->acc_m_s2[0];
  ff[3] = w->acc_m_s2[1];
}
