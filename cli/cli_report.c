/* mmcsim report [--out DIR] [--quick] [--scenarios DIR]
 *
 * Runs the experiments the report needs, each as a child `mmcsim` process
 * (this executable, /proc/self/exe) writing into DIR/data, draws the figures
 * with gnuplot (pngcairo) into DIR/fig, and writes DIR/index.html. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "mmc_params.h"
#include "cli.h"
#include "report_figs.h"
#include "report_html.h"

/* snprintf for paths and messages: truncation is acceptable here (a clipped
 * message; paths are PATH_MAX-bounded), and the wrapper keeps gcc's
 * -Wformat-truncation quiet for it. */
static void spf(char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, n, fmt, ap);
  va_end(ap);
}

#ifndef MMC_VERSION
#define MMC_VERSION "unknown"
#endif

/* Frames: --quick keeps CI fast (llvmpipe renders a 320x240 frame in ~0.02 s). */
typedef struct report_frames_cfg {
  const char* fps;
  const char* size;
} report_frames_cfg;
static const report_frames_cfg k_quick = {"0.25", "320x240"};
static const report_frames_cfg k_full = {"2", "640x480"};
enum { k_strip_frames = 8 };

/* One experiment of the report: scenarios/<name>.yaml. */
typedef struct report_exp {
  const char* name;        /* scenario stem = data folder name */
  const char* camera;      /* frames from this camera (NULL: none) */
  const char* strip_title; /* title of its frame strip */
  int in_quick;            /* also run with --quick */
} report_exp;
/* A drawn figure must not be blank: luminance variance above that of a plot
 * with only a frame (a white 800x600 PNG with axes is ~150; tests/render uses 200
 * for frames).  A gnuplot figure with curves and text is well above 500. */
#define FIG_MIN_VARIANCE 200.0

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim report [--out DIR] [--quick] [--scenarios DIR]\n"
          "\n"
          "Runs the experiments (mmcsim analyze --plot-data, mmcsim run of scenarios/flight_steps.yaml with\n"
          "rendered frames), draws the paper's figures with gnuplot (pngcairo) and writes DIR/index.html:\n"
          "parameters, paper-vs-ours quantities, every figure with a caption (or what it still needs),\n"
          "strips of frames, versions and this command.  Self-contained: relative links only.\n"
          "\n"
          "  --out DIR        output folder (default out/report); DIR/data has every CSV, DIR/gp every\n"
          "                   gnuplot script (cd DIR && gnuplot gp/fig4.gp redraws fig/fig4.png)\n"
          "  --quick          fewer and smaller frames (%s fps, %s) and no video, for CI\n"
          "  --scenarios DIR  where flight_steps.yaml is (default %s/scenarios)\n"
          "  -h, --help       this text\n"
          "\n"
          "Needs gnuplot with the pngcairo terminal (Debian: gnuplot-nox, installed by scripts/deps.sh).\n"
          "exit codes: 0 ok, 1 an experiment or figure failed (the page still lists what worked), 2 usage.\n",
          k_quick.fps, k_quick.size, MMC_SOURCE_DIR);
}

static int mkdir_p(const char* path, char* err, size_t errsz) {
  if (mmc_fs_mkdir_p(path) == 0) return 0;
  spf(err, errsz, "report: cannot create '%s': %s", path, strerror(errno));
  return -1;
}

static cJSON* read_json(const char* path) {
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* o = text ? cJSON_Parse(text) : NULL;
  free(text);
  return o;
}

/* Up to k_strip_frames frames of DIR/frames.csv, evenly spaced in index. */
static void load_strip(report_strip* st, const char* frames_dir) {
  char path[PATH_MAX + 32];
  spf(path, sizeof path, "%s/frames.csv", frames_dir);
  FILE* f = fopen(path, "r");
  st->n = 0;
  if (!f) return;
  static char names[4096][32];
  static double ts[4096];
  int n = 0;
  char line[256];
  if (!fgets(line, sizeof line, f)) {
    fclose(f);
    return;
  }
  while (n < 4096 && fgets(line, sizeof line, f)) {
    if (sscanf(line, "%31[^,],%lf", names[n], &ts[n]) == 2) n++;
  }
  fclose(f);
  int want = n < k_strip_frames ? n : k_strip_frames;
  for (int k = 0; k < want; k++) {
    int i = want > 1 ? (int)lround((double)k * (n - 1) / (want - 1)) : 0;
    spf(st->file[st->n], sizeof st->file[0], "%s", names[i]);
    st->t_s[st->n] = ts[i];
    st->n++;
  }
}

static void params_from_json(const cJSON* j, mmc_params* p) {
  memset(p, 0, sizeof *p);
  const cJSON* it;
  cJSON_ArrayForEach(it, j) {
    int idx = mmc_param_find(it->string);
    if (idx >= 0 && cJSON_IsNumber(it)) mmc_param_set(p, idx, it->valuedouble);
  }
}

