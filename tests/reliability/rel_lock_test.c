/* Concurrent writers on one output directory (util/mmc_outdir.h):
 *   - a second `mmcsim run` (and a `mmcsim sweep`) into the --out of a running one is refused at
 *     once: exit 1, a message naming the other process's pid and command, nothing of its own left
 *     in the directory; the first goes on and its files are whole;
 *   - two `mmcsim sweep` into one --out: the same;
 *   - two runs started at the same instant, several times: exactly one proceeds, the other is
 *     refused;
 *   - a holder killed outright (SIGKILL) does not block the directory: the next run proceeds and
 *     removes the dead one's incomplete temporary.
 * Nothing outside the directories given changes.  argv[1]: mmcsim. */
#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_lock_XXXXXX";
static const char* g_exe;
static char g_long[600], g_sweep[600];

/* Wait until DIR/.mmcsim.lock names pid (the holder has written itself into it): 1 when it does. */
static int holds_lock(const char* dir, pid_t pid) {
  char lock[900], want[64];
  snprintf(lock, sizeof lock, "%s/.mmcsim.lock", dir);
  snprintf(want, sizeof want, "pid %ld\n", (long)pid);
  for (int t = 0; t < 20000; t += 2) { /* up to 20 s: a sanitizer build starts slowly */
    char* s = test_slurp(lock);
    int ok = s && !strncmp(s, want, strlen(want));
    free(s);
    if (ok) return 1;
    test_cli_sleep_ms(2);
  }
  return 0;
}

/* The log of a run stopped by SIGINT: whole; summary.json says so. */
static void check_stopped_run(const char* dir) {
  char p[900], status[400];
  long rows;
  double t;
  snprintf(p, sizeof p, "%s/log.csv", dir);
  CHECK(rel_log_whole(p, &rows, &t));
  rel_summary_status(dir, status, sizeof status);
  CHECK(!strncmp(status, "interrupted by SIGINT", 21));
  snprintf(p, sizeof p, "%s/summary.json", dir);
  cJSON* o = test_json_load(p);
  const cJSON* st = cJSON_GetObjectItemCaseSensitive(o, "stopped");
  CHECK(cJSON_IsString(cJSON_GetObjectItemCaseSensitive(st, "signal")) &&
        !strcmp(cJSON_GetObjectItemCaseSensitive(st, "signal")->valuestring, "SIGINT"));
  cJSON_Delete(o);
  CHECK(rel_count_names(dir, ".incomplete-") == 0);
}

/* A refused second command: exit 1, the holder named, nothing of the refused one in dir. */
static void check_refused(char* const* args, const char* dir, pid_t holder, const char* holder_cmd) {
  char* err;
  char mine[64];
  int rc = rel_run(g_exe, args, NULL, g_dir, &err);
  char want[128];
  snprintf(want, sizeof want, "is in use by process %ld (mmcsim %s", (long)holder, holder_cmd);
  CHECK(rc == 1);
  CHECK(strstr(err, want) != NULL);
  if (rc != 1 || !strstr(err, want)) fprintf(stderr, "refused with %d: %s", rc, err);
  free(err);
  snprintf(mine, sizeof mine, "incomplete-%ld", (long)holder);
  CHECK(rel_count_names(dir, ".incomplete-") == rel_count_names(dir, mine)); /* only the holder's */
}

static void run_vs_run(void) {
  char out[900];
  snprintf(out, sizeof out, "%s/run", g_dir);
  char* a[] = {"run", g_long, "--out", out, NULL};
  char errp[1000];
  snprintf(errp, sizeof errp, "%s/a.stderr", g_dir);
  pid_t pa = rel_spawn(g_exe, a, NULL, errp);
  CHECK(holds_lock(out, pa));
  check_refused(a, out, pa, "run");
  char* s[] = {"sweep", g_sweep, "--out", out, "--no-progress", NULL}; /* another command: the same */
  check_refused(s, out, pa, "run");
  kill(pa, SIGINT);
  CHECK(rel_wait(pa) == 130);
  check_stopped_run(out);
  remove(errp);
}

