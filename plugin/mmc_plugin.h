/* mmc_plugin: what MuJoCo 2.2.2 does not know about the MMC vehicle.
 *
 * CONTRACT (written before the implementation; the plugin owner may extend it,
 * but the runner codes against these declarations).
 *
 * Layers, so that a port to the engine-plugin API of later MuJoCo versions only
 * replaces mmc_attach.c:
 *   mmc_rotor.h / mmc_servo.h  pure laws, no MuJoCo (plain functions)
 *   mmc_model.c                reading parameters from the model and editing the model
 *   mmc_attach.c               the only code that knows mjcb_* ; a registry from
 *                              const mjModel* to that model's plugin data, guarded
 *
 * Physics state lives in mjData: rotor speeds in d->act (filter dynamics,
 * tau = T_r), mass positions/velocities in qpos/qvel of the slide joints.
 * With the engine dynamics on (mmc_engine_on, mmc_rotor.h) the rotors' dyntype
 * is user (mmc_model_engine_hold): MuJoCo holds act (act_dot = 0, mjcb_act_dyn)
 * and the simulation writes the engine's output speed there every physics step.
 *
 * Notes for users (MuJoCo 2.2.2 specifics):
 * - The actuator order is servos 1-4 (stateless, dyntype none), then rotors 1-4
 *   (MuJoCo 2.2.2 requires stateless actuators before stateful ones): na = 4,
 *   act[actadr_rotor[j]] is rotor j's speed.  Everything is found by name.
 * - The callbacks are MuJoCo's process-wide mjcb_act_gain / mjcb_act_bias / mjcb_act_dyn,
 *   installed once by the first attach; do not install others.
 *   Once installed, a model that is not attached gets 0 from them (no thrust,
 *   no servo force); before the first attach MuJoCo's defaults apply (gain 1:
 *   force = act), so simulate only attached models.  The registry key is the
 *   mjModel pointer: a copy (mj_copyModel) must be attached on its own, and
 *   after mmc_model_apply on an attached model, detach and attach again (the
 *   plugin data is derived from p at attach; attach refuses a p that differs
 *   from the model's numerics).
 * - mmc_state_read uses d's kinematics (xquat, xpos, cvel).  They describe
 *   qpos after mj_forward or mj_step1; after a plain mj_step they lag one step
 *   behind qpos.  Controller loop: mj_step1, read, control, write, mj_step2.
 */
#ifndef MMC_PLUGIN_H
#define MMC_PLUGIN_H

#include <mujoco/mujoco.h>
#include <stddef.h>

#include "mmc_params.h"

/* Indices into the compiled model of everything the plugin and runner use.
 * Names in the MJCF (fixed, checked by mmc_vehicle_find):
 *   body "vehicle" (the rigid body; free joint in flight, two hinges on the gimbal)
 *   bodies "mass1".."mass4", slide joints "mass1".."mass4"
 *   sites "rotor1".."rotor4"
 *   actuators "rotor1".."rotor4" (input: rotor speed reference, rad/s)
 *   actuators "servo1".."servo4" (input: mass position reference, m) */
typedef struct mmc_vehicle {
  int body;            /* rigid body id */
  int body_mass[4];    /* moving-mass body ids */
  int jnt_mass[4];     /* slide joint ids */
  int qpos_mass[4];    /* qpos address of each slide joint */
  int dof_mass[4];     /* dof (qvel) address of each slide joint */
  int site_rotor[4];   /* rotor sites */
  int act_rotor[4];    /* rotor actuator ids */
  int act_servo[4];    /* servo actuator ids */
  int actadr_rotor[4]; /* d->act index of each rotor speed */
  int jnt_free;        /* free joint id, or -1 (gimbal) */
} mmc_vehicle;

/* Find every named element; on a missing one, return -1 and say which. */
int mmc_vehicle_find(const mjModel* m, mmc_vehicle* v, char* err, size_t errsz);

/* Fill p from the model's <custom><numeric> values (one per canonical name).
 * A missing or non-scalar numeric is an error naming it. */
int mmc_params_from_model(const mjModel* m, mmc_params* p, char* err, size_t errsz);

