/* mmcsim sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] [--quiet]
 * mmcsim sweep --merge [SWEEP.yaml] [--out DIR] SHARD.csv... */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sim_stop.h"
#include "sweep.h"

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] [--quiet]\n"
          "       mmcsim sweep --merge [SWEEP.yaml] [--out DIR] SHARD.csv...\n"
          "\n"
          "Runs every case of a parameter sweep or Monte Carlo study over a base scenario (kind\n"
          "flight, or an experiment kind: frequency_response, gain_ramp, critical_gain, rate_steps,\n"
          "linearize), in N threads of one process (flight: the XML parsed once, one mjModel per\n"
          "parameter set and one mjData per thread), and writes DIR/cases.csv, one row per case in\n"
          "case order (same seed, same rows, whatever the threads did), and DIR/summary.json;\n"
          "prints the summary.  A failed or diverging case is a row with its status and message;\n"
          "the sweep goes on.\n"
          "\n"
          "options:\n"
          "  --jobs N      threads (default: the number of online CPUs)\n"
          "  --shard I/N   run only cases I, I+N, I+2N, ... (0 <= I < N), into\n"
          "                DIR/cases.shard-I-of-N.csv: spread one sweep over machines (a Slurm\n"
          "                array: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), then --merge\n"
          "  --out DIR     output directory (default out/<sweep name>)\n"
          "  --merge       join shard CSVs into DIR/cases.csv in case order; with SWEEP.yaml, also\n"
          "                check that every case is there once and count its comparisons\n"
          "  --quiet       no summary on stdout\n"
          "  --no-progress no progress bar (cases done, rate, time left; drawn only when stderr\n"
          "                is a terminal)\n"
          "\n"
          "sweep file (YAML):\n"
          "  name: stability_map              optional; default: the file name\n"
          "  base: sweep_base_pitch1.yaml     the scenario each case starts from (relative to this file)\n"
          "  seed: 7                          Monte Carlo seed (default 0)\n"
          "  samples: 50                      Monte Carlo draws per grid point (needs a distribution)\n"
          "  vary:                            canonical parameter names ('mmcsim params')\n"
          "    - {param: Kp_in, values: [0.5, 0.7]}        list\n"
          "    - {param: Kp_out, linspace: [1, 15, 15]}    first, last, count\n"
          "    - {param: I_yy, logspace: [4, 9, 5]}        first, last, count, geometric\n"
          "    - {param: z_m, uniform: [-0.1, 0.1]}        Monte Carlo draw, lo, hi\n"
          "    - {param: I_xx, normal: [6.8, 0.5]}         Monte Carlo draw, mean, sd\n"
          "  metrics:                         CSV columns: dotted paths into the case's JSON\n"
          "    - {column: rise_s, path: steps.0.rise_time_s}\n"
          "    - {column: over, path: steps.axis=pitch.overshoot_pct}\n"
          "    - {path: response.stable}\n"
          "  compare: [{a: stable, b: lin_stable}]       optional: agreement of boolean columns\n"
          "\n"
          "the case document: of an experiment kind, its 'mmcsim run --json' (e.g. critical_gain,\n"
          "crossover_rad_s, analytical_critical_gain); of kind flight, the case's 'mmcsim run --json'\n"
          "(status, diverged, params.NAME, steps[i].rise_time_s / overshoot_pct / settling_time_s /\n"
          "undershoot_pct / ..., hold.*) plus\n"
          "  response.stable, decay_ratio, err_mid, err_late   last reference step: peak |error| in\n"
          "      the 3rd and 4th quarter of its window; stable = not diverged and (ratio < 0.95 or\n"
          "      err_late < 0.1 %% of the step)\n"
          "  analysis.kp_out_crit, spectral_radius, stable     the exact sampled cascade (linear,\n"
          "      same parameters, the stepped axis' inertia)\n"
          "\n"
          "exit codes: 0 the sweep ran (whatever its cases did), 1 I/O failure, 2 bad sweep file,\n"
          "options or shard files (--merge: a case missing or twice, other columns), 128 + N stopped by signal N (SIGINT 130, SIGTERM 143): no case is started after\n"
          "it, a case running then is dropped, the finished rows are kept in DIR/cases.csv with a\n"
          "last line '# status: interrupted by SIG... at case K (N of M rows)'.\n");
}

