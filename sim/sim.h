/* sim: one simulation of a scenario: the tick loop, its hook table, its log.
 *
 * Open (sim_open): a working copy of the loaded model (sim_setup.h) edited to the run's parameters
 * (mmc_model_apply, then mj_setConst), the physics step timestep_s (a step too coarse for the mass
 * servo, omega_mm timestep_s >= 2 (sqrt(zeta_mm^2 + 1) - zeta_mm), is refused: the explicit step
 * would make the masses chatter on their rails, bounded, unseen by the divergence checks; so is a
 * step longer than the rotor lag T_r), the vehicle (a free joint, or the gimbal testbed's hinges;
 * refused: a free flight whose rotors at omega_max cannot carry M g, a servo whose full-rail step
 * goes more than SIM_RAIL_OVERTRAVEL_M through the end stop), the plugin, the data, the control law
 * (controllers/ctl_law.h), the modules whose blocks the scenario has (sim_modules.h: the sensors
 * of a sensors: block), and the initial state
 * (height, attitude, rotors at the hover speed sqrt(M g / (4 b_f)), masses at rest; a free flight
 * starting more than SIM_GROUND_START_TOL_M inside the ground is refused by sim_begin).
 *
 * A tick (sim_tick), every T_s, in this order; the hooks run at the named points:
 *   1. mj_step1: kinematics of the state at t = k T_s
 *      -> after_kinematics hooks
 *   2. the state is read (mmc_state_read), the references are those of the schedule at t (or those
 *      set with sim_set_ref), the controller input is filled with the truth
 *      -> before_control hooks (sensors first, then in order of registration)
 *   3. the control law's step, the commands written to d->ctrl (mmc_command_write)
 *      -> after_control hooks
 *   4. the log row (sim_log.h) and the online metrics (sim_metrics.h); the checks: NaN/Inf in qpos, qvel or act, a MuJoCo warning,
 *      touching the ground faster than SIM_TOUCHDOWN_MAX_M_S or tilted beyond gear_tilt_rad (crashed,
 *      free flight; a slower, level touchdown is a landing), a mass more
 *      than SIM_RAIL_OVERTRAVEL_M through its stop, |roll| or |pitch| > 80 deg, a body rate > 1000
 *      deg/s (diverged), a stop request (a termination signal: sim_stop.h); either ends the run at
 *      this tick, the log keeping every row
 *   5. the physics sub-steps with the commands held (zero-order hold): before each of them
 *      -> substep hooks; then mj_step2 (the first; mj_step under RK4: mj_step2 always takes an
 *      Euler step), mj_step (T_s / timestep_s - 1 more); a MuJoCo
 *      warning after any of them ends the run there (diverged): MuJoCo has reset the state it found
 *      bad, so the log's last row and the metrics are the state before the reset
 * Nothing is allocated inside a tick (rows and the log's buffer are allocated by sim_begin).
 *
 * THE HOOK TABLE, and what each point may write (MuJoCo's mjdata.h style):
 *   after_kinematics  reads m and d (positions, velocities, kinematics of time t_s); writes nothing
 *                     of the simulation (frames, viewers, recorders); a disturbance adds what its
 *                     substep hook will apply from t_s on to s->loads (the log's record, cleared
 *                     before these hooks every tick)
 *   before_control    may write the controller input `in` (measurements: sensors; references,
 *                     u_att_add: excitation) and change the controller through its setters
 *                     (sim_flight(s), ctl_flight.h); must not write m or d
 *   after_control     may read `out` and overwrite d->ctrl (the commands); must not write the
 *                     state (qpos, qvel, act)
 *   substep           may add to d->xfrc_applied, d->qfrc_applied (forces, disturbances: both are
 *                     cleared before the substep hooks of every physics step, so they add), d->mocap_*,
 *                     m->opt.wind and m->opt.density (the run's own working model), and the state
 *                     for discrete events (a payload attached or released), the rotors' d->act (the
 *                     engine dynamics, sim_engine.h, alone); runs before the force
 *                     computation of every physics step, t_s that step's time
 *   reset             restarts the hook's own state (seeded noise, a gust's clock) at sim_reset
 *   close             releases the hook's context at sim_close (a module's, sim_modules.h)
 * Every function may be NULL.  A hook returning -1 (with e filled) stops the run: sim_tick and
 * sim_run return -1 with its error.  Hooks are called in the order they were added.
 *
 * Threads: a sim, its model copy and its data belong to one thread; distinct sims run in parallel
 * (the plugin's per-model dispatch, plugin/mmc_attach.c). */
