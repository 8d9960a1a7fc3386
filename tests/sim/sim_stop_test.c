/* sim_stop: the stop request is 0 until a signal, then names it
 * (raised here); more signals, the same or others, change nothing and do not
 * kill; the exit code of a stopped run is the shell's 128 + n.
 * (The atomic-write half of the old run_atomic test is tests/util/util_fs_test.c.) */
#include <signal.h>
#include <string.h>

#include "sim_stop.h"
#include "test_util.h"

int main(void) {
  CHECK(sim_stop_requested() == 0);
  CHECK(sim_stop_on_signals() == 0);
  raise(SIGTERM); /* the handler records it; the process goes on */
  CHECK(sim_stop_requested() == SIGTERM);
  raise(SIGINT); /* its handler is still installed (each signal resets its own); the first stays recorded */
  CHECK(sim_stop_requested() == SIGTERM);
  raise(SIGTERM); /* again: no SA_RESETHAND, the process goes on (a second signal never kills a shutdown) */
  raise(SIGHUP);
  raise(SIGQUIT);
  CHECK(sim_stop_requested() == SIGTERM);
  CHECK(!strcmp(sim_signal_name(SIGTERM), "SIGTERM") && !strcmp(sim_signal_name(SIGINT), "SIGINT"));
  CHECK(!strcmp(sim_signal_name(SIGHUP), "SIGHUP") && !strcmp(sim_signal_name(SIGXCPU), "SIGXCPU"));
  CHECK(!strcmp(sim_signal_name(SIGPROF), "signal")); /* left to profilers: not a stop signal */
  CHECK(sim_signal_exit_code(SIGINT) == 130 && sim_signal_exit_code(SIGTERM) == 143); /* the shell's 128 + n */
  return TEST_SUMMARY();
}
