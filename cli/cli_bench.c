/* mmcsim bench [SCENARIO.yaml] [--repeat N] [--json] [--sweep SWEEP.yaml] [--jobs N] [--no-sweep]
 *              [--no-commands]
 *
 * Steps per second of the full pipeline (plugin callbacks, controllers every T_s,
 * logging to a CSV file) against bare mj_step of the same edited model with no
 * callbacks and no controller, the same number of steps.  The bare model starts
 * 10 km up and falls freely, so that neither run touches the ground (no contacts
 * in either).  Two bare baselines: level (the vehicle as loaded) and tilted
 * by 1 deg in roll and pitch, because MuJoCo's broadphase does more work per
 * step once the attitude is not exactly level (the flight is not).  The bare runs come first, before any plugin is attached in this
 * process, so MuJoCo's callback pointers are still unset for them.  Best of N:
 * the least disturbed by other load on the machine.
 *
 * Then (issue 8): the sweep's throughput with --jobs N against --jobs 1 on the
 * same sweep (default scenarios/sweep_bench.yaml, N = the online CPUs), the
 * per-case overhead of a sweep (model copy + edit + attach, the reset, and the
 * metrics and row text, against the case's own simulation loop), and the wall
 * time of `mmcsim analyze` and `mmcsim report --quick` run as child processes of
 * this executable. */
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
#include "mmc_units.h"
#include "cli.h"
#include "sim.h"
#include "sweep.h"


static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim bench [SCENARIO.yaml] [--repeat N] [--json] [--sweep SWEEP.yaml] [--jobs N]\n"
          "                    [--no-sweep] [--no-commands]\n"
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
          "processes.  --no-sweep, --no-commands skip those parts.\n");
}

/* [issue 8] Bare mj_step on the pipeline's own states.  A child process (forked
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

static int rec_hook(void* vctx, struct sim* s, double t_s, char* err, size_t errsz) {
  rec_ctx* c = vctx;
  (void)t_s, (void)err, (void)errsz;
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
  int rc = mmc_params_from_model(m, p, lerr, sizeof lerr);
  if (rc == 0 && sim_params_resolve(sc, p, NULL, 0, lerr, sizeof lerr) != 0) rc = -1;
  if (rc == 0 && sim_scenario_check_timing(sc, p->T_s, lerr, sizeof lerr) != 0) rc = -1;
  m->opt.timestep = sc->timestep_s;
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
    static sim_summary sum;
    char e2[512];
    int r = sim_fly_hooked(sc, NULL, 0, NULL, rec_hook, &c, &sum, e2, sizeof e2);
    _exit(r == 0 && !sum.diverged ? 0 : 1);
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
  sweep_stats st1;      /* the jobs-1 run with the best wall */
  double steps;             /* physics steps of one sweep */
} sweep_bench;

/* The sweep with jobs 1 and jobs N, alternating, best of `repeat` each. */
static double cpu_s(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
         1e-6 * (double)ru.ru_stime.tv_usec;
}

