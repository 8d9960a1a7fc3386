/* Interruption: SIGINT and SIGTERM stop `mmcsim run` at the next
 * controller tick; the log is flushed and renamed into place with every row up
 * to that tick (plain CSV: rows only, no status line); the JSON summary is complete and says
 * "interrupted by SIG... at t = T s" with the time of the log's last row; the exit code is 128 + the
 * signal (the shell's convention); no temporary file is left.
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

static char g_dir[] = "/tmp/mmc_signal_XXXXXX";

static void one(const char* exe, int sig, const char* name) {
  char scen[512], out[700], tmp[800], logp[800], jsonp[800];
  snprintf(scen, sizeof scen, "%s/tests/data/long_hover.yaml", MMC_SOURCE_DIR);
  snprintf(out, sizeof out, "%s/%s", g_dir, name);
  snprintf(logp, sizeof logp, "%s/log.csv", out);
  snprintf(jsonp, sizeof jsonp, "%s/summary.json", out);
  char* args[] = {(char*)exe, "run", scen, "--out", out, NULL};
  pid_t pid = test_cli_spawn(args, NULL);
  CHECK(pid > 0);
  snprintf(tmp, sizeof tmp, "%s/.log.csv.incomplete-%ld", out, (long)pid); /* util/mmc_fs.h */
  /* wait until the loop is writing (the temporary log exists), then a little more */
  int waited = 0;
  while (access(tmp, F_OK) != 0 && waited < 20000) {
    test_cli_sleep_ms(1);
    waited++;
  }
  CHECK(access(tmp, F_OK) == 0);
  test_cli_sleep_ms(50);
  CHECK(test_cli_wait(pid, sig) == 128 + sig);
  CHECK(access(tmp, F_OK) != 0); /* renamed, not left behind */

  char* log = test_slurp(logp);
  CHECK(log != NULL);
  size_t n = log ? strlen(log) : 0;
  CHECK(n > 0 && log[n - 1] == '\n');
  double t_row = -1.0;
  if (n > 0) {
    /* the last line is the last row (no status line: that is the summary's) */
    log[n - 1] = '\0';
    char* last = strrchr(log, '\n');
    CHECK(last != NULL && last[1] != '#');
    t_row = last ? atof(last + 1) : -1.0;
    CHECK(t_row > 0.0 && t_row < 600.0); /* stopped early, after it started */
    long rows = 0;                         /* lines after the header */
    for (char* p = strchr(log, '\n'); p; p = strchr(p + 1, '\n')) rows++;
    /* one row per tick T_s = 0.01 s from t = 0: none lost before the stop */
    CHECK(rows == lround(t_row / 0.01) + 1);
  }
  free(log);
  cJSON* o = test_json_load(jsonp);
  CHECK(o != NULL);
  const cJSON* s = cJSON_GetObjectItemCaseSensitive(o, "status");
  CHECK(cJSON_IsString(s) && strstr(s->valuestring, "interrupted by") && strstr(s->valuestring, name));
  char want[64];
  snprintf(want, sizeof want, "interrupted by %s at t = ", name);
  const char* at = cJSON_IsString(s) ? strstr(s->valuestring, want) : NULL;
  CHECK(at != NULL);
  if (at) CHECK_NEAR(atof(at + strlen(want)), t_row, 0.0005); /* status printed with %.3f: half its last digit */
  cJSON_Delete(o);
}

int main(int argc, char** argv) {
  int rc = test_cli_stop_signals(argc, argv, g_dir, one);
  return rc ? rc : TEST_SUMMARY();
}
