/* mmcsim bench [SCENARIO.yaml] [--repeat N] [--json] [--sweep SWEEP.yaml] [--jobs N] [--no-sweep]
 *              [--no-commands] [--memory]
 *
 * Steps per second of the full pipeline (plugin callbacks, controllers every T_s,
 * logging to a CSV file) against bare mj_step of the same edited model with no
 * callbacks and no controller, the same number of steps.  The bare model starts
 * 10 km up and falls freely, so that neither run touches the ground (no contacts
 * in either).  Two bare baselines: level (the vehicle as loaded) and tilted
 * by 1 deg in roll and pitch, because MuJoCo's broadphase does more work per
 * step once the attitude is not exactly level (the flight is not).  The bare
 * runs come first, before any plugin is attached in this process, so MuJoCo's
 * callback pointers are still unset for them.  Best of N: the least disturbed
 * by other load on the machine.
 *
 * Then: the sweep's throughput with --jobs N against --jobs 1 on the
 * same sweep (default scenarios/sweep_bench.yaml, N = the online CPUs), the
 * per-case overhead of a sweep (model copy + edit + attach, the reset, and the
 * metrics and row text, against the case's own simulation loop), and the wall
 * time of `mmcsim analyze` and `mmcsim report --quick` run as child processes of
 * this executable.  --memory: the peak resident memory of the scenario flown for 100 s and for
 * 1e4 s (child processes, log to a file), which must not grow with the run's length. */
#define _XOPEN_SOURCE 700 /* nftw */
#define _DEFAULT_SOURCE   /* MAP_ANONYMOUS */
#include <cjson/cJSON.h>
#include <errno.h>
#include <ftw.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mmc_time.h"
#include "mmc_json.h"
#include "mmc_units.h"
#include "cli.h"
#include "mmc_parse.h"
#include "exp_flight.h"
#include "sim.h"
#include "sweep.h"


static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim bench [SCENARIO.yaml] [--repeat N] [--json] [--sweep SWEEP.yaml] [--jobs N]\n"
          "                    [--no-sweep] [--no-commands] [--memory]\n"
          "\n"
          "Measures, in one process, the speed of the full pipeline (plugin, controllers every T_s,\n"
          "CSV logging) on SCENARIO (default scenarios/flight_steps.yaml) against bare mj_step of\n"
          "the same model without callbacks or controller, for the same number of physics steps.\n"
          "Prints steps/s of both (the bare model level, and tilted 1 deg, which makes MuJoCo's\n"
          "broadphase do the work it does in flight), the ratios pipeline / bare (target >= 0.9)\n"
          "and the real-time factors, and a third baseline: bare mj_step replayed on the flight's own\n"
          "states (recorded every tick by a child process), MuJoCo's cost on exactly the states the\n"
          "pipeline stepped.  --repeat N: best of N runs of each (default 5).  --json: the numbers as JSON.\n"
          "\n"
          "Then: a sweep (default scenarios/sweep_bench.yaml) with --jobs N (default: the online CPUs)\n"
          "against --jobs 1, best of min(N, 3) each: throughput ratio (target >= 1.8 on 2 cores) and\n"
          "the per-case overhead, model copy + edit + attach + reset + metrics against the case's simulation\n"
          "(target < 5 %%); and the wall time of 'mmcsim analyze' and 'mmcsim report --quick' as child\n"
          "processes.  --no-sweep, --no-commands skip those parts.  --memory: the peak resident memory\n"
          "(RSS) of SCENARIO flown for 100 s and for 1e4 s, each a child process logging to a file (about\n"
          "80 s more; target: the long run within 1.5x of the short one).\n");
}

/* Bare mj_step on the pipeline's own states.  A child process (forked
 * before this process attaches any plugin, so the parent's MuJoCo callbacks stay
 * unset) flies the scenario and records qpos, qvel and act at every controller tick
 * (tick hook, after mj_step1) into shared memory.  The parent then, for each tick,
 * copies that state into a bare model's data and times the T_s / timestep_s plain
 * mj_step calls the pipeline made from it: MuJoCo's own cost on the very states of
 * the flight (attitude, rates, mass positions), without callbacks or controller. */
typedef struct rec_hdr {
  long n;     /* ticks recorded */
  int width;  /* nq + nv + na */
} rec_hdr;

typedef struct rec_ctx {
  rec_hdr* hdr;
  double* buf;
  long cap;
} rec_ctx;

static int rec_hook(void* vctx, const sim* s, double t_s, mmc_err* e) {
  rec_ctx* c = vctx;
  (void)t_s, (void)e;
  const mjModel* m = s->m;
  if (c->hdr->n >= c->cap || c->hdr->width != m->nq + m->nv + m->na) return 0;
  double* o = c->buf + c->hdr->n * c->hdr->width;
  memcpy(o, s->d->qpos, sizeof(double) * (size_t)m->nq);
  memcpy(o + m->nq, s->d->qvel, sizeof(double) * (size_t)m->nv);
  memcpy(o + m->nq + m->nv, s->d->act, sizeof(double) * (size_t)m->na);
  c->hdr->n++;
  return 0;
}