#ifndef SIM_H
#define SIM_H

#include <mujoco/mujoco.h>
#include <stddef.h>

#include "ctl_law.h"
#include "mmc_err.h"
#include "mmc_params.h"
#include "mmc_plugin.h"
#include "sim_log.h"
#include "sim_metrics.h"
#include "sim_scenario.h"
#include "sim_sensors.h"
#include "sim_setup.h"
#include "sim_waypoints.h"

/* Attitude beyond which a run counts as diverged, deg. */
#define SIM_DIVERGE_ANGLE_DEG 80.0
/* Body rate (|p|, |q|, |r|) beyond which a run counts as diverged, deg/s: about 2.8 turns a second,
 * far beyond the attitude steps a 34 kg vehicle flies; only a numerical blow-up or a spin gets there. */
#define SIM_DIVERGE_RATE_DEG_S 1000.0

/* A mass further than this beyond its end stop (+-dl) ends the run (diverged): MuJoCo's joint limit
 * is soft, a mass hitting it at 2 m/s goes about 4 mm in (models/vehicle_body.xml), the gain ramp's
 * masses on their rails 0.1 mm; 10 mm past it the stop no longer holds the mass. */
#define SIM_RAIL_OVERTRAVEL_M 0.01
/* A free flight touching the ground while descending faster than this has crashed (a multirotor
 * lands at 0.5 to 1 m/s; PX4's default landing speed is 0.7 m/s); slower is a landing. */
#define SIM_TOUCHDOWN_MAX_M_S 1.0
/* A free flight may start standing on the ground (its contacts at most this deep: MuJoCo's contact
 * margin and the legs' capsule ends); deeper into it is refused. */
#define SIM_GROUND_START_TOL_M 0.005

enum { SIM_HOOKS_MAX = 8 };

struct sim;

/* Where a tick stands, for the before/after-control hooks. */
typedef struct sim_tick_info {
  long k;                /* tick index, t_s = k T_s */
  double t_s;            /* simulated time, s */
  const mmc_state* st;   /* the true state read at this tick */
  const double* ref;     /* the references in force, SIM_AXIS_COUNT (deg, m) */
} sim_tick_info;

/* What acts on the vehicle besides its rotors' thrust and gravity, for the log (columns wind_*,
 * ext_*, payload_kg): the modules' after_kinematics hooks fill it every tick with what their substep
 * hooks apply from that tick's time on (sim_loads_add). */
typedef struct sim_loads {
  double air_w_m_s[3];   /* the air's velocity at the vehicle, world */
  double force_w_n[3];   /* external force at body vehicle's CoG (rotor drag, pulses), world */
  double torque_w_nm[3]; /* external moment about that CoG, world */
  double payload_kg;     /* payload carried */
} sim_loads;

/* Add to the record (any of the vectors may be NULL). */
void sim_loads_add(sim_loads* l, const double air_w_m_s[3], const double force_w_n[3], const double torque_w_nm[3]);

/* The plant a run simulates, measured on the working model (masses at mid-arm, the rigid body's
 * frame): what the linear analysis needs instead of the nominal parameters when a model or a payload
 * changes them. */
