/* mmcsim/mmcsim.h: the C API of libmmcsim, for programs that drive a simulation themselves (a
 * controller in the loop, a notebook, a viewer).  Build against it with
 * `pkg-config --cflags --libs mmcsim` or CMake's `find_package(mmcsim)` (target mmcsim::mmcsim).
 * The functions declared here are the stable API of the soname libmmcsim.so.0 (symbol version
 * MMCSIM_0); everything else the library exports is private to the mmcsim command.
 *
 * A mmcsim_sim is one simulation of a scenario file, opened exactly as `mmcsim run` opens it (the
 * model loaded once, the model's numerics, the scenario's params:, then the `sets`, validated by the
 * same function; the same physics, controller and log), stepped by whole controller ticks.
 *
 * Conventions:
 *   - Errors: functions returning a pointer return NULL and fill err (a message naming the file, the
 *     field and the allowed range); functions returning int return 0 on success and -1 on failure
 *     with the reason in mmcsim_status().
 *   - Ownership: a mmcsim_sim belongs to its caller (mmcsim_close frees it); strings returned are
 *     owned by the sim and valid until the next call on it, except where a function says the
 *     caller frees them with mmcsim_free.  Arrays passed in are the caller's and not kept.
 *   - Threads: distinct mmcsim_sim objects may be used from distinct threads at the same time; one
 *     object must not be used by two threads at once.  No global state is visible to the caller.
 *   - Units: SI, angles in degrees where the log column's name says so (`pitch_deg`).
 */
#ifndef MMCSIM_H
#define MMCSIM_H

#include <stddef.h>

#include "mmcsim/controller.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mmcsim_sim mmcsim_sim;

/* Open scenario_path with the overrides sets[0..n_sets) ("NAME=VALUE", as `mmcsim run --set`
 * takes them) and fly its first tick (t = 0).  Kinds that fly a schedule (flight, gimbal_steps) can
 * be stepped; other kinds are refused.  NULL with err on failure. */
mmcsim_sim* mmcsim_open(const char* scenario_path, const char* const* sets, int n_sets, char* err, size_t errsz);

/* The same with the caller's controller (mmcsim/controller.h: a table of init, reset, update, in
 * this process, e.g. Python's through ctypes) in place of the scenario's controller:; user is
 * passed to its init.  The table must outlive the sim. */
mmcsim_sim* mmcsim_open_controller(const char* scenario_path, const char* const* sets, int n_sets,
                                   const mmcsim_controller* controller, void* user, char* err, size_t errsz);

/* Advance by n_ticks controller ticks (T_s each).  0: the run goes on; 1: it has ended (the
 * scenario's duration reached, or it diverged: see mmcsim_status); -1: it failed (status says why).
 * After the end, further steps return 1 and change nothing. */
int mmcsim_step(mmcsim_sim* s, int n_ticks);

/* Back to the initial state at t = 0 (the references of the schedule again).  0 or -1. */
int mmcsim_reset(mmcsim_sim* s);

/* Simulated time of the last tick, s. */
double mmcsim_time(const mmcsim_sim* s);

/* The value of a log column at the last tick (`mmcsim run --help` lists them: t_s, roll_deg,
 * pitch_deg, q_deg_s, mass1_m, omega1_rad_s, ...).  0, or -1 for an unknown column. */
int mmcsim_get(const mmcsim_sim* s, const char* column, double* value);

/* A parameter of the run (`mmcsim params` names: the model's, the scenario's params:, the sets).
 * 0, or -1 for an unknown name. */
int mmcsim_get_param(const mmcsim_sim* s, const char* name, double* value);

/* Hold a reference from the next tick on, in place of the schedule's: key roll_deg, pitch_deg,
 * yaw_deg, height_m, x_m or y_m (x_m, y_m act when the scenario flies positions), value in the scenario's range for it.  0, or -1 (unknown key, out of range). */
int mmcsim_set_ref(mmcsim_sim* s, const char* key, double value);

/* ---- bulk state ----
 * The log's columns (the names mmcsim_get takes), in the order of log.csv; the set may grow
 * between versions: look columns up by name, not by position. */
int mmcsim_column_count(const mmcsim_sim* s);
/* The name / unit of column i, or NULL when i is out of range. */
const char* mmcsim_column_name(const mmcsim_sim* s, int i);
const char* mmcsim_column_unit(const mmcsim_sim* s, int i);
/* Every column of the last tick into values[0..n) (n >= mmcsim_column_count, else -1); 0. */
int mmcsim_get_row(const mmcsim_sim* s, double* values, int n);
/* mmcsim_step n_ticks times, the row of each tick after the step into rows (n_ticks rows of
 * row_len >= mmcsim_column_count doubles); *n_rows gets the rows written (fewer when the run
 * ends first).  The same return values as mmcsim_step. */
int mmcsim_step_rows(mmcsim_sim* s, int n_ticks, double* rows, int row_len, int* n_rows);

/* ---- disturbances ----
 * A force (N) and a torque (N m), world frame, on the vehicle's rigid body at its centre of mass
 * (MuJoCo's xfrc_applied of body `vehicle`), from the next physics step on until set again;
 * mmcsim_reset sets them back to zero.  NULL for either means zero.  0, or -1 for a non-finite
 * value. */
int mmcsim_set_force(mmcsim_sim* s, const double force_w_n[3], const double torque_w_n_m[3]);

/* ---- results ----
 * The run's summary as JSON, the object `mmcsim run` writes to summary.json (steps, hold,
 * response, status, parameters), once the run has ended (mmcsim_step returned 1); NULL before.
 * Owned by the sim, valid until mmcsim_reset or mmcsim_close. */
const char* mmcsim_summary_json(mmcsim_sim* s);

/* The paper's linear analysis (`mmcsim analyze --json`'s object: margins, critical gains, steps,
 * the paper's values) of this run's parameters with the sets ("NAME=VALUE") applied on top, on the
 * run's model (the testbed's plant on a gimbal scenario).  A string the caller frees with
 * mmcsim_free, or NULL with err. */
char* mmcsim_analyze_json(const mmcsim_sim* s, const char* const* sets, int n_sets, char* err, size_t errsz);
/* Frees what the library returned to be freed by the caller. */
void mmcsim_free(void* p);

/* "running", "ok" (the duration reached), the divergence ("diverged at t = ... s: ..."), or the last
 * error's message. */
const char* mmcsim_status(const mmcsim_sim* s);

void mmcsim_close(mmcsim_sim* s);

#ifdef __cplusplus
}
#endif

#endif