/* The scenario's model as the pipeline flies it, for the bare mj_step loops:
 * loaded (sim_load_model), the scenario's parameters (sim_params_resolve), the
 * timing checked, the physics step set and the model edited; *v its parts.
 * The model, or NULL with err. */
static mjModel* bench_model(const sim_scenario* sc, mmc_params* p, mmc_vehicle* v, char* err, size_t errsz) {
  char lerr[1024];
  mjModel* m = sim_load_model(sc->model_path, err, errsz);
  if (!m) return NULL;
  mmc_params base;
  mmc_err e;
  int rc = mmc_params_from_model(m, &base, lerr, sizeof lerr);
  if (rc == 0 && (sim_params_resolve(&base, sc, NULL, p, &e) != 0 || sim_scenario_check_timing(sc, p->T_s, &e) != 0)) {
    snprintf(lerr, sizeof lerr, "%s", e.msg);
    rc = -1;
  }
  m->opt.timestep = sc->timestep_s;
  if (sc->integrator != SIM_INTEGRATOR_MODEL) /* the scenario's integrator, as sim_open sets it */
    m->opt.integrator = sc->integrator == SIM_INTEGRATOR_RK4 ? mjINT_RK4 : mjINT_EULER;
  if (rc == 0) rc = mmc_model_apply(m, p, lerr, sizeof lerr);
  if (rc == 0) rc = mmc_vehicle_find(m, v, lerr, sizeof lerr);
  if (rc != 0) {
    snprintf(err, errsz, "%.400s: %.400s", sc->model_path, lerr);
    mj_deleteModel(m);
    return NULL;
  }
  return m;
}

/* Best wall of `repeat` replays; *steps the mj_step calls of one. */
static int bare_replay(const sim_scenario* sc, int repeat, long* steps, double* wall_s, char* err, size_t errsz) {
  mmc_params p;
  mmc_vehicle v;
  mjModel* m = bench_model(sc, &p, &v, err, errsz);
  if (!m) return -1;
  int spt = (int)floor(p.T_s / sc->timestep_s + 0.5);
  long cap = (long)floor(sc->duration_s / p.T_s + 1e-9) + 1;
  int width = m->nq + m->nv + m->na;
  size_t bytes = sizeof(rec_hdr) + 64 + sizeof(double) * (size_t)cap * (size_t)width;
  void* shm = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shm == MAP_FAILED) {
    snprintf(err, errsz, "mmap: %s", strerror(errno));
    mj_deleteModel(m);
    return -1;
  }
  rec_ctx c = {.hdr = shm, .buf = (double*)((char*)shm + 64), .cap = cap};
  c.hdr->n = 0;
  c.hdr->width = width;
  fflush(NULL);
  pid_t pid = fork();
  if (pid == 0) {
    mmc_err e2;
    sim_model mdl;
    sim_hooks hook = {.name = "bench recorder", .ctx = &c, .after_kinematics = rec_hook};
    exp_ctx x = {.sc = sc, .model = &mdl, .hooks = &hook, .n_hooks = 1};
    void* r = sim_model_load(&mdl, sc->model_path, sc->path, &e2) == 0 ? exp_result_run(exp_kind_of(sc), &x, &e2) : NULL;
    _exit(r && !((exp_flight_result*)r)->sum.diverged ? 0 : 1);
  }
  int st = 0;
  if (pid < 0 || waitpid(pid, &st, 0) != pid || !WIFEXITED(st) || WEXITSTATUS(st) != 0 || c.hdr->n < 2) {
    snprintf(err, errsz, "the recording run failed (or diverged)");
    munmap(shm, bytes);
    mj_deleteModel(m);
    return -1;
  }
  mjData* d = mj_makeData(m);
  *wall_s = INFINITY;
  *steps = (c.hdr->n - 1) * spt;
  for (int k = 0; k < repeat; k++) {
    mj_resetData(m, d);
    double t0 = mmc_now_s();
    for (long i = 0; i + 1 < c.hdr->n; i++) {
      const double* o = c.buf + i * width;
      memcpy(d->qpos, o, sizeof(double) * (size_t)m->nq);
      memcpy(d->qvel, o + m->nq, sizeof(double) * (size_t)m->nv);
      memcpy(d->act, o + m->nq + m->nv, sizeof(double) * (size_t)m->na);
      for (int j = 0; j < spt; j++) mj_step(m, d);
    }
    double w = mmc_now_s() - t0;
    if (w < *wall_s) *wall_s = w;
  }
  mj_deleteData(d);
  munmap(shm, bytes);
  mj_deleteModel(m);
  return 0;
}

