#include "sim_stop.h"

#include <signal.h>
#include <string.h>

/* The first stop signal received (0: none).  Written only by the handler. */
static volatile sig_atomic_t g_stop_signal = 0;

static void on_stop_signal(int sig) {
  if (!g_stop_signal) g_stop_signal = sig;
}

static const int k_signals[] = {
#define SIM_STOP_X(s) s,
    SIM_STOP_SIGNALS(SIM_STOP_X)
#undef SIM_STOP_X
};

enum { k_n_signals = (int)(sizeof k_signals / sizeof k_signals[0]) };

int sim_stop_on_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < k_n_signals; i++) sigaddset(&sa.sa_mask, k_signals[i]); /* one handler at a time */
  sa.sa_flags = SA_RESTART; /* no SA_RESETHAND: every later signal is recorded (ignored) too */
  for (int i = 0; i < k_n_signals; i++)
    if (sigaction(k_signals[i], &sa, NULL) != 0) return -1;
  struct sigaction ign;
  memset(&ign, 0, sizeof ign);
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  return sigaction(SIGXFSZ, &ign, NULL);
}

void sim_stop_default(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < k_n_signals; i++) sigaction(k_signals[i], &sa, NULL);
  sigaction(SIGXFSZ, &sa, NULL);
  if (g_stop_signal) raise(g_stop_signal);
}

int sim_stop_requested(void) { return (int)g_stop_signal; }

const char* sim_signal_name(int sig) {
  switch (sig) {
#define SIM_STOP_X(s) \
  case s: return #s;
    SIM_STOP_SIGNALS(SIM_STOP_X)
#undef SIM_STOP_X
    case SIGKILL: return "SIGKILL";
    default: return "signal";
  }
}

int sim_signal_exit_code(int sig) { return 128 + sig; }
