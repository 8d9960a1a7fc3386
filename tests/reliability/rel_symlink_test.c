/* Links planted in an output directory, each pointing outside it (util/mmc_fs.h, mmc_outdir.h):
 *   - at the old temporaries' names (DIR/summary.json.tmp, DIR/.log.csv.tmp) and at the final
 *     DIR/log.csv: the run succeeds, the files outside keep their bytes, log.csv and summary.json are
 *     regular files (the link at log.csv replaced, not written through), the other links untouched;
 *   - at the very names of this run's temporaries (DIR/.log.csv.incomplete-PID, planted before the
 *     process starts): never followed, another name is taken;
 *   - at the lock (DIR/.mmcsim.lock): the run is refused (exit 1, "symbolic link"), nothing written;
 *   - a manifest naming files outside (../, an absolute path, a path through a linked folder): the
 *     next run removes none of them;
 *   - at a frame's final name: replaced by the frame, the file outside untouched;
 *   - at a folder of a report (OUT/fig): the report is refused (exit 2, "symbolic link").
 * Each time the tree outside (g_dir/outside) is compared, byte for byte.  argv[1]: mmcsim. */
#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_link_XXXXXX";
static const char* g_exe;
static char g_out[1000], g_scen[700];

static void path_in(char* buf, size_t n, const char* dir, const char* name) { snprintf(buf, n, "%s/%s", dir, name); }

static void plant(const char* dir, const char* name, const char* target) {
  char p[1200];
  path_in(p, sizeof p, dir, name);
  CHECK(symlink(target, p) == 0);
}