/* rm -rf of a temporary directory we made */
static int rm_entry(const char* p, const struct stat* sb, int flag, struct FTW* ftw) {
  (void)sb, (void)flag, (void)ftw;
  return remove(p);
}

/* Wall seconds of this executable run with args (stdout and stderr to /dev/null);
 * *code: its exit code (-1 if it did not exit normally). */
static double time_child(char* const* args, int* code) {
  char exe[1024];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  *code = -1;
  if (n <= 0) return NAN;
  exe[n] = '\0';
  double t0 = mmc_now_s();
  pid_t pid = fork();
  if (pid < 0) return NAN;
  if (pid == 0) {
    FILE* nul = freopen("/dev/null", "w", stdout);
    FILE* nul2 = freopen("/dev/null", "w", stderr);
    (void)nul, (void)nul2;
    execv(exe, args);
    _exit(127);
  }
  int st;
  if (waitpid(pid, &st, 0) != pid) return NAN;
  double w = mmc_now_s() - t0;
  *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return w;
}

typedef struct sweep_bench {
  const char* path;
  long n_cases;
  int jobs;
  double wall1_s, wallN_s;  /* best of the repeats */
  double coresN;            /* CPU time / wall of the best jobs-N run: the cores it really had */
  double cpu1_s, cpuN_s;    /* least CPU time of a jobs-1 and a jobs-N run (work done, whatever the load) */
  sweep_stats st1;          /* the jobs-1 run with the best wall */
  double steps;             /* physics steps of one sweep */
} sweep_bench;

/* CPU time of this process so far (user + system), s. */
static double cpu_s(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
         1e-6 * (double)ru.ru_stime.tv_usec;
}

