/* report_make: the experiments, the figures and the page of `mmcsim report` (report.h). */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <mujoco/mujoco.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "exp.h"
#include "mmc_frames.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_params.h"
#include "report_figs.h"
#include "report_html.h"

enum { k_strip_frames = 8, k_runs_max = 32, k_frames_lines_max = 4096, k_child_args_max = 24 };

/* A drawn figure must not be blank: luminance variance above that of a plot
 * with only a frame (a white 800x600 PNG with axes is ~150; tests/render uses 200
 * for frames).  A gnuplot figure with curves and text is well above 500. */
#define FIG_MIN_VARIANCE 200.0

/* What one report_make works with (allocated: the document and the paths are large). */
typedef struct report_state {
  const report_opts* o;
  report_outcome* out;
  const char* fps;  /* frames of a run with a camera */
  const char* size;
  const char* const* child_env; /* put in each mmcsim child's environment (report_spawn_env) */
  char p_data[PATH_MAX], p_an[PATH_MAX], p_fig[PATH_MAX], p_gp[PATH_MAX], p_fr[PATH_MAX];
  report_doc doc;
  char an_txt[PATH_MAX + 32];
  cJSON* analyze;
  cJSON* exp_json[k_runs_max];
  char exp_txt[k_runs_max][PATH_MAX + 64];
  const char* skipped[k_runs_max]; /* the runs left out by --quick */
  int n_skipped;
  char gp_version[128];
  char too_long[96]; /* the start of a path that did not fit ("": none) */
  /* one's own scenarios (o->own): run as the kinds' report runs are, a figure of each log */
  exp_report_run own_run[REPORT_OWN_MAX];
  char own_name[REPORT_OWN_MAX][64], own_title[REPORT_OWN_MAX][160], own_data[REPORT_OWN_MAX][96];
  char own_caption[REPORT_OWN_MAX][PATH_MAX + 160], own_needs[REPORT_OWN_MAX][PATH_MAX + 32];
  char own_label[REPORT_OWN_MAX][16];
  report_fig own_fig[REPORT_OWN_MAX];
  mmc_params own_params[REPORT_OWN_MAX]; /* each run's own (its JSON's params) */
} report_state;

/* snprintf for paths and messages: truncation is acceptable here (a clipped
 * message; paths are PATH_MAX-bounded), and the wrapper keeps gcc's
 * -Wformat-truncation quiet for it. */
static void spf(char* buf, size_t n, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
static void spf(char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, n, fmt, ap);
  va_end(ap);
}

/* A path: into buf when it fits in n and in MMC_FS_PATH_MAX (0), else -1, and the report fails with
 * "path too long" (report_make; check_opts refuses such a folder before anything is created, so this
 * is the guard behind it). */
static int pth(report_state* st, char* buf, size_t n, const char* fmt, ...) __attribute__((format(printf, 4, 5)));
static int pth(report_state* st, char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(buf, n, fmt, ap);
  va_end(ap);
  if (k >= 0 && (size_t)k < n && k < MMC_FS_PATH_MAX) return 0;
  if (!st->too_long[0]) snprintf(st->too_long, sizeof st->too_long, "%.64s", buf);
  buf[0] = '\0';
  return -1;
}

/* One progress line, "mmcsim report: ...", to o->progress (if any). */
static void say(const report_state* st, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
static void say(const report_state* st, const char* fmt, ...) {
  FILE* f = st->o->progress;
  if (!f) return;
  va_list ap;
  va_start(ap, fmt);
  fputs("mmcsim report: ", f);
  vfprintf(f, fmt, ap);
  fputc('\n', f);
  va_end(ap);
}

static cJSON* read_json(const char* path) {
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* o = text ? cJSON_Parse(text) : NULL;
  free(text);
  return o;
}

/* Up to k_strip_frames frames of DIR/frames.csv (header, then "file,t_s" lines), evenly spaced in index. */
static void load_strip(report_state* st, report_strip* sp, const char* frames_dir) {
  char path[PATH_MAX + 32], line[256], name[32];
  double t;
  sp->n = 0;
  if (pth(st, path, sizeof path, "%s/frames.csv", frames_dir) != 0) return;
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
        spf(sp->file[sp->n], sizeof sp->file[0], "%s", name);
        sp->t_s[sp->n++] = t;
      }
  }
  fclose(f);
}

static void params_from_json(const cJSON* j, mmc_params* p) {
  memset(p, 0, sizeof *p);
  const cJSON* it;
  cJSON_ArrayForEach(it, j) {
    int idx = mmc_param_find(it->string);
    if (idx >= 0 && cJSON_IsNumber(it)) mmc_param_set(p, idx, it->valuedouble);
  }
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
    spf(c->label, sizeof c->label, "%s", label);
    return 0;
  }
  say(st, "%s", e.msg);
  return -1;
}

