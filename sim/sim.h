/* sim: one simulated flight of a scenario.
 *
 * Open: load the model (mj_loadXML), parameters = the model's numerics ->
 * the scenario's params: -> --set overrides; mmc_model_apply edits the compiled
 * model to match (then mj_setConst), the physics step becomes timestep_s,
 * (a physics step too coarse for the mass servo, omega_mm timestep_s >=
 * 2 (sqrt(zeta_mm^2 + 1) - zeta_mm), is refused: the explicit step would make
 * the masses chatter on their rails, bounded, unseen by the divergence checks),
 * mmc_plugin_attach, mj_makeData, initial state (height, attitude, rotors at the
 * hover speed sqrt(M g / (4 b_f)), masses at rest), controller initialised.
 *
 * Run: every T_s (the controller tick): mj_step1 (kinematics of the current
 * state), mmc_state_read, ctl_flight_step, mmc_command_write, mj_step2; then
 * T_s / timestep_s - 1 further mj_step with the commands held (zero-order hold).
 * One log row per tick.  Each tick checks for divergence (NaN/Inf in qpos, qvel
 * or act, a MuJoCo warning, |roll| or |pitch| > 80 deg) and stops, naming the
 * quantity and the time; the log keeps the rows so far.  Nothing is allocated
 * inside the loop (rows and the log's buffer are allocated before it).
 */
#ifndef SIM_H
#define SIM_H

#include <mujoco/mujoco.h>
#include <stddef.h>

#include "ctl_flight.h"
#include "mmc_params.h"
#include "mmc_plugin.h"
#include "sim_log.h"
#include "sim_scenario.h"
#include "sim_sensors.h" /* [issue 5] */

/* Attitude beyond which a run counts as diverged, deg. */
#define SIM_DIVERGE_ANGLE_DEG 80.0
/* [issue 7] Body rate (|p|, |q|, |r|) beyond which a run counts as diverged,
 * deg/s: about 2.8 turns a second, far beyond the attitude steps a 34 kg
 * vehicle flies; only a numerical blow-up or a spin gets there. */
#define SIM_DIVERGE_RATE_DEG_S 1000.0

/* [issue 6: per-tick hook] Called once per controller tick right after mj_step1
 * (d's kinematics match t_s), before the controller runs; it must not write to
 * the simulation (frames only read mjData).  Nonzero return stops the run with
 * err.  NULL (the default after sim_open) = off: the loop is unchanged. */
struct sim;
typedef int (*sim_tick_hook)(void* ctx, struct sim* s, double t_s, char* err, size_t errsz);
/* [/issue 6] */

/* [issue 4: experiment hook] Called every controller tick: pre after the
 * controller input is filled and before ctl_flight_step (may set in->u_att_add,
 * edit the gains in s->ctl, e.g. a gain schedule or an opened loop); post after
 * the commands are written (observes the state and the controller output).
 * NULL (the default after sim_open) = off.  No allocation allowed in them. */
struct sim;
typedef struct exp_hook {
  void* ctx;
  void (*pre)(void* ctx, struct sim* s, long k, double t_s, ctl_flight_input* in);
  void (*post)(void* ctx, const struct sim* s, long k, double t_s, const mmc_state* st,
               const ctl_flight_output* out);
} exp_hook;
/* [/issue 4] */

typedef struct sim {
  const sim_scenario* sc;
  mjModel* m;
  mjData* d;
  mmc_vehicle v;
  mmc_params p;           /* the final parameters of this run */
  mmc_plugin* plugin;
  ctl_flight_cfg ctl_cfg;
  ctl_flight ctl;
  int steps_per_tick;     /* T_s / timestep_s */
  long n_ticks;           /* controller ticks after t = 0 (duration / T_s) */
  int free_qpos;          /* qpos address of the free joint */
  const exp_hook* exp_hook; /* [issue 4] experiment hook, NULL = off */
  sim_tick_hook tick_hook; /* [issue 6] per-tick hook (frames), NULL = off */
  void* tick_ctx;          /* [issue 6] its context */
  /* [issue 5] gimbal testbed and sensors */
  int gimbal;              /* 1 on a testbed model (mmc_gimbal_find), free_qpos is then -1 */
  mmc_gimbal g;            /* its hinges */
  sim_sensors sensors;     /* the measurement model (the scenario's sensors: block) */
  /* [/issue 5] */
  int borrowed;            /* 1: m and d belong to the caller of sim_open_on */
} sim;

