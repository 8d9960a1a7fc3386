/* The experiments of report_make: the linear analysis, the kinds' report runs, their parts and
 * merges, the report's sweeps and one's own scenarios, as child processes o->jobs at a time (the
 * pool the figures use too), and their results into the document (report_state.h). */
#include "report_state.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "exp.h"
#include "mmc_frames.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"

enum { k_strip_frames = 8, k_frames_lines_max = 4096, k_child_args_max = 24 };

/* Up to k_strip_frames frames of DIR/frames.csv (header, then "file,t_s" lines), evenly spaced in index. */
static void load_strip(report_state* st, report_strip* sp, const char* frames_dir) {
  char path[PATH_MAX + 32], line[256], name[32];
  double t;
  sp->n = 0;
  if (report_pth(st, path, sizeof path, "%s/frames.csv", frames_dir) != 0) return;
  FILE* f = fopen(path, "r");
  if (!f) return;
  int n = 0;
  if (fgets(line, sizeof line, f))
    while (n < k_frames_lines_max && fgets(line, sizeof line, f)) n += sscanf(line, "%31[^,],%lf", name, &t) == 2;
  int want = n < k_strip_frames ? n : k_strip_frames;
  rewind(f);
  int i = 0; /* index of the frame line read last */
  if (!fgets(line, sizeof line, f)) want = 0;
  for (int k = 0; k < want; k++) {
    int pick = want > 1 ? (int)lround((double)k * (n - 1) / (want - 1)) : 0;
    while (i <= pick && fgets(line, sizeof line, f))
      if (sscanf(line, "%31[^,],%lf", name, &t) == 2 && i++ == pick) {
        report_spf(sp->file[sp->n], sizeof sp->file[0], "%s", name);
        sp->t_s[sp->n++] = t;
      }
  }
  fclose(f);
}

/* The argument vector of a child mmcsim with args (NULL-terminated). */
static void child_argv(const report_state* st, char* const* args, char** argv) {
  int n = 0;
  argv[n++] = (char*)st->o->self;
  for (; args[n - 1] && n < k_child_args_max - 1; n++) argv[n] = args[n - 1];
  argv[n] = NULL;
}

/* `mmcsim ARGS` started as c, its stdout to out and its stderr to log, label its name in the
 * progress lines: 0, or -1 (said). */
static int start_child(report_state* st, char* const* args, const char* out, const char* log, const char* label,
                       report_child* c) {
  char* argv[k_child_args_max];
  child_argv(st, args, argv);
  mmc_err e;
  mmc_err_clear(&e);
  if (report_spawn_env(c, argv, st->child_env, NULL, out, log, &e) == 0) {
    report_spf(c->label, sizeof c->label, "%s", label);
    return 0;
  }
  report_say(st, "%s", e.msg);
  return -1;
}

void report_pool_run(report_state* st, int n, int width, report_pool_start_fn start, void* ctx, int* rc) {
  report_child* cs = calloc((size_t)(n > 0 ? n : 1), sizeof *cs);
  int* running = calloc((size_t)(n > 0 ? n : 1), sizeof *running);
  report_child** live = calloc((size_t)(n > 0 ? n : 1), sizeof *live);
  int* idx = calloc((size_t)(n > 0 ? n : 1), sizeof *idx);
  for (int i = 0; i < n; i++) rc[i] = -1;
  if (!cs || !running || !live || !idx) {
    report_say(st, "out of memory for %d child processes", n);
    st->out->failures++;
    n = 0;
  }
  if (width < 1) width = 1;
  int next = 0, n_running = 0;
  while (next < n || n_running > 0) {
    if (next < n && n_running < width) {
      int i = next++;
      if (start(st, ctx, i, &cs[i]) == 0) running[i] = 1, n_running++;
      continue;
    }
    int m = 0;
    for (int i = 0; i < n; i++)
      if (running[i]) live[m] = &cs[i], idx[m++] = i;
    mmc_err e;
    mmc_err_clear(&e);
    int which = -1;
    int r = report_wait_any(live, m, &which, &e);
    if (which < 0) { /* nothing left to wait for */
      report_say(st, "%s", e.msg);
      for (int k = 0; k < m; k++) running[idx[k]] = 0;
      n_running = 0;
      continue;
    }
    running[idx[which]] = 0;
    n_running--;
    rc[idx[which]] = r;
    if (r < 0) report_say(st, "%s", e.msg);
    const report_child* c = &cs[idx[which]];
    if (c->label[0]) report_say(st, "done %s: exit %d, %.2f s wall, %.2f s CPU", c->label, r, c->wall_s, c->cpu_s);
  }
  free(cs);
  free(running);
  free(live);
  free(idx);
}

