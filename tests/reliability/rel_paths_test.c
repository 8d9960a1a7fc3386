/* Output paths that do not fit (util/mmc_fs.h: an output directory may have MMC_FS_DIR_MAX - 1 bytes,
 * so that every file's path below it, its temporary's too, fits in MMC_FS_PATH_MAX):
 *   - a --out of exactly the longest length works, and its files are in that very directory (no
 *     truncated name, no other directory);
 *   - one byte more is refused before anything is created: exit 2, "path too long", the tree
 *     unchanged; for run --out, --frames, --video, sweep --out, report --out, analyze --plot-data.
 * argv[1]: mmcsim. */
#include "mmc_fs.h"
#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_paths_XXXXXX";
static const char* g_exe;

/* A path below g_dir of exactly len bytes, in components of at most 200 (NAME_MAX is 255). */
static void long_path(char* buf, size_t n, size_t len) {
  size_t k = (size_t)snprintf(buf, n, "%s", g_dir);
  while (k < len && k + 2 < n) {
    size_t part = len - k - 1 > 200 ? 200 : len - k - 1;
    if (len - k - 1 - part == 1) part--; /* never leave a last part of 0 bytes */
    buf[k++] = '/';
    memset(buf + k, 'p', part);
    k += part;
    buf[k] = '\0';
  }
}

/* A refused command: exit 2, "path too long", nothing created. */
static void refused(char* const* args, const char* what) {
  char* before = rel_tree(g_dir, NULL);
  char* err;
  int rc = rel_run(g_exe, args, NULL, g_dir, &err);
  CHECK(rc == 2 && strstr(err, "path too long"));
  if (rc != 2 || !strstr(err, "path too long")) fprintf(stderr, "%s: exit %d: %s", what, rc, err);
  free(err);
  char* after = rel_tree(g_dir, NULL);
  CHECK(!strcmp(before, after));
  free(before);
  free(after);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  char scen[700], sweep[900], text[1200], ok[MMC_FS_PATH_MAX + 64], over[MMC_FS_PATH_MAX + 64], p[2400], *err;
  snprintf(scen, sizeof scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  snprintf(sweep, sizeof sweep, "%s/small.yaml", g_dir);
  snprintf(text, sizeof text,
           "name: small\nbase: %s/tests/data/short_step.yaml\nvary:\n  - {param: z_m, values: [0.0]}\n"
           "metrics:\n  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR);
  rel_write(sweep, text);
  long_path(ok, sizeof ok, MMC_FS_DIR_MAX - 1);
  long_path(over, sizeof over, MMC_FS_DIR_MAX);
  CHECK(strlen(ok) == MMC_FS_DIR_MAX - 1 && strlen(over) == MMC_FS_DIR_MAX);
  /* one byte over: refused, nothing created */
  char* r1[] = {"run", scen, "--out", over, NULL};
  refused(r1, "run --out");
  /* 1100 bytes: where the old 1100-byte buffers cut "DIR/log.csv" into another directory's name */
  char huge[1200];
  long_path(huge, sizeof huge, 1100);
  char* r0[] = {"run", scen, "--out", huge, NULL};
  refused(r0, "run --out (1100 bytes)");
  char out[900];
  snprintf(out, sizeof out, "%s/out", g_dir);
  char* r2[] = {"run", scen, "--out", out, "--frames", over, "--size", "32x32", NULL};
  refused(r2, "run --frames");
  char* r3[] = {"run", scen, "--out", out, "--frames", out, "--size", "32x32", "--video", over, NULL};
  refused(r3, "run --video");
  char* r4[] = {"sweep", sweep, "--out", over, "--quiet", "--no-progress", NULL};
  refused(r4, "sweep --out");
  char* r5[] = {"report", "--quick", "--out", over, NULL};
  refused(r5, "report --out");
  char* r6[] = {"analyze", "--plot-data", over, NULL};
  refused(r6, "analyze --plot-data");
  /* the longest that fits: the files are where they were asked for */
  char* a1[] = {"run", scen, "--out", ok, NULL};
  CHECK(rel_run(g_exe, a1, NULL, g_dir, &err) == 0);
  free(err);
  snprintf(p, sizeof p, "%s/log.csv", ok);
  CHECK(access(p, F_OK) == 0);
  snprintf(p, sizeof p, "%s/summary.json", ok);
  CHECK(access(p, F_OK) == 0);
  char* a2[] = {"sweep", sweep, "--out", ok, "--quiet", "--no-progress", NULL};
  CHECK(rel_run(g_exe, a2, NULL, g_dir, &err) == 0);
  free(err);
  snprintf(p, sizeof p, "%s/cases.csv", ok);
  CHECK(access(p, F_OK) == 0);
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