/* Edit the compiled model to match p: body masses, positions (L, z_m, z_r),
 * rigid-body inertia chosen so the overall inertia about the system CoG with
 * the masses at rest is (I_xx, I_yy, I_zz), joint ranges +-dl, rotor time
 * constant and speed range, servo gains derived from omega_mm, zeta_mm, m,
 * gravity g, and the numerics themselves; then mj_setConst.
 * Validates p first (mmc_params_validate: the overall moments obey the
 * triangle rule, each at most the sum of the other two), and refuses an
 * I_xx / I_yy / I_zz smaller than the masses alone contribute (the rigid body's
 * moment would be <= 0) or one that leaves the rigid body without the masses
 * breaking the triangle rule (e.g. I_yy = 4 with I_zz = 12 is refused; with
 * I_zz = 10 it is a real body).  On error the model is left unchanged. */
int mmc_model_apply(mjModel* m, const mmc_params* p, char* err, size_t errsz);

/* The engine dynamics on (mmc_rotor.h): the rotors' dyntype set to user, so that MuJoCo holds
 * their speeds (act_dot = 0) for the engine law, stepped outside MuJoCo, to write. */
void mmc_model_engine_hold(mjModel* m, const mmc_vehicle* v);

/* Attach: register model m with its plugin data so the global mjcb_* callbacks
 * dispatch to it.  Thread safe; several models may be attached at once.
 * Call after mmc_model_apply (the plugin data is derived from p). */
typedef struct mmc_plugin mmc_plugin;
mmc_plugin* mmc_plugin_attach(const mjModel* m, const mmc_params* p, char* err, size_t errsz);
void mmc_plugin_detach(mmc_plugin* plugin);

/* Vehicle state as the controllers see it. */
typedef struct mmc_state {
  double quat_w[4];        /* attitude quaternion (w, x, y, z), body to world */
  double euler_rad[3];     /* roll phi, pitch theta, yaw psi (ZYX: yaw, then pitch, then roll) */
  double rate_b_rad_s[3];  /* body angular velocity, body frame */
  double pos_w_m[3];       /* rigid-body origin position, world */
  double vel_w_m_s[3];     /* rigid-body origin velocity, world */
  double mass_pos_m[4];    /* slide displacement of each mass from mid-arm */
  double mass_vel_m_s[4];
  double omega_rad_s[4];   /* rotor speeds */
  double thrust_n[4];      /* thrust_scale b_f Omega^2 */
} mmc_state;

void mmc_state_read(const mjModel* m, const mjData* d, const mmc_vehicle* v, const mmc_params* p,
                    mmc_state* s);

/* Write the actuator inputs (held until the next controller tick).  mass_ref_m in
 * the order x1, y2, x3, y4; either array may be NULL to leave those inputs alone. */
void mmc_command_write(mjData* d, const mmc_vehicle* v, const double mass_ref_m[4],
                       const double omega_ref_rad_s[4]);

/* Put the vehicle at rest: rotor speeds act = omega (and their references ctrl = omega),
 * masses at mid-arm with zero speed (and their references 0). */
void mmc_state_set_rotors(mjData* d, const mmc_vehicle* v, double omega_rad_s);

/* ---- gimbal testbed (plugin/mmc_gimbal.c, models/mmc_gimbal.xml) ----
 * A testbed model has hinge "gimbal_pitch" (outer, on the ring body, through the rotation point, the
 * ring's origin) and hinge "gimbal_roll" (inner, on body "vehicle", whose parent is the ring), and no
 * free joint.  The hinge angles are the ZYX Euler pitch and roll (yaw 0). */
typedef struct mmc_gimbal {
  int jnt_pitch, jnt_roll;   /* hinge joint ids */
  int qpos_pitch, qpos_roll; /* their qpos addresses */
  int dof_pitch, dof_roll;   /* their dof addresses */
  int body_ring;             /* body of the pitch hinge (its origin is the rotation point) */
  int body_vehicle;          /* body "vehicle" */
} mmc_gimbal;

/* Find the testbed's joints: 0, or -1 when m is not a gimbal model (as described above). */
int mmc_gimbal_find(const mjModel* m, mmc_gimbal* g);

/* Called by mmc_model_apply (p already validated): on a gimbal model, body "vehicle" at (x_b, y_b, z_b)
 * from the rotation point and the roll hinge at -(x_b, y_b, z_b) in it (the axes pass through the
 * point), damping gimbal_damping and frictionloss gimbal_friction on both hinges.  Returns 1 if the
 * model is a testbed, 0 if not (nothing edited).  thrust_scale acts in the plugin's rotor gain. */
int mmc_gimbal_apply(mjModel* m, const mmc_params* p);

#endif