/* 1. the linear analysis: its table, JSON and plot data (two children, run in the experiments'
 * queue), then the parameters from its JSON. */
typedef struct an_paths {
  char json[PATH_MAX + 32], log[PATH_MAX + 32], log_json[PATH_MAX + 48];
  int ok; /* the paths fit */
} an_paths;

static void analyze_paths(report_state* st, an_paths* a) {
  a->ok = !(report_pth(st, st->an_txt, sizeof st->an_txt, "%s/analyze.txt", st->p_data) |
            report_pth(st, a->json, sizeof a->json, "%s/analyze.json", st->p_data) |
            report_pth(st, a->log, sizeof a->log, "%s/analyze.stderr.txt", st->p_data) |
            report_pth(st, a->log_json, sizeof a->log_json, "%s/analyze_json.stderr.txt", st->p_data));
}

/* analyze --plot-data (i = 0) or analyze --json (i = 1) started into c. */
static int analyze_start(report_state* st, const an_paths* a, int i, report_child* c) {
  if (!a->ok) return -1;
  /* --gazebo: the side by side G1 (its table, JSON presets and gazebo_steps.csv) */
  char* a1[] = {"analyze", "--gazebo", "--plot-data", st->p_an, NULL};
  char* a2[] = {"analyze", "--gazebo", "--json", NULL};
  if (i == 0) report_say(st, "analyze ...");
  return start_child(st, i == 0 ? a1 : a2, i == 0 ? st->an_txt : a->json, i == 0 ? a->log : a->log_json,
                     i == 0 ? "analyze --plot-data" : "analyze --json", c);
}

/* Their exit codes rc[0], rc[1]: the JSON and the parameters into the document. */
static void analyze_result(report_state* st, const an_paths* a, const int* rc) {
  if (!a->ok) return;
  if (rc[0] != 0 || rc[1] != 0) {
    report_say(st, "mmcsim analyze failed (see %s, %s)", a->log, a->log_json);
    st->out->failures++;
  }
  st->analyze = report_read_json(a->json);
  if (!st->analyze) {
    report_say(st, "no analysis JSON in %s", a->json);
    st->out->failures++;
  }
  st->doc.analyze = st->analyze;
  st->doc.analyze_txt = st->an_txt;
  report_params_from_json(st->analyze ? cJSON_GetObjectItemCaseSensitive(st->analyze, "params") : NULL,
                          &st->doc.params);
}

/* The paths of one run: its scenario, output folder, JSON, stderr, frames, video. */
typedef struct run_paths {
  char scen[PATH_MAX + 64], out[PATH_MAX + 64], json[PATH_MAX + 64], log[PATH_MAX + 64], frames[PATH_MAX + 64],
      video[PATH_MAX + 64];
} run_paths;

static int run_paths_of(report_state* st, const exp_report_run* x, run_paths* p) {
  return report_pth(st, p->scen, sizeof p->scen, "%s/%s.yaml", st->o->scenarios_dir, x->scenario) |
         report_pth(st, p->out, sizeof p->out, "%s/%s", st->p_data, x->scenario) |
         report_pth(st, p->json, sizeof p->json, "%s/%s.json", st->p_data, x->scenario) |
         report_pth(st, p->log, sizeof p->log, "%s/%s.stderr.txt", st->p_data, x->scenario) |
         report_pth(st, p->frames, sizeof p->frames, "%s/%s", st->p_fr, x->scenario) |
         report_pth(st, p->video, sizeof p->video, "%s/%s.mp4", st->o->out_dir, x->scenario);
}

/* A run's own folders below the report's must be real folders, not links (what a child writes into
 * them would land elsewhere); they are recorded as the report's (util/mmc_outdir.h).  0, or -1 said. */
