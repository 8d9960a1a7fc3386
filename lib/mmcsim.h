/* mmcsim.h: the library API of mmcsim, for programs that drive a simulation themselves (a
 * controller in the loop, a notebook, a viewer).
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
 *     owned by the sim and valid until the next call on it.
 *   - Threads: distinct mmcsim_sim objects may be used from distinct threads at the same time; one
 *     object must not be used by two threads at once.  No global state is visible to the caller.
 *   - Units: SI, angles in degrees where the log column's name says so (`pitch_deg`).
 */
#ifndef MMCSIM_H
#define MMCSIM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mmcsim_sim mmcsim_sim;

/* Open scenario_path with the overrides sets[0..n_sets) ("NAME=VALUE", as `mmcsim run --set`
 * takes them) and fly its first tick (t = 0).  Kinds that fly a schedule (flight, gimbal_steps) can
 * be stepped; other kinds are refused.  NULL with err on failure. */
mmcsim_sim* mmcsim_open(const char* scenario_path, const char* const* sets, int n_sets, char* err, size_t errsz);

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

/* Hold a reference from the next tick on, in place of the schedule's: key roll_deg, pitch_deg,
 * yaw_deg or height_m, value in the scenario's range for it.  0, or -1 (unknown key, out of range). */
int mmcsim_set_ref(mmcsim_sim* s, const char* key, double value);

/* "running", "ok" (the duration reached), the divergence ("diverged at t = ... s: ..."), or the last
 * error's message. */
const char* mmcsim_status(const mmcsim_sim* s);

void mmcsim_close(mmcsim_sim* s);

#ifdef __cplusplus
}
#endif

#endif
