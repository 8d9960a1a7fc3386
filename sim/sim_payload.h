/* sim_payload: a payload picked up and released at scheduled times.
 *
 * Done with MuJoCo's own means: at the pickup the payload's mass properties are added to body
 * `vehicle` (its mass, the combined CoG as body_ipos, the combined inertia about it as body_inertia
 * and body_iquat, principal axes from GSL's symmetric eigensolver when the payload's offset is not
 * along a body axis), mj_setConst recomputes the model's derived constants, and the multibody
 * dynamics carry it from that physics step on (the gravity on it, its inertia, the moving CoG); at
 * the release the body's own properties come back.  The payload moves with the vehicle when it is
 * taken (a pickup from a hover: its speed is the vehicle's), and keeps nothing when released.
 *
 *   c_p = c_0 + cog_m            the payload's CoG, body frame; c_0 the vehicle's CoG with the masses
 *                                at mid-arm (4 m z_m / M above the origin for Table 1)
 *   m'  = m_b + m_p,  c' = (m_b c_b + m_p c_p) / m'
 *   I'  = R_b I_b R_b^T + m_b [(d_b.d_b) 1 - d_b d_b^T] + I_p + m_p [(d_p.d_p) 1 - d_p d_p^T],
 *         d_b = c_b - c',  d_p = c_p - c'      (parallel axes, about c')
 *
 * The run's plant phases (sim.h): before the pickup, carrying, after the release, each with the
 * plant measured on the model (sim_plant_from_model: total mass, CoG, I_xx, I_yy, I_zz and z_m from
 * the new CoG of everything but the moving masses), for the summary and its linear analysis.
 *
 * The scenario block:
 *   payload: {mass_kg: 5, cog_m: [0, 0, -0.1], inertia_kgm2: [0.02, 0.02, 0.02], pickup_s: 10,
 *             release_s: 40}
 * cog_m is the offset from the vehicle's CoG (body frame), inertia_kgm2 the payload's principal
 * moments about its own CoG along the body axes (default 0: a point mass; else the triangle rule),
 * release_s optional (kept to the end). */
#ifndef SIM_PAYLOAD_H
#define SIM_PAYLOAD_H

#include <mujoco/mujoco.h>

#include "sim_scenario.h"

typedef struct sim_payload_cfg {
  double mass_kg;
  double cog_m[3];
  double inertia_kgm2[3];
  double pickup_s;
  double release_s; /* INFINITY: never */
} sim_payload_cfg;

/* Body `body`'s mass properties with the payload added at c_p (body frame): mass, CoG, principal
 * inertia and its frame (quaternion), as MuJoCo stores them. */
void sim_payload_combine(const mjModel* m, int body, const sim_payload_cfg* c, const double c_p[3], double* mass,
                         double ipos[3], double inertia[3], double iquat[4]);

extern const sim_block sim_payload_block;

#endif
