/* report_make: the experiments, the figures and the page of `mmcsim report` (report.h). */
#include "report.h"

#include <errno.h>
#include <mujoco/mujoco.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "exp.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_params.h"
#include "report_figs.h"
#include "report_html.h"
#include "report_state.h"

/* A drawn figure must not be blank: luminance variance above that of a plot
 * with only a frame (a white 800x600 PNG with axes is ~150; tests/render uses 200
 * for frames).  A gnuplot figure with curves and text is well above 500. */
#define FIG_MIN_VARIANCE 200.0

/* The helpers of report_state.h. */
void report_spf(char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, n, fmt, ap);
  va_end(ap);
}

int report_pth(report_state* st, char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(buf, n, fmt, ap);
  va_end(ap);
  if (k >= 0 && (size_t)k < n && k < MMC_FS_PATH_MAX) return 0;
  if (!st->too_long[0]) snprintf(st->too_long, sizeof st->too_long, "%.64s", buf);
  buf[0] = '\0';
  return -1;
}

void report_say(const report_state* st, const char* fmt, ...) {
  FILE* f = st->o->progress;
  if (!f) return;
  va_list ap;
  va_start(ap, fmt);
  fputs("mmcsim report: ", f);
  vfprintf(f, fmt, ap);
  fputc('\n', f);
  va_end(ap);
}

cJSON* report_read_json(const char* path) {
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* o = text ? cJSON_Parse(text) : NULL;
  free(text);
  return o;
}

void report_params_from_json(const cJSON* j, mmc_params* p) {
  memset(p, 0, sizeof *p);
  const cJSON* it;
  cJSON_ArrayForEach(it, j) {
    int idx = mmc_param_find(it->string);
    if (idx >= 0 && cJSON_IsNumber(it)) mmc_param_set(p, idx, it->valuedouble);
  }
}