static void sweep_vs_sweep(void) {
  char out[900], errp[1000], p[1000], status[200];
  snprintf(out, sizeof out, "%s/sweep", g_dir);
  snprintf(errp, sizeof errp, "%s/a.stderr", g_dir);
  char* a[] = {"sweep", g_sweep, "--out", out, "--jobs", "2", "--no-progress", NULL};
  pid_t pa = rel_spawn(g_exe, a, NULL, errp);
  CHECK(holds_lock(out, pa));
  check_refused(a, out, pa, "sweep");
  kill(pa, SIGINT);
  CHECK(rel_wait(pa) == 130);
  snprintf(p, sizeof p, "%s/cases.csv", out); /* whole: its header, rows, the status line last */
  char* csv = test_slurp(p);
  size_t n = csv ? strlen(csv) : 0;
  CHECK(n > 0 && !strncmp(csv, "case,z_m,status,rise_s,message\n", 31) && csv[n - 1] == '\n');
  const char* last = n > 1 ? csv + n - 2 : csv;
  while (csv && last > csv && *last != '\n') last--;
  CHECK(csv && sscanf(last + 1, "# status: %199[^\n]", status) == 1 && !strncmp(status, "interrupted by SIGINT", 21));
  free(csv);
  CHECK(rel_count_names(out, ".incomplete-") == 0);
  remove(errp);
}

/* Two runs at once, k_races times (main names their directories race0..3): exactly one refused (exit
 * 1, "in use"), the other stopped whole. */
enum { k_races = 4 };
static void races(void) {
  for (int r = 0; r < k_races; r++) {
    char out[900], e1[1000], e2[1000];
    snprintf(out, sizeof out, "%s/race%d", g_dir, r);
    snprintf(e1, sizeof e1, "%s/r1.stderr", g_dir);
    snprintf(e2, sizeof e2, "%s/r2.stderr", g_dir);
    char* a[] = {"run", g_long, "--out", out, NULL};
    pid_t p1 = rel_spawn(g_exe, a, NULL, e1), p2 = rel_spawn(g_exe, a, NULL, e2);
    int st = 0;
    pid_t first = -1;
    for (int t = 0; t < 20000 && first <= 0; t += 2) { /* the refused one ends at once */
      first = waitpid(-1, &st, WNOHANG);
      if (first == 0) test_cli_sleep_ms(2);
    }
    CHECK(first == p1 || first == p2);
    pid_t other = first == p1 ? p2 : p1;
    char* err = test_slurp(first == p1 ? e1 : e2);
    int refused = WIFEXITED(st) && WEXITSTATUS(st) == 1 && err && strstr(err, "is in use by process");
    CHECK(refused);
    if (!refused) fprintf(stderr, "race %d: the first to end (status %#x) said: %s", r, st, err ? err : "(nothing)\n");
    free(err);
    CHECK(holds_lock(out, other));
    kill(other, SIGINT);
    CHECK(rel_wait(other) == 130);
    check_stopped_run(out);
    remove(e1);
    remove(e2);
  }
}

/* A holder killed with SIGKILL: the kernel drops its lock; the next run proceeds and removes its
 * temporary (named for the dead pid). */
static void dead_holder(void) {
  char out[900], errp[1000], tmp[1000];
  snprintf(out, sizeof out, "%s/dead", g_dir);
  snprintf(errp, sizeof errp, "%s/a.stderr", g_dir);
  char* a[] = {"run", g_long, "--out", out, NULL};
  pid_t pa = rel_spawn(g_exe, a, NULL, errp);
  snprintf(tmp, sizeof tmp, "%s/.log.csv.incomplete-%ld", out, (long)pa);
  CHECK(rel_wait_for(tmp, 20000));
  kill(pa, SIGKILL);
  CHECK(rel_wait(pa) == 1000 + SIGKILL);
  CHECK(access(tmp, F_OK) == 0); /* clearly named as incomplete, with the writer's pid */
  char scen[700], *err;
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  char* b[] = {"run", scen, "--out", out, NULL};
  CHECK(rel_run(g_exe, b, NULL, g_dir, &err) == 0);
  free(err);
  CHECK(access(tmp, F_OK) != 0 && rel_count_names(out, ".incomplete-") == 0);
  remove(errp);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  snprintf(g_long, sizeof g_long, "%s/tests/data/long_hover.yaml", MMC_SOURCE_DIR);
  snprintf(g_sweep, sizeof g_sweep, "%s/tests/data/signal_sweep.yaml", MMC_SOURCE_DIR);
  char outside[1000];
  snprintf(outside, sizeof outside, "%s/outside.txt", g_dir);
  rel_write(outside, "not mmcsim's\n");
  char* before = rel_tree(g_dir, NULL);
  run_vs_run();
  sweep_vs_sweep();
  races();
  dead_holder();
  /* outside the directories given: nothing new, outside.txt unchanged */
  char d[8][900];
  const char* outs[9] = {NULL};
  const char* names[] = {"run", "sweep", "race0", "race1", "race2", "race3", "dead"};
  for (int i = 0; i < 7; i++) {
    snprintf(d[i], sizeof d[i], "%s/%s", g_dir, names[i]);
    outs[i] = d[i];
  }
  char* after = rel_tree_but(g_dir, outs);
  CHECK(!strcmp(before, after));
  free(before);
  free(after);
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