static int parse_int(const char* s, long lo, long hi, long* out) {
  char* end;
  long v = strtol(s, &end, 10);
  if (end == s || *end || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

static int has_suffix(const char* s, const char* suf) {
  size_t n = strlen(s), k = strlen(suf);
  return n >= k && !strcmp(s + n - k, suf);
}

int cli_cmd_sweep(int argc, char** argv) {
  const char* path = NULL;
  const char* out_dir = NULL;
  long jobs = sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 1) jobs = 1;
  long shard_i = 0, shard_n = 1;
  int merge = 0, quiet = 0, no_progress = 0;
  const char** files = calloc((size_t)argc + 1, sizeof *files);
  int n_files = 0;
  if (!files) return CLI_EXIT_FAIL;
  int rc = CLI_EXIT_USAGE;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      free(files);
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "--merge")) {
      merge = 1;
    } else if (!strcmp(a, "--quiet")) {
      quiet = 1;
    } else if (!strcmp(a, "--no-progress")) {
      no_progress = 1;
    } else if (!strcmp(a, "--jobs") || !strcmp(a, "--shard") || !strcmp(a, "--out")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "mmcsim sweep: %s needs a value (see mmcsim sweep --help)\n", a);
        goto out;
      }
      const char* v = argv[++i];
      if (!strcmp(a, "--out")) {
        out_dir = v;
      } else if (!strcmp(a, "--jobs")) {
        if (parse_int(v, 1, 1024, &jobs) != 0) {
          fprintf(stderr, "mmcsim sweep: --jobs expects 1..1024, got '%s'\n", v);
          goto out;
        }
      } else {
        char buf[64];
        snprintf(buf, sizeof buf, "%s", v);
        char* slash = strchr(buf, '/');
        if (slash) *slash = '\0';
        if (!slash || parse_int(buf, 0, 1000000, &shard_i) != 0 || parse_int(slash + 1, 1, 1000000, &shard_n) != 0 ||
            shard_i >= shard_n) {
          fprintf(stderr, "mmcsim sweep: --shard expects I/N with 0 <= I < N, got '%s'\n", v);
          goto out;
        }
      }
    } else if (a[0] == '-' && a[1] != '\0') {
      fprintf(stderr, "mmcsim sweep: unknown option '%s' (see mmcsim sweep --help)\n", a);
      goto out;
    } else if (!path && (has_suffix(a, ".yaml") || has_suffix(a, ".yml"))) {
      path = a;
    } else if (merge) {
      files[n_files++] = a;
    } else {
      fprintf(stderr, "mmcsim sweep: unexpected argument '%s' (one SWEEP.yaml; CSV files only with --merge)\n", a);
      goto out;
    }
  }
  if (!merge && !path) {
    fprintf(stderr, "mmcsim sweep: no sweep file given\n\n");
    usage(stderr);
    goto out;
  }
  if (merge && (n_files == 0 || (!path && !out_dir))) {
    fprintf(stderr, "mmcsim sweep: --merge needs shard CSV files and --out DIR (or the SWEEP.yaml)\n");
    goto out;
  }
  static sweep_spec sw; /* large (the base scenario); one per process */
  mmc_err e;
  if (path && sweep_load(path, &sw, &e) != 0) {
    rc = cli_fail("sweep", &e);
    goto out;
  }
  char def_out[SIM_NAME_MAX + 8];
  if (!out_dir) {
    snprintf(def_out, sizeof def_out, "out/%s", sw.name);
    out_dir = def_out;
  }
  if (merge) {
    rc = sweep_merge(path ? &sw : NULL, files, n_files, out_dir, quiet ? NULL : stdout, &e) == 0
             ? CLI_EXIT_OK
             : cli_fail("sweep --merge", &e);
  } else {
    sweep_opts o = {.jobs = (int)jobs,
                        .shard_i = (int)shard_i,
                        .shard_n = (int)shard_n,
                        .out_dir = out_dir,
                        .progress = !no_progress && isatty(STDERR_FILENO) ? stderr : NULL,
                        .out = quiet ? NULL : stdout};
    sweep_stats st;
    if (!quiet)
      printf("sweep %s: %ld cases%s, base %s, %ld jobs\n", sw.name, sw.n_cases,
             shard_n > 1 ? " (this shard: every N-th)" : "", sw.base.path, jobs);
    sim_stop_on_signals(); /* SIGINT / SIGTERM: take no more cases, keep the finished rows */
    rc = sweep_execute(&sw, &o, &st, &e) == 0 ? CLI_EXIT_OK : cli_fail("sweep", &e);
    if (rc == CLI_EXIT_OK && st.stop_signal) {
      fprintf(stderr, "mmcsim sweep: interrupted by %s at case %ld: %ld of the shard's rows in %s\n",
              sim_signal_name(st.stop_signal), st.stop_case, st.n_written, st.csv_path);
      rc = sim_signal_exit_code(st.stop_signal);
    }
  }
  if (path) sweep_free(&sw);
out:
  free(files);
  return rc;
}
