/* Disk full, from an LD_PRELOAD shim (enospc_shim.c) that fails write(2) with ENOSPC after N bytes
 * to the files it is told, or rename(2) onto them:
 *   - run: the log, summary.json (its write, its rename), a frame; sweep: cases.csv, summary.json;
 *   - each: exit 1, the message names the file and says "No space left on device" (and, for a
 *     write, how many bytes had been written: the shim's N exactly), the file it could not write is
 *     absent (no partial final file), no temporary is left, what was complete before stays whole,
 *     and nothing outside --out changed.
 * argv[1]: mmcsim, argv[2]: the shim. */
#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_enospc_XXXXXX";
static const char* g_exe;
static char g_preload[1200];
static char g_asan[] = "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0"; /* an ASan build with a preload */

/* One faulty run in a fresh DIR/NAME (the tree beside it must not change): its exit code, stderr. */
static int faulty(const char* name, char** args, const char* match, const char* after, const char* rename_to,
                  char* out, size_t outsz, char** err) {
  snprintf(out, outsz, "%s/%s", g_dir, name);
  char* before = rel_tree(g_dir, out);
  char m[256], a[64], r[256];
  snprintf(m, sizeof m, "MMC_SHIM_MATCH=%s", match ? match : "");
  snprintf(a, sizeof a, "MMC_SHIM_WRITE_AFTER=%s", after ? after : "0");
  snprintf(r, sizeof r, "MMC_SHIM_RENAME=%s", rename_to ? rename_to : "");
  char* env[] = {g_preload, g_asan, m, a, r, NULL};
  for (int i = 0; args[i]; i++)
    if (!strcmp(args[i], "@OUT@")) args[i] = out;
  int rc = rel_run(g_exe, args, env, g_dir, err);
  char* after_tree = rel_tree(g_dir, out);
  CHECK(!strcmp(before, after_tree)); /* nothing outside --out changed */
  free(before);
  free(after_tree);
  CHECK(rel_count_names(out, ".incomplete-") == 0); /* no temporary left */
  return rc;
}

static void run_cases(void) {
  char scen[600], out[900], *err;
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  /* the log: 100000 bytes of its ~190 kB (5 s of 1 ms ticks), then the disk is full */
  char* a1[] = {"run", scen, "--out", "@OUT@", NULL};
  CHECK(faulty("log", a1, ".log.csv", "100000", NULL, out, sizeof out, &err) == 1);
  CHECK(strstr(err, "log.csv") && strstr(err, "No space left on device") && strstr(err, "after 100000 bytes"));
  CHECK(!rel_has(out, "log.csv") && !rel_has(out, "summary.json"));
  free(err);
  /* summary.json: 100 bytes of its ~2 kB; the log before it is whole */
  char* a2[] = {"run", scen, "--out", "@OUT@", NULL};
  CHECK(faulty("summary", a2, ".summary.json", "100", NULL, out, sizeof out, &err) == 1);
  CHECK(strstr(err, "summary.json") && strstr(err, "No space left on device") && strstr(err, "after 100 bytes"));
  char log[1000];
  long rows;
  double t;
  snprintf(log, sizeof log, "%s/log.csv", out);
  CHECK(rel_log_whole(log, &rows, &t));
  CHECK(rows == 501 && t == 5.0); /* complete: 5 s of T_s = 0.01 s ticks from t = 0 (printed with 9 digits: "5") */
  CHECK(!rel_has(out, "summary.json"));
  free(err);
  /* summary.json's rename (a full directory) */
  char* a3[] = {"run", scen, "--out", "@OUT@", NULL};
  CHECK(faulty("rename", a3, NULL, NULL, "summary.json", out, sizeof out, &err) == 1);
  CHECK(strstr(err, "cannot rename") && strstr(err, "summary.json") && strstr(err, "No space left on device"));
  CHECK(!rel_has(out, "summary.json"));
  free(err);
  /* a frame (frame 3 of 2 fps, at t = 1.5 s): the frames before it whole, the run failed, no log */
  char fr[1000];
  snprintf(fr, sizeof fr, "%s/frames_run/frames", g_dir);
  char* a4[] = {"run", scen, "--out", "@OUT@", "--frames", fr, "--fps", "2", "--size", "32x32", NULL};
  CHECK(faulty("frames_run", a4, "frame_00003", "0", NULL, out, sizeof out, &err) == 1);
  CHECK(strstr(err, "frame_00003.png") && strstr(err, "No space left on device"));
  CHECK(rel_has(fr, "frame_00002.png") && !rel_has(fr, "frame_00003.png") && !rel_has(fr, "frames.csv"));
  CHECK(rel_count_names(fr, ".incomplete-") == 0 && !rel_has(out, "log.csv"));
  free(err);
}

static void sweep_cases(void) {
  char sweep[600], out[900], *err, text[1200];
  snprintf(sweep, sizeof sweep, "%s/sweep.yaml", g_dir); /* 8 cases of 10 s: ~0.3 s on 2 threads */
  snprintf(text, sizeof text,
           "name: rel\nbase: %s/tests/data/signal_sweep_base.yaml\nvary:\n  - {param: z_m, linspace: [0.0, 0.07, 8]}\n"
           "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR);
  rel_write(sweep, text);
  /* cases.csv: 100 bytes of its 210 (a 31-byte header, 8 rows of ~22), then full: the sweep ends, no
   * partial CSV */
  char* a1[] = {"sweep", sweep, "--jobs", "2", "--no-progress", "--quiet", "--out", "@OUT@", NULL};
  CHECK(faulty("sweep_csv", a1, ".cases.csv", "100", NULL, out, sizeof out, &err) == 1);
  CHECK(strstr(err, "cases.csv") && strstr(err, "No space left on device") && strstr(err, "after 100 bytes"));
  CHECK(!rel_has(out, "cases.csv") && !rel_has(out, "summary.json"));
  free(err);
  /* its summary.json */
  char* a2[] = {"sweep", sweep, "--jobs", "2", "--no-progress", "--quiet", "--out", "@OUT@", NULL};
  CHECK(faulty("sweep_json", a2, ".summary.json", "10", NULL, out, sizeof out, &err) == 1);
  CHECK(strstr(err, "summary.json") && strstr(err, "No space left on device"));
  CHECK(rel_has(out, "cases.csv") && !rel_has(out, "summary.json"));
  free(err);
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s MMCSIM SHIM.so\n", argv[0]);
    return 2;
  }
  g_exe = argv[1];
  snprintf(g_preload, sizeof g_preload, "LD_PRELOAD=%s", argv[2]);
  rel_mkdtemp(g_dir);
  char outside[1000];
  snprintf(outside, sizeof outside, "%s/outside.txt", g_dir); /* a file beside every --out */
  rel_write(outside, "not mmcsim's\n");
  run_cases();
  sweep_cases();
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
