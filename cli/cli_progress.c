/* The progress of a long `mmcsim run` on stderr (cli.h): a hook of the simulation's after_control
 * point that reads the tick and the clock and prints; it writes nothing of the simulation, so a run
 * logs the same with and without it. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "mmc_time.h"
#include "sim.h"

/* The clock is read every k_every ticks (a tick is ~10-100 us of wall time: 64 of them are well
 * under the 0.25 s between two redraws of the bar). */
enum { k_every = 64 };
/* Wall time before the first output: a bar on a terminal, a line elsewhere (a short run, which is
 * most runs, prints nothing: its stderr stays as it was). */
#define BAR_AFTER_S 1.0
#define BAR_EVERY_S 0.25
#define LINE_AFTER_S CLI_PROGRESS_LINE_S

static void progress_reset(void* ctx, sim* s) {
  cli_progress* p = ctx;
  (void)s;
  p->t0_s = mmc_now_s();
  p->last_s = 0.0;
}

static void fmt_left(char* buf, size_t n, double left_s) {
  if (!isfinite(left_s)) snprintf(buf, n, "--");
  else if (left_s >= 3600) snprintf(buf, n, "%.1f h", left_s / 3600);
  else if (left_s >= 60) snprintf(buf, n, "%.0f min", left_s / 60);
  else snprintf(buf, n, "%.0f s", left_s);
}

static int progress_after_control(void* ctx, sim* s, const sim_tick_info* tk, const ctl_flight_output* out,
                                  mmc_err* e) {
  cli_progress* p = ctx;
  (void)out, (void)e;
  if (tk->k % k_every) return 0;
  double wall_s = mmc_now_s() - p->t0_s;
  if (wall_s < (p->tty ? BAR_AFTER_S : LINE_AFTER_S) ||
      (p->last_s > 0.0 && wall_s - p->last_s < (p->tty ? BAR_EVERY_S : CLI_PROGRESS_LINE_S)))
    return 0;
  p->last_s = wall_s;
  long n = s->run.n_ticks > 0 ? s->run.n_ticks : 1;
  double frac = (double)tk->k / (double)n, dur_s = (double)n * s->p.T_s;
  char left[32];
  fmt_left(left, sizeof left, frac > 0 ? wall_s * (1.0 - frac) / frac : NAN);
  if (p->tty) {
    char bar[32];
    int fill = (int)(30.0 * frac);
    for (int i = 0; i < 30; i++) bar[i] = i < fill ? '#' : '.';
    bar[30] = '\0';
    fprintf(stderr, "\r[%s] %.1f of %.1f s simulated, %s left   ", bar, tk->t_s, dur_s, left);
    p->drawn = 1;
  } else {
    fprintf(stderr, "mmcsim %s: t = %.1f of %.1f s simulated (%.0f %%) in %.0f s, about %s left\n", p->cmd, tk->t_s,
            dur_s, 100.0 * frac, wall_s, left);
  }
  fflush(stderr);
  return 0;
}

static void progress_close(void* ctx) {
  cli_progress* p = ctx;
  if (p->drawn) fputc('\n', stderr); /* the bar's line ends; what follows starts on its own */
  p->drawn = 0;
}

void cli_progress_hooks(cli_progress* p, const char* cmd, sim_hooks* h) {
  memset(p, 0, sizeof *p);
  p->cmd = cmd;
  p->tty = isatty(STDERR_FILENO);
  p->t0_s = mmc_now_s();
  memset(h, 0, sizeof *h);
  h->name = "progress";
  h->ctx = p;
  h->after_control = progress_after_control;
  h->reset = progress_reset;
  h->close = progress_close;
}