/* sets: n_sets "NAME=VALUE" strings (--set).  Returns 0, or -1 with err (and
 * everything released).  = sim_load_model + sim_params_resolve + sim_open_on. */
int sim_open(sim* s, const sim_scenario* sc, const char* const* sets, int n_sets, char* err,
                 size_t errsz);
/* Frees what open made; with a borrowed model and data (sim_open_on) it
 * only detaches the plugin. */
void sim_close(sim* s);

/* mj_loadXML with MuJoCo's message (several lines) made one line: the model, or
 * NULL with err "cannot load 'PATH': MESSAGE".  The one way every command loads
 * a model file. */
mjModel* sim_load_model(const char* path, char* err, size_t errsz);

/* The parameters of a run: p holds the model's numerics (mmc_params_from_model);
 * the scenario's params: and then the n_sets --set assignments are applied and
 * the whole validated (the error names the scenario line of a parameter it
 * blames).  Returns 0, or -1 with err. */
int sim_params_resolve(const sim_scenario* sc, mmc_params* p, const char* const* sets, int n_sets, char* err,
                   size_t errsz);

/* Open a run of sc on the loaded model m with the final parameters p (validated):
 * the timing check, the physics step, mmc_model_apply (m must still hold the
 * file's numerics: a fresh load or mj_copyModel of a pristine one), the vehicle
 * (free joint or gimbal testbed), the plugin, the data, the sensors and the
 * controller.  d NULL: the data is made here and s owns m and d (close frees
 * them; open then resets to the initial state).  d given (the sweep: one per
 * thread, made from a model of the same sizes): m and d are borrowed, close
 * leaves them, and no reset is done here (sim_run starts with one; resetting
 * twice would clear the 1.3 MB of mjData twice per case).  Returns 0, or -1 with
 * err; on failure what was opened here is released. */
int sim_open_on(sim* s, const sim_scenario* sc, mjModel* m, mjData* d, const mmc_params* p, char* err,
                    size_t errsz);

/* Put the vehicle in the scenario's initial state (also done by open). */
void sim_reset(sim* s);

typedef struct sim_result {
  int diverged;              /* 1 if stopped early */
  char status[320];          /* "ok" or "diverged at t = ... s: ..." */
  double t_end_s;            /* last logged time */
  sim_log_row* rows;         /* one per tick (t = 0 included), owned */
  size_t n_rows;
  long physics_steps;        /* mj_step equivalents done */
  double wall_s;             /* wall-clock time of the loop */
} sim_result;

/* Fly the scenario from the initial state.  out_dir: where log.csv goes (NULL:
 * no file).  Returns 0 when the run completed or diverged (see r->diverged),
 * -1 with err on an I/O or allocation failure. */
int sim_run(sim* s, const char* out_dir, sim_result* r, char* err, size_t errsz);
void sim_result_free(sim_result* r);

/* Overall mass and inertia of the vehicle about its system CoG, from the
 * compiled model and d's current kinematics (parallel-axis sum over body
 * 'vehicle' and its descendants, in the rigid body's frame: whatever holds it,
 * a gimbal ring, is not part of it).  Call after mj_forward.  Also check-model's. */
void sim_vehicle_inertia(const mjModel* m, const mjData* d, const mmc_vehicle* v, double* mass_kg,
                         double inertia_b[9]);



#include "sim_summary.h"

/* The summary of a finished run (sum is cleared first): p its parameters, the
 * status and times of res, the hold and step metrics of its rows; log_path
 * out_dir/log.csv when out_dir.  sim_fly's and every sweep case's. */
void sim_summary_from_result(sim_summary* sum, const sim_scenario* sc, const mmc_params* p, const sim_result* res,
                             const char* out_dir);

/* Open, fly, compute the metrics, close: the whole of `mmcsim run` except the
 * printing.  out_dir NULL: no log file.  Returns 0 (see sum->diverged) or -1
 * with err.  sum is large: allocate it statically or on the heap. */
int sim_fly(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, sim_summary* sum,
            char* err, size_t errsz);
/* [issue 6] sim_fly with a per-tick hook set after open (hook NULL: sim_fly). */
int sim_fly_hooked(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir,
                   sim_tick_hook hook, void* hook_ctx, sim_summary* sum, char* err, size_t errsz);
#endif