/* A queue of n child processes run width at a time: start(st, ctx, i, c) starts the i-th into c
 * (0, or -1 when it could not be started, said), whichever ends first is reaped; rc[i] gets each
 * one's exit code (-1: not started, or not waited for).  The results are the caller's to take in
 * its own order, so that nothing depends on the finishing order. */
typedef int (*pool_start_fn)(report_state* st, void* ctx, int i, report_child* c);

static void pool_run(report_state* st, int n, int width, pool_start_fn start, void* ctx, int* rc) {
  report_child* cs = calloc((size_t)(n > 0 ? n : 1), sizeof *cs);
  int* running = calloc((size_t)(n > 0 ? n : 1), sizeof *running);
  report_child** live = calloc((size_t)(n > 0 ? n : 1), sizeof *live);
  int* idx = calloc((size_t)(n > 0 ? n : 1), sizeof *idx);
  for (int i = 0; i < n; i++) rc[i] = -1;
  if (!cs || !running || !live || !idx) {
    say(st, "out of memory for %d child processes", n);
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
      say(st, "%s", e.msg);
      for (int k = 0; k < m; k++) running[idx[k]] = 0;
      n_running = 0;
      continue;
    }
    running[idx[which]] = 0;
    n_running--;
    rc[idx[which]] = r;
    if (r < 0) say(st, "%s", e.msg);
    const report_child* c = &cs[idx[which]];
    if (c->label[0]) say(st, "done %s: exit %d, %.2f s wall, %.2f s CPU", c->label, r, c->wall_s, c->cpu_s);
  }
  free(cs);
  free(running);
  free(live);
  free(idx);
}

/* The report folder and its data, data/analyze, fig, gp and frames folders. */
static int make_dirs(report_state* st, mmc_err* e) {
  const char* out = st->o->out_dir;
  if (pth(st, st->p_data, sizeof st->p_data, "%s/data", out) |
      pth(st, st->p_an, sizeof st->p_an, "%s/data/analyze", out) | pth(st, st->p_fig, sizeof st->p_fig, "%s/fig", out) |
      pth(st, st->p_gp, sizeof st->p_gp, "%s/gp", out) | pth(st, st->p_fr, sizeof st->p_fr, "%s/frames", out))
    return mmc_err_set(e, MMC_ERR_INPUT, "report folder '%s...': path too long", st->too_long);
  const char* dirs[] = {out, st->p_data, st->p_an, st->p_fig, st->p_gp, st->p_fr};
  for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
    if (mmc_fs_mkdir_p(dirs[i]) != 0) /* the folder --out names cannot be used: a bad option */
      return mmc_err_set(e, MMC_ERR_INPUT, "cannot create '%s': %s", dirs[i], strerror(errno));
    if (i > 0 && !mmc_fs_is_real_dir(dirs[i])) /* a link there would send the report's files elsewhere */
      return mmc_err_set(e, MMC_ERR_INPUT,
                         "'%s' is a symbolic link: the report writes only into real folders below its --out "
                         "(remove the link or choose another folder)",
                         dirs[i]);
  }
  mmc_outdir_record_dir(st->p_an); /* analyze --plot-data's own folder (its files: its manifest) */
  return 0;
}

/* The page's provenance: command, versions, date, mode. */
static void doc_begin(report_state* st) {
  report_doc* d = &st->doc;
  d->command = st->o->command ? st->o->command : "";
  d->version = st->o->version ? st->o->version : "unknown";
  d->mujoco_version = mj_version();
  d->quick = st->o->quick;
  time_t now = time(NULL);
  struct tm tm;
  gmtime_r(&now, &tm);
  strftime(d->date_utc, sizeof d->date_utc, "%Y-%m-%d %H:%M:%S", &tm);
}

/* 1. the linear analysis: its table, JSON and plot data (two children, run in the experiments'
 * queue), then the parameters from its JSON. */
typedef struct an_paths {
  char json[PATH_MAX + 32], log[PATH_MAX + 32], log_json[PATH_MAX + 48];
  int ok; /* the paths fit */
} an_paths;

static void analyze_paths(report_state* st, an_paths* a) {
  a->ok = !(pth(st, st->an_txt, sizeof st->an_txt, "%s/analyze.txt", st->p_data) |
            pth(st, a->json, sizeof a->json, "%s/analyze.json", st->p_data) |
            pth(st, a->log, sizeof a->log, "%s/analyze.stderr.txt", st->p_data) |
            pth(st, a->log_json, sizeof a->log_json, "%s/analyze_json.stderr.txt", st->p_data));
}

/* analyze --plot-data (i = 0) or analyze --json (i = 1) started into c. */
static int analyze_start(report_state* st, const an_paths* a, int i, report_child* c) {
  if (!a->ok) return -1;
  /* --gazebo: the side by side G1 (its table, JSON presets and gazebo_steps.csv) */
  char* a1[] = {"analyze", "--gazebo", "--plot-data", st->p_an, NULL};
  char* a2[] = {"analyze", "--gazebo", "--json", NULL};
  if (i == 0) say(st, "analyze ...");
  return start_child(st, i == 0 ? a1 : a2, i == 0 ? st->an_txt : a->json, i == 0 ? a->log : a->log_json,
                     i == 0 ? "analyze --plot-data" : "analyze --json", c);
}