static int run_dirs_ok(report_state* st, const exp_report_run* x, const run_paths* p) {
  const char* dirs[] = {p->out, x->camera ? p->frames : NULL};
  for (int i = 0; i < 2; i++) {
    if (!dirs[i]) continue;
    struct stat lst;
    if (lstat(dirs[i], &lst) == 0 && !S_ISDIR(lst.st_mode)) {
      report_say(st, "%s: %s is not a folder (a link is never followed): left out", x->scenario, dirs[i]);
      st->out->failures++;
      return -1;
    }
    mmc_outdir_record_dir(dirs[i]);
  }
  return 0;
}

/* `mmcsim run SCENARIO --out DIR --json`, with frames (and, in full, a video) when x has a camera. */
static void run_args(const report_state* st, const exp_report_run* x, run_paths* p, char** args) {
  int na = 0;
  args[na++] = "run";
  args[na++] = p->scen;
  args[na++] = "--out";
  args[na++] = p->out;
  args[na++] = "--json";
  if (x->camera) {
    args[na++] = "--frames";
    args[na++] = p->frames;
    args[na++] = "--fps";
    args[na++] = (char*)st->fps;
    args[na++] = "--size";
    args[na++] = (char*)st->size;
    args[na++] = "--camera";
    args[na++] = (char*)x->camera;
    if (!st->o->quick && mmc_video_available()) { /* a video: ffmpeg (scripts/deps.sh) */
      args[na++] = "--video";
      args[na++] = p->video;
    }
  }
  args[na] = NULL;
}

/* Its JSON result into the document (slot: the run's index; own: one's own scenario's index, or -1). */
static void run_result(report_state* st, const exp_report_run* x, const run_paths* p, int slot, int own) {
  report_doc* d = &st->doc;
  st->exp_json[slot] = report_read_json(p->json);
  report_spf(st->exp_txt[slot], sizeof st->exp_txt[slot], "%s", p->log);
  if (!st->exp_json[slot]) {
    report_say(st, "%s: no JSON result (see %s)", x->scenario, p->log);
    st->out->failures++;
  }
  if (own >= 0) {
    report_own* w = &d->own[own];
    w->json = st->exp_json[slot];
    w->txt = st->exp_txt[slot];
    if (!w->json)
      report_spf(w->note, sizeof w->note, "no result: the run failed (see data/%s.stderr.txt)", x->scenario);
  } else if (st->exp_json[slot] && d->n_exps < REPORT_EXPS_MAX) {
    d->exp_txt[d->n_exps] = st->exp_txt[slot];
    d->exp_name[d->n_exps] = x->scenario;
    d->exp_json[d->n_exps++] = st->exp_json[slot];
  }
}

/* One of the kinds' report runs, from its start to its result. */
typedef struct run_job {
  const exp_report_run* x;
  int slot;             /* its place in the kinds' table: the page's order, whatever the finishing order */
  int own;              /* one's own scenario's index (report_opts.own), -1: a kind's report run */
  run_paths p;
  report_strip* strip;  /* its frame strip (NULL: none) */
  int rc;               /* its exit code, -1 when it could not be run */
  int n_parts;          /* > 0: its kind runs in parts (exp.h), each a child, then one that merges them */
  char parts_dir[PATH_MAX + 80]; /* data/<name>.parts: the parts' JSON (part_<K>.json) and stderr */
} run_job;

/* scenarios/<name>.yaml (own >= 0: the file o->own[own]) as `mmcsim run` into data/<name>/ with its
 * JSON in data/<name>.json; a scenario that is not there is left out (the page says what it needs).
 * 1 when it is to be run. */
