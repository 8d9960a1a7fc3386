#include "sim_stop.h"

#include <signal.h>
#include <string.h>

/* The first stop signal received (0: none).  Written only by the handler. */
static volatile sig_atomic_t g_stop_signal = 0;

static void on_stop_signal(int sig) {
  if (!g_stop_signal) g_stop_signal = sig;
}

int sim_stop_on_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND; /* a second signal takes the default action: kill */
  if (sigaction(SIGINT, &sa, NULL) != 0) return -1;
  if (sigaction(SIGTERM, &sa, NULL) != 0) return -1;
  return 0;
}

int sim_stop_requested(void) { return (int)g_stop_signal; }

const char* sim_signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal";
}

int sim_signal_exit_code(int sig) { return 128 + sig; }