/* Their exit codes rc[0], rc[1]: the JSON and the parameters into the document. */
static void analyze_result(report_state* st, const an_paths* a, const int* rc) {
  if (!a->ok) return;
  if (rc[0] != 0 || rc[1] != 0) {
    say(st, "mmcsim analyze failed (see %s, %s)", a->log, a->log_json);
    st->out->failures++;
  }
  st->analyze = read_json(a->json);
  if (!st->analyze) {
    say(st, "no analysis JSON in %s", a->json);
    st->out->failures++;
  }
  st->doc.analyze = st->analyze;
  st->doc.analyze_txt = st->an_txt;
  params_from_json(st->analyze ? cJSON_GetObjectItemCaseSensitive(st->analyze, "params") : NULL, &st->doc.params);
}

/* The paths of one run: its scenario, output folder, JSON, stderr, frames, video. */
typedef struct run_paths {
  char scen[PATH_MAX + 64], out[PATH_MAX + 64], json[PATH_MAX + 64], log[PATH_MAX + 64], frames[PATH_MAX + 64],
      video[PATH_MAX + 64];
} run_paths;

static int run_paths_of(report_state* st, const exp_report_run* x, run_paths* p) {
  return pth(st, p->scen, sizeof p->scen, "%s/%s.yaml", st->o->scenarios_dir, x->scenario) |
         pth(st, p->out, sizeof p->out, "%s/%s", st->p_data, x->scenario) |
         pth(st, p->json, sizeof p->json, "%s/%s.json", st->p_data, x->scenario) |
         pth(st, p->log, sizeof p->log, "%s/%s.stderr.txt", st->p_data, x->scenario) |
         pth(st, p->frames, sizeof p->frames, "%s/%s", st->p_fr, x->scenario) |
         pth(st, p->video, sizeof p->video, "%s/%s.mp4", st->o->out_dir, x->scenario);
}

/* A run's own folders below the report's must be real folders, not links (what a child writes into
 * them would land elsewhere); they are recorded as the report's (util/mmc_outdir.h).  0, or -1 said. */