static void join_command(char* buf, size_t n, int argc, char** argv) {
  size_t used = (size_t)snprintf(buf, n, "mmcsim report");
  for (int i = 1; i < argc && used < n; i++) {
    int plain = strspn(argv[i], "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=,:") ==
                strlen(argv[i]);
    used += (size_t)snprintf(buf + used, n - used, plain ? " %s" : " '%s'", argv[i]);
  }
}

/* A child mmcsim; its stdout and stderr go to files.  Returns its exit code. */
static int child(const char* self, char* const* args, const char* out_path, const char* err_path) {
  char* argv[24];
  int n = 0;
  argv[n++] = (char*)self;
  for (; args[n - 1] && n < 23; n++) argv[n] = args[n - 1];
  argv[n] = NULL;
  char err[512];
  int rc = report_exec(argv, NULL, out_path, err_path, err, sizeof err);
  if (rc < 0) fprintf(stderr, "mmcsim report: %s\n", err);
  return rc;
}

int cli_cmd_report(int argc, char** argv) {
  const char* out = "out/report";
  const char* scen_dir = MMC_SOURCE_DIR "/scenarios";
  int quick = 0;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "--quick")) {
      quick = 1;
    } else if (!strcmp(a, "--out") || !strcmp(a, "--scenarios")) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        fprintf(stderr, "mmcsim report: %s needs a value (see mmcsim report --help)\n", a);
        return CLI_EXIT_USAGE;
      }
      if (a[2] == 'o') out = argv[++i];
      else scen_dir = argv[++i];
    } else {
      fprintf(stderr, "mmcsim report: unknown argument '%s' (see mmcsim report --help)\n", a);
      return CLI_EXIT_USAGE;
    }
  }
  const report_frames_cfg* fc = quick ? &k_quick : &k_full;
  char err[1024];
  char p_data[PATH_MAX], p_an[PATH_MAX], p_fig[PATH_MAX], p_gp[PATH_MAX], p_fr[PATH_MAX];
  spf(p_data, sizeof p_data, "%s/data", out);
  spf(p_an, sizeof p_an, "%s/data/analyze", out);
  spf(p_fig, sizeof p_fig, "%s/fig", out);
  spf(p_gp, sizeof p_gp, "%s/gp", out);
  spf(p_fr, sizeof p_fr, "%s/frames", out);
  const char* dirs[] = {out, p_data, p_an, p_fig, p_gp, p_fr};
  for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++)
    if (mkdir_p(dirs[i], err, sizeof err) != 0) {
      fprintf(stderr, "mmcsim report: %s\n", err);
      return CLI_EXIT_USAGE;
    }
  char self[PATH_MAX];
  ssize_t sn = readlink("/proc/self/exe", self, sizeof self - 1);
  if (sn <= 0) {
    fprintf(stderr, "mmcsim report: cannot find this executable (/proc/self/exe): %s\n", strerror(errno));
    return CLI_EXIT_FAIL;
  }
  self[sn] = '\0';

  static report_doc doc;
  memset(&doc, 0, sizeof doc);
  int failures = 0;
  char cmdline[2048];
  join_command(cmdline, sizeof cmdline, argc, argv);
  doc.command = cmdline;
  doc.version = MMC_VERSION;
  doc.mujoco_version = mj_version();
  doc.quick = quick;
  time_t now = time(NULL);
  struct tm tm;
  gmtime_r(&now, &tm);
  strftime(doc.date_utc, sizeof doc.date_utc, "%Y-%m-%d %H:%M:%S", &tm);

  /* 1. the linear analysis: table, JSON, plot data */
  char an_txt[PATH_MAX + 32], an_json[PATH_MAX + 32], an_log[PATH_MAX + 32];
  spf(an_txt, sizeof an_txt, "%s/analyze.txt", p_data);
  spf(an_json, sizeof an_json, "%s/analyze.json", p_data);
  spf(an_log, sizeof an_log, "%s/analyze.stderr.txt", p_data);
  fprintf(stderr, "mmcsim report: analyze ...\n");
  char* a1[] = {"analyze", "--plot-data", p_an, NULL};
  char* a2[] = {"analyze", "--json", NULL};
  if (child(self, a1, an_txt, an_log) != 0 || child(self, a2, an_json, an_log) != 0) {
    fprintf(stderr, "mmcsim report: mmcsim analyze failed (see %s)\n", an_log);
    failures++;
  }
  cJSON* analyze = read_json(an_json);
  if (!analyze) {
    fprintf(stderr, "mmcsim report: no analysis JSON in %s\n", an_json);
    failures++;
  }
  doc.analyze = analyze;
  doc.analyze_txt = an_txt;
  params_from_json(analyze ? cJSON_GetObjectItemCaseSensitive(analyze, "params") : NULL, &doc.params);

  /* 2. the experiments on the simulation: scenarios/<name>.yaml, each run as
   * `mmcsim run` into data/<name>/ with its JSON in data/<name>.json; a
   * scenario that is not there is left out (the page says what it needs). */
  static const report_exp k_exps[] = {
      {"flight_steps", "chase", "free flight, scenarios/flight_steps.yaml, chase camera", 1},
      {"gimbal_steps", "side", "gimbal testbed, scenarios/gimbal_steps.yaml, side camera (pitch tilts in view)", 1},
      {"crossover_mmc", NULL, NULL, 1},
      {"crossover_rotor", NULL, NULL, 1},
      {"rate_steps_zm", NULL, NULL, 1},
      {"critical_gain", NULL, NULL, 0}, /* ~3.5 s of bisection runs: full report only */
      {"gain_ramp", NULL, NULL, 1}, /* ~1 s */
      {"identify_inertia", NULL, NULL, 1},
      {"identify_servo", NULL, NULL, 1},
  };
  static cJSON* exp_json[sizeof k_exps / sizeof k_exps[0]];
  static char exp_txt[sizeof k_exps / sizeof k_exps[0]][PATH_MAX + 64];
  const char* skipped[sizeof k_exps / sizeof k_exps[0]]; /* left out by --quick */
  int n_skipped = 0;
  for (size_t e = 0; e < sizeof k_exps / sizeof k_exps[0]; e++) {
    const report_exp* x = &k_exps[e];
    char scen[PATH_MAX + 64], eo[PATH_MAX + 64], ej[PATH_MAX + 64], el[PATH_MAX + 64], ef[PATH_MAX + 64],
        video[PATH_MAX + 64];
    spf(scen, sizeof scen, "%s/%s.yaml", scen_dir, x->name);
    spf(eo, sizeof eo, "%s/%s", p_data, x->name);
    spf(ej, sizeof ej, "%s/%s.json", p_data, x->name);
    spf(el, sizeof el, "%s/%s.stderr.txt", p_data, x->name);
    spf(ef, sizeof ef, "%s/%s", p_fr, x->name);
    spf(video, sizeof video, "%s/%s.mp4", out, x->name);
    report_strip* strip = NULL;
    if (x->camera && doc.n_strips < REPORT_STRIPS_MAX) {
      strip = &doc.strips[doc.n_strips++];
      spf(strip->title, sizeof strip->title, "%s", x->strip_title);
      spf(strip->dir_rel, sizeof strip->dir_rel, "frames/%s", x->name);
    }
    if (!mmc_fs_exists(scen)) {
      if (strip) spf(strip->missing, sizeof strip->missing, "needs scenarios/%s.yaml", x->name);
      fprintf(stderr, "mmcsim report: no %s: left out\n", scen);
      continue;
    }
    if (quick && !x->in_quick) {
      skipped[n_skipped++] = x->name;
      if (strip) spf(strip->missing, sizeof strip->missing, "not run with --quick");
      fprintf(stderr, "mmcsim report: %s: not run with --quick\n", x->name);
      continue;
    }
    char* args[20];
    int na = 0;
    args[na++] = "run";
    args[na++] = scen;
    args[na++] = "--out";
    args[na++] = eo;
    args[na++] = "--json";
    if (x->camera) {
      args[na++] = "--frames";
      args[na++] = ef;
      args[na++] = "--fps";
      args[na++] = (char*)fc->fps;
      args[na++] = "--size";
      args[na++] = (char*)fc->size;
      args[na++] = "--camera";
      args[na++] = (char*)x->camera;
      if (!quick) {
        args[na++] = "--video";
        args[na++] = video;
      }
    }
    args[na] = NULL;
    fprintf(stderr, "mmcsim report: run %s%s ...\n", scen, x->camera ? " with frames" : "");
    int rc = child(self, args, ej, el);
    /* exit 1 = the run diverged (a result, e.g. a gain ramp's end), still reported */
    if (rc != 0 && rc != 1) {
      fprintf(stderr, "mmcsim report: %s failed (exit %d, see %s)\n", x->name, rc, el);
      failures++;
    }
    exp_json[e] = read_json(ej);
    if (exp_json[e] && doc.n_exps < REPORT_EXPS_MAX) {
      spf(exp_txt[e], sizeof exp_txt[e], "%s", el);
      doc.exp_txt[doc.n_exps] = exp_txt[e];
      doc.exp_name[doc.n_exps] = x->name;
      doc.exp_json[doc.n_exps++] = exp_json[e];
    } else if (!exp_json[e]) {
      fprintf(stderr, "mmcsim report: %s: no JSON result (see %s)\n", x->name, el);
      failures++;
    }
    if (strip) {
      load_strip(strip, ef);
      if (strip->n == 0) spf(strip->missing, sizeof strip->missing, "the run wrote no frames (see data/%s.stderr.txt)", x->name);
    }
    if (strip && !quick && mmc_fs_exists(video)) spf(strip->video_rel, sizeof strip->video_rel, "%s.mp4", x->name);
  }

  /* 4. figures */
  int nf = 0;
  const report_fig* figs = report_figs(&nf);
  int cairo = report_have_pngcairo();
  static char gp_version[128];
  {
    char vpath[PATH_MAX + 32];
    spf(vpath, sizeof vpath, "%s/gnuplot_version.txt", p_data);
    char* va[] = {"gnuplot", "--version", NULL};
    if (report_exec(va, NULL, vpath, "/dev/null", err, sizeof err) == 0) {
      FILE* vf = fopen(vpath, "r");
      if (vf && fgets(gp_version, sizeof gp_version, vf)) gp_version[strcspn(gp_version, "\n")] = '\0';
      if (vf) fclose(vf);
    }
    doc.gnuplot_version = gp_version[0] ? gp_version : "not found";
  }
  if (!cairo) {
    fprintf(stderr, "mmcsim report: gnuplot with the pngcairo terminal is not installed "
                    "(Debian: gnuplot-nox; scripts/deps.sh installs it): no figures\n");
    failures++;
  }
  int drawn = 0, nodata = 0;
  for (int i = 0; i < nf && doc.n_figs < (int)(sizeof doc.figs / sizeof doc.figs[0]); i++) {
    report_item* it = &doc.figs[doc.n_figs++];
    it->fig = &figs[i];
    char data[PATH_MAX + 64];
    spf(data, sizeof data, "%s/%s", out, figs[i].data);
    if (!figs[i].script || !mmc_fs_exists(data)) {
      it->status = REPORT_FIG_NO_DATA;
      for (int k = 0; k < n_skipped; k++) {
        char pre[128];
        spf(pre, sizeof pre, "data/%s/", skipped[k]);
        if (!strncmp(figs[i].data, pre, strlen(pre)))
          spf(it->note, sizeof it->note, "left out by --quick (scenarios/%s.yaml is there; the full report draws it)",
              skipped[k]);
      }
      nodata++;
      continue;
    }
    it->status = REPORT_FIG_FAILED;
    if (!cairo) {
      spf(it->note, sizeof it->note, "gnuplot with pngcairo is not installed");
      continue;
    }
    if (report_fig_script(out, &figs[i], &doc.params, err, sizeof err) != 0) {
      spf(it->note, sizeof it->note, "%s", err);
      failures++;
      continue;
    }
    char gp[PATH_MAX], gplog[PATH_MAX + 64], png[PATH_MAX + 64];
    spf(gp, sizeof gp, "gp/%s.gp", figs[i].id);
    spf(gplog, sizeof gplog, "%s/gp/%s.log", out, figs[i].id);
    spf(png, sizeof png, "%s/fig/%s.png", out, figs[i].id);
    remove(png);
    char* ga[] = {"gnuplot", gp, NULL};
    int rc = report_exec(ga, out, NULL, gplog, err, sizeof err);
    double var = 0;
    if (rc != 0) {
      spf(it->note, sizeof it->note, "gnuplot exit %d (see gp/%s.log)", rc, figs[i].id);
    } else if (!report_png_ok(png, FIG_MIN_VARIANCE, &var)) {
      spf(it->note, sizeof it->note, "fig/%s.png missing or blank (luminance variance %.1f)", figs[i].id, var);
    } else {
      it->status = REPORT_FIG_DRAWN;
      drawn++;
      continue;
    }
    fprintf(stderr, "mmcsim report: %s: %s\n", figs[i].label, it->note);
    failures++;
  }

  /* 5. the page */
  char index[PATH_MAX + 32];
  spf(index, sizeof index, "%s/index.html", out);
  int rc = report_html_write(index, &doc, err, sizeof err);
  cJSON_Delete(analyze);
  for (size_t e = 0; e < sizeof exp_json / sizeof exp_json[0]; e++) cJSON_Delete(exp_json[e]);
  if (rc != 0) {
    fprintf(stderr, "mmcsim report: %s\n", err);
    return CLI_EXIT_FAIL;
  }
  int frames = 0;
  for (int s = 0; s < doc.n_strips; s++) frames += doc.strips[s].n;
  printf("%s: %d figures drawn, %d not yet available, %d frames in the strips%s\n", index, drawn, nodata, frames,
         failures ? " (with failures, see above)" : "");
  return failures ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}
