/* Signals at random points of a run and of a sweep (sim/sim_stop.h), every catchable termination
 * signal, each sent again one to three times at random during the shutdown:
 *   - a run signalled once its log is being written: exit 128 + signal; log.csv whole (the header,
 *     complete rows of numbers only, one per tick, none lost, the last row at T); summary.json's
 *     "status" says "interrupted by SIG... at t = T s" and its "stopped" names the signal and T; no
 *     temporary nor lock left;
 *   - a run signalled at a random instant from its start: the same, or (before the handlers exist,
 *     in the first milliseconds) killed by the signal with no log and no summary at all;
 *   - a sweep: exit 128 + signal with cases.csv whole (rows in case order, each complete, the status
 *     line last and counting them) and summary.json saying it ("interrupted", "signal"), or, when
 *     the signal came after the last case, exit 0 with every row;
 *   - SIGKILL (not catchable): the previous complete log and summary stay byte for byte, beside a
 *     temporary named ".log.csv.incomplete-PID"; the next run removes it.
 * Nothing outside --out changes.  The delays are random (the seed is printed: a failure names it).
 * argv[1]: mmcsim. */
#include <time.h>

#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_signal_XXXXXX";
static const char* g_exe;
static char g_long[600], g_sweep[900];

static const int k_sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXCPU, SIGALRM, SIGVTALRM, SIGUSR1, SIGUSR2};
static const char* const k_names[] = {"SIGINT",  "SIGTERM", "SIGHUP",    "SIGQUIT", "SIGPIPE",
                                      "SIGXCPU", "SIGALRM", "SIGVTALRM", "SIGUSR1", "SIGUSR2"};
enum { k_nsigs = (int)(sizeof k_sigs / sizeof k_sigs[0]) };

static long rnd(long lo, long hi) { return lo + rand() % (hi - lo + 1); }

/* The signal, then again 1 to 3 times, each 0-20 ms after the last (a shutdown takes a few ms: the
 * log's last 64 kB, its rename, the summary). */
static void send_repeated(pid_t pid, int sig) {
  kill(pid, sig);
  for (long n = rnd(1, 3); n > 0; n--) {
    test_cli_sleep_ms(rnd(0, 20));
    kill(pid, sig);
  }
}

/* A stopped run's outputs: the log whole up to its stop, the summary saying why and when. */
static void check_run_outputs(const char* out, const char* name) {
  char p[1000], status[400], want[80];
  long rows;
  double t_row;
  snprintf(p, sizeof p, "%s/log.csv", out);
  CHECK(rel_log_whole(p, &rows, &t_row));
  rel_summary_status(out, status, sizeof status);
  snprintf(want, sizeof want, "interrupted by %s at t = ", name);
  CHECK(!strncmp(status, want, strlen(want)));
  double t_stop = atof(status + strlen(want));
  CHECK_NEAR(t_row, t_stop, 0.0005);      /* the status prints %.3f: half its last digit */
  CHECK(rows == lround(t_stop / 0.01) + 1); /* one row per tick (T_s = 0.01 s) from t = 0: none lost */
  snprintf(p, sizeof p, "%s/summary.json", out);
  cJSON* o = test_json_load(p);
  const cJSON* s = cJSON_GetObjectItemCaseSensitive(o, "stopped");
  const cJSON* sn = cJSON_GetObjectItemCaseSensitive(s, "signal");
  CHECK(cJSON_IsString(sn) && !strcmp(sn->valuestring, name));
  CHECK_NEAR(test_json_num(s, "t_s"), t_stop, 0.0005); /* the same time, the same rounding */
  cJSON_Delete(o);
  snprintf(p, sizeof p, "%s/.mmcsim.lock", out);
  CHECK(rel_count_names(out, ".incomplete-") == 0 && access(p, F_OK) != 0);
}