/* The sweep with jobs 1 and jobs N, alternating, best of `repeat` each. */
static int bench_sweep(sweep_bench* b, int repeat, char* err, size_t errsz) {
  static sweep_spec sw;
  mmc_err e;
  if (sweep_load(b->path, &sw, &e) != 0) {
    snprintf(err, errsz, "%s", e.msg);
    return -1;
  }
  b->n_cases = sw.n_cases;
  char dir[] = "/tmp/mmcsim_bench_sweepXXXXXX";
  if (!mkdtemp(dir)) {
    snprintf(err, errsz, "mkdtemp: %s", strerror(errno));
    sweep_free(&sw);
    return -1;
  }
  b->wall1_s = b->wallN_s = b->cpu1_s = b->cpuN_s = INFINITY;
  int rc = 0;
  for (int k = 0; k < repeat && rc == 0; k++) {
    for (int pass = 0; pass < 2 && rc == 0; pass++) {
      sweep_opts o = {.jobs = pass ? b->jobs : 1, .shard_i = 0, .shard_n = 1, .out_dir = dir};
      sweep_stats st;
      double c0 = cpu_s();
      rc = sweep_execute(&sw, &o, &st, &e);
      if (rc) snprintf(err, errsz, "%s", e.msg);
      double cpu = cpu_s() - c0, cores = cpu / st.wall_s;
      if (!pass && cpu < b->cpu1_s) b->cpu1_s = cpu;
      if (pass && cpu < b->cpuN_s) b->cpuN_s = cpu;
      if (rc) break;
      if (st.n_ok != st.n_run) fprintf(stderr, "mmcsim bench: note: %ld of %ld sweep cases not ok\n",
                                       st.n_run - st.n_ok, st.n_run);
      b->steps = st.physics_steps;
      if (!pass && st.wall_s < b->wall1_s) {
        b->wall1_s = st.wall_s;
        b->st1 = st;
      }
      if (pass && st.wall_s < b->wallN_s) {
        b->wallN_s = st.wall_s;
        b->coresN = cores;
      }
    }
  }
  nftw(dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  sweep_free(&sw);
  return rc;
}

/* Wall time of bare mj_step calls on the scenario's edited model, as many as
 * the pipeline takes: duration / T_s ticks of T_s / timestep_s steps (*steps). */
static int bare_run(const sim_scenario* sc, double tilt_deg, long* steps, double* wall_s, char* err,
                    size_t errsz) {
  mmc_params p;
  mmc_vehicle v;
  mjModel* m = bench_model(sc, &p, &v, err, errsz);
  if (!m) return -1;
  if (v.jnt_free < 0) {
    snprintf(err, errsz, "%.400s: no free joint", sc->model_path);
    mj_deleteModel(m);
    return -1;
  }
  mjData* d = mj_makeData(m);
  double* q = d->qpos + m->jnt_qposadr[v.jnt_free];
  q[2] = 1.0e4; /* free fall, never reaching the ground */
  double h = 0.5 * tilt_deg * MMC_PI / 180.0; /* roll = pitch = tilt (small-angle quat) */
  q[3] = cos(h) * cos(h);
  q[4] = sin(h) * cos(h);
  q[5] = cos(h) * sin(h);
  q[6] = -sin(h) * sin(h);
  mmc_state_set_rotors(d, &v, mmc_params_hover_omega(&p));
  mj_forward(m, d);
  *steps = (long)floor(sc->duration_s / p.T_s + 1e-9) * (long)floor(p.T_s / sc->timestep_s + 0.5);
  double t0 = mmc_now_s();
  for (long i = 0; i < *steps; i++) mj_step(m, d);
  *wall_s = mmc_now_s() - t0;
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}

/* ---------------- the command: options, measurements, output ---------------- */

typedef struct bench_args {
  const char* path;       /* the scenario (flown as the pipeline, and the bare runs' model) */
  const char* sweep_path; /* NULL: the default sweep */
  int repeat, json, do_sweep, do_cmds, do_memory;
  long jobs;              /* the sweep's jobs N */
} bench_args;

/* rel when it is readable from here, else the source tree's (buf). */
static const char* default_file(const char* rel, char* buf, size_t bufsz) {
  if (access(rel, R_OK) == 0) return rel;
  snprintf(buf, bufsz, "%s/%s", MMC_SOURCE_DIR, rel);
  return buf;
}

/* A number option in [lo, hi]; 0, or -1 with the message printed. */
static int parse_count(const char* opt, const char* text, long lo, long hi, long* v) {
  if (mmc_parse_long(text, lo, hi, v) != 0) {
    fprintf(stderr, "mmcsim bench: %s expects %ld..%ld, got '%s'\n", opt, lo, hi, text);
    return -1;
  }
  return 0;
}

/* argv into a; 1 to go on, else 0 with *code the exit code (--help, bad usage). */
static int bench_parse(int argc, char** argv, bench_args* a, int* code) {
  static char def_path[1024];
  *a = (bench_args){.repeat = 5, .do_sweep = 1, .do_cmds = 1, .jobs = sysconf(_SC_NPROCESSORS_ONLN)};
  if (a->jobs < 2) a->jobs = 2;
  *code = CLI_EXIT_USAGE;
  for (int i = 1; i < argc; i++) {
    long n;
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      *code = CLI_EXIT_OK;
      return 0;
    } else if (!strcmp(argv[i], "--json")) {
      a->json = 1;
    } else if (!strcmp(argv[i], "--no-sweep")) {
      a->do_sweep = 0;
    } else if (!strcmp(argv[i], "--no-commands")) {
      a->do_cmds = 0;
    } else if (!strcmp(argv[i], "--memory")) {
      a->do_memory = 1;
    } else if (!strcmp(argv[i], "--sweep") && i + 1 < argc) {
      a->sweep_path = argv[++i];
    } else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      if (parse_count("--jobs", argv[++i], 2, 1024, &a->jobs) != 0) return 0;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      if (parse_count("--repeat", argv[++i], 1, 100, &n) != 0) return 0;
      a->repeat = (int)n;
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "mmcsim bench: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return 0;
    } else if (!a->path) {
      a->path = argv[i];
    } else {
      usage(stderr);
      return 0;
    }
  }
  if (!a->path) a->path = default_file("scenarios/flight_steps.yaml", def_path, sizeof def_path);
  return 1;
}

/* Everything the bench measured. */
typedef struct bench_result {
  long steps;              /* physics steps of one bare run (the pipeline's number, when all is well) */
  double bare_s, tilted_s; /* best wall of the bare runs: level, tilted 1 deg */
  long replay_steps;       /* mj_step calls of one replay */
  double replay_s;         /* best wall of the replays (NAN: no replay baseline) */
  double full_s;           /* best wall of the pipeline runs */
  sim_summary sum;         /* the last pipeline run's summary */
  int sweep_repeat;        /* best of this many sweeps each */
  sweep_bench sb;          /* the sweep (zero when --no-sweep) */
  double analyze_s, report_s; /* wall of the commands (NAN: not run) */
  long rss_kb[2];          /* --memory: peak RSS of the 100 s and the 1e4 s run, kB (-1: failed) */
  double rss_wall_s[2];
  int analyze_rc, report_rc;  /* their exit codes (-1: not run, or did not exit) */
  char loadavg[64];        /* /proc/loadavg at the end ("" if unreadable) */
} bench_result;

/* The bare runs, level and tilted, best of repeat each.  They come first: no plugin is attached
 * in this process yet, so MuJoCo's callback pointers are unset for them. */
