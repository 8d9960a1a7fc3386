/* sim_forces: scheduled external force and torque pulses on the vehicle.
 *
 * A pulse acts from t_s for duration_s (t_s <= t < t_s + duration_s, on the physics steps' times):
 * a force at the CoG of body `vehicle` (the rigid body) and a torque, constant in the world frame
 * (frame: world) or turning with the vehicle (frame: body).  Pulses may overlap: they add.  Applied
 * through MuJoCo's xfrc_applied of body `vehicle` (a substep hook, sim.h), any model (free flight or
 * the testbed).
 *
 * The scenario block:
 *   forces:
 *     pulses:                      # at most SIM_FORCES_PULSES_MAX
 *       - {t_s: 5, duration_s: 0.5, force_n: [20, 0, 0], frame: world}
 *       - {t_s: 12, duration_s: 0.2, torque_nm: [0, 5, 0], frame: body}
 * force_n and torque_nm default to 0, frame to world. */
#ifndef SIM_FORCES_H
#define SIM_FORCES_H

#include "sim_scenario.h"

enum { SIM_FORCES_PULSES_MAX = 8 };

typedef struct sim_pulse {
  double t_s, duration_s;
  double force_n[3];   /* in its frame */
  double torque_nm[3];
  int body_frame;      /* 1: body frame, 0: world */
} sim_pulse;

typedef struct sim_forces_cfg {
  int n;
  sim_pulse pulse[SIM_FORCES_PULSES_MAX];
} sim_forces_cfg;

/* The pulses' force and torque at t, world frame, for a vehicle whose body-to-world rotation is R
 * (row-major 3x3). */
void sim_forces_at(const sim_forces_cfg* c, double t_s, const double R[9], double f_w_n[3], double tau_w_nm[3]);

extern const sim_block sim_forces_block;

#endif