typedef struct sim_plant {
  double mass_kg;         /* the whole vehicle (body vehicle and everything below it) */
  double cog_b_m[3];      /* its CoG in body vehicle's frame */
  double inertia_kgm2[3]; /* I_xx, I_yy, I_zz about that CoG, body axes */
  double z_m_m;           /* the masses' height above the CoG of the rest (rigid body, payload): (38)'s z_m */
} sim_plant;

/* The plant from a model's mass properties: every body below v->body (its joints at qpos0, the
 * masses at mid-arm); 0, or -1 out of memory (sim/sim_plant.c). */
int sim_plant_from_model(const mjModel* m, const mmc_vehicle* v, sim_plant* out);
/* 1 if body b is b0 or below it. */
int sim_body_in_subtree(const mjModel* m, int b, int b0);

enum { SIM_PHASES_MAX = 4, SIM_PHASE_NAME_MAX = 24 };

/* A phase of a run: from t0_s on the model is the plant given (a payload carried or not); measured
 * in it (ticks with t >= t0_s until the next phase): the largest |height - ref|, the largest sag
 * ref - height, the largest |roll| or |pitch| and |angle - ref|, and with the position loop on the
 * largest horizontal distance to the position reference. */
typedef struct sim_phase {
  char name[SIM_PHASE_NAME_MAX];
  double t0_s;
  sim_plant plant;
  double alt_dev_max_m, alt_dip_max_m, tilt_max_deg, att_dev_max_deg;
  double horiz_dev_max_m; /* the largest horizontal distance to the position reference (NAN: no position loop) */
  long ticks;
} sim_phase;

/* A module that changes the plant during the run adds its phases when it attaches (times
 * increasing; phase 0, from t = 0, is the model's own plant, its name "run" unless renamed). */
int sim_phase_add(struct sim* s, const char* name, double t0_s, const sim_plant* plant, mmc_err* e);

typedef struct sim_hooks {
  const char* name; /* for messages */
  void* ctx;        /* the hook's own context, passed back to each function */
  int (*after_kinematics)(void* ctx, const struct sim* s, double t_s, mmc_err* e);
  int (*before_control)(void* ctx, struct sim* s, const sim_tick_info* tk, ctl_flight_input* in, mmc_err* e);
  int (*after_control)(void* ctx, struct sim* s, const sim_tick_info* tk, const ctl_flight_output* out, mmc_err* e);
  int (*substep)(void* ctx, struct sim* s, double t_s, mmc_err* e);
  void (*reset)(void* ctx, struct sim* s);
  void (*close)(void* ctx); /* at sim_close: the hook's context released (a module's own) */
} sim_hooks;

/* How a run ended (sim_result.end): MMC_OK, MMC_ERR_DIVERGED or MMC_ERR_INTERRUPTED. */
typedef struct sim_result {
  mmc_status end;            /* MMC_OK (completed), MMC_ERR_DIVERGED, MMC_ERR_INTERRUPTED */
  int signal;                /* the signal of an interruption */
  int diverged;              /* 1 if stopped early (diverged or interrupted) */
  char status[320];          /* "ok", "diverged at t = ... s: ..." or "interrupted by SIG... at t = ... s" */
  double t_end_s;            /* last logged time */
  sim_log_row* rows;         /* one per tick (t = 0 included), owned; NULL when not kept */
  size_t n_rows;             /* ticks logged (kept or not) */
  sim_step_metrics* steps;   /* the step metrics, computed tick by tick (sim_metrics.h), owned */
  int n_steps;
  sim_hold_metrics hold;     /* the whole-run hold metrics, rail swings, limit cycle */
  int n_phases;              /* the plant's phases and what was measured in each */
  sim_phase phase[SIM_PHASES_MAX];
  long physics_steps;        /* mj_step equivalents done */
  int integrator;            /* SIM_INTEGRATOR_EULER or _RK4: the integrator the run used */
  double wall_s;             /* wall-clock time of the loop */
} sim_result;