static int run_dirs_ok(report_state* st, const exp_report_run* x, const run_paths* p) {
  const char* dirs[] = {p->out, x->camera ? p->frames : NULL};
  for (int i = 0; i < 2; i++) {
    if (!dirs[i]) continue;
    struct stat lst;
    if (lstat(dirs[i], &lst) == 0 && !S_ISDIR(lst.st_mode)) {
      say(st, "%s: %s is not a folder (a link is never followed): left out", x->scenario, dirs[i]);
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
  st->exp_json[slot] = read_json(p->json);
  spf(st->exp_txt[slot], sizeof st->exp_txt[slot], "%s", p->log);
  if (!st->exp_json[slot]) {
    say(st, "%s: no JSON result (see %s)", x->scenario, p->log);
    st->out->failures++;
  }
  if (own >= 0) {
    report_own* w = &d->own[own];
    w->json = st->exp_json[slot];
    w->txt = st->exp_txt[slot];
    if (!w->json) spf(w->note, sizeof w->note, "no result: the run failed (see data/%s.stderr.txt)", x->scenario);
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
  if (own >= 0 && pth(st, j->p.scen, sizeof j->p.scen, "%s", st->o->own[own]) != 0) return 0;
  if (own >= 0) d->own[own].strip = -1;
  if (x->camera && d->n_strips < REPORT_STRIPS_MAX) {
    if (own >= 0) d->own[own].strip = d->n_strips;
    d->strips[d->n_strips].own = own >= 0;
    j->strip = &d->strips[d->n_strips++];
    spf(j->strip->title, sizeof j->strip->title, "%s", x->strip_title);
    spf(j->strip->dir_rel, sizeof j->strip->dir_rel, "frames/%s", x->scenario);
  }
  if (!mmc_fs_exists(j->p.scen)) {
    if (j->strip) spf(j->strip->missing, sizeof j->strip->missing, "needs scenarios/%s.yaml", x->scenario);
    say(st, "no %s: left out", j->p.scen);
    return 0;
  }
  if (st->o->quick && !x->in_quick) {
    st->skipped[st->n_skipped++] = x->scenario;
    if (j->strip) spf(j->strip->missing, sizeof j->strip->missing, "not run with --quick");
    say(st, "%s: not run with --quick", x->scenario);
    return 0;
  }
  return run_dirs_ok(st, x, &j->p) == 0;
}

/* The child of j started into c: 0, or -1 (said). */
static int run_start(report_state* st, const run_job* j, report_child* c) {
  char* args[20];
  run_paths p = j->p;
  run_args(st, j->x, &p, args);
  say(st, "run %s%s ...", p.scen, j->x->camera ? " with frames" : "");
  return start_child(st, args, p.json, p.log, j->x->scenario, c);
}

/* The paths of part k of j: its JSON (the child's stdout) and its stderr; 0, or -1 (too long). */
static int part_paths(report_state* st, const run_job* j, int k, char* json, size_t nj, char* log, size_t nl) {
  return pth(st, json, nj, "%s/" EXP_PART_FILE, j->parts_dir, k) |
         pth(st, log, nl, "%s/part_%d.stderr.txt", j->parts_dir, k);
}

/* Part k of j's run started into c (`mmcsim run SCEN --part K`): 0, or -1 (said). */
static int part_start(report_state* st, const run_job* j, int k, report_child* c) {
  char json[PATH_MAX + 128], log[PATH_MAX + 128], kt[16];
  if (part_paths(st, j, k, json, sizeof json, log, sizeof log) != 0) return -1;
  spf(kt, sizeof kt, "%d", k);
  char* args[] = {"run", (char*)j->p.scen, "--part", kt, NULL};
  say(st, "run %s part %d of %d ...", j->p.scen, k, j->n_parts);
  char label[128];
  spf(label, sizeof label, "%s part %d of %d", j->x->scenario, k, j->n_parts);
  return start_child(st, args, json, log, label, c);
}

/* The child that merges j's parts (`mmcsim run SCEN --out DIR --json --parts-from DIR.parts`): the
 * run's JSON, table, CSV and summary as one run makes them.  0, or -1 (said). */
static int merge_start(report_state* st, void* ctx, int i, report_child* c) {
  run_job* j = ((run_job**)ctx)[i];
  char* args[] = {"run", j->p.scen, "--out", j->p.out, "--json", "--parts-from", j->parts_dir, NULL};
  char label[128];
  spf(label, sizeof label, "%s: its %d parts merged", j->x->scenario, j->n_parts);
  return start_child(st, args, j->p.json, j->p.log, label, c);
}

/* The result of a run that has ended, into the document (in slot order). */
static void run_finish(report_state* st, run_job* j) {
  const exp_report_run* x = j->x;
  /* exit 1 = the run diverged (a result, e.g. a gain ramp's end), still reported */
  if (j->rc != 0 && j->rc != 1) {
    say(st, "%s failed (exit %d, see %s)", x->scenario, j->rc, j->p.log);
    st->out->failures++;
  }
  run_result(st, x, &j->p, j->slot, j->own);
  report_strip* strip = j->strip;
  if (!strip) return;
  load_strip(st, strip, j->p.frames);
  if (strip->n == 0)
    spf(strip->missing, sizeof strip->missing, "the run wrote no frames (see data/%s.stderr.txt)", x->scenario);
  if (!st->o->quick && mmc_fs_exists(j->p.video)) {
    spf(strip->video_rel, sizeof strip->video_rel, "%s.mp4", x->scenario);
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
  if (pth(st, j->scen, sizeof j->scen, "%s/%s.yaml", st->o->scenarios_dir, j->name) |
      pth(st, j->out, sizeof j->out, "%s/%s", st->p_data, j->name) |
      pth(st, j->log, sizeof j->log, "%s/%s.stderr.txt", st->p_data, j->name) |
      pth(st, j->csv, sizeof j->csv, "%s/%s/cases.csv", st->p_data, j->name))
    return 0;
  if (!mmc_fs_exists(j->scen)) {
    spf(w->note, sizeof w->note, "needs scenarios/%s.yaml", j->name);
    say(st, "no %s: left out", j->scen);
    return 0;
  }
  struct stat lst;
  if (lstat(j->out, &lst) == 0 && !S_ISDIR(lst.st_mode)) {
    say(st, "%s: %s is not a folder (a link is never followed): left out", j->name, j->out);
    st->out->failures++;
    return 0;
  }
  mmc_outdir_record_dir(j->out);
  return 1;
}

static int sweep_start(report_state* st, const sweep_job* j, report_child* c) {
  char* args[] = {"sweep", (char*)j->scen, "--jobs", "1", "--quiet", "--no-progress", "--out", (char*)j->out, NULL};
  say(st, "sweep %s ...", j->scen);
  char label[128];
  spf(label, sizeof label, "sweep %s", j->name);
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
  spf(out, n, "%.*s", (int)(m < n ? m : n - 1), line);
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
    say(st, "%s failed (exit %d, see %s)", j->name, j->rc, j->log);
    st->out->failures++;
    spf(w->note, sizeof w->note, "the sweep failed (see data/%s.stderr.txt)", j->name);
    return;
  }
  FILE* f = fopen(j->csv, "r");
  char line[2048], h[2048];
  if (!f || !fgets(h, sizeof h, f)) {
    if (f) fclose(f);
    spf(w->note, sizeof w->note, "no rows in data/%s/cases.csv", j->name);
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
      if (n > 0 && (pth(st, j->parts_dir, sizeof j->parts_dir, "%s/%s.parts", st->p_data, j->x->scenario) != 0 ||
                    (lstat(j->parts_dir, &lst) == 0 && !S_ISDIR(lst.st_mode)) || mmc_fs_mkdir_p(j->parts_dir) != 0)) {
        say(st, "%s: %s cannot be a folder of parts: run whole", j->x->scenario, j->parts_dir);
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
      say(st, "%s: part %d of %d failed (exit %d, see %s)", j->x->scenario, it->part, j->n_parts, rc[i], j->p.log);
    }
    if (j->rc == 0) todo[n++] = j;
  }
  int mrc[k_runs_max];
  pool_run(st, n, st->o->jobs, merge_start, todo, mrc);
  for (int k = 0; k < n; k++) todo[k]->rc = mrc[k];
}

/* 1 and 2. the linear analysis and the experiments on the simulation: the kinds' report runs
 * (exp/exp_kinds.c), then one's own scenarios, o->jobs children at a time, a run of a kind with
 * parts as a child per part and one that merges them; their results in the table's order. */
static void step_experiments(report_state* st) {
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
    say(st, "out of memory for the experiments' queue");
    st->out->failures++;
    q.n_todo = 0;
  } else {
    q.items[q.n_items++] = (exp_item){-1, 0, 0.0};
    q.items[q.n_items++] = (exp_item){-1, 1, 0.0};
    for (int k = 0; k < ns; k++) q.items[q.n_items++] = (exp_item){-2, q.sweep_todo[k], 0.0};
    for (int k = 0; k < q.n_todo; k++)
      if (!add_parts(st, &q, q.todo[k])) q.items[q.n_items++] = (exp_item){q.todo[k], -1, jobs[q.todo[k]].x->cost_s};
    order_items(&q, 2 + ns);
    pool_run(st, q.n_items, st->o->jobs, exp_start, &q, rc);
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

/* `gnuplot --version` into data/gnuplot_version.txt and the document. */
static void gnuplot_version(report_state* st) {
  char vpath[PATH_MAX + 32];
  char* va[] = {"gnuplot", "--version", NULL};
  if (pth(st, vpath, sizeof vpath, "%s/gnuplot_version.txt", st->p_data) == 0 &&
      report_exec(va, NULL, vpath, "/dev/null", NULL) == 0) {
    FILE* vf = fopen(vpath, "r");
    if (vf && fgets(st->gp_version, sizeof st->gp_version, vf)) st->gp_version[strcspn(st->gp_version, "\n")] = '\0';
    if (vf) fclose(vf);
  }
  st->doc.gnuplot_version = st->gp_version[0] ? st->gp_version : "not found";
}

/* A figure without its data: why, when --quick left its run out. */
static void fig_no_data(report_state* st, report_item* it) {
  it->status = REPORT_FIG_NO_DATA;
  for (int k = 0; k < st->n_skipped; k++) {
    char pre[128];
    spf(pre, sizeof pre, "data/%s/", st->skipped[k]);
    if (!strncmp(it->fig->data, pre, strlen(pre)))
      spf(it->note, sizeof it->note, "left out by --quick (scenarios/%s.yaml is there; the full report draws it)",
          st->skipped[k]);
  }
  st->out->figs_not_available++;
}

/* A figure to draw: its item and the parameters of its script. */
typedef struct fig_todo {
  report_item* it;
  const mmc_params* p;
} fig_todo;

enum { k_figs_todo_max = 32 + REPORT_OWN_MAX };
static const char* const k_fig_fmts[3] = {"png", "svg", "pdf"};

typedef struct fig_queue {
  fig_todo f[k_figs_todo_max];
  int n;
} fig_queue;

/* fig/<id>.<fmt> of the figure i / 3 in the format i % 3 (png, svg, pdf) from its script, by a gnuplot
 * child in the report folder (its stderr: gp/<id>.log, gp/<id>.<fmt>.log). */
static int fig_start(report_state* st, void* ctx, int i, report_child* c) {
  const fig_queue* q = ctx;
  const report_fig* fig = q->f[i / 3].it->fig;
  const char* fmt = k_fig_fmts[i % 3];
  char gp[PATH_MAX], def[32], path[PATH_MAX + 64], gplog[PATH_MAX + 64];
  spf(gp, sizeof gp, "gp/%s.gp", fig->id); /* relative to the report folder */
  spf(def, sizeof def, "fmt='%s'", fmt);
  if (pth(st, path, sizeof path, "%s/fig/%s.%s", st->o->out_dir, fig->id, fmt) |
      (i % 3 == 0 ? pth(st, gplog, sizeof gplog, "%s/gp/%s.log", st->o->out_dir, fig->id)
                  : pth(st, gplog, sizeof gplog, "%s/gp/%s.%s.log", st->o->out_dir, fig->id, fmt)))
    return -1;
  remove(path); /* gnuplot writes it anew (a link there removed, not followed) */
  char* ga[] = {"gnuplot", "-e", def, gp, NULL};
  mmc_err e;
  mmc_err_clear(&e);
  if (report_spawn(c, ga, st->o->out_dir, NULL, gplog, &e) == 0) {
    spf(c->label, sizeof c->label, "gnuplot fig/%s.%s", fig->id, fmt);
    return 0;
  }
  say(st, "%s", e.msg);
  return -1;
}

/* fig/<id>.<fmt> (svg, pdf) drawn by a child that exited rc: 1, or 0 with the note. */
static int fig_vector_ok(report_state* st, const report_fig* fig, const char* fmt, int rc, report_item* it) {
  char path[PATH_MAX + 64];
  struct stat sb;
  if (pth(st, path, sizeof path, "%s/fig/%s.%s", st->o->out_dir, fig->id, fmt) == 0 && rc == 0 &&
      stat(path, &sb) == 0 && sb.st_size > 0) {
    mmc_outdir_record(path);
    return 1;
  }
  spf(it->note, sizeof it->note, "fig/%s.%s not drawn (see gp/%s.%s.log)", fig->id, fmt, fig->id, fmt);
  return 0;
}

/* The figure's three children ended with rc[0..2]: the PNG there and not blank, then its SVG and PDF. */
static void fig_finish(report_state* st, report_item* it, const int* rc) {
  const report_fig* fig = it->fig;
  char png[PATH_MAX + 64];
  if (pth(st, png, sizeof png, "%s/fig/%s.png", st->o->out_dir, fig->id) != 0) return;
  double var = 0;
  if (rc[0] < 0) {
    spf(it->note, sizeof it->note, "gnuplot could not be run (see the report's messages)");
  } else if (rc[0] != 0) {
    spf(it->note, sizeof it->note, "gnuplot exit %d (see gp/%s.log)", rc[0], fig->id);
  } else if (!report_png_ok(png, FIG_MIN_VARIANCE, &var)) {
    spf(it->note, sizeof it->note, "fig/%s.png missing or blank (luminance variance %.1f)", fig->id, var);
  } else if (fig_vector_ok(st, fig, "svg", rc[1], it) && fig_vector_ok(st, fig, "pdf", rc[2], it)) {
    mmc_outdir_record(png); /* gnuplot's file, the report's */
    it->status = REPORT_FIG_DRAWN;
    st->out->figs_drawn++;
    return;
  }
  say(st, "%s: %s", fig->label, it->note);
  st->out->failures++;
}

/* Queue the figure of it (its script written with p first); without pngcairo, or when the script
 * cannot be written, it fails here. */
static void fig_queue_add(report_state* st, fig_queue* q, report_item* it, const mmc_params* p, int cairo) {
  it->status = REPORT_FIG_FAILED;
  mmc_err e;
  mmc_err_clear(&e);
  if (!cairo) {
    spf(it->note, sizeof it->note, "gnuplot with pngcairo is not installed");
  } else if (report_fig_script(st->o->out_dir, it->fig, p, &e) != 0) {
    spf(it->note, sizeof it->note, "%s", e.msg);
    st->out->failures++;
  } else if (q->n < k_figs_todo_max) {
    q->f[q->n++] = (fig_todo){it, p};
    return;
  }
  st->out->figs_failed++;
}

/* The figure of one's own scenario's log: the attitude with its references, the masses against
 * their stops (dl_m: the run's own). */
static const char k_own_script[] =
    "set multiplot layout 2,1 title 'attitude and moving masses'\n"
    "set xlabel 'time [s]'\nset key outside right top\nset ylabel 'angle [deg]'\n"
    "plot f using 't_s':'roll_ref_deg' w l lw 2 dt 2 lc rgb 'black' t 'roll reference', "
    "f using 't_s':'roll_deg' w l lw 2 lc 1 t 'roll', "
    "f using 't_s':'pitch_ref_deg' w l lw 2 dt 3 lc rgb 'gray40' t 'pitch reference', "
    "f using 't_s':'pitch_deg' w l lw 2 lc 2 t 'pitch'\n"
    "set ylabel 'mass position [cm]'\n"
    "plot f using 't_s':(100*column('mass1_m')) w l lw 1.5 lc 3 t 'mass x_1', "
    "f using 't_s':(100*column('mass2_m')) w l lw 1.5 lc 4 t 'mass y_2', "
    "f using 't_s':(100*column('mass3_m')) w l lw 1 dt 2 lc 6 t 'mass x_3', "
    "f using 't_s':(100*column('mass4_m')) w l lw 1 dt 2 lc 7 t 'mass y_4', "
    "100*dl_m w l dt 3 lc rgb 'black' t 'stops +-dl', -100*dl_m w l dt 3 lc rgb 'black' notitle\n"
    "unset multiplot\n";

/* One's own scenarios' figures queued: of each run that wrote a log, with its own parameters (its
 * JSON's). */
static void own_figures(report_state* st, fig_queue* q, int cairo) {
  for (int i = 0; i < st->doc.n_own; i++) {
    report_own* w = &st->doc.own[i];
    char data[PATH_MAX + 96];
    spf(st->own_data[i], sizeof st->own_data[i], "data/%s/log.csv", st->own_name[i]);
    if (!w->json || pth(st, data, sizeof data, "%s/%s", st->o->out_dir, st->own_data[i]) != 0 || !mmc_fs_exists(data))
      continue; /* no result, or a kind without a time series */
    spf(st->own_label[i], sizeof st->own_label[i], "Fig. S%d", i + 1);
    spf(st->own_caption[i], sizeof st->own_caption[i],
        "Your scenario %s: roll and pitch with their references (top), the four moving masses against their "
        "stops +-dl (bottom)",
        w->file);
    spf(st->own_needs[i], sizeof st->own_needs[i], "mmcsim run %s", w->file);
    st->own_fig[i] = (report_fig){.id = st->own_name[i], .label = st->own_label[i], .caption = st->own_caption[i],
                                  .needs = st->own_needs[i], .data = st->own_data[i], .width_px = 900,
                                  .height_px = 700, .script = k_own_script};
    w->fig.fig = &st->own_fig[i];
    params_from_json(cJSON_GetObjectItemCaseSensitive(w->json, "params"), &st->own_params[i]);
    fig_queue_add(st, q, &w->fig, &st->own_params[i], cairo);
  }
}

/* 3. the figures: every one of report_figs, drawn, without its data, or failed, then one's own
 * scenarios'; their gnuplot children (three formats each) o->jobs at a time. */
static void step_figures(report_state* st) {
  int nf = 0;
  const report_fig* figs = report_figs(&nf);
  int cairo = report_have_pngcairo();
  gnuplot_version(st);
  if (!cairo) {
    say(st, "gnuplot with the pngcairo terminal is not installed "
            "(Debian: gnuplot-nox; scripts/deps.sh installs it): no figures");
    st->out->failures++;
  }
  static fig_queue q;
  memset(&q, 0, sizeof q);
  report_doc* d = &st->doc;
  for (int i = 0; i < nf && d->n_figs < (int)(sizeof d->figs / sizeof d->figs[0]); i++) {
    report_item* it = &d->figs[d->n_figs++];
    it->fig = &figs[i];
    char data[PATH_MAX + 64];
    if (pth(st, data, sizeof data, "%s/%s", st->o->out_dir, figs[i].data) != 0 || !figs[i].script ||
        !mmc_fs_exists(data)) {
      fig_no_data(st, it);
      continue;
    }
    fig_queue_add(st, &q, it, &st->doc.params, cairo);
  }
  own_figures(st, &q, cairo);
  int rc[3 * k_figs_todo_max];
  pool_run(st, 3 * q.n, st->o->jobs, fig_start, &q, rc);
  for (int k = 0; k < q.n; k++) {
    fig_finish(st, q.f[k].it, &rc[3 * k]);
    if (q.f[k].it->status == REPORT_FIG_FAILED) st->out->figs_failed++;
  }
}

/* 4. the page, and the frames its strips show. */
static int step_page(report_state* st, mmc_err* e) {
  if (st->too_long[0]) return mmc_err_set(e, MMC_ERR_INPUT, "report folder: path too long ('%s...')", st->too_long);
  if (pth(st, st->out->index, sizeof st->out->index, "%s/index.html", st->o->out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "report folder '%s...': path too long", st->too_long);
  if (report_html_write(st->out->index, &st->doc, e) != 0) return -1;
  for (int s = 0; s < st->doc.n_strips; s++) st->out->frames += st->doc.strips[s].n;
  return 0;
}

/* What the report adds below its folder before a file's name: "frames/<the longest report
 * scenario>/" (data/<name>/ is shorter). */
static size_t sub_reserve(void) {
  size_t n = strlen("data/analyze/");
  for (int i = 0; i < exp_kind_count(); i++)
    for (int j = 0; j < EXP_REPORT_RUNS_MAX && exp_kind_at(i)->report[j].scenario; j++) {
      size_t k = strlen("frames/") + strlen(exp_kind_at(i)->report[j].scenario) + 1;
      if (k > n) n = k;
    }
  return n;
}

static int check_opts(const report_opts* o, mmc_err* e) {
  char err[600];
  if (!o->out_dir || !o->out_dir[0]) return mmc_err_set(e, MMC_ERR_INPUT, "no output folder given");
  if (mmc_fs_dir_fits(o->out_dir, sub_reserve(), "--out", err, sizeof err) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (!o->scenarios_dir || !o->scenarios_dir[0]) return mmc_err_set(e, MMC_ERR_INPUT, "no scenarios folder given");
  if (!o->self || !o->self[0]) return mmc_err_set(e, MMC_ERR_INPUT, "no mmcsim executable given to run the experiments");
  return 0;
}

/* One's own scenarios checked before anything is made: each loads (the loader's message, naming the
 * file, MMC_ERR_INPUT) and gets its folder name own_<stem> (the file's name without .yaml, other
 * characters than letters, digits, '-' and '_' made '_'); two of one name are refused.  Frames (the
 * chase camera) for a kind whose own report runs have a camera. */
static int own_check(report_state* st, mmc_err* e) {
  const report_opts* o = st->o;
  if (o->n_own > REPORT_OWN_MAX)
    return mmc_err_set(e, MMC_ERR_INPUT, "--scenario: at most %d files (got %d)", REPORT_OWN_MAX, o->n_own);
  sim_scenario* sc = o->n_own ? malloc(sizeof *sc) : NULL; /* large */
  if (o->n_own && !sc) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  int rc = 0;
  size_t reserve = 0;
  for (int i = 0; rc == 0 && i < o->n_own; i++) {
    const char* file = o->own[i] ? o->own[i] : "";
    if (!file[0]) {
      rc = mmc_err_set(e, MMC_ERR_INPUT, "--scenario: an empty file name");
      break;
    }
    if (exp_scenario_load(file, sc, e) != 0) {
      rc = -1;
      break;
    }
    const exp_kind* k = exp_kind_of(sc);
    int framed = 0;
    for (int j = 0; j < EXP_REPORT_RUNS_MAX && k->report[j].scenario; j++) framed |= k->report[j].camera != NULL;
    const char* base = strrchr(file, '/') ? strrchr(file, '/') + 1 : file;
    size_t n = strcspn(base, ".");
    if (n > 40) n = 40;
    char* name = st->own_name[i];
    spf(name, sizeof st->own_name[i], "own_%.*s", (int)n, base);
    for (char* c = name + 4; *c; c++)
      if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_'))
        *c = '_';
    for (int j = 0; j < i && rc == 0; j++)
      if (!strcmp(st->own_name[j], name))
        rc = mmc_err_set(e, MMC_ERR_INPUT, "--scenario %s and %s: both would be data/%s/ (rename one of the files)",
                         o->own[j], file, name);
    spf(st->own_title[i], sizeof st->own_title[i], "%s, chase camera", file);
    st->own_run[i] = (exp_report_run){.scenario = name, .camera = framed ? "chase" : NULL,
                                      .strip_title = st->own_title[i], .in_quick = 1};
    st->doc.own[i] = (report_own){.file = file, .name = name, .strip = -1};
    size_t k_res = strlen("frames/") + strlen(name) + 1;
    if (k_res > reserve) reserve = k_res;
  }
  free(sc);
  char err[600];
  if (rc == 0 && reserve && mmc_fs_dir_fits(o->out_dir, reserve, "--out", err, sizeof err) != 0)
    rc = mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (rc == 0) st->doc.n_own = o->n_own;
  return rc;
}

int report_make(const report_opts* o, report_outcome* out, mmc_err* e) {
  memset(out, 0, sizeof *out);
  if (check_opts(o, e) != 0) return -1;
  report_state* st = calloc(1, sizeof *st);
  if (!st) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  st->o = o;
  st->out = out;
  st->fps = o->quick ? REPORT_QUICK_FPS : REPORT_FULL_FPS;
  st->size = o->quick ? REPORT_QUICK_SIZE : REPORT_FULL_SIZE;
  /* Mesa's software renderer (llvmpipe) draws a run's frames with a thread per core of its own; with
   * o->jobs children at once that is o->jobs times too many threads on the cores, and measured 20 %
   * more CPU for the same report.  One thread each then, unless the caller's environment says. */
  static const char* const one_render_thread[] = {"LP_NUM_THREADS=1", NULL};
  st->child_env = o->jobs > 1 ? one_render_thread : NULL;
  int rc = own_check(st, e);
  if (rc == 0 && mmc_fs_mkdir_p(o->out_dir) != 0) /* the folder --out names cannot be used: a bad option */
    rc = mmc_err_set(e, MMC_ERR_INPUT, "cannot create '%s': %s", o->out_dir, strerror(errno));
  /* one report at a time in a folder; the caller releases it (mmc_outdir_release_all) */
  if (rc == 0) rc = mmc_outdir_claim(o->out_dir, NULL, o->command, e);
  if (rc == 0) rc = make_dirs(st, e);
  if (rc == 0) {
    doc_begin(st);
    step_experiments(st);
    mmc_outdir_prune(o->out_dir, "data/"); /* a previous report's data that this one did not make: */
    mmc_outdir_prune(o->out_dir, "frames/"); /* no figure or strip is drawn from it */
    step_figures(st);
    rc = step_page(st, e);
  }
  cJSON_Delete(st->analyze);
  for (int i = 0; i < k_runs_max; i++) cJSON_Delete(st->exp_json[i]);
  free(st);
  return rc;
}
