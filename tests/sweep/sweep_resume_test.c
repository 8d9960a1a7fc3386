/* Resuming a sweep: a run stopped by SIGINT, SIGTERM or SIGKILL after some rows, then rerun with
 * --resume into the same directory, simulates only the cases without a row (summary.json: resumed
 * = the rows the journal held) and ends with a cases.csv byte for byte that of an uninterrupted
 * run; the journal is gone once cases.csv is whole; a resume of a whole run simulates nothing and
 * changes no byte; a resume after the base scenario changed is refused (exit 2, the reason on
 * stderr) and touches nothing.
 * argv[1]: the mmcsim executable. */
#include <cjson/cJSON.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_cli.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_resume_XXXXXX";

/* 24 cases of a 10 s flight (~65 ms of loop each): long
 * enough to be stopped after a few rows, short enough for four runs. */
enum { k_cases = 24 };

static char g_sweep[600], g_base[600], g_ref[800];

/* Complete lines of the file at path (0 when absent). */
static long lines_of(const char* path) {
  char* t = test_slurp(path);
  long n = 0;
  for (const char* c = t; c && *c; c++) n += *c == '\n';
  free(t);
  return n;
}

/* 1 when the files at a and b hold the same bytes. */
static int same_bytes(const char* a, const char* b) {
  size_t na = 0, nb = 0;
  char* ta = test_slurp_len(a, &na);
  char* tb = test_slurp_len(b, &nb);
  int same = ta && tb && na == nb && memcmp(ta, tb, na) == 0;
  free(ta), free(tb);
  return same;
}

/* `mmcsim sweep` of g_sweep into out with extra (NULL or "--resume"); its pid. */
static pid_t start(const char* exe, const char* out, const char* extra, const char* err) {
  char* args[] = {(char*)exe, "sweep", g_sweep, "--jobs", "2", "--no-progress", "--quiet", "--out", (char*)out,
                  (char*)extra, NULL};
  return test_cli_spawn(args, err);
}

/* The number at key of DIR/summary.json (NaN: none). */
static double summary_num(const char* out, const char* key) {
  char p[800];
  snprintf(p, sizeof p, "%s/summary.json", out);
  cJSON* o = test_json_load(p);
  double v = test_json_num(o, key);
  cJSON_Delete(o);
  return v;
}

/* Stop a run with sig once its journal holds 3 rows (2 lines of head: sweep.h), resume it, compare. */
static void stop_and_resume(const char* exe, int sig, const char* name) {
  char out[700], journal[800], csv[800];
  snprintf(out, sizeof out, "%s/%s", g_dir, name);
  snprintf(journal, sizeof journal, "%s/.cases.journal", out);
  snprintf(csv, sizeof csv, "%s/cases.csv", out);
  pid_t pid = start(exe, out, NULL, "/dev/null");
  CHECK(pid > 0);
  long waited = 0; /* 60 s allows for a sanitizer build on a loaded machine */
  while (lines_of(journal) < 2 + 3 && waited < 60000) {
    test_cli_sleep_ms(2);
    waited += 2;
  }
  int code = test_cli_wait(pid, sig);
  CHECK(code == (sig == SIGKILL ? -1 : 128 + sig)); /* SIGKILL: no exit of its own */
  long kept = lines_of(journal) - 2;                  /* its whole rows */
  CHECK(kept >= 3 && kept < k_cases);
  if (sig != SIGKILL) CHECK(lines_of(csv) > 0);        /* the interrupted cases.csv, committed */

  CHECK(test_cli_wait(start(exe, out, "--resume", "/dev/null"), 0) == 0);
  CHECK(same_bytes(csv, g_ref));
  CHECK(summary_num(out, "resumed") == (double)kept); /* only the others were simulated */
  CHECK(summary_num(out, "rows") == (double)k_cases);
  CHECK(access(journal, F_OK) != 0);                  /* whole: the journal is gone */
}

/* A resume of a whole run: nothing simulated, the same bytes. */
static void resume_whole(const char* exe) {
  char out[700], csv[800];
  snprintf(out, sizeof out, "%s/SIGINT", g_dir);
  snprintf(csv, sizeof csv, "%s/cases.csv", out);
  CHECK(test_cli_wait(start(exe, out, "--resume", "/dev/null"), 0) == 0);
  CHECK(same_bytes(csv, g_ref));
  CHECK(summary_num(out, "resumed") == (double)k_cases);
}

/* The base scenario changed after the stop: refused, nothing touched. */
static void resume_changed(const char* exe) {
  char out[700], journal[800], before[800], err[800];
  snprintf(out, sizeof out, "%s/changed", g_dir);
  snprintf(journal, sizeof journal, "%s/.cases.journal", out);
  snprintf(before, sizeof before, "%s/journal.before", g_dir);
  snprintf(err, sizeof err, "%s/changed.err", g_dir);
  pid_t pid = start(exe, out, NULL, "/dev/null");
  long waited = 0;
  while (lines_of(journal) < 2 + 1 && waited < 60000) {
    test_cli_sleep_ms(2);
    waited += 2;
  }
  CHECK(test_cli_wait(pid, SIGTERM) == 128 + SIGTERM);
  char* j = test_slurp(journal);
  CHECK(j != NULL);
  if (j) test_write_in(g_dir, "journal.before", j);
  free(j);
  char* base = test_slurp(g_base);
  CHECK(base != NULL);
  char* at = base ? strstr(base, "roll_deg: 2") : NULL;
  CHECK(at != NULL);
  if (at) at[strlen("roll_deg: ")] = '3'; /* another step: other rows */
  if (base) test_write_in(g_dir, "base.yaml", base);
  free(base);
  CHECK(test_cli_wait(start(exe, out, "--resume", err), 0) == 2);
  char* msg = test_slurp(err);
  CHECK(msg && strstr(msg, "written from other inputs") && strstr(msg, "base.yaml"));
  if (msg && !strstr(msg, "written from other inputs")) fprintf(stderr, "resume said: %s", msg);
  free(msg);
  CHECK(same_bytes(journal, before));
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  const char* exe = argv[1];
  /* the 10 s hover with a small roll step of tests/data/signal_sweep_base.yaml */
  test_write_scenario(g_dir, "base.yaml", "flight", "mmc_quad.xml", 10.0,
                      "initial: {height_m: 5}\nschedule:\n  - {t_s: 0.1, roll_deg: 2}\n");
  char text[4096];
  snprintf(text, sizeof text,
           "name: resume\nbase: base.yaml\nvary:\n  - {param: z_m, linspace: [0.0, 0.08, %d]}\n"
           "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n  - {path: steps.0.overshoot_pct}\n",
           k_cases);
  test_write_in(g_dir, "sweep.yaml", text);
  snprintf(g_sweep, sizeof g_sweep, "%s/sweep.yaml", g_dir);
  snprintf(g_base, sizeof g_base, "%s/base.yaml", g_dir);
  char ref_out[700];
  snprintf(ref_out, sizeof ref_out, "%s/ref", g_dir);
  snprintf(g_ref, sizeof g_ref, "%s/cases.csv", ref_out);
  CHECK(test_cli_wait(start(exe, ref_out, NULL, "/dev/null"), 0) == 0); /* uninterrupted */
  CHECK(lines_of(g_ref) == 1 + k_cases);

  stop_and_resume(exe, SIGINT, "SIGINT");
  stop_and_resume(exe, SIGTERM, "SIGTERM");
  stop_and_resume(exe, SIGKILL, "SIGKILL");
  resume_whole(exe);
  resume_changed(exe);
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
