/* Progress of long commands on stderr when it is not a terminal (cli/cli_progress.c, sweep_exec.c):
 *   - a long run prints "mmcsim run: t = T of D s simulated (P %) in W s, about L left" lines, the
 *     first once it has run CLI_PROGRESS_LINE_S of wall time; a short run prints none (its stderr is
 *     its table only);
 *   - a sweep of 1000 cases or more says how many before it starts, then prints "mmcsim sweep: N/M
 *     cases (P %) in W s, ..." lines, the first after SWEEP_PROGRESS_LINE_S;
 *   - --jobs beyond the online CPUs is capped, with a note.
 * The long ones are stopped (SIGINT) at their first progress line.  argv[1]: mmcsim. */
#include "cli.h"
#include "rel.h"
#include "sweep.h"

static char g_dir[] = "/tmp/mmc_rel_progress_XXXXXX";
static const char* g_exe;

/* Wait (up to limit_ms) until the file at path holds what; its text then (free it), else NULL. */
static char* wait_text(const char* path, const char* what, long limit_ms) {
  for (long t = 0; t < limit_ms; t += 20) {
    char* s = test_slurp(path);
    if (s && strstr(s, what)) return s;
    free(s);
    test_cli_sleep_ms(20);
  }
  return NULL;
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  char scen[700], sweep[900], text[1400], run_err[1000], sweep_err[1000], out1[900], out2[900];
  snprintf(scen, sizeof scen, "%s/tests/data/long_hover.yaml", MMC_SOURCE_DIR);
  snprintf(sweep, sizeof sweep, "%s/big.yaml", g_dir); /* 1000 cases of a 5 s flight: ~17 s on 2 threads */
  snprintf(text, sizeof text,
           "name: big\nbase: %s/tests/data/short_step.yaml\nvary:\n  - {param: z_m, linspace: [0.0, 0.05, 1000]}\n"
           "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR);
  rel_write(sweep, text);
  snprintf(run_err, sizeof run_err, "%s/run.stderr", g_dir);
  snprintf(sweep_err, sizeof sweep_err, "%s/sweep.stderr", g_dir);
  snprintf(out1, sizeof out1, "%s/run", g_dir);
  snprintf(out2, sizeof out2, "%s/sweep", g_dir);
  char* ra[] = {"run", scen, "--out", out1, NULL};
  char* sa[] = {"sweep", sweep, "--jobs", "2", "--quiet", "--out", out2, NULL};
  pid_t pr = rel_spawn(g_exe, ra, NULL, run_err), ps = rel_spawn(g_exe, sa, NULL, sweep_err);
  /* the sweep's size, before its cases */
  char* s = wait_text(sweep_err, "mmcsim sweep: 1000 cases to run in 2 threads", 20000);
  CHECK(s != NULL);
  free(s);
  /* the run's first line: after CLI_PROGRESS_LINE_S of wall time (60 s allow for a sanitizer build) */
  s = wait_text(run_err, "mmcsim run: t = ", 60000);
  CHECK(s != NULL);
  double t = -1, d = -1, pct = -1, wall = -1;
  CHECK(s && sscanf(strstr(s, "mmcsim run: t = "), "mmcsim run: t = %lf of %lf s simulated (%lf %%) in %lf s", &t, &d,
                    &pct, &wall) == 4);
  CHECK(d == 600.0 && t > 0 && t < d && wall >= CLI_PROGRESS_LINE_S); /* long_hover's 600 s */
  CHECK_NEAR(pct, 100.0 * t / d, 0.5);                                 /* printed with %.0f */
  free(s);
  kill(pr, SIGINT);
  CHECK(rel_wait(pr) == 130);
  s = wait_text(sweep_err, "/1000 cases (", 60000);
  CHECK(s != NULL);
  long done = -1;
  const char* line = s ? strstr(s, "/1000 cases (") : NULL;
  while (line && line > s && line[-1] != '\n') line--; /* its line's start */
  CHECK(line && sscanf(line, "mmcsim sweep: %ld/1000 cases (%lf %%) in %lf s", &done, &pct, &wall) == 3);
  CHECK(done >= 0 && done <= 1000 && wall >= SWEEP_PROGRESS_LINE_S);
  free(s);
  kill(ps, SIGINT);
  CHECK(rel_wait(ps) == 130);
  /* a short run: no progress line; --jobs 1000: capped with a note */
  char short_scen[700], *err;
  snprintf(short_scen, sizeof short_scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  char* qa[] = {"run", short_scen, "--out", out1, NULL};
  CHECK(rel_run(g_exe, qa, NULL, g_dir, &err) == 0);
  CHECK(!strstr(err, "simulated ("));
  free(err);
  snprintf(text, sizeof text,
           "name: small\nbase: %s/tests/data/short_step.yaml\nvary:\n  - {param: z_m, values: [0.0]}\n"
           "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR);
  snprintf(sweep, sizeof sweep, "%s/small.yaml", g_dir);
  rel_write(sweep, text);
  char* ja[] = {"sweep", sweep, "--jobs", "1000", "--out", out2, NULL};
  CHECK(rel_run(g_exe, ja, NULL, g_dir, &err) == 0);
  CHECK(strstr(err, "--jobs 1000 is more than the ") && strstr(err, " online CPUs: running "));
  free(err);
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