static int run_prepare(report_state* st, const exp_report_run* x, int slot, int own, run_job* j) {
  report_doc* d = &st->doc;
  memset(j, 0, sizeof *j);
  j->x = x;
  j->slot = slot;
  j->own = own;
  j->rc = -1;
  if (run_paths_of(st, x, &j->p) != 0) return 0;
  if (own >= 0 && report_pth(st, j->p.scen, sizeof j->p.scen, "%s", st->o->own[own]) != 0) return 0;
  if (own >= 0) d->own[own].strip = -1;
  if (x->camera && d->n_strips < REPORT_STRIPS_MAX) {
    if (own >= 0) d->own[own].strip = d->n_strips;
    d->strips[d->n_strips].own = own >= 0;
    j->strip = &d->strips[d->n_strips++];
    report_spf(j->strip->title, sizeof j->strip->title, "%s", x->strip_title);
    report_spf(j->strip->dir_rel, sizeof j->strip->dir_rel, "frames/%s", x->scenario);
  }
  if (!mmc_fs_exists(j->p.scen)) {
    if (j->strip) report_spf(j->strip->missing, sizeof j->strip->missing, "needs scenarios/%s.yaml", x->scenario);
    report_say(st, "no %s: left out", j->p.scen);
    return 0;
  }
  if (st->o->quick && !x->in_quick) {
    st->skipped[st->n_skipped++] = x->scenario;
    if (j->strip) report_spf(j->strip->missing, sizeof j->strip->missing, "not run with --quick");
    report_say(st, "%s: not run with --quick", x->scenario);
    return 0;
  }
  return run_dirs_ok(st, x, &j->p) == 0;
}

/* The child of j started into c: 0, or -1 (said). */
static int run_start(report_state* st, const run_job* j, report_child* c) {
  char* args[20];
  run_paths p = j->p;
  run_args(st, j->x, &p, args);
  report_say(st, "run %s%s ...", p.scen, j->x->camera ? " with frames" : "");
  return start_child(st, args, p.json, p.log, j->x->scenario, c);
}

/* The paths of part k of j: its JSON (the child's stdout) and its stderr; 0, or -1 (too long). */
static int part_paths(report_state* st, const run_job* j, int k, char* json, size_t nj, char* log, size_t nl) {
  return report_pth(st, json, nj, "%s/" EXP_PART_FILE, j->parts_dir, k) |
         report_pth(st, log, nl, "%s/part_%d.stderr.txt", j->parts_dir, k);
}

/* Part k of j's run started into c (`mmcsim run SCEN --part K`): 0, or -1 (said). */
static int part_start(report_state* st, const run_job* j, int k, report_child* c) {
  char json[PATH_MAX + 128], log[PATH_MAX + 128], kt[16];
  if (part_paths(st, j, k, json, sizeof json, log, sizeof log) != 0) return -1;
  report_spf(kt, sizeof kt, "%d", k);
  char* args[] = {"run", (char*)j->p.scen, "--part", kt, NULL};
  report_say(st, "run %s part %d of %d ...", j->p.scen, k, j->n_parts);
  char label[128];
  report_spf(label, sizeof label, "%s part %d of %d", j->x->scenario, k, j->n_parts);
  return start_child(st, args, json, log, label, c);
}

/* The child that merges j's parts (`mmcsim run SCEN --out DIR --json --parts-from DIR.parts`): the
 * run's JSON, table, CSV and summary as one run makes them.  0, or -1 (said). */
static int merge_start(report_state* st, void* ctx, int i, report_child* c) {
  run_job* j = ((run_job**)ctx)[i];
  char* args[] = {"run", j->p.scen, "--out", j->p.out, "--json", "--parts-from", j->parts_dir, NULL};
  char label[128];
  report_spf(label, sizeof label, "%s: its %d parts merged", j->x->scenario, j->n_parts);
  return start_child(st, args, j->p.json, j->p.log, label, c);
}

/* The result of a run that has ended, into the document (in slot order). */
static void run_finish(report_state* st, run_job* j) {
  const exp_report_run* x = j->x;
  /* exit 1 = the run diverged (a result, e.g. a gain ramp's end), still reported */
  if (j->rc != 0 && j->rc != 1) {
    report_say(st, "%s failed (exit %d, see %s)", x->scenario, j->rc, j->p.log);
    st->out->failures++;
  }
  run_result(st, x, &j->p, j->slot, j->own);
  report_strip* strip = j->strip;
  if (!strip) return;
  load_strip(st, strip, j->p.frames);
  if (strip->n == 0)
    report_spf(strip->missing, sizeof strip->missing, "the run wrote no frames (see data/%s.stderr.txt)", x->scenario);
  if (!st->o->quick && mmc_fs_exists(j->p.video)) {
    report_spf(strip->video_rel, sizeof strip->video_rel, "%s.mp4", x->scenario);
    mmc_outdir_record(j->p.video); /* written by the child, into this folder */
  }
}

