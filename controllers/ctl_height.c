#include "ctl_height.h"

#include <math.h>

void ctl_height_init(ctl_height* h, const ctl_height_cfg* cfg) {
  h->cfg = *cfg;
  ctl_pid_cfg pc = {.Kp = cfg->Kp_vz,
                    .Ki = cfg->Ki_vz,
                    .Kd = cfg->Kd_vz,
                    .T_d_s = cfg->T_d_s,
                    .T_s = cfg->T_s,
                    .out_min = -cfg->domega_max_rad_s,
                    .out_max = cfg->domega_max_rad_s,
                    .anti_windup = 1};
  ctl_pid_init(&h->vz_pid, &pc);
  ctl_pid_cfg zc = {.Kp = cfg->Kp_z,
                    .Ki = cfg->Ki_z,
                    .Kd = cfg->Kd_z,
                    .T_d_s = cfg->T_d_s,
                    .T_s = cfg->T_s,
                    .out_min = -cfg->vz_max_m_s,
                    .out_max = cfg->vz_max_m_s,
                    .anti_windup = 1};
  ctl_pid_init(&h->z_pid, &zc);
  ctl_height_reset(h);
}

void ctl_height_reset(ctl_height* h) {
  ctl_pid_reset(&h->vz_pid);
  ctl_pid_reset(&h->z_pid);
  h->vz_ref_m_s = 0.0;
  h->domega_rad_s = 0.0;
  h->tilt_factor = 1.0;
}

double ctl_tilt_factor(double roll_rad, double pitch_rad, double c_min) {
  double c = cos(roll_rad) * cos(pitch_rad);
  if (!(c >= c_min)) c = c_min; /* also catches NaN */
  return 1.0 / sqrt(c);
}

double ctl_height_step(ctl_height* h, double ref_height_m, double height_m, double vz_m_s,
                       double roll_rad, double pitch_rad) {
  const ctl_height_cfg* k = &h->cfg;
  h->vz_ref_m_s = ctl_pid_step(&h->z_pid, ref_height_m, height_m);
  h->domega_rad_s = ctl_pid_step(&h->vz_pid, h->vz_ref_m_s, vz_m_s);
  h->tilt_factor = ctl_tilt_factor(roll_rad, pitch_rad, k->tilt_cos_min);
  return (k->omega_hover_rad_s + h->domega_rad_s) * h->tilt_factor;
}

int ctl_height_set_Kp_z(ctl_height* h, double Kp_z) {
  return ctl_pid_set_Kp(&h->z_pid, Kp_z) == 0 ? ctl_gain_set(&h->cfg.Kp_z, Kp_z) : -1;
}

int ctl_height_set_Kp_vz(ctl_height* h, double Kp_vz) {
  return ctl_pid_set_Kp(&h->vz_pid, Kp_vz) == 0 ? ctl_gain_set(&h->cfg.Kp_vz, Kp_vz) : -1;
}

int ctl_height_set_Ki_vz(ctl_height* h, double Ki_vz) {
  return ctl_pid_set_Ki(&h->vz_pid, Ki_vz) == 0 ? ctl_gain_set(&h->cfg.Ki_vz, Ki_vz) : -1;
}

int ctl_height_set_Kd_vz(ctl_height* h, double Kd_vz) {
  return ctl_pid_set_Kd(&h->vz_pid, Kd_vz) == 0 ? ctl_gain_set(&h->cfg.Kd_vz, Kd_vz) : -1;
}