static int bench_sweep(sweep_bench* b, int repeat, char* err, size_t errsz) {
  static sweep_spec sw;
  if (sweep_load(b->path, &sw, err, errsz) != 0) return -1;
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
      sweep_opts o = {.jobs = pass ? b->jobs : 1, .shard_i = 0, .shard_n = 1, .out_dir = dir, .progress = 0,
                          .quiet = 1};
      sweep_stats st;
      double c0 = cpu_s();
      rc = sweep_execute(&sw, &o, &st, err, errsz);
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

int cli_cmd_bench(int argc, char** argv) {
  const char* path = NULL;
  int repeat = 5, json = 0, do_sweep = 1, do_cmds = 1;
  const char* sweep_path = NULL;
  long jobs = sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 2) jobs = 2;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      return CLI_EXIT_OK;
    } else if (!strcmp(argv[i], "--json")) {
      json = 1;
    } else if (!strcmp(argv[i], "--no-sweep")) {
      do_sweep = 0;
    } else if (!strcmp(argv[i], "--no-commands")) {
      do_cmds = 0;
    } else if (!strcmp(argv[i], "--sweep") && i + 1 < argc) {
      sweep_path = argv[++i];
    } else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
      char* end;
      jobs = strtol(argv[++i], &end, 10);
      if (*end || jobs < 2 || jobs > 1024) {
        fprintf(stderr, "mmcsim bench: --jobs expects 2..1024, got '%s'\n", argv[i]);
        return CLI_EXIT_USAGE;
      }
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      char* end;
      long n = strtol(argv[++i], &end, 10);
      if (*end || n < 1 || n > 100) {
        fprintf(stderr, "mmcsim bench: --repeat expects 1..100, got '%s'\n", argv[i]);
        return CLI_EXIT_USAGE;
      }
      repeat = (int)n;
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "mmcsim bench: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return CLI_EXIT_USAGE;
    } else if (!path) {
      path = argv[i];
    } else {
      usage(stderr);
      return CLI_EXIT_USAGE;
    }
  }
  static char def_path[1024];
  if (!path) {
    path = "scenarios/flight_steps.yaml";
    if (access(path, R_OK) != 0) {
      snprintf(def_path, sizeof def_path, "%s/scenarios/flight_steps.yaml", MMC_SOURCE_DIR);
      path = def_path;
    }
  }
  static sim_scenario sc;
  static sim_summary sum;
  char err[1024];
  if (sim_scenario_load(path, &sc, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim bench: %s\n", err);
    return CLI_EXIT_USAGE;
  }
  char dir[] = "/tmp/mmcsim_benchXXXXXX";
  if (!mkdtemp(dir)) {
    perror("mmcsim bench: mkdtemp");
    return CLI_EXIT_FAIL;
  }
  long steps = 0;
  /* all bare runs first (no plugin attached yet in this process, so MuJoCo's
   * callback pointers are unset), then the pipeline runs; best of N each,
   * which is the least disturbed by other load on the machine */
  double bare = INFINITY, tilted = INFINITY, full = INFINITY;
  for (int k = 0; k < repeat; k++) {
    double w, wt;
    if (bare_run(&sc, 0.0, &steps, &w, err, sizeof err) != 0 || bare_run(&sc, 1.0, &steps, &wt, err, sizeof err)) {
      fprintf(stderr, "mmcsim bench: %s\n", err);
      return CLI_EXIT_FAIL;
    }
    if (w < bare) bare = w;
    if (wt < tilted) tilted = wt;
  }
  long replay_steps = 0;
  double replay = NAN;
  if (bare_replay(&sc, repeat, &replay_steps, &replay, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim bench: note: no replay baseline: %s\n", err);
    replay = NAN;
  }
  for (int k = 0; k < repeat; k++) {
    if (sim_fly(&sc, NULL, 0, dir, &sum, err, sizeof err) != 0) {
      fprintf(stderr, "mmcsim bench: %s\n", err);
      return CLI_EXIT_FAIL;
    }
    if (sum.diverged) fprintf(stderr, "mmcsim bench: note: the run %s\n", sum.status);
    if (sum.wall_s < full) full = sum.wall_s;
    if (sum.physics_steps != steps)
      fprintf(stderr, "mmcsim bench: note: the pipeline took %ld steps, the bare run %ld\n", sum.physics_steps, steps);
  }
  char logp[1100];
  snprintf(logp, sizeof logp, "%s/log.csv", dir);
  remove(logp);
  rmdir(dir);

  /* [issue 8] the sweep: jobs N vs jobs 1, per-case overhead */
  sweep_bench sb;
  memset(&sb, 0, sizeof sb);
  static char def_sweep[1024];
  if (do_sweep) {
    if (!sweep_path) {
      sweep_path = "scenarios/sweep_bench.yaml";
      if (access(sweep_path, R_OK) != 0) {
        snprintf(def_sweep, sizeof def_sweep, "%s/scenarios/sweep_bench.yaml", MMC_SOURCE_DIR);
        sweep_path = def_sweep;
      }
    }
    sb.path = sweep_path;
    sb.jobs = (int)jobs;
    if (bench_sweep(&sb, repeat < 3 ? repeat : 3, err, sizeof err) != 0) {
      fprintf(stderr, "mmcsim bench: sweep: %s\n", err);
      return CLI_EXIT_FAIL;
    }
  }
  /* [issue 8] the commands end to end, as child processes of this executable */
  double analyze_s = NAN, report_s = NAN;
  int analyze_rc = -1, report_rc = -1;
  if (do_cmds) {
    char* a_args[] = {"mmcsim", "analyze", NULL};
    analyze_s = time_child(a_args, &analyze_rc);
    char rdir[] = "/tmp/mmcsim_bench_reportXXXXXX";
    if (mkdtemp(rdir)) {
      char* r_args[] = {"mmcsim", "report", "--quick", "--out", rdir, NULL};
      report_s = time_child(r_args, &report_rc);
      nftw(rdir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    }
  }
  double sweep_ratio = sb.wall1_s / sb.wallN_s;
  double n1 = (double)(sb.st1.n_run > 0 ? sb.st1.n_run : 1);
  double ovh_setup = sb.st1.sim_s > 0 ? sb.st1.setup_s / sb.st1.sim_s : NAN;
  double ovh_all = sb.st1.sim_s > 0 ? (sb.st1.case_s - sb.st1.sim_s) / sb.st1.sim_s : NAN;

  /* other load on the machine: the numbers mean little unless it is idle */
  char lbuf[64] = "";
  FILE* la = fopen("/proc/loadavg", "r");
  if (la) {
    if (!fgets(lbuf, sizeof lbuf, la)) lbuf[0] = '\0';
    fclose(la);
  }
  lbuf[strcspn(lbuf, "\n")] = '\0';

  double sim_s = steps * sc.timestep_s;
  double full_sps = sum.physics_steps / full, bare_sps = steps / bare, tilted_sps = steps / tilted;
  double ratio = full_sps / bare_sps, ratio_t = full_sps / tilted_sps;
  if (json) {
    cJSON* o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "scenario", sc.path);
    cJSON_AddNumberToObject(o, "physics_steps", (double)steps);
    cJSON_AddNumberToObject(o, "timestep_s", sc.timestep_s);
    cJSON_AddNumberToObject(o, "repeat", repeat);
    cJSON_AddNumberToObject(o, "pipeline_steps_per_s", full_sps);
    cJSON_AddNumberToObject(o, "bare_steps_per_s", bare_sps);
    cJSON_AddNumberToObject(o, "bare_tilted_steps_per_s", tilted_sps);
    cJSON_AddNumberToObject(o, "ratio", ratio);
    cJSON_AddNumberToObject(o, "ratio_tilted", ratio_t);
    if (isfinite(replay)) {
      cJSON_AddNumberToObject(o, "bare_replay_steps_per_s", replay_steps / replay);
      cJSON_AddNumberToObject(o, "ratio_replay", full_sps / (replay_steps / replay));
    }
    cJSON_AddNumberToObject(o, "pipeline_realtime_factor", sim_s / full);
    cJSON_AddNumberToObject(o, "bare_realtime_factor", sim_s / bare);
    cJSON_AddStringToObject(o, "loadavg", lbuf);
    if (do_sweep) {
      cJSON* w = cJSON_AddObjectToObject(o, "sweep");
      cJSON_AddStringToObject(w, "file", sb.path);
      cJSON_AddNumberToObject(w, "cases", (double)sb.n_cases);
      cJSON_AddNumberToObject(w, "physics_steps", sb.steps);
      cJSON_AddNumberToObject(w, "jobs", sb.jobs);
      cJSON_AddNumberToObject(w, "wall_jobs1_s", sb.wall1_s);
      cJSON_AddNumberToObject(w, "wall_jobsN_s", sb.wallN_s);
      cJSON_AddNumberToObject(w, "speedup", sweep_ratio);
      cJSON_AddNumberToObject(w, "cores_used_jobsN", sb.coresN);
      cJSON_AddNumberToObject(w, "cpu_jobs1_s", sb.cpu1_s);
      cJSON_AddNumberToObject(w, "cpu_jobsN_s", sb.cpuN_s);
      cJSON_AddNumberToObject(w, "parallel_efficiency", sb.cpu1_s / sb.cpuN_s);
      cJSON_AddNumberToObject(w, "setup_s_per_case", sb.st1.setup_s / n1);
      cJSON_AddNumberToObject(w, "sim_s_per_case", sb.st1.sim_s / n1);
      cJSON_AddNumberToObject(w, "post_s_per_case", sb.st1.post_s / n1);
      cJSON_AddNumberToObject(w, "overhead_setup", ovh_setup);
      cJSON_AddNumberToObject(w, "case_s_per_case", sb.st1.case_s / n1);
      cJSON_AddNumberToObject(w, "overhead_total", ovh_all);
    }
    if (do_cmds) {
      cJSON* c = cJSON_AddObjectToObject(o, "commands");
      if (analyze_rc == 0) cJSON_AddNumberToObject(c, "analyze_s", analyze_s); else cJSON_AddNullToObject(c, "analyze_s");
      if (report_rc == 0) cJSON_AddNumberToObject(c, "report_quick_s", report_s); else cJSON_AddNullToObject(c, "report_quick_s");
      cJSON_AddNumberToObject(c, "analyze_exit", analyze_rc);
      cJSON_AddNumberToObject(c, "report_quick_exit", report_rc);
    }
    char* s = cJSON_Print(o);
    if (s) printf("%s\n", s);
    free(s);
    cJSON_Delete(o);
  }
  {
    FILE* tf = json ? stderr : stdout; /* --json: the table on stderr, the JSON on stdout */
    fprintf(tf, "bench: %s, %ld physics steps of %g s (%.1f s simulated), best of %d\n", sc.path, steps, sc.timestep_s,
           sim_s, repeat);
    if (lbuf[0]) fprintf(tf, "  (load average at the end: %s; numbers are only meaningful on an idle machine)\n", lbuf);
    fprintf(tf, "  pipeline (plugin, controllers every %g s, CSV log): %10.0f steps/s  %7.1fx real time\n",
           sum.params.T_s, full_sps, sim_s / full);
    fprintf(tf, "  bare mj_step (same model, no callbacks):          %10.0f steps/s  %7.1fx real time\n", bare_sps,
           sim_s / bare);
    fprintf(tf, "  bare mj_step, attitude tilted 1 deg:               %10.0f steps/s  %7.1fx real time\n", tilted_sps,
           sim_s / tilted);
    if (isfinite(replay))
      fprintf(tf, "  bare mj_step on the flight's own states (replay):  %10.0f steps/s\n", replay_steps / replay);
    fprintf(tf, "  ratio pipeline / bare: %.3f level, %.3f tilted", ratio, ratio_t);
    if (isfinite(replay)) fprintf(tf, ", %.3f replay", full_sps / (replay_steps / replay));
    fprintf(tf, " (target >= 0.9)\n");
    fprintf(tf, "  (MuJoCo 2.2.2's broadphase costs more once the vehicle is not exactly level: its principal-axis\n"
           "   solve, mju_eig3, has nothing to do for a level symmetric vehicle; the tilted baseline does\n"
           "   the same work per step as a vehicle in flight)\n");
    if (do_sweep) {
      fprintf(tf, "sweep: %s, %ld cases, %.0f physics steps, best of %d\n", sb.path, sb.n_cases, sb.steps,
             repeat < 3 ? repeat : 3);
      fprintf(tf, "  --jobs 1: %.3f s  --jobs %d: %.3f s  speedup %.2fx (target >= 1.8 on 2 cores); the --jobs %d run\n"
             "  had %.2f cores (CPU time / wall: less than %d means other load took the rest)\n",
             sb.wall1_s, sb.jobs, sb.wallN_s, sweep_ratio, sb.jobs, sb.coresN, sb.jobs);
      fprintf(tf,
              "  CPU time (least of the repeats): --jobs 1 %.3f s, --jobs %d %.3f s: ratio %.3f (1 = threads add\n"
              "  no work; CPU time depends much less on other load than wall time does)\n",
              sb.cpu1_s, sb.jobs, sb.cpuN_s, sb.cpu1_s / sb.cpuN_s);
      fprintf(tf, "  per case (--jobs 1): model copy + edit + attach %.3f ms, simulation loop %.1f ms, metrics +\n"
             "  row %.3f ms, whole case (with the reset and the log rows' allocation) %.1f ms\n",
             1e3 * sb.st1.setup_s / n1, 1e3 * sb.st1.sim_s / n1, 1e3 * sb.st1.post_s / n1, 1e3 * sb.st1.case_s / n1);
      fprintf(tf, "  overhead vs the case's own simulation loop: all of it %.2f %% (target < 5 %%), of which model\n"
             "  copy + edit + attach %.2f %%\n",
             100 * ovh_all, 100 * ovh_setup);
    }
    if (do_cmds) {
      fprintf(tf, "commands (child processes, wall):\n");
      if (analyze_rc == 0)
        fprintf(tf, "  mmcsim analyze:         %.2f s\n", analyze_s);
      else
        fprintf(tf, "  mmcsim analyze:         failed (exit %d)\n", analyze_rc);
      if (report_rc == 0)
        fprintf(tf, "  mmcsim report --quick:  %.2f s\n", report_s);
      else
        fprintf(tf, "  mmcsim report --quick:  failed (exit %d)\n", report_rc);
    }
  }
  return CLI_EXIT_OK;
}
