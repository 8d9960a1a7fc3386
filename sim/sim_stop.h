/* sim_stop: stop requests.  (The atomic writes that once lived here
 * with them, run_atomic, are util/mmc_fs.h now.)
 *
 * sim_stop_on_signals installs handlers for the catchable termination signals, SIM_STOP_SIGNALS:
 * SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXCPU, SIGALRM, SIGVTALRM, SIGUSR1, SIGUSR2.  A
 * handler only records the first signal; the simulation loop (sim.c) polls sim_stop_requested()
 * once per controller tick, stops there, and closes its log with a final status line naming the
 * signal and the time.  The handlers stay installed (no SA_RESETHAND): a second signal, or a third
 * (`timeout` sends SIGTERM to the process and to its group: two), changes nothing, so the shutdown
 * always completes and the log is whole.  A process that must die at once needs SIGKILL: it leaves
 * the previous outputs, or temporaries named ".NAME.incomplete-PID" (util/mmc_fs.h), never a
 * corrupt final file.  SIGXFSZ (a file beyond `ulimit -f`) is ignored: the write then fails with
 * EFBIG and is reported as an I/O error, the file removed.  SIGPROF is left to profilers.
 *
 * The recorded signal is the one process-wide mutable state of the runner besides the plugin's
 * registry: a signal is delivered to the process, not to one simulation, so every simulation of the
 * process (threads of a sweep too) stops on it. */
#ifndef SIM_STOP_H
#define SIM_STOP_H

#define SIM_STOP_SIGNALS(X) \
  X(SIGINT) X(SIGTERM) X(SIGHUP) X(SIGQUIT) X(SIGPIPE) X(SIGXCPU) X(SIGALRM) X(SIGVTALRM) X(SIGUSR1) X(SIGUSR2)

/* Install the handlers (idempotent; SIGXFSZ ignored).  Returns 0 or -1. */
int sim_stop_on_signals(void);

/* Back to the default actions (for work that does not poll the request: a kind that cannot stop
 * early).  A signal already recorded is raised again, so the process ends as it would have. */
void sim_stop_default(void);

/* 0, or the number of the first of those signals received since the handlers were installed. */
int sim_stop_requested(void);

/* "SIGINT", "SIGTERM", ... for the signals above and SIGKILL; "signal" for another. */
const char* sim_signal_name(int sig);

/* Exit code of a process stopped by signal sig (128 + sig, the shell's rule). */
int sim_signal_exit_code(int sig);

#endif