static int measure_bare(const sim_scenario* sc, int repeat, bench_result* r, char* err, size_t errsz) {
  r->bare_s = r->tilted_s = INFINITY;
  for (int k = 0; k < repeat; k++) {
    double w, wt;
    if (bare_run(sc, 0.0, &r->steps, &w, err, errsz) != 0 || bare_run(sc, 1.0, &r->steps, &wt, err, errsz))
      return -1;
    if (w < r->bare_s) r->bare_s = w;
    if (wt < r->tilted_s) r->tilted_s = wt;
  }
  return 0;
}

/* The replay baseline (a child process flies and records); without it, a note and NAN. */
static void measure_replay(const sim_scenario* sc, int repeat, bench_result* r) {
  char err[1024];
  r->replay_steps = 0;
  r->replay_s = NAN;
  if (bare_replay(sc, repeat, &r->replay_steps, &r->replay_s, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim bench: note: no replay baseline: %s\n", err);
    r->replay_s = NAN;
  }
}

/* The full pipeline (plugin, controllers, the CSV log into dir), best of repeat. */
static int measure_pipeline(const sim_scenario* sc, int repeat, const char* dir, bench_result* r, mmc_err* e) {
  r->full_s = INFINITY;
  for (int k = 0; k < repeat; k++) {
    if (exp_fly(sc, NULL, 0, dir, &r->sum, e) != 0) return -1;
    if (r->sum.diverged) fprintf(stderr, "mmcsim bench: note: the run %s\n", r->sum.status);
    if (r->sum.wall_s < r->full_s) r->full_s = r->sum.wall_s;
    if (r->sum.physics_steps != r->steps)
      fprintf(stderr, "mmcsim bench: note: the pipeline took %ld steps, the bare run %ld\n", r->sum.physics_steps,
              r->steps);
  }
  return 0;
}

/* The pipeline's log and its temporary directory. */
static void remove_log_dir(const char* dir) {
  char logp[1100];
  snprintf(logp, sizeof logp, "%s/log.csv", dir);
  remove(logp);
  rmdir(dir);
}

/* The sweep: jobs N vs jobs 1, per-case overhead; best of min(repeat, 3). */
static int measure_sweep(const bench_args* a, bench_result* r, char* err, size_t errsz) {
  static char def_sweep[1024];
  r->sweep_repeat = a->repeat < 3 ? a->repeat : 3;
  r->sb.path = a->sweep_path ? a->sweep_path : default_file("scenarios/sweep_bench.yaml", def_sweep, sizeof def_sweep);
  r->sb.jobs = (int)a->jobs;
  return bench_sweep(&r->sb, r->sweep_repeat, err, errsz);
}

/* Peak RSS (kB, from wait4) of a child process flying sc for duration_s with its log streamed into
 * a temporary directory; -1 if it failed or diverged. */
static long child_peak_rss_kb(const sim_scenario* sc, double duration_s, double* wall_s) {
  fflush(NULL);
  double t0 = mmc_now_s();
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    static sim_scenario c;
    static sim_summary sum;
    c = *sc;
    c.duration_s = duration_s;
    char dir[] = "/tmp/mmcsim_bench_memXXXXXX";
    mmc_err e;
    int rc = mkdtemp(dir) ? exp_fly(&c, NULL, 0, dir, &sum, &e) : -1;
    remove_log_dir(dir);
    _exit(rc == 0 && !sum.diverged ? 0 : 1);
  }
  int status = 0;
  struct rusage ru;
  if (wait4(pid, &status, 0, &ru) != pid) return -1;
  *wall_s = mmc_now_s() - t0;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? ru.ru_maxrss : -1; /* Linux: kB */
}

static void measure_memory(const sim_scenario* sc, bench_result* r) {
  static const double k_dur_s[2] = {100.0, 1.0e4};
  for (int i = 0; i < 2; i++) r->rss_kb[i] = child_peak_rss_kb(sc, k_dur_s[i], &r->rss_wall_s[i]);
}