typedef struct sim {
  /* configuration (fixed once open) */
  const sim_scenario* sc;
  mmc_params p;              /* the final parameters of this run */
  mjModel* m;                /* the working model (edited to p) */
  mjData* d;
  mmc_vehicle v;
  mmc_plugin* plugin;
  int gimbal;                /* 1 on a testbed model (mmc_gimbal_find), free_qpos is then -1 */
  mmc_gimbal g;              /* its hinges */
  int free_qpos;             /* qpos address of the free joint */
  double gear_tilt_rad;      /* tilt at which the vehicle on its gear tips over (NaN: no feet found) */
  int steps_per_tick;        /* T_s / timestep_s */
  long n_ticks;              /* controller ticks after t = 0 (duration / T_s) */
  const ctl_law* law;        /* the controller */
  void* ctl;                 /* its state (law->state_size bytes, owned) */
  int ctl_open;              /* 1: law->open succeeded (law->close at sim_close) */
  int n_hooks;
  sim_hooks hooks[SIM_HOOKS_MAX];
  int own_m, own_d;          /* 1: m / d are freed by sim_close */
  int n_phases;              /* the phases of the plant (sim_phase_add), phase 0 the model's own */
  sim_phase phase[SIM_PHASES_MAX];
  sim_loads* loads;          /* &loads_rec: writable through a const sim (after_kinematics hooks) */
  sim_loads loads_rec;
  /* state of the run in progress (sim_begin .. sim_end) */
  struct sim_run_state {
    long k;                  /* the next tick */
    long n_ticks;            /* the last tick of this run */
    int active, done;
    int io_error;            /* a log row could not be written: the run ends, sim_end fails */
    int warn0[mjNWARNING];   /* MuJoCo's warning counters at the start */
    sim_log* log;            /* NULL: no file */
    sim_log_row last;        /* the row of the last tick */
    double descent_prev_m_s; /* -vz of the tick before (the touchdown's speed) */
    double ref_hold[SIM_AXIS_COUNT]; /* references set with sim_set_ref */
    unsigned ref_hold_mask;          /* 1 << axis: set, the schedule no longer moves it */
    sim_wp wp;               /* the waypoint mission's reference (sc->n_waypoints > 0) */
    double t0_wall_s;
    sim_metrics_acc metrics; /* the step and hold metrics, row by row: no rows need be kept */
    sim_result res;
  } run;
} sim;

/* Open a run of sc with the final parameters p (sim_params_resolve) on a copy of the loaded model:
 * into m_work when given (a worker's, reused from run to run: no allocation) else a copy made and
 * owned here; d_work likewise (made from a model of the same sizes).  On failure what was opened
 * here is released.  MMC_ERR_INPUT (timing, servo step, the model's parts, a kind on the wrong
 * model) or MMC_ERR_NOMEM. */
int sim_open(sim* s, const sim_scenario* sc, const sim_model* mdl, const mmc_params* p, mjModel* m_work,
             mjData* d_work, mmc_err* e);
/* A bare simulation for an experiment that drives the physics itself (the identifications on the
 * testbed): the working model edited to p with the step timestep_s and the integrator
 * (SIM_INTEGRATOR_*, sim_scenario.h; SIM_INTEGRATOR_MODEL: the model's), the vehicle on a model of the
 * given kinds (SIM_MODEL_*), the plugin and the data; no scenario, controller or hooks (sim_tick
 * and sim_reset do not apply).  what names it in messages. */
int sim_open_bare(sim* s, const sim_model* mdl, const mmc_params* p, double timestep_s, int integrator,
                  unsigned models, const char* what, mmc_err* e);
/* Frees what open made (and detaches the plugin). */
void sim_close(sim* s);

/* Add a hook (copied); at most SIM_HOOKS_MAX. */
int sim_hook_add(sim* s, const sim_hooks* h, mmc_err* e);
/* The number of hooks; sim_hooks_keep(s, n) removes those added after the first n (an experiment's
 * excitation of one trial). */
int sim_hook_count(const sim* s);
void sim_hooks_keep(sim* s, int n);