/* The sweeps the report runs beside the kinds' runs (its section "Engine dynamics"):
 * scenarios/<name>.yaml as `mmcsim sweep --jobs 1 --quiet --no-progress --out data/<name>` (one
 * thread: the report's --jobs runs the children at once), its rows (data/<name>/cases.csv) a figure's
 * data and a table of the page (report_doc.sweep). */
static const char* const k_report_sweeps[REPORT_SWEEPS_MAX] = {"sweep_engine_lag_report"};

typedef struct sweep_job {
  const char* name;
  char scen[PATH_MAX + 64], out[PATH_MAX + 64], log[PATH_MAX + 64], csv[PATH_MAX + 80];
  int rc;
} sweep_job;

/* The paths of sweep k; 1 when its file is there and it is to be run. */
static int sweep_prepare(report_state* st, int k, sweep_job* j) {
  memset(j, 0, sizeof *j);
  j->name = k_report_sweeps[k];
  j->rc = -1;
  report_sweep* w = &st->doc.sweep[st->doc.n_sweeps++];
  w->name = j->name;
  if (report_pth(st, j->scen, sizeof j->scen, "%s/%s.yaml", st->o->scenarios_dir, j->name) |
      report_pth(st, j->out, sizeof j->out, "%s/%s", st->p_data, j->name) |
      report_pth(st, j->log, sizeof j->log, "%s/%s.stderr.txt", st->p_data, j->name) |
      report_pth(st, j->csv, sizeof j->csv, "%s/%s/cases.csv", st->p_data, j->name))
    return 0;
  if (!mmc_fs_exists(j->scen)) {
    report_spf(w->note, sizeof w->note, "needs scenarios/%s.yaml", j->name);
    report_say(st, "no %s: left out", j->scen);
    return 0;
  }
  struct stat lst;
  if (lstat(j->out, &lst) == 0 && !S_ISDIR(lst.st_mode)) {
    report_say(st, "%s: %s is not a folder (a link is never followed): left out", j->name, j->out);
    st->out->failures++;
    return 0;
  }
  mmc_outdir_record_dir(j->out);
  return 1;
}

static int sweep_start(report_state* st, const sweep_job* j, report_child* c) {
  char* args[] = {"sweep", (char*)j->scen, "--jobs", "1", "--quiet", "--no-progress", "--out", (char*)j->out, NULL};
  report_say(st, "sweep %s ...", j->scen);
  char label[128];
  report_spf(label, sizeof label, "sweep %s", j->name);
  return start_child(st, args, "/dev/null", j->log, label, c);
}

/* The index of column name in the header line h (comma-separated), or -1. */
static int csv_col(const char* h, const char* name) {
  size_t n = strlen(name);
  for (int k = 0; h && *h; k++) {
    size_t m = strcspn(h, ",\r\n");
    if (m == n && !strncmp(h, name, n)) return k;
    h += m;
    if (*h != ',') break;
    h++;
  }
  return -1;
}

/* Field k of the CSV line (no quotes before it) into out. */
static void csv_field(const char* line, int k, char* out, size_t n) {
  out[0] = '\0';
  for (int i = 0; i < k && line; i++) line = strchr(line, ',') ? strchr(line, ',') + 1 : NULL;
  if (!line || k < 0) return;
  size_t m = strcspn(line, ",\r\n");
  report_spf(out, n, "%.*s", (int)(m < n ? m : n - 1), line);
}

static double csv_num(const char* line, int k) {
  char f[64], *end;
  csv_field(line, k, f, sizeof f);
  double v = strtod(f, &end);
  return f[0] && !*end ? v : NAN;
}

/* Its rows into the page's table: controller, T_r, status, the simulated and the analytical critical
 * gain, their relative difference. */
