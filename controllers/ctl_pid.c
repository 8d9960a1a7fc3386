#include "ctl_pid.h"

#include <math.h>

void ctl_pid_init(ctl_pid* c, const ctl_pid_cfg* cfg) {
  c->cfg = *cfg;
  ctl_pt1_cfg fc = {.T_f_s = cfg->T_d_s, .T_s = cfg->T_s};
  ctl_pt1_init(&c->d_filter, &fc);
  ctl_pid_reset(c);
}

void ctl_pid_reset(ctl_pid* c) {
  ctl_pt1_reset(&c->d_filter);
  c->integ = 0.0;
  c->prev_meas = 0.0;
  c->e = 0.0;
  c->sat = 0;
  c->started = 0;
  c->p = 0.0;
  c->d = 0.0;
}

double ctl_pid_output(ctl_pid* c, double ref, double meas) {
  const ctl_pid_cfg* k = &c->cfg;
  c->e = ref - meas;
  c->p = k->Kp * c->e;
  /* derivative on measurement: a reference step gives no kick; the first tick has
   * no previous measurement, so no derivative either */
  double d_raw = c->started ? -k->Kd * (meas - c->prev_meas) / k->T_s : 0.0;
  c->d = ctl_pt1_step(&c->d_filter, d_raw);
  c->prev_meas = meas;
  c->started = 1;
  double u = c->p + c->integ + c->d;
  c->sat = 0;
  if (u > k->out_max) {
    u = k->out_max;
    c->sat = 1;
  } else if (u < k->out_min) {
    u = k->out_min;
    c->sat = -1;
  }
  return u;
}

void ctl_pid_integrate(ctl_pid* c, int downstream_sat) {
  const ctl_pid_cfg* k = &c->cfg;
  double di = k->Ki * k->T_s * c->e;
  if (k->anti_windup) {
    /* conditional integration: hold while any saturation is in the direction
     * this increment would push (Ki >= 0, so the increment has the sign of e) */
    int push_up = di > 0.0, push_down = di < 0.0;
    if ((push_up && (c->sat > 0 || downstream_sat > 0)) ||
        (push_down && (c->sat < 0 || downstream_sat < 0)))
      di = 0.0;
    c->integ = mmc_clamp(c->integ + di, k->out_min, k->out_max);
  } else {
    c->integ += di;
  }
}

double ctl_pid_step(ctl_pid* c, double ref, double meas) {
  double u = ctl_pid_output(c, ref, meas);
  ctl_pid_integrate(c, 0);
  return u;
}

int ctl_pid_set_Kp(ctl_pid* c, double Kp) { return ctl_gain_set(&c->cfg.Kp, Kp); }

int ctl_pid_set_Ki(ctl_pid* c, double Ki) { return ctl_gain_set(&c->cfg.Ki, Ki); }

int ctl_pid_set_Kd(ctl_pid* c, double Kd) { return ctl_gain_set(&c->cfg.Kd, Kd); }