/* The commands end to end, as child processes of this executable. */
static void measure_commands(bench_result* r) {
  char* a_args[] = {"mmcsim", "analyze", NULL};
  r->analyze_s = time_child(a_args, &r->analyze_rc);
  char rdir[] = "/tmp/mmcsim_bench_reportXXXXXX";
  if (mkdtemp(rdir)) {
    char* r_args[] = {"mmcsim", "report", "--quick", "--out", rdir, NULL};
    r->report_s = time_child(r_args, &r->report_rc);
    nftw(rdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  }
}

/* Other load on the machine: the numbers mean little unless it is idle. */
static void read_loadavg(char* buf, size_t n) {
  buf[0] = '\0';
  FILE* la = fopen("/proc/loadavg", "r");
  if (la) {
    if (!fgets(buf, (int)n, la)) buf[0] = '\0';
    fclose(la);
  }
  buf[strcspn(buf, "\n")] = '\0';
}

/* The numbers the table and the JSON show, derived from a bench_result. */
typedef struct bench_rates {
  double sim_s;                             /* simulated time of one run */
  double full_sps, bare_sps, tilted_sps;    /* steps/s */
  double ratio, ratio_t;                    /* pipeline / bare, level and tilted */
  int has_replay;
  double replay_sps, ratio_replay;          /* when has_replay */
  double sweep_ratio;                       /* wall jobs 1 / wall jobs N */
  double n1;                                /* cases of the best jobs-1 run (at least 1) */
  double ovh_setup, ovh_all;                /* overheads against the cases' own simulation loops */
} bench_rates;

static bench_rates bench_rates_of(const sim_scenario* sc, const bench_result* r) {
  bench_rates q;
  const sweep_bench* sb = &r->sb;
  q.sim_s = r->steps * sc->timestep_s;
  q.full_sps = r->sum.physics_steps / r->full_s;
  q.bare_sps = r->steps / r->bare_s;
  q.tilted_sps = r->steps / r->tilted_s;
  q.ratio = q.full_sps / q.bare_sps;
  q.ratio_t = q.full_sps / q.tilted_sps;
  q.has_replay = isfinite(r->replay_s);
  q.replay_sps = r->replay_steps / r->replay_s;
  q.ratio_replay = q.full_sps / (r->replay_steps / r->replay_s);
  q.sweep_ratio = sb->wall1_s / sb->wallN_s;
  q.n1 = (double)(sb->st1.n_run > 0 ? sb->st1.n_run : 1);
  q.ovh_setup = sb->st1.sim_s > 0 ? sb->st1.setup_s / sb->st1.sim_s : NAN;
  q.ovh_all = sb->st1.sim_s > 0 ? (sb->st1.case_s - sb->st1.sim_s) / sb->st1.sim_s : NAN;
  return q;
}

static void json_sweep(cJSON* o, const bench_result* r, const bench_rates* q) {
  const sweep_bench* sb = &r->sb;
  cJSON* w = cJSON_AddObjectToObject(o, "sweep");
  cJSON_AddStringToObject(w, "file", sb->path);
  cJSON_AddNumberToObject(w, "cases", (double)sb->n_cases);
  cJSON_AddNumberToObject(w, "physics_steps", sb->steps);
  cJSON_AddNumberToObject(w, "jobs", sb->jobs);
  cJSON_AddNumberToObject(w, "wall_jobs1_s", sb->wall1_s);
  cJSON_AddNumberToObject(w, "wall_jobsN_s", sb->wallN_s);
  cJSON_AddNumberToObject(w, "speedup", q->sweep_ratio);
  cJSON_AddNumberToObject(w, "cores_used_jobsN", sb->coresN);
  cJSON_AddNumberToObject(w, "cpu_jobs1_s", sb->cpu1_s);
  cJSON_AddNumberToObject(w, "cpu_jobsN_s", sb->cpuN_s);
  cJSON_AddNumberToObject(w, "parallel_efficiency", sb->cpu1_s / sb->cpuN_s);
  cJSON_AddNumberToObject(w, "setup_s_per_case", sb->st1.setup_s / q->n1);
  cJSON_AddNumberToObject(w, "sim_s_per_case", sb->st1.sim_s / q->n1);
  cJSON_AddNumberToObject(w, "post_s_per_case", sb->st1.post_s / q->n1);
  cJSON_AddNumberToObject(w, "overhead_setup", q->ovh_setup);
  cJSON_AddNumberToObject(w, "case_s_per_case", sb->st1.case_s / q->n1);
  cJSON_AddNumberToObject(w, "overhead_total", q->ovh_all);
}

static void json_commands(cJSON* o, const bench_result* r) {
  cJSON* c = cJSON_AddObjectToObject(o, "commands");
  if (r->analyze_rc == 0) cJSON_AddNumberToObject(c, "analyze_s", r->analyze_s);
  else cJSON_AddNullToObject(c, "analyze_s");
  if (r->report_rc == 0) cJSON_AddNumberToObject(c, "report_quick_s", r->report_s);
  else cJSON_AddNullToObject(c, "report_quick_s");
  cJSON_AddNumberToObject(c, "analyze_exit", r->analyze_rc);
  cJSON_AddNumberToObject(c, "report_quick_exit", r->report_rc);
}

/* --json: the numbers as one JSON document on stdout. */
static void print_json(const bench_args* a, const sim_scenario* sc, const bench_result* r, const bench_rates* q) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_stamp(o, "mmcsim.bench");
  cJSON_AddStringToObject(o, "scenario", sc->path);
  cJSON_AddNumberToObject(o, "physics_steps", (double)r->steps);
  cJSON_AddNumberToObject(o, "timestep_s", sc->timestep_s);
  cJSON_AddNumberToObject(o, "repeat", a->repeat);
  cJSON_AddNumberToObject(o, "pipeline_steps_per_s", q->full_sps);
  cJSON_AddNumberToObject(o, "bare_steps_per_s", q->bare_sps);
  cJSON_AddNumberToObject(o, "bare_tilted_steps_per_s", q->tilted_sps);
  cJSON_AddNumberToObject(o, "ratio", q->ratio);
  cJSON_AddNumberToObject(o, "ratio_tilted", q->ratio_t);
  if (q->has_replay) {
    cJSON_AddNumberToObject(o, "bare_replay_steps_per_s", q->replay_sps);
    cJSON_AddNumberToObject(o, "ratio_replay", q->ratio_replay);
  }
  cJSON_AddNumberToObject(o, "pipeline_realtime_factor", q->sim_s / r->full_s);
  cJSON_AddNumberToObject(o, "bare_realtime_factor", q->sim_s / r->bare_s);
  cJSON_AddStringToObject(o, "loadavg", r->loadavg);
  if (a->do_sweep) json_sweep(o, r, q);
  if (a->do_cmds) json_commands(o, r);
  if (a->do_memory) {
    cJSON* m = cJSON_AddObjectToObject(o, "memory");
    cJSON_AddNumberToObject(m, "peak_rss_100s_kb", (double)r->rss_kb[0]);
    cJSON_AddNumberToObject(m, "peak_rss_1e4s_kb", (double)r->rss_kb[1]);
    cJSON_AddNumberToObject(m, "ratio", r->rss_kb[0] > 0 && r->rss_kb[1] > 0 ? (double)r->rss_kb[1] / r->rss_kb[0] : NAN);
    cJSON_AddNumberToObject(m, "wall_100s_s", r->rss_wall_s[0]);
    cJSON_AddNumberToObject(m, "wall_1e4s_s", r->rss_wall_s[1]);
  }
  char* s = cJSON_Print(o);
  if (s) printf("%s\n", s);
  free(s);
  cJSON_Delete(o);
}

