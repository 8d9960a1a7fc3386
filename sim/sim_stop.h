/* sim_stop: stop requests.  (The atomic writes that once lived here
 * with them, run_atomic, are util/mmc_fs.h now.)
 *
 * sim_stop_on_signals installs SIGINT and SIGTERM handlers that only record
 * the signal; the simulation loop (sim.c) polls sim_stop_requested() once
 * per controller tick, stops there, and closes its log with a final status
 * line naming the signal and the time.  The recorded signal is the one
 * process-wide mutable state of the runner besides the plugin's registry: a
 * signal is delivered to the process, not to one simulation, so every
 * simulation of the process (threads of a sweep too) stops on it.  The
 * handlers are installed once, with SA_RESETHAND: a second Ctrl-C kills at once.
 */
#ifndef SIM_STOP_H
#define SIM_STOP_H

/* Install the SIGINT / SIGTERM handlers (idempotent).  Returns 0 or -1. */
int sim_stop_on_signals(void);

/* 0, or the number of the first SIGINT / SIGTERM received since start. */
int sim_stop_requested(void);

/* "SIGINT", "SIGTERM" or "signal N" (static text, N not kept: "signal"). */
const char* sim_signal_name(int sig);

/* Exit code of a process stopped by signal sig (128 + sig, the shell's rule). */
int sim_signal_exit_code(int sig);

#endif
