#include "ctl_attitude.h"

#include <math.h>

void ctl_attitude_init(ctl_attitude* a, const ctl_attitude_cfg* cfg) {
  a->cfg = *cfg;
  ctl_pid_cfg oc = {.Kp = cfg->Kp_out,
                    .Ki = cfg->Ki_out,
                    .Kd = 0.0,
                    .T_d_s = 0.0,
                    .T_s = cfg->T_s,
                    .out_min = -INFINITY,
                    .out_max = INFINITY,
                    .anti_windup = 1};
  ctl_pid_init(&a->outer, &oc);
  ctl_pt1_cfg fc = {.T_f_s = cfg->T_f_s, .T_s = cfg->T_s};
  ctl_pt1_init(&a->rate_filter, &fc);
  a->outer_open = 0;
  ctl_attitude_reset(a);
}

void ctl_attitude_reset(ctl_attitude* a) {
  ctl_pid_reset(&a->outer);
  ctl_pt1_reset(&a->rate_filter);
  a->rate_ref_rad_s = 0.0;
  a->rate_f_rad_s = 0.0;
  a->u = a->u_unsat = 0.0;
  a->sat = 0;
}

double ctl_attitude_step(ctl_attitude* a, double ref_rad, double angle_rad, double rate_rad_s,
                         double u_add) {
  const ctl_attitude_cfg* k = &a->cfg;
  /* open: the angle PI is not run (its state stays frozen), rate reference 0 */
  a->rate_ref_rad_s = a->outer_open ? 0.0 : ctl_pid_output(&a->outer, ref_rad, angle_rad);
  a->rate_f_rad_s = ctl_pt1_step(&a->rate_filter, rate_rad_s);
  double u = k->Kp_in * (a->rate_ref_rad_s - a->rate_f_rad_s) + u_add;
  a->sat = 0;
  a->u_unsat = u;
  if (u > k->u_max) {
    u = k->u_max;
    a->sat = 1;
  } else if (u < -k->u_max) {
    u = -k->u_max;
    a->sat = -1;
  }
  /* the angle integrator is held while u is saturated the way it would push */
  if (!a->outer_open) ctl_pid_integrate(&a->outer, a->sat);
  a->u = u;
  return u;
}

int ctl_attitude_set_Kp_out(ctl_attitude* a, double Kp_out) {
  return ctl_pid_set_Kp(&a->outer, Kp_out) == 0 ? ctl_gain_set(&a->cfg.Kp_out, Kp_out) : -1;
}

int ctl_attitude_set_Ki_out(ctl_attitude* a, double Ki_out) {
  return ctl_pid_set_Ki(&a->outer, Ki_out) == 0 ? ctl_gain_set(&a->cfg.Ki_out, Ki_out) : -1;
}

int ctl_attitude_set_Kp_in(ctl_attitude* a, double Kp_in) { return ctl_gain_set(&a->cfg.Kp_in, Kp_in); }

void ctl_attitude_set_outer_open(ctl_attitude* a, int open) { a->outer_open = open != 0; }
