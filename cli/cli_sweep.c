/* mmcsim sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] [--resume] [--quiet]
 * mmcsim sweep --merge [SWEEP.yaml] [--out DIR] SHARD.csv... */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "mmc_parse.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "report_figs.h"
#include "sim_stop.h"
#include "sweep.h"

/* A sweep is large from this many cases (of its shard) on: it says so before it starts (at 200x
 * real time a flight case of a few seconds is ~20 ms of a thread: 1000 of them are tens of seconds
 * of several threads, worth knowing before waiting). */
enum { k_large_cases = 1000 };

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] [--resume]\n"
          "                         [--keep-logs all|N] [--quiet]\n"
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
          "  --jobs N      threads (default, and at most: the number of online CPUs; more would\n"
          "                only cost memory and time)\n"
          "  --shard I/N   run only cases I, I+N, I+2N, ... (0 <= I < N), into\n"
          "                DIR/cases.shard-I-of-N.csv: spread one sweep over machines (a Slurm\n"
          "                array: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), then --merge\n"
          "  --out DIR     output directory (default out/<sweep name>)\n"
          "  --keep-logs all|N  keep the time series (log.csv) of every case, or of N cases drawn\n"
          "                with the sweep's seed (the same whatever the shards), in\n"
          "                DIR/logs/case-IDX/\n"
          "  --resume      keep the rows an earlier run of the same sweep (and shard) left in DIR\n"
          "                (interrupted, killed, or whole) and run only the other cases: cases.csv\n"
          "                is then byte for byte that of an uninterrupted run.  The rows come from\n"
          "                DIR/.cases.journal (every finished row, as it finishes; removed once\n"
          "                cases.csv is whole) or a whole cases.csv; refused (exit 2) when the\n"
          "                sweep file, its base scenario or its model changed since (their hash\n"
          "                is in the journal and summary.json: inputs_hash)\n"
          "  --merge       join shard CSVs into DIR/cases.csv in case order; with SWEEP.yaml, also\n"
          "                check that every case is there once and count its comparisons\n"
          "  --quiet       no summary on stdout\n"
          "  --no-progress no progress on stderr (cases done, rate, time left: a bar on a\n"
          "                terminal, else a line every %g s once the sweep has run that long)\n"
          "\n"
          "sweep file (YAML):\n"
          "  name: stability_map              optional; default: the file name\n"
          "  base: sweep_base_pitch1.yaml     the scenario each case starts from (relative to this file)\n"
          "  seed: 7                          Monte Carlo seed (default 0)\n"
          "  samples: 50                      Monte Carlo draws per grid point (needs a distribution)\n"
          "  vary:                            canonical parameters ('mmcsim params') or fields\n"
          "    - {param: Kp_in, values: [0.5, 0.7]}        list\n"
          "    - {param: Kp_out, linspace: [1, 15, 15]}    first, last, count\n"
          "    - {param: I_yy, logspace: [4, 9, 5]}        first, last, count, geometric\n"
          "    - {param: z_m, uniform: [-0.1, 0.1]}        Monte Carlo draw, lo, hi\n"
          "    - {param: I_xx, normal: [6.8, 0.5]}         Monte Carlo draw, mean, sd\n"
          "    - {field: timestep_s, values: [0.001, 0.0005]}   any scenario field by its path:\n"
          "    - {field: controller, values: [mmc, rotor]}      duration_s, initial.height_m,\n"
          "    - {field: schedule.0.pitch_deg, linspace: [1, 10, 4]}  BLOCK.FIELD, ... (numbers\n"
          "                                     or words; checked as the scenario file's own)\n"
          "  metrics:                         CSV columns: dotted paths into the case's JSON\n"
          "    - {column: rise_s, path: steps.0.rise_time_s}\n"
          "    - {column: over, path: steps.axis=pitch.overshoot_pct}\n"
          "    - {path: response.stable}\n"
          "  compare: [{a: stable, b: lin_stable}]       optional: agreement of boolean columns\n"
          "  envelope: {columns: [pitch_deg], quantiles: [0.05, 0.5, 0.95]}   optional: with\n"
          "                 --keep-logs, DIR/envelope.csv (per time n, min, max, mean, quantiles of\n"
          "                 the kept logs' columns) and its figure DIR/envelope_COL.png\n"
          "\n",
          SWEEP_PROGRESS_LINE_S);
  fprintf(f,
          "the case document: of an experiment kind, its 'mmcsim run --json' (e.g. critical_gain,\n"
          "crossover_rad_s, analytical_critical_gain); of kind flight, the case's 'mmcsim run --json'\n"
          "(status, diverged, params.NAME, steps[i].rise_time_s / overshoot_pct / settling_time_s /\n"
          "undershoot_pct / ..., hold.* without the steps' transients, tracking.* the whole run) plus\n"
          "  response.stable, decay_ratio, err_mid, err_late   last reference step: peak |error| in\n"
          "      the 3rd and 4th quarter of its window; stable = not diverged and (ratio < 0.95 or\n"
          "      err_late < 0.1 %% of the step)\n"
          "  analysis.kp_out_crit, spectral_radius, stable     the exact sampled cascade (linear,\n"
          "      same parameters, the stepped axis' inertia)\n"
          "\n"
          "outputs: DIR belongs to one sweep at a time (DIR/.mmcsim.lock; a shard's own:\n"
          "  DIR/.mmcsim-shard-I-of-N.lock): a second one is refused, naming the first; what the\n"
          "  previous command wrote into DIR and this one does not is removed at its end\n"
          "  (DIR/.mmcsim.manifest); files are written through DIR/.NAME.incomplete-PID and\n"
          "  renamed.  A sweep of %d cases or more says so before it starts.\n"
          "\n"
          "exit codes: 0 the sweep ran (whatever its cases did), 1 I/O failure (disk full: the\n"
          "file, the reason; no partial cases.csv) or DIR in use, 2 bad sweep file, options, shard\n"
          "files (--merge: a case missing or twice, other columns) or an output path too long,\n"
          "128 + N stopped by signal N (SIGINT 130, SIGTERM 143, SIGHUP 129, ...; once or many\n"
          "times): no case is started after it, a case running then is dropped, the finished rows\n"
          "are kept in DIR/cases.csv with a last line '# status: interrupted by SIG... at case K\n"
          "(N of M rows)', summary.json says the same (interrupted, signal, stop_case).\n",
          k_large_cases);
}