/* One run signalled: once its log is written (early = 0) or at a random instant from its start. */
static void run_trial(int i, int early) {
  char out[900], tmp[1000], errp[1000];
  snprintf(out, sizeof out, "%s/run_%s_%d", g_dir, k_names[i], early);
  snprintf(errp, sizeof errp, "%s/err.txt", g_dir);
  char* before = rel_tree(g_dir, out);
  char* a[] = {"run", g_long, "--out", out, NULL};
  pid_t pid = rel_spawn(g_exe, a, NULL, errp);
  snprintf(tmp, sizeof tmp, "%s/.log.csv.incomplete-%ld", out, (long)pid);
  if (early) {
    test_cli_sleep_ms(rnd(0, 30));
  } else {
    CHECK(rel_wait_for(tmp, 20000));
    test_cli_sleep_ms(rnd(0, 200));
  }
  send_repeated(pid, k_sigs[i]);
  int rc = rel_wait(pid);
  remove(errp);
  if (early && rc == 1000 + k_sigs[i]) { /* before the handlers: nothing written at all */
    char p[1000];
    snprintf(p, sizeof p, "%s/log.csv", out);
    CHECK(access(p, F_OK) != 0);
    snprintf(p, sizeof p, "%s/summary.json", out);
    CHECK(access(p, F_OK) != 0);
  } else {
    CHECK(rc == 128 + k_sigs[i]);
    if (rc != 128 + k_sigs[i]) fprintf(stderr, "%s (early %d): exit %d\n", k_names[i], early, rc);
    check_run_outputs(out, k_names[i]);
  }
  char* after = rel_tree(g_dir, out);
  CHECK(!strcmp(before, after)); /* nothing outside --out changed */
  free(before);
  free(after);
}

/* cases.csv of a signalled sweep: whole, in case order; 1 when it ends with the status of name
 * (then *n_rows is what the status counts), 0 when it has every row and no status. */
static int check_cases(const char* csv_path, const char* name, long n_cases, long* n_rows) {
  char* text = test_slurp(csv_path);
  size_t n = text ? strlen(text) : 0;
  CHECK(n > 0 && text[n - 1] == '\n' && !strncmp(text, "case,z_m,status,rise_s,message\n", 31));
  long rows = 0, prev = -1, k = -1, nr = -1, m = -1;
  int status = 0, ok = n > 31;
  char want[80];
  snprintf(want, sizeof want, "# status: interrupted by %s at case ", name);
  for (char* line = text && n > 31 ? text + 31 : NULL; ok && line && *line;) {
    char* end = strchr(line, '\n');
    *end = '\0';
    long idx;
    double z, rise;
    int used = 0;
    if (status) {
      ok = 0; /* nothing after the status line */
    } else if (line[0] == '#') {
      status = !strncmp(line, want, strlen(want)) && sscanf(line + strlen(want), "%ld (%ld of %ld rows)", &k, &nr, &m) == 3;
      ok = status;
    } else { /* a complete row: index, value, status, metric, empty message; in case order */
      ok = sscanf(line, "%ld,%lf,ok,%lf,%n", &idx, &z, &rise, &used) == 3 && line[used] == '\0' && idx > prev;
      prev = idx;
      rows++;
    }
    line = end + 1;
  }
  CHECK(ok);
  /* K, the first case without a row, follows the rows without a gap; later finished cases may follow */
  CHECK(status ? nr == rows && m == n_cases && k <= rows : rows == n_cases);
  free(text);
  *n_rows = rows;
  return status;
}

enum { k_sweep_cases = 24 };