static int is_regular(const char* dir, const char* name) {
  char p[1200];
  struct stat st;
  path_in(p, sizeof p, dir, name);
  return lstat(p, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_link(const char* dir, const char* name) {
  char p[1200];
  struct stat st;
  path_in(p, sizeof p, dir, name);
  return lstat(p, &st) == 0 && S_ISLNK(st.st_mode);
}

/* A fresh --out (g_out), the outside tree's fingerprint before. */
static char* fresh(const char* name) {
  snprintf(g_out, sizeof g_out, "%s/%s", g_dir, name);
  CHECK(mkdir(g_out, 0755) == 0);
  char outside[1000];
  snprintf(outside, sizeof outside, "%s/outside", g_dir);
  return rel_tree(outside, NULL);
}

/* The outside tree as it was (frees before). */
static void outside_same(char* before) {
  char outside[1000];
  snprintf(outside, sizeof outside, "%s/outside", g_dir);
  char* after = rel_tree(outside, NULL);
  CHECK(!strcmp(before, after));
  free(before);
  free(after);
}

static int run_into(const char* out, char** err) {
  char* a[] = {"run", g_scen, "--out", (char*)out, NULL};
  return rel_run(g_exe, a, NULL, g_dir, err);
}

static void old_names(void) {
  char* before = fresh("old_names");
  char v1[1000], v2[1000], *err;
  snprintf(v1, sizeof v1, "%s/outside/victim1", g_dir);
  snprintf(v2, sizeof v2, "%s/outside/victim2", g_dir);
  plant(g_out, "summary.json.tmp", v1);
  plant(g_out, ".log.csv.tmp", v1);
  plant(g_out, "log.csv", v2);
  CHECK(run_into(g_out, &err) == 0);
  free(err);
  CHECK(is_regular(g_out, "log.csv") && is_regular(g_out, "summary.json"));
  CHECK(is_link(g_out, "summary.json.tmp") && is_link(g_out, ".log.csv.tmp"));
  outside_same(before);
}

/* This run's own temporaries' names, planted between fork and exec (the pid is known then). */
static void own_names(void) {
  char* before = fresh("own_names");
  char v1[1000], errp[1000], name[128];
  snprintf(v1, sizeof v1, "%s/outside/victim1", g_dir);
  snprintf(errp, sizeof errp, "%s/err.txt", g_dir);
  int go[2];
  CHECK(pipe(go) == 0);
  fflush(stdout);
  pid_t pid = fork();
  if (pid == 0) {
    char c;
    close(go[1]);
    if (read(go[0], &c, 1) != 1 || !freopen("/dev/null", "w", stdout) || !freopen(errp, "w", stderr)) _exit(126);
    execl(g_exe, g_exe, "run", g_scen, "--out", g_out, (char*)NULL);
    _exit(127);
  }
  close(go[0]);
  const char* names[] = {".log.csv.incomplete-%ld", ".summary.json.incomplete-%ld"};
  for (int i = 0; i < 2; i++) {
    snprintf(name, sizeof name, names[i], (long)pid);
    plant(g_out, name, v1);
  }
  CHECK(write(go[1], "x", 1) == 1);
  close(go[1]);
  CHECK(rel_wait(pid) == 0);
  remove(errp);
  CHECK(is_regular(g_out, "log.csv") && is_regular(g_out, "summary.json"));
  CHECK(is_link(g_out, name)); /* left as it was */
  outside_same(before);
}

static void lock_link(void) {
  char* before = fresh("lock_link");
  char v1[1000], *err;
  snprintf(v1, sizeof v1, "%s/outside/victim1", g_dir);
  plant(g_out, ".mmcsim.lock", v1);
  CHECK(run_into(g_out, &err) == 1);
  CHECK(strstr(err, ".mmcsim.lock") && strstr(err, "symbolic link"));
  free(err);
  CHECK(!is_regular(g_out, "log.csv") && !is_regular(g_out, "summary.json"));
  outside_same(before);
}

static void manifest_outside(void) {
  char* before = fresh("manifest");
  char text[2400], *err;
  snprintf(text, sizeof text,
           "# planted\nf ../outside/victim1\nf %s/outside/victim2\nd ../outside\nf linked/victim1\nd linked\n"
           "f ./linked/victim2\nf linked/../../outside/victim1\n",
           g_dir);
  char p[1200], target[1000];
  path_in(p, sizeof p, g_out, ".mmcsim.manifest");
  rel_write(p, text);
  snprintf(target, sizeof target, "%s/outside", g_dir);
  plant(g_out, "linked", target); /* a folder of DIR that is a link out of it */
  CHECK(run_into(g_out, &err) == 0); /* it removes what the manifest names and it did not write */
  free(err);
  CHECK(run_into(g_out, &err) == 0); /* twice: the first's manifest is its own */
  free(err);
  CHECK(is_link(g_out, "linked"));
  outside_same(before);
}

static void frame_link(void) {
  char* before = fresh("frame_link");
  char v1[1000], fr[1100], *err;
  snprintf(v1, sizeof v1, "%s/outside/victim1", g_dir);
  snprintf(fr, sizeof fr, "%s/frames", g_out);
  CHECK(mkdir(fr, 0755) == 0);
  plant(fr, "frame_00000.png", v1);
  plant(fr, "frames.csv", v1);
  char* a[] = {"run", g_scen, "--out", g_out, "--frames", fr, "--fps", "1", "--size", "32x32", NULL};
  CHECK(rel_run(g_exe, a, NULL, g_dir, &err) == 0);
  free(err);
  CHECK(is_regular(fr, "frame_00000.png") && is_regular(fr, "frames.csv"));
  outside_same(before);
}

static void report_link(void) {
  char* before = fresh("report");
  char target[1000], *err;
  snprintf(target, sizeof target, "%s/outside", g_dir);
  plant(g_out, "fig", target);
  char* a[] = {"report", "--quick", "--out", g_out, NULL};
  CHECK(rel_run(g_exe, a, NULL, g_dir, &err) == 2);
  CHECK(strstr(err, "/fig' is a symbolic link"));
  free(err);
  outside_same(before);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  snprintf(g_scen, sizeof g_scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  char p[1000];
  snprintf(p, sizeof p, "%s/outside", g_dir);
  CHECK(mkdir(p, 0755) == 0);
  snprintf(p, sizeof p, "%s/outside/victim1", g_dir);
  rel_write(p, "victim 1: not mmcsim's\n");
  snprintf(p, sizeof p, "%s/outside/victim2", g_dir);
  rel_write(p, "victim 2: not mmcsim's either\n");
  old_names();
  own_names();
  lock_link();
  manifest_outside();
  frame_link();
  report_link();
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
