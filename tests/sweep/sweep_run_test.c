/* sweep_spec: running sweeps.  A stability line at the paper's Kp_in = 0.7 and z_m = 0.05: the
 * simulated verdict brackets the analytical critical Kp_out of the exact sampled cascade; rows
 * do not depend on threads or shards (--jobs 1 = --jobs 2 = merged shards, byte for byte); a
 * failed and a diverging case are rows and the sweep goes on; the command line's exit codes.
 * argv[1]: the mmcsim executable. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "exp_flight.h"
#include "sim.h"
#include "sim_summary.h"
#include "sweep.h"
#include "test_cli.h"
#include "test_exp.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_sweep_runXXXXXX";

/* Cell col (0-based) of data row r (0-based) of a CSV without quoted commas before col. */
static int cell(const char* csv, int r, int col, char* out, size_t outsz) {
  const char* p = strchr(csv, '\n');
  for (int i = 0; p && i < r; i++) p = strchr(p + 1, '\n');
  if (!p) return -1;
  p++;
  for (int c = 0; c < col; c++) {
    p = strpbrk(p, ",\n");
    if (!p || *p == '\n') return -1;
    p++;
  }
  size_t n = strcspn(p, ",\n");
  if (n >= outsz) n = outsz - 1;
  memcpy(out, p, n);
  out[n] = '\0';
  return 0;
}

/* sweep_load of the sweep file DIR/name. */
static int load(const char* name, sweep_spec* sw, mmc_err* err) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", g_dir, name);
  return sweep_load(path, sw, err);
}

/* Write the sweep file DIR/name (text) and load it. */
static int load_text(const char* name, const char* text, sweep_spec* sw, mmc_err* err) {
  test_write_in(g_dir, name, text);
  return load(name, sw, err);
}

/* The whole sweep (one shard), in jobs threads, into out_dir, quietly. */
static sweep_opts opts(int jobs, const char* out_dir) {
  return (sweep_opts){.jobs = jobs, .shard_i = 0, .shard_n = 1, .out_dir = out_dir, .progress = NULL, .out = NULL};
}