static int has_suffix(const char* s, const char* suf) {
  size_t n = strlen(s), k = strlen(suf);
  return n >= k && !strcmp(s + n - k, suf);
}

/* What argv says. */
typedef struct sweep_args {
  const char* path;
  const char* out_dir;
  long jobs, shard_i, shard_n;
  int merge, quiet, no_progress, resume;
  long keep_logs;
  const char** files;
  int n_files;
} sweep_args;

/* --jobs and --shard's value into a.  0, or -1 after a message. */
static int parse_value(sweep_args* a, const char* opt, const char* v) {
  if (!strcmp(opt, "--out")) {
    a->out_dir = v;
  } else if (!strcmp(opt, "--jobs")) {
    if (mmc_parse_long(v, 1, 1024, &a->jobs) != 0) {
      fprintf(stderr, "mmcsim sweep: --jobs expects 1..1024, got '%s'\n", v);
      return -1;
    }
  } else {
    char buf[64];
    snprintf(buf, sizeof buf, "%s", v);
    char* slash = strchr(buf, '/');
    if (slash) *slash = '\0';
    if (!slash || mmc_parse_long(buf, 0, 1000000, &a->shard_i) != 0 ||
        mmc_parse_long(slash + 1, 1, 1000000, &a->shard_n) != 0 || a->shard_i >= a->shard_n) {
      fprintf(stderr, "mmcsim sweep: --shard expects I/N with 0 <= I < N, got '%s'\n", v);
      return -1;
    }
  }
  return 0;
}