static void sweep_finish(report_state* st, sweep_job* j, report_sweep* w) {
  if (j->rc != 0) {
    report_say(st, "%s failed (exit %d, see %s)", j->name, j->rc, j->log);
    st->out->failures++;
    report_spf(w->note, sizeof w->note, "the sweep failed (see data/%s.stderr.txt)", j->name);
    return;
  }
  FILE* f = fopen(j->csv, "r");
  char line[2048], h[2048];
  if (!f || !fgets(h, sizeof h, f)) {
    if (f) fclose(f);
    report_spf(w->note, sizeof w->note, "no rows in data/%s/cases.csv", j->name);
    st->out->failures++;
    return;
  }
  int c_ctl = csv_col(h, "controller"), c_tr = csv_col(h, "T_r"), c_st = csv_col(h, "status"),
      c_sim = csv_col(h, "kp_crit_sim"), c_ana = csv_col(h, "kp_crit_analytical"), c_rel = csv_col(h, "rel_diff");
  while (w->n < REPORT_SWEEP_ROWS_MAX && fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    report_sweep_row* r = &w->row[w->n++];
    csv_field(line, c_ctl, r->controller, sizeof r->controller);
    csv_field(line, c_st, r->status, sizeof r->status);
    r->T_r_s = csv_num(line, c_tr);
    r->kp_sim = csv_num(line, c_sim);
    r->kp_ana = csv_num(line, c_ana);
    r->rel_diff = csv_num(line, c_rel);
  }
  fclose(f);
  w->ran = 1;
}

/* A child of the experiments' queue: one of analyze's (job -1; part 0: --plot-data, 1: --json), a
 * sweep (job -2, part: its index), a run (part -1) or part `part` of a run; cost_s orders the runs
 * and parts, the costliest first. */
typedef struct exp_item {
  int job, part;
  double cost_s;
} exp_item;

/* The experiments' queue: analyze's two children, the sweeps, then the runs and parts to do. */
typedef struct exp_queue {
  an_paths an;
  sweep_job sweeps[REPORT_SWEEPS_MAX];
  int sweep_todo[REPORT_SWEEPS_MAX], n_sweep_todo;
  run_job* jobs;
  int todo[k_runs_max], n_todo;
  exp_item* items;
  int n_items;
} exp_queue;

static int exp_start(report_state* st, void* ctx, int i, report_child* c) {
  exp_queue* q = ctx;
  const exp_item* it = &q->items[i];
  if (it->job == -1) return analyze_start(st, &q->an, it->part, c);
  if (it->job == -2) return sweep_start(st, &q->sweeps[it->part], c);
  const run_job* j = &q->jobs[it->job];
  return it->part < 0 ? run_start(st, j, c) : part_start(st, j, it->part, c);
}

/* Whether j's kind runs in parts (exp.h): its scenario and model loaded here, the parts counted (a
 * scenario that does not load, or a count that fails, is run whole: the child says why), their costs
 * into the queue, data/<name>.parts made (a real folder, the report's).  The items added. */
static int add_parts(report_state* st, exp_queue* q, int job) {
  run_job* j = &q->jobs[job];
  sim_scenario* sc = malloc(sizeof *sc); /* large */
  mmc_err e;
  mmc_err_clear(&e);
  int n = 0;
  if (sc && exp_scenario_load(j->p.scen, sc, &e) == 0 && exp_kind_of(sc)->parts) {
    const exp_parts* ps = exp_kind_of(sc)->parts;
    sim_model mdl;
    if (sim_model_load(&mdl, sc->model_path, sc->path, &e) == 0) {
      exp_ctx c = {.sc = sc, .model = &mdl, .jobs = 1};
      n = ps->count(&c, &e);
      struct stat lst;
      if (n > 0 && (report_pth(st, j->parts_dir, sizeof j->parts_dir, "%s/%s.parts", st->p_data, j->x->scenario) != 0 ||
                    (lstat(j->parts_dir, &lst) == 0 && !S_ISDIR(lst.st_mode)) || mmc_fs_mkdir_p(j->parts_dir) != 0)) {
        report_say(st, "%s: %s cannot be a folder of parts: run whole", j->x->scenario, j->parts_dir);
        n = 0;
      }
      for (int k = 0; k < n; k++) q->items[q->n_items++] = (exp_item){job, k, ps->cost_s ? ps->cost_s(&c, k) : 0.0};
      sim_model_free(&mdl);
    }
  }
  free(sc);
  j->n_parts = n > 0 ? n : 0;
  if (j->n_parts) mmc_outdir_record_dir(j->parts_dir);
  return j->n_parts;
}

/* The queue's runs and parts (after analyze's two and the sweeps, items[0 .. head)) in the order they
 * start: the costliest first (ties: the table's order), so that no long one is left for the end. */
static void order_items(exp_queue* q, int head) {
  for (int k = head + 1; k < q->n_items; k++) {
    exp_item x = q->items[k];
    int i = k;
    for (; i > head && q->items[i - 1].cost_s < x.cost_s; i--) q->items[i] = q->items[i - 1];
    q->items[i] = x;
  }
}