static void table_pipeline(FILE* tf, const bench_args* a, const sim_scenario* sc, const bench_result* r,
                           const bench_rates* q) {
  fprintf(tf, "bench: %s, %ld physics steps of %g s (%.1f s simulated), best of %d\n", sc->path, r->steps,
          sc->timestep_s, q->sim_s, a->repeat);
  if (r->loadavg[0])
    fprintf(tf, "  (load average at the end: %s; numbers are only meaningful on an idle machine)\n", r->loadavg);
  fprintf(tf, "  pipeline (plugin, controllers every %g s, CSV log): %10.0f steps/s  %7.1fx real time\n",
          r->sum.params.T_s, q->full_sps, q->sim_s / r->full_s);
  fprintf(tf, "  bare mj_step (same model, no callbacks):          %10.0f steps/s  %7.1fx real time\n", q->bare_sps,
          q->sim_s / r->bare_s);
  fprintf(tf, "  bare mj_step, attitude tilted 1 deg:               %10.0f steps/s  %7.1fx real time\n",
          q->tilted_sps, q->sim_s / r->tilted_s);
  if (q->has_replay)
    fprintf(tf, "  bare mj_step on the flight's own states (replay):  %10.0f steps/s\n", q->replay_sps);
  fprintf(tf, "  ratio pipeline / bare: %.3f level, %.3f tilted", q->ratio, q->ratio_t);
  if (q->has_replay) fprintf(tf, ", %.3f replay", q->ratio_replay);
  fprintf(tf, " (target >= 0.9)\n");
  fprintf(tf, "  (MuJoCo 2.2.2's broadphase costs more once the vehicle is not exactly level: its principal-axis\n"
              "   solve, mju_eig3, has nothing to do for a level symmetric vehicle; the tilted baseline does\n"
              "   the same work per step as a vehicle in flight)\n");
}

static void table_sweep(FILE* tf, const bench_result* r, const bench_rates* q) {
  const sweep_bench* sb = &r->sb;
  fprintf(tf, "sweep: %s, %ld cases, %.0f physics steps, best of %d\n", sb->path, sb->n_cases, sb->steps,
          r->sweep_repeat);
  fprintf(tf, "  --jobs 1: %.3f s  --jobs %d: %.3f s  speedup %.2fx (target >= 1.8 on 2 cores); the --jobs %d run\n"
              "  had %.2f cores (CPU time / wall: less than %d means other load took the rest)\n",
          sb->wall1_s, sb->jobs, sb->wallN_s, q->sweep_ratio, sb->jobs, sb->coresN, sb->jobs);
  fprintf(tf,
          "  CPU time (least of the repeats): --jobs 1 %.3f s, --jobs %d %.3f s: ratio %.3f (1 = threads add\n"
          "  no work; CPU time depends much less on other load than wall time does)\n",
          sb->cpu1_s, sb->jobs, sb->cpuN_s, sb->cpu1_s / sb->cpuN_s);
  fprintf(tf, "  per case (--jobs 1): model copy + edit + attach %.3f ms, simulation loop %.1f ms, metrics +\n"
              "  row %.3f ms, whole case (with the reset and the log rows' allocation) %.1f ms\n",
          1e3 * sb->st1.setup_s / q->n1, 1e3 * sb->st1.sim_s / q->n1, 1e3 * sb->st1.post_s / q->n1,
          1e3 * sb->st1.case_s / q->n1);
  fprintf(tf, "  overhead vs the case's own simulation loop: all of it %.2f %% (target < 5 %%), of which model\n"
              "  copy + edit + attach %.2f %%\n",
          100 * q->ovh_all, 100 * q->ovh_setup);
}

