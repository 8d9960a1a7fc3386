/* Determinism: the same scenario and seed give a byte-identical log,
 * run twice by the command line, with frames on and off, twice in one process,
 * and in-process against the command line.  The simulation has no source of
 * variation but its inputs (MuJoCo's Euler step, the plugin's laws, the
 * controllers are deterministic; rendering only reads mjData), so anything but
 * identical bytes is a defect: no tolerance.  The scenario has seeded sensor
 * noise (the controller sees the noisy measurements): another seed must give
 * another log, so the seed is really what fixes the noise.
 * argv[1]: the mmcsim executable. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "exp_flight.h"
#include "sim.h"
#include "test_cli.h"
#include "test_exp.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_determinism_XXXXXX";

/* Whole file into a malloc'd buffer (NUL-terminated); NULL if unreadable. */
static int same_file(const char* a, const char* b) {
  size_t la = 0, lb = 0;
  char* x = test_slurp_len(a, &la);
  char* y = test_slurp_len(b, &lb);
  int same = x && y && la == lb && la > 0 && memcmp(x, y, la) == 0;
  if (!same) fprintf(stderr, "differ: %s (%zu bytes) and %s (%zu bytes)\n", a, la, b, lb);
  free(x);
  free(y);
  return same;
}

static long count_rows(const char* path) {
  size_t n = 0;
  char* t = test_slurp_len(path, &n);
  if (!t) return -1;
  long rows = -1; /* the header */
  for (char* p = t; *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : p + strlen(p))
    rows++;
  free(t);
  return rows;
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  char scen[512], cmd[4096], a[600], b[600], c[600], d[600], e[600];
  mmc_err err;
  snprintf(scen, sizeof scen, "%s/tests/data/determinism.yaml", MMC_SOURCE_DIR);

  /* the command line, twice, then with frames (small and few: only the log matters) */
  snprintf(cmd, sizeof cmd, "'%s' run '%s' --out '%s/a' > /dev/null", argv[1], scen, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(cmd, sizeof cmd, "'%s' run '%s' --out '%s/b' > /dev/null", argv[1], scen, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(cmd, sizeof cmd, "'%s' run '%s' --out '%s/c' --frames '%s/c/frames' --fps 2 --size 64x48 > /dev/null 2>&1",
           argv[1], scen, g_dir, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(a, sizeof a, "%s/a/log.csv", g_dir);
  snprintf(b, sizeof b, "%s/b/log.csv", g_dir);
  snprintf(c, sizeof c, "%s/c/log.csv", g_dir);
  snprintf(cmd, sizeof cmd, "%s/c/frames/frame_00000.png", g_dir);
  CHECK(access(cmd, R_OK) == 0); /* frames were on: the first frame exists */
  CHECK(count_rows(a) == 601);   /* 6 s at T_s = 0.01: ticks 0..600, i.e. the run completed */
  CHECK(same_file(a, b));
  CHECK(same_file(a, c));
  /* the same scenario with seed 8 instead of 7: different noise, different log */
  char scen8[512], f8[600];
  snprintf(scen8, sizeof scen8, "%s/tests/data/determinism_seed8.yaml", MMC_SOURCE_DIR);
  snprintf(cmd, sizeof cmd, "'%s' run '%s' --out '%s/f' > /dev/null", argv[1], scen8, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(f8, sizeof f8, "%s/f/log.csv", g_dir);
  CHECK(count_rows(f8) == 601);
  size_t l1 = 0, l2 = 0;
  char* x = test_slurp_len(a, &l1);
  char* y = test_slurp_len(f8, &l2);
  CHECK(x && y && !(l1 == l2 && memcmp(x, y, l1) == 0));
  free(x);
  free(y);

  /* in one process, twice (no state survives a run), and equal to the command line's */
  static sim_scenario sc;
  static sim_summary sum;
  CHECK(test_scenario(scen, &sc) == 0);
  snprintf(d, sizeof d, "%s/d", g_dir);
  snprintf(e, sizeof e, "%s/e", g_dir);
  CHECK(exp_fly(&sc, NULL, 0, d, &sum, &err) == 0 && !sum.diverged);
  CHECK(exp_fly(&sc, NULL, 0, e, &sum, &err) == 0 && !sum.diverged);
  snprintf(d, sizeof d, "%s/d/log.csv", g_dir);
  snprintf(e, sizeof e, "%s/e/log.csv", g_dir);
  CHECK(same_file(d, e));
  CHECK(same_file(a, d));

  /* the runs moved: the roll step is in the log (a log of constants would be trivially equal) */
  CHECK(sum.n_steps >= 2 && sum.steps[0].resp.rise_time_s > 0.0);

  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