/* The report folder and its data, data/analyze, fig, gp and frames folders. */
static int make_dirs(report_state* st, mmc_err* e) {
  const char* out = st->o->out_dir;
  if (report_pth(st, st->p_data, sizeof st->p_data, "%s/data", out) |
      report_pth(st, st->p_an, sizeof st->p_an, "%s/data/analyze", out) |
      report_pth(st, st->p_fig, sizeof st->p_fig, "%s/fig", out) |
      report_pth(st, st->p_gp, sizeof st->p_gp, "%s/gp", out) |
      report_pth(st, st->p_fr, sizeof st->p_fr, "%s/frames", out))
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

/* `gnuplot --version` into data/gnuplot_version.txt and the document. */
static void gnuplot_version(report_state* st) {
  char vpath[PATH_MAX + 32];
  char* va[] = {"gnuplot", "--version", NULL};
  if (report_pth(st, vpath, sizeof vpath, "%s/gnuplot_version.txt", st->p_data) == 0 &&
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
    report_spf(pre, sizeof pre, "data/%s/", st->skipped[k]);
    if (!strncmp(it->fig->data, pre, strlen(pre)))
      report_spf(it->note, sizeof it->note,
                 "left out by --quick (scenarios/%s.yaml is there; the full report draws it)", st->skipped[k]);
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
  report_spf(gp, sizeof gp, "gp/%s.gp", fig->id); /* relative to the report folder */
  report_spf(def, sizeof def, "fmt='%s'", fmt);
  if (report_pth(st, path, sizeof path, "%s/fig/%s.%s", st->o->out_dir, fig->id, fmt) |
      (i % 3 == 0 ? report_pth(st, gplog, sizeof gplog, "%s/gp/%s.log", st->o->out_dir, fig->id)
                  : report_pth(st, gplog, sizeof gplog, "%s/gp/%s.%s.log", st->o->out_dir, fig->id, fmt)))
    return -1;
  remove(path); /* gnuplot writes it anew (a link there removed, not followed) */
  char* ga[] = {"gnuplot", "-e", def, gp, NULL};
  mmc_err e;
  mmc_err_clear(&e);
  if (report_spawn(c, ga, st->o->out_dir, NULL, gplog, &e) == 0) {
    report_spf(c->label, sizeof c->label, "gnuplot fig/%s.%s", fig->id, fmt);
    return 0;
  }
  report_say(st, "%s", e.msg);
  return -1;
}

/* fig/<id>.<fmt> (svg, pdf) drawn by a child that exited rc: 1, or 0 with the note. */
static int fig_vector_ok(report_state* st, const report_fig* fig, const char* fmt, int rc, report_item* it) {
  char path[PATH_MAX + 64];
  struct stat sb;
  if (report_pth(st, path, sizeof path, "%s/fig/%s.%s", st->o->out_dir, fig->id, fmt) == 0 && rc == 0 &&
      stat(path, &sb) == 0 && sb.st_size > 0) {
    mmc_outdir_record(path);
    return 1;
  }
  report_spf(it->note, sizeof it->note, "fig/%s.%s not drawn (see gp/%s.%s.log)", fig->id, fmt, fig->id, fmt);
  return 0;
}

/* The figure's three children ended with rc[0..2]: the PNG there and not blank, then its SVG and PDF. */
static void fig_finish(report_state* st, report_item* it, const int* rc) {
  const report_fig* fig = it->fig;
  char png[PATH_MAX + 64];
  if (report_pth(st, png, sizeof png, "%s/fig/%s.png", st->o->out_dir, fig->id) != 0) return;
  double var = 0;
  if (rc[0] < 0) {
    report_spf(it->note, sizeof it->note, "gnuplot could not be run (see the report's messages)");
  } else if (rc[0] != 0) {
    report_spf(it->note, sizeof it->note, "gnuplot exit %d (see gp/%s.log)", rc[0], fig->id);
  } else if (!report_png_ok(png, FIG_MIN_VARIANCE, &var)) {
    report_spf(it->note, sizeof it->note, "fig/%s.png missing or blank (luminance variance %.1f)", fig->id, var);
  } else if (fig_vector_ok(st, fig, "svg", rc[1], it) && fig_vector_ok(st, fig, "pdf", rc[2], it)) {
    mmc_outdir_record(png); /* gnuplot's file, the report's */
    it->status = REPORT_FIG_DRAWN;
    st->out->figs_drawn++;
    return;
  }
  report_say(st, "%s: %s", fig->label, it->note);
  st->out->failures++;
}

/* Queue the figure of it (its script written with p first); without pngcairo, or when the script
 * cannot be written, it fails here. */
static void fig_queue_add(report_state* st, fig_queue* q, report_item* it, const mmc_params* p, int cairo) {
  it->status = REPORT_FIG_FAILED;
  mmc_err e;
  mmc_err_clear(&e);
  if (!cairo) {
    report_spf(it->note, sizeof it->note, "gnuplot with pngcairo is not installed");
  } else if (report_fig_script(st->o->out_dir, it->fig, p, &e) != 0) {
    report_spf(it->note, sizeof it->note, "%s", e.msg);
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
    "set xlabel 'time [s]'\n" REPORT_GP_KEY_RIGHT(10, 25) "set ylabel 'angle [deg]'\n"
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
    report_spf(st->own_data[i], sizeof st->own_data[i], "data/%s/log.csv", st->own_name[i]);
    if (!w->json || report_pth(st, data, sizeof data, "%s/%s", st->o->out_dir, st->own_data[i]) != 0 ||
        !mmc_fs_exists(data))
      continue; /* no result, or a kind without a time series */
    report_spf(st->own_label[i], sizeof st->own_label[i], "Fig. S%d", i + 1);
    report_spf(st->own_caption[i], sizeof st->own_caption[i],
               "Your scenario %s: roll and pitch with their references (top), the four moving masses against "
               "their stops +-dl (bottom)",
               w->file);
    report_spf(st->own_needs[i], sizeof st->own_needs[i], "mmcsim run %s", w->file);
    st->own_fig[i] = (report_fig){.id = st->own_name[i], .label = st->own_label[i], .caption = st->own_caption[i],
                                  .needs = st->own_needs[i], .data = st->own_data[i], .width_px = 900,
                                  .height_px = 700, .script = k_own_script};
    w->fig.fig = &st->own_fig[i];
    report_params_from_json(cJSON_GetObjectItemCaseSensitive(w->json, "params"), &st->own_params[i]);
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
    report_say(st, "gnuplot with the pngcairo terminal is not installed "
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
    if (report_pth(st, data, sizeof data, "%s/%s", st->o->out_dir, figs[i].data) != 0 || !figs[i].script ||
        !mmc_fs_exists(data)) {
      fig_no_data(st, it);
      continue;
    }
    fig_queue_add(st, &q, it, &st->doc.params, cairo);
  }
  own_figures(st, &q, cairo);
  int rc[3 * k_figs_todo_max];
  report_pool_run(st, 3 * q.n, st->o->jobs, fig_start, &q, rc);
  for (int k = 0; k < q.n; k++) {
    fig_finish(st, q.f[k].it, &rc[3 * k]);
    if (q.f[k].it->status == REPORT_FIG_FAILED) st->out->figs_failed++;
  }
}

/* 4. the page, and the frames its strips show. */
static int step_page(report_state* st, mmc_err* e) {
  if (st->too_long[0]) return mmc_err_set(e, MMC_ERR_INPUT, "report folder: path too long ('%s...')", st->too_long);
  if (report_pth(st, st->out->index, sizeof st->out->index, "%s/index.html", st->o->out_dir) != 0)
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
    report_spf(name, sizeof st->own_name[i], "own_%.*s", (int)n, base);
    for (char* c = name + 4; *c; c++)
      if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_'))
        *c = '_';
    for (int j = 0; j < i && rc == 0; j++)
      if (!strcmp(st->own_name[j], name))
        rc = mmc_err_set(e, MMC_ERR_INPUT, "--scenario %s and %s: both would be data/%s/ (rename one of the files)",
                         o->own[j], file, name);
    report_spf(st->own_title[i], sizeof st->own_title[i], "%s, chase camera", file);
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
    report_step_experiments(st);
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