static void table_commands(FILE* tf, const bench_result* r) {
  fprintf(tf, "commands (child processes, wall):\n");
  if (r->analyze_rc == 0)
    fprintf(tf, "  mmcsim analyze:         %.2f s\n", r->analyze_s);
  else
    fprintf(tf, "  mmcsim analyze:         failed (exit %d)\n", r->analyze_rc);
  if (r->report_rc == 0)
    fprintf(tf, "  mmcsim report --quick:  %.2f s\n", r->report_s);
  else
    fprintf(tf, "  mmcsim report --quick:  failed (exit %d)\n", r->report_rc);
}

/* The table: on stdout, or on stderr with --json (the JSON has stdout). */
static void print_table(const bench_args* a, const sim_scenario* sc, const bench_result* r, const bench_rates* q) {
  FILE* tf = a->json ? stderr : stdout;
  table_pipeline(tf, a, sc, r, q);
  if (a->do_sweep) table_sweep(tf, r, q);
  if (a->do_cmds) table_commands(tf, r);
  if (a->do_memory) {
    fprintf(tf, "memory (child processes, log streamed to a file):\n");
    if (r->rss_kb[0] > 0 && r->rss_kb[1] > 0)
      fprintf(tf, "  peak RSS: 100 s flown %ld kB (%.1f s wall), 1e4 s flown %ld kB (%.1f s wall): ratio %.3f "
                  "(target <= 1.5)\n",
              r->rss_kb[0], r->rss_wall_s[0], r->rss_kb[1], r->rss_wall_s[1], (double)r->rss_kb[1] / r->rss_kb[0]);
    else
      fprintf(tf, "  failed: a run did not complete (%ld, %ld kB)\n", r->rss_kb[0], r->rss_kb[1]);
  }
}

/* The kinds that fly the scenario's schedule (exp_flight.h), the only ones the bench can time. */
static int flies_schedule(const exp_kind* k) {
  return k && (k == exp_kind_find("flight") || k == exp_kind_find("gimbal_steps"));
}

int cli_cmd_bench(int argc, char** argv) {
  bench_args a;
  int code;
  if (!bench_parse(argc, argv, &a, &code)) return code;
  static sim_scenario sc;
  static bench_result r;
  memset(&r, 0, sizeof r);
  r.analyze_s = r.report_s = NAN;
  r.analyze_rc = r.report_rc = -1;
  char err[1024];
  mmc_err e;
  if (exp_scenario_load(a.path, &sc, &e) != 0) return cli_fail("bench", &e);
  if (!flies_schedule(exp_kind_of(&sc))) {
    fprintf(stderr, "mmcsim bench: %s: kind %s: bench flies the schedule (kind flight or gimbal_steps)\n", a.path,
            sc.kind_name);
    return CLI_EXIT_USAGE;
  }
  char dir[] = "/tmp/mmcsim_benchXXXXXX";
  if (!mkdtemp(dir)) {
    perror("mmcsim bench: mkdtemp");
    return CLI_EXIT_FAIL;
  }
  /* all bare runs first (no plugin attached yet in this process, so MuJoCo's callback pointers are
   * unset), then the replay (its recording run is a child process), then the pipeline runs */
  if (measure_bare(&sc, a.repeat, &r, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim bench: %s\n", err);
    remove_log_dir(dir);
    return CLI_EXIT_FAIL;
  }
  measure_replay(&sc, a.repeat, &r);
  int prc = measure_pipeline(&sc, a.repeat, dir, &r, &e);
  remove_log_dir(dir);
  if (prc != 0) return cli_fail("bench", &e);
  if (a.do_sweep && measure_sweep(&a, &r, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim bench: sweep: %s\n", err);
    return CLI_EXIT_FAIL;
  }
  if (a.do_cmds) measure_commands(&r);
  if (a.do_memory) measure_memory(&sc, &r);
  read_loadavg(r.loadavg, sizeof r.loadavg);
  bench_rates q = bench_rates_of(&sc, &r);
  if (a.json) print_json(&a, &sc, &r, &q);
  print_table(&a, &sc, &r, &q);
  return CLI_EXIT_OK;
}