/* Put the vehicle in the scenario's initial state, the controller and every hook reset. */
void sim_reset(sim* s);

/* The flight controller of the run, for its setters (ctl_flight.h); NULL when the law is not one. */
ctl_flight* sim_flight(sim* s);

/* Hold the reference of an axis (SIM_AXIS_*; deg or m) from the next tick on, in place of the
 * schedule's (the library's and a viewer's keys).  -1 for a bad axis or a value outside the
 * scenario's own range for that reference. */
int sim_set_ref(sim* s, int axis, double value, mmc_err* e);

/* Start a run from the initial state (sim_reset): the log into out_dir/log.csv when out_dir is not
 * NULL, rows kept in memory when keep_rows, n_ticks ticks after t = 0 (<= 0: the scenario's
 * duration / T_s).  MMC_ERR_IO, MMC_ERR_NOMEM. */
int sim_begin(sim* s, const char* out_dir, int keep_rows, long n_ticks, mmc_err* e);
/* One controller tick (see above).  Returns 1 while the run goes on, 0 when it has ended (the last
 * tick done, diverged, or stopped: sim_end tells), -1 with e on an I/O or hook failure. */
int sim_tick(sim* s, mmc_err* e);
/* The row of the last tick (the log's columns). */
const sim_log_row* sim_last_row(const sim* s);
/* End the run: the log closed and renamed into place; r gets the result (rows
 * owned by r).  After a failed tick (aborted = 1) the log is removed.  MMC_ERR_IO. */
int sim_end(sim* s, int aborted, sim_result* r, mmc_err* e);

/* sim_begin, every tick, sim_end: fly the scenario (no rows kept: the log streams to its file, the
 * metrics are computed tick by tick, so memory does not grow with the run's length).  Returns 0 when
 * the run completed, diverged or was stopped (see r->end), -1 with e on an I/O, allocation or hook
 * failure. */
int sim_run(sim* s, const char* out_dir, sim_result* r, mmc_err* e);
/* The same for n_ticks ticks (<= 0: the scenario's duration), no log, rows kept when keep_rows (a
 * test's, or an experiment's that needs every row). */
int sim_run_for(sim* s, long n_ticks, int keep_rows, sim_result* r, mmc_err* e);
void sim_result_free(sim_result* r);

/* The end stops' test (sim_open refuses more than SIM_RAIL_OVERTRAVEL_M): one mass alone, at -dl at
 * rest, its reference stepped to +dl, flown with the servo law, the rail's drag and MuJoCo's
 * soft joint limit (the working model's solref and solimp) at the physics step, relative to a body
 * held still, for 16 positions of the physics steps against the stop (the limit engages at the
 * first step that starts past it: the depth varies by up to a step's travel).  The deepest
 * overtravel past +dl (m) with its speed at the stop (m/s), and the shallowest (NULL: not wanted);
 * NaN for a limit given as direct stiffness and damping (negative solref). */
double sim_stop_overtravel(const sim* s, double* v_hit_m_s, double* shallowest_m);

/* MuJoCo's fluid force on the vehicle, world component k (the log's aero_f*_n): the free joint's
 * translational passive force, the drag of every body of the vehicle; 0 on the testbed. */
double sim_fluid_force_w(const sim* s, int k);

/* Body `vehicle`'s rotation, body to world, row-major: from the free joint's quaternion in qpos (the
 * state itself, also between physics steps), else from d's kinematics (the testbed). */
void sim_vehicle_rotation(const sim* s, double R[9]);

/* Overall mass and inertia of the vehicle about its system CoG, from the compiled model and d's
 * current kinematics (parallel-axis sum over body 'vehicle' and its descendants, in the rigid body's
 * frame: whatever holds it, a gimbal ring, is not part of it).  Call after mj_forward.  Also
 * check-model's. */
void sim_vehicle_inertia(const mjModel* m, const mjData* d, const mmc_vehicle* v, double* mass_kg,
                         double inertia_b[9]);

#endif
