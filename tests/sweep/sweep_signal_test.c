/* Interrupting a sweep: SIGINT and SIGTERM during `mmcsim sweep` stop the
 * workers taking cases; the rows of the finished cases are kept, in case order,
 * whole; cases.csv is committed (no .cases.csv.incomplete-PID left) with a last line
 * "# status: interrupted by SIG... at case K (N of M rows)", K the first case
 * without a row; summary.json counts the N rows and says the same; the exit
 * code is 128 + the signal.  A merge of the interrupted CSV names the first
 * missing case (the status line is a comment, not a malformed row).
 * argv[1]: the mmcsim executable. */
#include <cjson/cJSON.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "test_cli.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_signal_XXXXXX";

/* tests/data/signal_sweep.yaml: z_m linspace [0, 0.08, 80] */
#define N_CASES 80
#define Z_LAST_M 0.08

static void one(const char* exe, int sig, const char* name) {
  char sweep[512], out[700], tmp[800], csv[800], jsonp[800];
  snprintf(sweep, sizeof sweep, "%s/tests/data/signal_sweep.yaml", MMC_SOURCE_DIR);
  snprintf(out, sizeof out, "%s/%s", g_dir, name);
  snprintf(csv, sizeof csv, "%s/cases.csv", out);
  snprintf(jsonp, sizeof jsonp, "%s/summary.json", out);
  char* args[] = {(char*)exe, "sweep", sweep, "--jobs", "2", "--no-progress", "--out", out, NULL};
  pid_t pid = test_cli_spawn(args, "/dev/null");
  CHECK(pid > 0);
  snprintf(tmp, sizeof tmp, "%s/.cases.csv.incomplete-%ld", out, (long)pid); /* util/mmc_fs.h */
  /* wait until the temporary CSV holds the header and two rows (rows are
   * flushed as cases finish; a case is ~65 ms of loop here, the whole sweep
   * ~2.5 s; 60 s allows for a sanitizer build), then stop it */
  int waited = 0, lines = 0;
  while (lines < 3 && waited < 60000) {
    test_cli_sleep_ms(2);
    waited += 2;
    char* t = test_slurp(tmp);
    lines = 0;
    for (const char* c = t; c && *c; c++) lines += *c == '\n';
    free(t);
  }
  CHECK(lines >= 3);
  CHECK(test_cli_wait(pid, sig) == 128 + sig);
  CHECK(access(tmp, F_OK) != 0); /* committed, not left behind */

  char* text = test_slurp(csv);
  CHECK(text != NULL);
  if (!text) return;
  long n_rows = 0, prev = -1, first_missing = -1, k_status = -2, n_status = -2, m_status = -2;
  int header_ok = 0, status_last = 0, rows_ok = 1;
  char want[64];
  snprintf(want, sizeof want, "# status: interrupted by %s at case ", name);
  for (char* line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
    if (!header_ok) {
      header_ok = !strcmp(line, "case,z_m,status,rise_s,message");
      continue;
    }
    if (status_last) rows_ok = 0; /* nothing after the status line */
    if (line[0] == '#') {
      status_last = !strncmp(line, want, strlen(want)) &&
                    sscanf(line + strlen(want), "%ld (%ld of %ld rows)", &k_status, &n_status, &m_status) == 3;
      continue;
    }
    long idx;
    double z, rise;
    char status[16];
    int used = 0;
    if (sscanf(line, "%ld,%lf,%15[a-z],%lf,%n", &idx, &z, status, &rise, &used) != 4 || line[used] != '\0') {
      rows_ok = 0; /* every kept row whole: index, value, status, metric, empty message */
      continue;
    }
    /* in case order, each case once */
    if (idx <= prev || idx < 0 || idx >= N_CASES) rows_ok = 0;
    if (first_missing < 0 && idx != prev + 1) first_missing = prev + 1;
    prev = idx;
    /* the case's own value: linspace, printed with %.9g (1e-8 relative) */
    if (fabs(z - Z_LAST_M * (double)idx / (N_CASES - 1)) > 1e-9) rows_ok = 0;
    /* a finished (not cut short) 2 deg roll step of the nominal vehicle: ok,
     * and a rise time, inside the 10 s run */
    if (strcmp(status, "ok") || !(rise > 0.0 && rise < 10.0)) rows_ok = 0;
    n_rows++;
  }
  if (first_missing < 0) first_missing = prev + 1;
  CHECK(header_ok);
  CHECK(rows_ok);
  CHECK(status_last);
  CHECK(n_rows >= 2);                  /* waited for two rows */
  CHECK(n_rows < N_CASES);             /* stopped before the end */
  CHECK(n_status == n_rows);           /* the status line counts the rows */
  CHECK(m_status == N_CASES);
  CHECK(k_status == first_missing);    /* it names the first case without a row */
  free(text);

  cJSON* o = test_json_load(jsonp);
  CHECK(o != NULL);
  const cJSON* rows = cJSON_GetObjectItemCaseSensitive(o, "rows");
  const cJSON* okc = cJSON_GetObjectItemCaseSensitive(o, "ok");
  const cJSON* why = cJSON_GetObjectItemCaseSensitive(o, "interrupted");
  CHECK(cJSON_IsNumber(rows) && rows->valuedouble == (double)n_rows);
  CHECK(cJSON_IsNumber(okc) && okc->valuedouble == (double)n_rows);
  char at[64];
  snprintf(at, sizeof at, "at case %ld", first_missing);
  CHECK(cJSON_IsString(why) && strstr(why->valuestring, name) && strstr(why->valuestring, at));
  cJSON_Delete(o);

  /* the interrupted CSV merged against its sweep: incomplete, naming the first missing case */
  char mout[800], merr[800];
  snprintf(mout, sizeof mout, "%s/merged", out);
  snprintf(merr, sizeof merr, "%s/merge.err", out);
  char* margs[] = {(char*)exe, "sweep", "--merge", sweep, "--out", mout, csv, NULL};
  CHECK(test_cli_wait(test_cli_spawn(margs, merr), 0) == 2); /* incomplete shard files: bad input */
  char* et = test_slurp(merr);
  char miss[160];
  snprintf(miss, sizeof miss, "%ld of %d cases present (first missing: case %ld); missing: cases %ld", n_rows,
           N_CASES, first_missing, first_missing); /* not a shard's file: the cases themselves */
  CHECK(et && strstr(et, miss));
  if (et && !strstr(et, miss)) fprintf(stderr, "merge said: %s", et);
  free(et);
}

int main(int argc, char** argv) {
  int rc = test_cli_stop_signals(argc, argv, g_dir, one);
  return rc ? rc : TEST_SUMMARY();
}