static void sweep_trial(int i) {
  char out[900], tmp[1000], errp[1000], p[1000];
  snprintf(out, sizeof out, "%s/sweep_%s", g_dir, k_names[i]);
  snprintf(errp, sizeof errp, "%s/err.txt", g_dir);
  char* before = rel_tree(g_dir, out);
  char* a[] = {"sweep", g_sweep, "--jobs", "2", "--no-progress", "--quiet", "--out", out, NULL};
  pid_t pid = rel_spawn(g_exe, a, NULL, errp);
  snprintf(tmp, sizeof tmp, "%s/.cases.csv.incomplete-%ld", out, (long)pid);
  CHECK(rel_wait_for(tmp, 20000));
  test_cli_sleep_ms(rnd(0, 600)); /* the sweep takes ~0.9 s on 2 threads: from its start to its end */
  send_repeated(pid, k_sigs[i]);
  int rc = rel_wait(pid);
  remove(errp);
  snprintf(p, sizeof p, "%s/cases.csv", out);
  long rows = 0;
  int stopped = check_cases(p, k_names[i], k_sweep_cases, &rows);
  CHECK(rc == (stopped ? 128 + k_sigs[i] : 0));
  snprintf(p, sizeof p, "%s/summary.json", out);
  cJSON* o = test_json_load(p);
  const cJSON* sg = cJSON_GetObjectItemCaseSensitive(o, "signal");
  CHECK(o != NULL);
  CHECK(stopped ? cJSON_IsString(sg) && !strcmp(sg->valuestring, k_names[i]) &&
                      cJSON_IsString(cJSON_GetObjectItemCaseSensitive(o, "interrupted"))
                : sg == NULL);
  cJSON_Delete(o);
  CHECK(rel_count_names(out, ".incomplete-") == 0);
  char* after = rel_tree(g_dir, out);
  CHECK(!strcmp(before, after));
  free(before);
  free(after);
}

/* SIGKILL: the previous complete outputs stay, beside the dead run's named temporary. */
static void kill_trial(void) {
  char out[900], errp[1000], tmp[1000], scen[700], p[1000], *err;
  snprintf(out, sizeof out, "%s/killed", g_dir);
  snprintf(errp, sizeof errp, "%s/err.txt", g_dir);
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  char* first[] = {"run", scen, "--out", out, NULL};
  CHECK(rel_run(g_exe, first, NULL, g_dir, &err) == 0);
  free(err);
  char* tree0 = rel_tree(out, NULL);
  char* a[] = {"run", g_long, "--out", out, NULL};
  pid_t pid = rel_spawn(g_exe, a, NULL, errp);
  snprintf(tmp, sizeof tmp, "%s/.log.csv.incomplete-%ld", out, (long)pid);
  CHECK(rel_wait_for(tmp, 20000));
  test_cli_sleep_ms(rnd(0, 200));
  kill(pid, SIGKILL);
  CHECK(rel_wait(pid) == 1000 + SIGKILL);
  remove(errp);
  char lock[1000];
  snprintf(lock, sizeof lock, "%s/.mmcsim.lock", out);
  const char* skip[] = {tmp, lock, NULL}; /* the dead run's temporary and lock: all it left */
  char* tree1 = rel_tree_but(out, skip);
  CHECK(!strcmp(tree0, tree1)); /* log.csv, summary.json, the manifest: the previous ones, byte for byte */
  CHECK(access(tmp, F_OK) == 0);
  free(tree0);
  free(tree1);
  CHECK(rel_run(g_exe, first, NULL, g_dir, &err) == 0); /* the next run: proceeds, cleans up */
  free(err);
  CHECK(access(tmp, F_OK) != 0);
  snprintf(p, sizeof p, "%s/log.csv", out);
  CHECK(access(p, F_OK) == 0);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  unsigned seed = (unsigned)time(NULL);
  srand(seed);
  printf("seed %u\n", seed);
  snprintf(g_long, sizeof g_long, "%s/tests/data/long_hover.yaml", MMC_SOURCE_DIR);
  snprintf(g_sweep, sizeof g_sweep, "%s/sweep.yaml", g_dir);
  char text[1200];
  snprintf(text, sizeof text,
           "name: rel_signal\nbase: %s/tests/data/signal_sweep_base.yaml\nvary:\n  - {param: z_m, linspace: [0.0, "
           "0.069, %d]}\nmetrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR, k_sweep_cases);
  rel_write(g_sweep, text);
  for (int i = 0; i < k_nsigs; i++) {
    run_trial(i, 0);
    run_trial(i, 1);
  }
  for (int i = 0; i < k_nsigs; i++)
    if (k_sigs[i] != SIGPIPE && k_sigs[i] != SIGALRM && k_sigs[i] != SIGVTALRM) sweep_trial(i); /* 7 of them */
  kill_trial();
  if (test_failures == 0) test_cli_remove(g_dir);
  else printf("seed %u (failed)\n", seed);
  return TEST_SUMMARY();
}