int main(int argc, char** argv) {
  if (test_cli_begin(argc, argv, g_dir) != 0) return 2;
  char out1[512], out2[512], outs[512], cmd[2048];
  mmc_err err;

  /* A 0.5 deg pitch step, 20 s: small enough that the masses stay inside their travel up to
   * Kp_out = 11 (0.7 * 11 * 0.0087 = 0.067 m << dl = 0.25 m), so the loop is the linear one. */
  test_write_scenario(g_dir, "base.yaml", "flight", "mmc_quad.xml", 20,
                      "params: {z_m: 0.05, Kp_in: 0.7, Kp_out: 1.4}\ninitial: {height_m: 5}\n"
                      "schedule:\n  - {t_s: 1, pitch_deg: 0.5}\n");
  /* Kp_out on both sides of the critical gain, at least 8 % away from it (8.72, see below):
   * there the closed loop's envelope changes by >= 20 % per 4.75 s quarter, far from the
   * verdict's 5 % threshold.  The last two cases: dl beyond the rail (failed), and a valid one. */
  test_write_in(g_dir, "line.yaml",
                "name: line\nbase: base.yaml\n"
                "vary:\n  - {param: Kp_out, values: [2, 5, 8, 9.5, 11]}\n  - {param: dl, values: [0.25, 0.5]}\n"
                "metrics:\n"
                "  - {column: stable, path: response.stable}\n"
                "  - {column: lin_stable, path: analysis.stable}\n"
                "  - {column: kp_crit, path: analysis.kp_out_crit}\n"
                "  - {column: over, path: steps.axis=pitch.overshoot_pct}\n"
                "  - {column: status_text, path: status}\n"
                "  - {column: nothing, path: steps.7.rise_time_s}\n"
                "compare:\n  - {a: stable, b: lin_stable}\n");
  static sweep_spec sw;
  int rc = load("line.yaml", &sw, &err);
  CHECK(rc == 0);
  if (rc) {
    fprintf(stderr, "%s\n", err.msg);
    return TEST_SUMMARY();
  }
  CHECK(sw.n_cases == 10);

  snprintf(out1, sizeof out1, "%s/j1", g_dir);
  snprintf(out2, sizeof out2, "%s/j2", g_dir);
  snprintf(outs, sizeof outs, "%s/sh", g_dir);
  sweep_opts o = opts(1, out1);
  sweep_stats st;
  rc = sweep_execute(&sw, &o, &st, &err);
  CHECK(rc == 0);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(st.n_run == 10 && st.n_ok == 5 && st.n_failed == 5 && st.n_diverged == 0);
  /* the per-case setup (model copy, edit, attach, reset) is small beside a 20 s simulation:
   * both are measured; the bound is loose (the target is 5 %, here 20 % against noise) */
  CHECK(st.sim_s > 0 && st.setup_s > 0 && st.setup_s < 0.2 * st.sim_s);
  o.jobs = 2;
  o.out_dir = out2;
  rc = sweep_execute(&sw, &o, &st, &err);
  CHECK(rc == 0);
  o.jobs = 2;
  o.out_dir = outs;
  o.shard_n = 3; /* uneven shards: 4, 3, 3 cases */
  for (int i = 0; i < 3; i++) {
    o.shard_i = i;
    CHECK(sweep_execute(&sw, &o, &st, &err) == 0);
    CHECK(st.n_run == (i == 0 ? 4 : 3));
  }
  char f0[600], f1[600], f2[600], merged[600];
  snprintf(f0, sizeof f0, "%s/cases.shard-0-of-3.csv", outs);
  snprintf(f1, sizeof f1, "%s/cases.shard-1-of-3.csv", outs);
  snprintf(f2, sizeof f2, "%s/cases.shard-2-of-3.csv", outs);
  const char* files[3] = {f2, f0, f1}; /* any order */
  CHECK(sweep_merge(&sw, files, 3, outs, NULL, &err) == 0);
  /* a missing shard (1 of 3: cases 1, 4, 7) is an error naming the first missing case, the shard,
   * its cases and how to rerun it alone */
  mmc_err e2;
  mmc_err_clear(&e2);
  CHECK(sweep_merge(&sw, files, 2, outs, NULL, &e2) == -1);
  CHECK(strstr(e2.msg, "first missing: case 1") != NULL);
  CHECK(strstr(e2.msg, "shard 1 of 3 (not given): 3 cases missing (1, 4, 7): rerun it alone with --shard 1/3") != NULL);
  CHECK(strstr(e2.msg, "shard 0 of 3") == NULL && strstr(e2.msg, "shard 2 of 3") == NULL); /* those are whole */
  const char* dup[2] = {f0, f0};
  mmc_err_clear(&e2);
  CHECK(sweep_merge(NULL, dup, 2, outs, NULL, &e2) == -1);
  CHECK(strstr(e2.msg, "twice") != NULL);

  char p1[600], p2[600];
  snprintf(p1, sizeof p1, "%s/cases.csv", out1);
  snprintf(p2, sizeof p2, "%s/cases.csv", out2);
  snprintf(merged, sizeof merged, "%s/cases.csv", outs);
  char* c1 = test_slurp(p1);
  char* c2 = test_slurp(p2);
  char* c3 = test_slurp(merged);
  CHECK(c1 && c2 && c3);
  if (!c1 || !c2 || !c3) return TEST_SUMMARY();
  CHECK(!strcmp(c1, c2)); /* same rows, same order, whatever the threads */
  CHECK(!strcmp(c1, c3)); /* merged shards = the whole sweep */
  const char* header = "case,Kp_out,dl,status,stable,lin_stable,kp_crit,over,status_text,nothing,message\n";
  CHECK(!strncmp(c1, header, strlen(header)));

  /* the analytical critical Kp_out for the case's parameters (the CSV's kp_crit, from analysis/)
   * against an independent number: the exact cascade's 8.72 (analysis/README.md) differs from the
   * paper's 8.2, read off the root locus of (61), by 6 %; bound 8 % */
  char c[128];
  CHECK(cell(c1, 0, 6, c, sizeof c) == 0);
  double kcrit = atof(c);
  CHECK_REL(kcrit, 8.2, 0.08);
  int lo_ok = 1, hi_ok = 1;
  for (int r = 0; r < 10; r += 2) { /* dl = 0.25 rows */
    char kp[32], status[32], stable[8], lin[8];
    cell(c1, r, 1, kp, sizeof kp);
    cell(c1, r, 3, status, sizeof status);
    cell(c1, r, 4, stable, sizeof stable);
    cell(c1, r, 5, lin, sizeof lin);
    double k = atof(kp);
    CHECK(!strcmp(status, "ok"));
    /* the simulated verdict agrees with the analytical one on every side of the boundary */
    CHECK(!strcmp(stable, lin));
    if (k < kcrit && strcmp(stable, "1")) lo_ok = 0;
    if (k > kcrit && strcmp(stable, "0")) hi_ok = 0;
    if (strcmp(stable, lin)) fprintf(stderr, "  Kp_out %g: simulated stable %s, linear %s\n", k, stable, lin);
  }
  CHECK(lo_ok); /* 2, 5, 8 < 8.72: stable in the simulation */
  CHECK(hi_ok); /* 9.5, 11 > 8.72: growing until the masses saturate */
  /* overshoot of the nominal-ish loop at Kp_out = 2: a fraction of the step, finite */
  CHECK(cell(c1, 0, 7, c, sizeof c) == 0 && atof(c) > 0 && atof(c) < 100);
  CHECK(cell(c1, 0, 8, c, sizeof c) == 0 && !strcmp(c, "ok")); /* a string field */
  CHECK(cell(c1, 0, 9, c, sizeof c) == 0 && c[0] == '\0');    /* a missing field: empty */
  /* the failed rows carry the validation message and no metrics */
  CHECK(cell(c1, 1, 3, c, sizeof c) == 0 && !strcmp(c, "failed"));
  /* (the case goes through the one setup path, sim_params_resolve, whose message names the base
   * scenario the parameters were resolved against) */
  char want_msg[SIM_PATH_MAX + 128];
  snprintf(want_msg, sizeof want_msg,
           "\"%s (after the scenario's params: and --set): parameter dl = 0.5 is beyond the rail", sw.base.path);
  CHECK(strstr(strchr(strchr(c1, '\n') + 1, '\n'), want_msg) != NULL);

  /* summary.json: the comparison counts the five simulated rows, all agreeing */
  char sj[600];
  snprintf(sj, sizeof sj, "%s/summary.json", out1);
  char* js = test_slurp(sj);
  CHECK(js && strstr(js, "\"agree\":\t5") != NULL);
  free(js);
  free(c1);
  free(c2);
  free(c3);
  sweep_free(&sw);

  /* a diverging case is a row: from 60 deg pitch, a 19.9 deg step with the nominal loop's ~10 %
   * overshoot (sim/README.md) peaks near 82 deg, beyond the 80 deg divergence limit; with
   * Kp_out = 0 there is no angle feedback: the run completes, the error never decays */
  test_write_scenario(g_dir, "steep.yaml", "flight", "mmc_quad.xml", 10,
                      "initial: {height_m: 50, pitch_deg: 60}\nschedule:\n  - {t_s: 0.5, pitch_deg: 79.9}\n");
  CHECK(load_text("div.yaml",
                  "base: steep.yaml\nvary:\n  - {param: Kp_out, values: [0, 1.4]}\n"
                  "metrics:\n  - {path: response.stable}\n  - {path: diverged}\n",
                  &sw, &err) == 0);
  o = opts(2, out1);
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0);
  CHECK(st.n_ok == 1 && st.n_diverged == 1);
  c1 = test_slurp(p1);
  CHECK(c1 && cell(c1, 0, 2, c, sizeof c) == 0 && !strcmp(c, "ok"));
  CHECK(c1 && cell(c1, 0, 3, c, sizeof c) == 0 && !strcmp(c, "0"));
  CHECK(c1 && cell(c1, 1, 2, c, sizeof c) == 0 && !strcmp(c, "diverged"));
  CHECK(c1 && strstr(c1, "beyond +-80 deg") != NULL);
  free(c1);
  sweep_free(&sw);

  /* a sweep case is the same simulation as `mmcsim run` with --set: same numbers to the last
   * printed digit, with seeded sensor noise too (exp_fly opens the model its own way) */
  test_write_scenario(g_dir, "noisy.yaml", "flight", "mmc_quad.xml", 4,
                      "seed: 3\nsensors: {gyro_noise_rad_s: 0.005, att_noise_rad: 0.0005}\n"
                      "initial: {height_m: 5}\nschedule:\n  - {t_s: 0.5, pitch_deg: 2}\n");
  CHECK(load_text("same.yaml",
                  "base: noisy.yaml\nvary:\n  - {param: Kp_out, values: [1.4, 3]}\n  - {param: z_m, values: [0.1]}\n"
                  "metrics:\n  - {path: steps.0.overshoot_pct}\n  - {path: hold.pitch_dev_deg}\n",
                  &sw, &err) == 0);
  o = opts(2, out2);
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0 && st.n_ok == 2);
  {
    static sim_summary sum, sum0;
    const char* sets[2] = {"Kp_out=3", "z_m=0.1"};
    CHECK(exp_fly(&sw.base, sets, 2, NULL, &sum, &err) == 0);
    static sim_scenario quiet;
    quiet = sw.base; /* the same without noise: the noise must matter here */
    CHECK(test_block_remove(&quiet, &sim_sensors_block) == 0);
    CHECK(exp_fly(&quiet, sets, 2, NULL, &sum0, &err) == 0);
    char want[64], want2[64];
    snprintf(want, sizeof want, "%.9g", sum.steps[0].resp.overshoot_pct);
    snprintf(want2, sizeof want2, "%.9g", sum.hold.pitch_dev_deg);
    c2 = test_slurp(p2);
    CHECK(c2 && cell(c2, 1, 4, c, sizeof c) == 0 && !strcmp(c, want));
    if (c2 && strcmp(c, want)) fprintf(stderr, "  sweep %s, exp_fly %s\n", c, want);
    CHECK(c2 && cell(c2, 1, 5, c, sizeof c) == 0 && !strcmp(c, want2));
    CHECK(sum0.steps[0].resp.overshoot_pct != sum.steps[0].resp.overshoot_pct);
    free(c2);
  }
  sweep_free(&sw);

  /* Monte Carlo rows: the same seed gives the same rows whatever the threads (the draws depend
   * only on seed and case index); another seed gives other values */
  test_write_scenario(g_dir, "short.yaml", "flight", "mmc_quad.xml", 2,
                      "initial: {height_m: 5}\nschedule:\n  - {t_s: 0.5, pitch_deg: 2}\n");
  CHECK(load_text("mc.yaml",
                  "base: short.yaml\nseed: 5\nsamples: 6\nvary:\n  - {param: z_m, uniform: [-0.1, 0.1]}\n"
                  "  - {param: I_yy, normal: [6.5, 0.5]}\nmetrics:\n  - {path: steps.0.overshoot_pct}\n",
                  &sw, &err) == 0);
  char mc1[600], mc2[600], mcf1[700], mcf2[700];
  snprintf(mc1, sizeof mc1, "%s/mc1", g_dir); /* out1 holds the diverging sweep, for the CLI check */
  snprintf(mc2, sizeof mc2, "%s/mc2", g_dir);
  snprintf(mcf1, sizeof mcf1, "%s/cases.csv", mc1);
  snprintf(mcf2, sizeof mcf2, "%s/cases.csv", mc2);
  o = opts(1, mc1);
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0 && st.n_ok == 6);
  o.jobs = 2;
  o.out_dir = mc2;
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0 && st.n_ok == 6);
  c1 = test_slurp(mcf1);
  c2 = test_slurp(mcf2);
  CHECK(c1 && c2 && !strcmp(c1, c2));
  free(c2);
  sw.seed = 6;
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0);
  c2 = test_slurp(mcf2);
  CHECK(c1 && c2 && strcmp(c1, c2) != 0);
  free(c1);
  free(c2);
  sweep_free(&sw);

  /* an experiment kind: the case document is the kind's JSON.  linearize: MuJoCo's
   * linearisation about hover; its low-frequency slope of s G(s) is 2 m g / I_yy (38) whatever
   * z_m, 2 * 1 * 9.81 / I_yy; 1 % covers the terms (38) neglects (its "dominant terms") */
  test_write_scenario(g_dir, "lin.yaml", "linearize", "mmc_quad.xml", 1,
                      "initial: {height_m: 5}\nparams: {I_zz: 10}\n"); /* I_yy 4 is then a real body */
  CHECK(load_text("lin_sweep.yaml",
                  "base: lin.yaml\nvary:\n  - {param: I_yy, values: [4, 9]}\n"
                  "metrics:\n  - {column: slope, path: dc_slope_linearised}\n  - {column: nope, path: no.such.field}\n",
                  &sw, &err) == 0);
  o.out_dir = out2; /* out1 holds the diverging sweep, compared with the CLI below */
  CHECK(sweep_execute(&sw, &o, &st, &err) == 0);
  CHECK(st.n_ok == 2);
  c1 = test_slurp(p2);
  CHECK(c1 && cell(c1, 0, 3, c, sizeof c) == 0);
  CHECK_REL(atof(c), 2 * 9.81 / 4.0, 0.01);
  CHECK(c1 && cell(c1, 1, 3, c, sizeof c) == 0);
  CHECK_REL(atof(c), 2 * 9.81 / 9.0, 0.01);
  CHECK(c1 && cell(c1, 1, 4, c, sizeof c) == 0 && c[0] == '\0');
  free(c1);
  sweep_free(&sw);

  /* the command line: exit codes, shards, merge */
  snprintf(cmd, sizeof cmd, "%s sweep %s/line.yaml --shard 3/3 2>/dev/null", argv[1], g_dir);
  CHECK(test_cli_system(cmd) == 2);
  snprintf(cmd, sizeof cmd, "%s sweep %s/nothere.yaml 2>/dev/null", argv[1], g_dir);
  CHECK(test_cli_system(cmd) == 2);
  snprintf(cmd, sizeof cmd, "%s sweep --jobs 0 %s/line.yaml 2>/dev/null", argv[1], g_dir);
  CHECK(test_cli_system(cmd) == 2);
  snprintf(cmd, sizeof cmd, "%s sweep %s/div.yaml --out %s/cli --jobs 2 --shard 1/2 --quiet", argv[1], g_dir, g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(cmd, sizeof cmd, "%s sweep %s/div.yaml --merge --out %s/cli --quiet %s/cli/cases.shard-1-of-2.csv 2>/dev/null",
           argv[1], g_dir, g_dir, g_dir);
  CHECK(test_cli_system(cmd) == 2); /* shard 0 is missing: the shard files given are incomplete (bad input) */
  snprintf(cmd, sizeof cmd, "%s sweep %s/div.yaml --out %s/cli --shard 0/2 --quiet --no-progress", argv[1], g_dir,
           g_dir);
  CHECK(test_cli_system(cmd) == 0);
  snprintf(cmd, sizeof cmd,
           "%s sweep %s/div.yaml --merge --out %s/cli --quiet %s/cli/cases.shard-0-of-2.csv "
           "%s/cli/cases.shard-1-of-2.csv && cmp -s %s/cli/cases.csv %s",
           argv[1], g_dir, g_dir, g_dir, g_dir, g_dir, p1);
  CHECK(test_cli_system(cmd) == 0); /* the CLI's merged shards = the in-process run above */

  test_cli_remove(g_dir);
  return TEST_SUMMARY();
}