/* 0 to go on; else the exit code (after a message, or --help). */
static int parse_args(int argc, char** argv, sweep_args* a) {
  for (int i = 1; i < argc; i++) {
    const char* x = argv[i];
    if (!strcmp(x, "-h") || !strcmp(x, "--help")) {
      usage(stdout);
      return -1;
    } else if (!strcmp(x, "--merge")) {
      a->merge = 1;
    } else if (!strcmp(x, "--quiet")) {
      a->quiet = 1;
    } else if (!strcmp(x, "--no-progress")) {
      a->no_progress = 1;
    } else if (!strcmp(x, "--resume")) {
      a->resume = 1;
    } else if (!strcmp(x, "--keep-logs")) {
      long n = 0;
      if (i + 1 >= argc || (strcmp(argv[i + 1], "all") && mmc_parse_long(argv[i + 1], 1, 10000000, &n) != 0)) {
        fprintf(stderr, "mmcsim sweep: --keep-logs expects 'all' or a number of cases 1..10000000, got '%s'\n",
                i + 1 < argc ? argv[i + 1] : "");
        return CLI_EXIT_USAGE;
      }
      a->keep_logs = strcmp(argv[++i], "all") ? n : -1;
    } else if (!strcmp(x, "--jobs") || !strcmp(x, "--shard") || !strcmp(x, "--out")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "mmcsim sweep: %s needs a value (see mmcsim sweep --help)\n", x);
        return CLI_EXIT_USAGE;
      }
      if (parse_value(a, x, argv[++i]) != 0) return CLI_EXIT_USAGE;
    } else if (x[0] == '-' && x[1] != '\0') {
      fprintf(stderr, "mmcsim sweep: unknown option '%s' (see mmcsim sweep --help)\n", x);
      return CLI_EXIT_USAGE;
    } else if (!a->path && (has_suffix(x, ".yaml") || has_suffix(x, ".yml"))) {
      a->path = x;
    } else if (a->merge) {
      a->files[a->n_files++] = x;
    } else {
      fprintf(stderr, "mmcsim sweep: unexpected argument '%s' (one SWEEP.yaml; CSV files only with --merge)\n", x);
      return CLI_EXIT_USAGE;
    }
  }
  if (!a->merge && !a->path) {
    fprintf(stderr, "mmcsim sweep: no sweep file given\n\n");
    usage(stderr);
    return CLI_EXIT_USAGE;
  }
  if (a->merge && a->resume) {
    fprintf(stderr, "mmcsim sweep: --resume is for running a sweep, not --merge (a merge reads what is there)\n");
    return CLI_EXIT_USAGE;
  }
  if (a->merge && (a->n_files == 0 || (!a->path && !a->out_dir))) {
    fprintf(stderr, "mmcsim sweep: --merge needs shard CSV files and --out DIR (or the SWEEP.yaml)\n");
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The output directory: not too long, created, claimed (its shard's tag).  0, or -1 with e. */
static int claim_out(const sweep_args* a, const char* cmdline, mmc_err* e) {
  char err[600], tag[64] = "";
  if (mmc_fs_dir_fits(a->out_dir, 0, "--out", err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (mmc_fs_mkdir_p(a->out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_IO, "cannot create the output directory '%s': %s", a->out_dir, strerror(errno));
  if (!a->merge && a->shard_n > 1) snprintf(tag, sizeof tag, "shard-%ld-of-%ld", a->shard_i, a->shard_n);
  return mmc_outdir_claim(a->out_dir, tag, cmdline, e);
}

/* The band figures of the envelope this command wrote (report_band_figure), one per column; a
 * machine without gnuplot's pngcairo gets a note instead.  0, or -1 with e. */
static int draw_bands(const sweep_spec* sw, const char* out_dir, mmc_err* e) {
  if (!report_have_pngcairo()) {
    fprintf(stderr, "mmcsim sweep: gnuplot with pngcairo not found: the band figures of %s/envelope.csv not drawn\n",
            out_dir);
    return 0;
  }
  for (int k = 0; k < sw->n_env_cols; k++)
    if (report_band_figure(out_dir, sw->env_cols[k], sw->env_quant, sw->n_env_quant, e) != 0) return -1;
  return 0;
}

/* The sweep's cases in threads; the exit code. */
static int run_sweep(const sweep_args* a, const sweep_spec* sw, mmc_err* e) {
  /* more threads than cores: only memory and time (one mjData each) */
  long jobs = cli_jobs_online("sweep", a->jobs, "threads");
  sweep_opts o = {.jobs = (int)jobs,
                  .shard_i = (int)a->shard_i,
                  .shard_n = (int)a->shard_n,
                  .out_dir = a->out_dir,
                  .resume = a->resume,
                  .keep_logs = a->keep_logs,
                  .progress = a->no_progress ? NULL : stderr,
                  .out = a->quiet ? NULL : stdout};
  sweep_stats st;
  if (!a->quiet)
    printf("sweep %s: %ld cases%s, base %s, %ld jobs\n", sw->name, sw->n_cases,
           a->shard_n > 1 ? " (this shard: every N-th)" : "", sw->base.path, jobs);
  long n_local = sw->n_cases > a->shard_i ? (sw->n_cases - a->shard_i + a->shard_n - 1) / a->shard_n : 0;
  if (n_local >= k_large_cases)
    fprintf(stderr, "mmcsim sweep: %ld cases to run in %ld threads%s\n", n_local, jobs,
            a->no_progress ? "" : "; progress below");
  fflush(stdout);
  int rc = sweep_execute(sw, &o, &st, e) == 0 ? CLI_EXIT_OK : cli_fail("sweep", e);
  if (rc == CLI_EXIT_OK && !st.stop_signal && a->shard_n == 1 && a->keep_logs && sw->n_env_cols &&
      draw_bands(sw, a->out_dir, e) != 0)
    rc = cli_fail("sweep", e);
  if (rc == CLI_EXIT_OK && st.stop_signal) {
    fprintf(stderr, "mmcsim sweep: interrupted by %s at case %ld: %ld of the shard's rows in %s\n",
            sim_signal_name(st.stop_signal), st.stop_case, st.n_written, st.csv_path);
    rc = sim_signal_exit_code(st.stop_signal);
  }
  return cli_outputs_end(rc, rc == CLI_EXIT_OK || rc > 128); /* rows kept: its files are whole */
}

int cli_cmd_sweep(int argc, char** argv) {
  sim_stop_on_signals(); /* first: a signal takes no more cases and keeps the finished rows */
  sweep_args a = {.jobs = sysconf(_SC_NPROCESSORS_ONLN), .shard_n = 1};
  if (a.jobs < 1) a.jobs = 1;
  a.files = calloc((size_t)argc + 1, sizeof *a.files);
  if (!a.files) return CLI_EXIT_FAIL;
  int rc = parse_args(argc, argv, &a);
  if (rc != 0) {
    free(a.files);
    return rc < 0 ? CLI_EXIT_OK : rc;
  }
  static sweep_spec sw; /* large (the base scenario); one per process */
  mmc_err e;
  mmc_err_clear(&e);
  if (a.path && sweep_load(a.path, &sw, &e) != 0) {
    free(a.files);
    return cli_fail("sweep", &e);
  }
  char def_out[SIM_NAME_MAX + 8], cmdline[2048];
  if (!a.out_dir) {
    snprintf(def_out, sizeof def_out, "out/%s", sw.name);
    a.out_dir = def_out;
  }
  cli_command_line(cmdline, sizeof cmdline, argc, argv);
  if (claim_out(&a, cmdline, &e) != 0) {
    rc = cli_outputs_end(cli_fail(a.merge ? "sweep --merge" : "sweep", &e), 0);
  } else if (a.merge) {
    char logs[MMC_FS_PATH_MAX];
    int ok = sweep_merge(a.path ? &sw : NULL, a.files, a.n_files, a.out_dir, a.quiet ? NULL : stdout, &e) == 0;
    if (ok && a.path && sw.n_env_cols && mmc_fs_path(logs, sizeof logs, "%s/logs", a.out_dir) == 0 &&
        mmc_fs_is_real_dir(logs)) /* the merge wrote the band (sweep_merge) */
      ok = draw_bands(&sw, a.out_dir, &e) == 0;
    rc = ok ? cli_outputs_end(CLI_EXIT_OK, 1) : cli_outputs_end(cli_fail("sweep --merge", &e), 0);
  } else {
    rc = run_sweep(&a, &sw, &e);
  }
  if (a.path) sweep_free(&sw);
  free(a.files);
  return rc;
}
