/* Stale files (util/mmc_outdir.h: DIR/.mmcsim.manifest lists what the last command wrote; the next
 * one removes those it does not write again):
 *   - a shorter run into the same --frames directory (fewer frames) leaves none of the longer one's;
 *   - a run into a --out that held frames (--frames DIR = --out DIR) and then a run without frames:
 *     no frame left; a sweep's cases.csv is gone after a run into its directory;
 *   - a file this program did not write (DIR/notes.txt) is never removed;
 *   - a run that fails after claiming the directory (bad camera) removes nothing: the previous log
 *     and summary stay byte for byte, and the next successful run still removes the stale files;
 *   - a report into the folder of an earlier one that ran an experiment, now without it: the
 *     experiment's data and frames are gone and no figure is drawn from them.
 * argv[1]: mmcsim. */
#include "rel.h"

static char g_dir[] = "/tmp/mmc_rel_stale_XXXXXX";
static const char* g_exe;
static char g_scen[700];

static int run(char** args) {
  char* err;
  int rc = rel_run(g_exe, args, NULL, g_dir, &err);
  if (rc != 0 && rc != 2) fprintf(stderr, "exit %d: %s", rc, err);
  free(err);
  return rc;
}

static void frames(void) {
  char out[900], fr[1000];
  snprintf(out, sizeof out, "%s/frames_out", g_dir);
  snprintf(fr, sizeof fr, "%s/frames", g_dir);
  /* short_step: 5 s; at 4 fps frames 0..20 (t = 0 to 5 s), at 1 fps frames 0..5 (a frame costs ~60 ms) */
  char* a1[] = {"run", g_scen, "--out", out, "--frames", fr, "--fps", "4", "--size", "32x32", NULL};
  CHECK(run(a1) == 0);
  CHECK(rel_count_names(fr, "frame_") == 21);
  char notes[1100];
  snprintf(notes, sizeof notes, "%s/notes.txt", fr);
  rel_write(notes, "mine\n");
  char* a2[] = {"run", g_scen, "--out", out, "--frames", fr, "--fps", "1", "--size", "32x32", NULL};
  CHECK(run(a2) == 0);
  CHECK(rel_count_names(fr, "frame_") == 6 && rel_has(fr, "frame_00005.png") && !rel_has(fr, "frame_00006.png"));
  CHECK(rel_has(fr, "frames.csv") && rel_has(fr, "notes.txt"));
}

static void kinds(void) {
  char out[900], sweep[1000], text[1200], log[1100], sum[1100];
  snprintf(out, sizeof out, "%s/mixed", g_dir);
  char* a1[] = {"run", g_scen, "--out", out, "--frames", out, "--fps", "1", "--size", "32x32", NULL};
  CHECK(run(a1) == 0);
  CHECK(rel_count_names(out, "frame_") == 6); /* t = 0..5 s at 1 fps, in --out itself */
  char* a2[] = {"run", g_scen, "--out", out, NULL};
  CHECK(run(a2) == 0);
  CHECK(rel_count_names(out, "frame_") == 0 && !rel_has(out, "frames.csv") && rel_has(out, "log.csv"));
  /* a sweep into it, then a run: the sweep's CSV goes, the run's files come */
  snprintf(sweep, sizeof sweep, "%s/sweep.yaml", g_dir);
  snprintf(text, sizeof text,
           "name: rel\nbase: %s/tests/data/short_step.yaml\nvary:\n  - {param: z_m, values: [0.0, 0.01]}\nmetrics:\n"
           "  - {column: rise_s, path: steps.0.rise_time_s}\n",
           MMC_SOURCE_DIR);
  rel_write(sweep, text);
  char* a3[] = {"sweep", sweep, "--out", out, "--quiet", "--no-progress", NULL};
  CHECK(run(a3) == 0);
  CHECK(rel_has(out, "cases.csv") && !rel_has(out, "log.csv"));
  /* a failure after the claim (an unknown camera, seen at the first frame): nothing removed */
  snprintf(log, sizeof log, "%s/cases.csv", out);
  snprintf(sum, sizeof sum, "%s/summary.json", out);
  char *c0 = test_slurp(log), *s0 = test_slurp(sum);
  char* a4[] = {"run", g_scen, "--out", out, "--frames", out, "--camera", "no_such_camera", "--size", "32x32", NULL};
  CHECK(run(a4) == 2);
  char *c1 = test_slurp(log), *s1 = test_slurp(sum);
  CHECK(c0 && c1 && !strcmp(c0, c1) && s0 && s1 && !strcmp(s0, s1));
  free(c0), free(c1), free(s0), free(s1);
  CHECK(run(a2) == 0); /* the next success: the sweep's files, the rest */
  CHECK(!rel_has(out, "cases.csv") && rel_has(out, "log.csv") && rel_has(out, "summary.json"));
}

/* A report that ran flight_steps (a 5 s copy), then one without it: its data and frames go. */
static void report(void) {
  char out[900], sc1[1000], sc2[1000], p[1200], text[1200];
  snprintf(out, sizeof out, "%s/report", g_dir);
  snprintf(sc1, sizeof sc1, "%s/scen_with", g_dir);
  snprintf(sc2, sizeof sc2, "%s/scen_without", g_dir);
  CHECK(mkdir(sc1, 0755) == 0 && mkdir(sc2, 0755) == 0);
  snprintf(p, sizeof p, "%s/flight_steps.yaml", sc1);
  snprintf(text, sizeof text,
           "name: flight_steps\nkind: flight\nmodel: %s/models/mmc_quad.xml\nduration_s: 5\ntimestep_s: 0.001\n"
           "controller: mmc\ninitial: {height_m: 5}\nschedule:\n  - {t_s: 1, pitch_deg: 5}\n",
           MMC_SOURCE_DIR);
  rel_write(p, text);
  char* a1[] = {"report", "--quick", "--out", out, "--scenarios", sc1, NULL};
  int rc1 = run(a1);
  CHECK(rc1 == 0 || rc1 == 1); /* 1: figures whose experiments are not there (a report's own verdict) */
  snprintf(p, sizeof p, "%s/data", out);
  CHECK(rel_has(p, "flight_steps") && rel_has(p, "flight_steps.json"));
  snprintf(p, sizeof p, "%s/frames", out);
  CHECK(rel_has(p, "flight_steps"));
  char* a2[] = {"report", "--quick", "--out", out, "--scenarios", sc2, NULL};
  int rc2 = run(a2);
  CHECK(rc2 == 0 || rc2 == 1);
  snprintf(p, sizeof p, "%s/data", out);
  CHECK(!rel_has(p, "flight_steps") && !rel_has(p, "flight_steps.json") && rel_has(p, "analyze.json"));
  snprintf(p, sizeof p, "%s/frames", out);
  CHECK(!rel_has(p, "flight_steps"));
  snprintf(p, sizeof p, "%s/index.html", out);
  char* html = test_slurp(p);
  CHECK(html && !strstr(html, "frames/flight_steps/frame_")); /* no strip from the old frames */
  free(html);
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  g_exe = argv[1];
  snprintf(g_scen, sizeof g_scen, "%s/tests/data/short_step.yaml", MMC_SOURCE_DIR);
  frames();
  kinds();
  report();
  if (test_failures == 0) test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