/* The runs with parts whose parts all ended 0: merged by a child each (o->jobs at once); the others
 * fail with their first failed part.  Each job's rc. */
static void merge_parts(report_state* st, exp_queue* q, const int* rc) {
  run_job* todo[k_runs_max];
  int n = 0;
  for (int t = 0; t < q->n_todo; t++) {
    run_job* j = &q->jobs[q->todo[t]];
    if (!j->n_parts) continue;
    j->rc = 0;
    for (int i = 0; i < q->n_items && j->rc == 0; i++) {
      const exp_item* it = &q->items[i];
      if (it->job < 0 || &q->jobs[it->job] != j || rc[i] == 0) continue;
      j->rc = rc[i] != 0 ? rc[i] : -1;
      char json[PATH_MAX + 128];
      if (part_paths(st, j, it->part, json, sizeof json, j->p.log, sizeof j->p.log) != 0) j->p.log[0] = '\0';
      report_say(st, "%s: part %d of %d failed (exit %d, see %s)", j->x->scenario, it->part, j->n_parts, rc[i],
                 j->p.log);
    }
    if (j->rc == 0) todo[n++] = j;
  }
  int mrc[k_runs_max];
  report_pool_run(st, n, st->o->jobs, merge_start, todo, mrc);
  for (int k = 0; k < n; k++) todo[k]->rc = mrc[k];
}

void report_step_experiments(report_state* st) {
  static run_job jobs[k_runs_max];
  static exp_queue q;
  memset(&q, 0, sizeof q);
  q.jobs = jobs;
  analyze_paths(st, &q.an);
  int n = 0;
  for (int i = 0; i < exp_kind_count(); i++)
    for (int j = 0; j < EXP_REPORT_RUNS_MAX && exp_kind_at(i)->report[j].scenario && n < k_runs_max; j++, n++)
      if (run_prepare(st, &exp_kind_at(i)->report[j], n, -1, &jobs[n])) q.todo[q.n_todo++] = n;
  for (int i = 0; i < st->doc.n_own && n < k_runs_max; i++, n++)
    if (run_prepare(st, &st->own_run[i], n, i, &jobs[n])) q.todo[q.n_todo++] = n;
  for (int k = 0; k < REPORT_SWEEPS_MAX && k_report_sweeps[k]; k++)
    if (sweep_prepare(st, k, &q.sweeps[k])) q.sweep_todo[q.n_sweep_todo++] = k;
  int ns = q.n_sweep_todo;
  size_t cap = 2 + (size_t)ns + (size_t)q.n_todo * EXP_PARTS_MAX;
  q.items = malloc(cap * sizeof *q.items);
  int* rc = malloc(cap * sizeof *rc);
  if (!q.items || !rc) {
    report_say(st, "out of memory for the experiments' queue");
    st->out->failures++;
    q.n_todo = 0;
  } else {
    q.items[q.n_items++] = (exp_item){-1, 0, 0.0};
    q.items[q.n_items++] = (exp_item){-1, 1, 0.0};
    for (int k = 0; k < ns; k++) q.items[q.n_items++] = (exp_item){-2, q.sweep_todo[k], 0.0};
    for (int k = 0; k < q.n_todo; k++)
      if (!add_parts(st, &q, q.todo[k])) q.items[q.n_items++] = (exp_item){q.todo[k], -1, jobs[q.todo[k]].x->cost_s};
    order_items(&q, 2 + ns);
    report_pool_run(st, q.n_items, st->o->jobs, exp_start, &q, rc);
    analyze_result(st, &q.an, rc);
    for (int i = 2; i < q.n_items; i++) {
      const exp_item* it = &q.items[i];
      if (it->job == -2) {
        q.sweeps[it->part].rc = rc[i];
        sweep_finish(st, &q.sweeps[it->part], &st->doc.sweep[it->part]);
      } else if (it->job >= 0 && it->part < 0) {
        jobs[it->job].rc = rc[i];
      }
    }
    merge_parts(st, &q, rc);
  }
  for (int k = 0; k < q.n_todo; k++) run_finish(st, &jobs[q.todo[k]]);
  free(q.items);
  free(rc);
}
