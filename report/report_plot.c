/* report_plot: `mmcsim plot` (report_plot.h). */
#include "report_plot.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "mmc_suggest.h"
#include "report_figs.h"
#include "sim_log.h"

enum { k_label_max = 512, k_header_cols_max = 512 };

#define DEFAULT_X "t_s"

/* The figure's size: the report's time plots (report_figs.c, Figs. 15-16). */
enum { k_width_px = 900, k_height_px = 600 };

/* One log: its path, header line (the columns, split in place) and its legend. */
typedef struct plot_log {
  const char* path;
  char* header;                     /* malloc'd; the names point into it */
  const char* col[k_header_cols_max];
  int n_col;
  char label[k_label_max];
} plot_log;

/* What the figure shows. */
typedef struct plot_job {
  const report_plot_opts* o;
  plot_log log[REPORT_PLOT_LOGS_MAX];
  char ybuf[4096];                  /* --y, split in place */
  const char* y[REPORT_PLOT_COLS_MAX];
  int n_y;
  char unit[REPORT_PLOT_COLS_MAX][32];
  char axis_unit[2][32];            /* the left axis' unit, the right one's ("" none) */
  int axis[REPORT_PLOT_COLS_MAX];   /* 1 left, 2 right */
  const char* fmt;                  /* png, svg, pdf */
} plot_job;

/* Unit suffixes of our names (STYLE.md), longest first: the last match of the name's end wins. */
static const char* const k_suffix[][2] = {
    {"_deg_s", "deg/s"}, {"_rad_s2", "rad/s^2"}, {"_rad_s", "rad/s"}, {"_m_s2", "m/s^2"}, {"_m_s", "m/s"},
    {"_kgm2", "kg m^2"}, {"_deg", "deg"},        {"_rad", "rad"},     {"_nm", "N m"},     {"_kg", "kg"},
    {"_hz", "Hz"},       {"_pct", "%"},          {"_cm", "cm"},       {"_mm", "mm"},      {"_ms", "ms"},
    {"_db", "dB"},       {"_n", "N"},            {"_m", "m"},         {"_s", "s"},
};

const char* report_plot_unit(const char* column, char* buf, int n) {
  int k = sim_log_column_find(column);
  const char* u = k >= 0 ? sim_log_columns()[k].unit : "";
  size_t len = strlen(column);
  for (size_t i = 0; k < 0 && i < sizeof k_suffix / sizeof k_suffix[0]; i++) {
    size_t sl = strlen(k_suffix[i][0]);
    if (len > sl && !strcmp(column + len - sl, k_suffix[i][0])) {
      u = k_suffix[i][1];
      break;
    }
  }
  snprintf(buf, (size_t)n, "%s", u);
  return buf;
}

/* s without the blanks around it, in place. */
static char* trim(char* s) {
  while (*s == ' ' || *s == '\t') s++;
  size_t n = strlen(s);
  while (n && strchr(" \t\r\n", s[n - 1])) s[--n] = '\0';
  return s;
}

/* The header of lg->path: its first line that is neither empty nor a comment, split at commas. */
static int read_header(plot_log* lg, mmc_err* e) {
  FILE* f = fopen(lg->path, "r");
  if (!f) return mmc_err_set(e, MMC_ERR_INPUT, "%s: cannot read the log: %s", lg->path, strerror(errno));
  char* line = NULL;
  size_t cap = 0;
  ssize_t got;
  while ((got = getline(&line, &cap, f)) >= 0) {
    char* t = trim(line);
    if (*t && *t != '#') break;
  }
  fclose(f);
  if (got < 0) {
    free(line);
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: no header line (a CSV log of mmcsim run has its columns' names first)",
                       lg->path);
  }
  lg->header = line;
  char* s = trim(line);
  while (s && lg->n_col < k_header_cols_max) {
    char* c = strchr(s, ',');
    if (c) *c = '\0';
    lg->col[lg->n_col++] = trim(s);
    s = c ? c + 1 : NULL;
  }
  return 0;
}

static int has_col(const plot_log* lg, const char* name) {
  for (int i = 0; i < lg->n_col; i++)
    if (!strcmp(lg->col[i], name)) return 1;
  return 0;
}

/* Refuse a column that lg does not have: its columns listed, the closest one suggested. */
static int unknown_col(const plot_log* lg, const char* opt, const char* name, mmc_err* e) {
  char list[MMC_ERR_MSG_MAX];
  size_t used = 0;
  list[0] = '\0';
  for (int i = 0; i < lg->n_col && used < sizeof list; i++)
    used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", lg->col[i]);
  const char* best = mmc_suggest(name, lg->col, (size_t)lg->n_col, MMC_SUGGEST_MAX_DISTANCE, MMC_SUGGEST_HALF);
  char hint[128] = "";
  if (best) snprintf(hint, sizeof hint, " (did you mean '%.64s'?)", best);
  return mmc_err_set(e, MMC_ERR_INPUT, "%s: %s: no column '%s'%s; its columns: %s", lg->path, opt, name, hint, list);
}

/* The legend of a run: "SCENARIO (SET, SET)" from the summary.json beside its log, else its path. */
static void run_label(plot_log* lg) {
  char dir[MMC_FS_PATH_MAX], path[MMC_FS_PATH_MAX + 16];
  snprintf(dir, sizeof dir, "%s", lg->path);
  char* slash = strrchr(dir, '/');
  if (slash) slash[1] = '\0';
  else dir[0] = '\0';
  snprintf(path, sizeof path, "%ssummary.json", dir);
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* j = text ? cJSON_Parse(text) : NULL;
  free(text);
  const cJSON* sc = cJSON_GetObjectItemCaseSensitive(j, "scenario");
  if (!cJSON_IsString(sc)) {
    snprintf(lg->label, sizeof lg->label, "%s", lg->path);
    cJSON_Delete(j);
    return;
  }
  size_t used = (size_t)snprintf(lg->label, sizeof lg->label, "%s", sc->valuestring);
  const cJSON* sets = cJSON_GetObjectItemCaseSensitive(j, "sets");
  int k = 0;
  const cJSON* it;
  cJSON_ArrayForEach(it, sets) {
    if (!cJSON_IsString(it) || used >= sizeof lg->label) continue;
    used += (size_t)snprintf(lg->label + used, sizeof lg->label - used, "%s%s", k++ ? ", " : " (", it->valuestring);
  }
  if (k && used < sizeof lg->label) snprintf(lg->label + used, sizeof lg->label - used, ")");
  cJSON_Delete(j);
}

/* Two runs with one legend (the same scenario and sets): their paths are added. */
static void distinct_labels(plot_job* j) {
  int n = j->o->n_logs, same[REPORT_PLOT_LOGS_MAX] = {0};
  for (int a = 0; a < n; a++)
    for (int b = a + 1; b < n; b++)
      if (!strcmp(j->log[a].label, j->log[b].label)) same[a] = same[b] = 1;
  for (int a = 0; a < n; a++) {
    size_t used = strlen(j->log[a].label);
    if (same[a] && used < sizeof j->log[a].label)
      snprintf(j->log[a].label + used, sizeof j->log[a].label - used, " [%s]", j->log[a].path);
  }
}

/* --y split; the units, the axes. */
static int parse_y(plot_job* j, mmc_err* e) {
  if (!j->o->y || !j->o->y[0]) return mmc_err_set(e, MMC_ERR_INPUT, "--y: no column given (--y COL[,COL...])");
  if (strlen(j->o->y) >= sizeof j->ybuf) return mmc_err_set(e, MMC_ERR_INPUT, "--y: too long");
  strcpy(j->ybuf, j->o->y);
  for (char* s = j->ybuf; s;) {
    char* c = strchr(s, ',');
    if (c) *c = '\0';
    char* name = trim(s);
    if (!*name) return mmc_err_set(e, MMC_ERR_INPUT, "--y '%s': an empty column name", j->o->y);
    if (j->n_y == REPORT_PLOT_COLS_MAX)
      return mmc_err_set(e, MMC_ERR_INPUT, "--y: at most %d columns", REPORT_PLOT_COLS_MAX);
    j->y[j->n_y++] = name;
    s = c ? c + 1 : NULL;
  }
  for (int i = 0; i < j->n_y; i++) {
    report_plot_unit(j->y[i], j->unit[i], sizeof j->unit[i]);
    int a = 0;
    while (a < 2 && j->axis_unit[a][0] && strcmp(j->axis_unit[a], j->unit[i])) a++;
    if (a == 2)
      return mmc_err_set(e, MMC_ERR_INPUT,
                         "--y: columns in three units ([%s], [%s], and '%s' in [%s]); a figure has two axes "
                         "(left and right): draw the others in a second figure",
                         j->axis_unit[0], j->axis_unit[1], j->y[i], j->unit[i]);
    if (!j->axis_unit[a][0]) snprintf(j->axis_unit[a], sizeof j->axis_unit[a], "%s", j->unit[i][0] ? j->unit[i] : " ");
    j->axis[i] = a + 1;
  }
  return 0;
}

static int check_opts(plot_job* j, mmc_err* e) {
  const report_plot_opts* o = j->o;
  if (o->n_logs < 1) return mmc_err_set(e, MMC_ERR_INPUT, "no log given (mmcsim plot LOG.csv [LOG2.csv ...] --y COL)");
  if (o->n_logs > REPORT_PLOT_LOGS_MAX) return mmc_err_set(e, MMC_ERR_INPUT, "at most %d logs", REPORT_PLOT_LOGS_MAX);
  if (!isnan(o->t0) && !isnan(o->t1) && !(o->t0 < o->t1))
    return mmc_err_set(e, MMC_ERR_INPUT, "--t0 %g, --t1 %g: --t0 must be below --t1", o->t0, o->t1);
  const char* ext = o->out ? strrchr(o->out, '.') : NULL;
  if (!ext || strchr(ext, '/') || (strcmp(ext, ".png") && strcmp(ext, ".svg") && strcmp(ext, ".pdf")))
    return mmc_err_set(e, MMC_ERR_INPUT, "--out '%s': the figure's name must end in .png, .svg or .pdf",
                       o->out ? o->out : "");
  char err[600];
  if (mmc_fs_dir_fits(o->out, 0, "--out", err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  j->fmt = ext + 1;
  return 0;
}

/* s in a gnuplot single-quoted string ('' is a quote). */
static void gp_str(FILE* f, const char* s) {
  fputc('\'', f);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', f);
    fputc(*s, f);
  }
  fputc('\'', f);
}

/* An axis label: the columns on it and their unit. */
static void axis_label(FILE* f, const plot_job* j, int axis) {
  char text[1024];
  size_t used = 0;
  text[0] = '\0';
  for (int i = 0; i < j->n_y && used < sizeof text; i++)
    if (j->axis[i] == axis) used += (size_t)snprintf(text + used, sizeof text - used, "%s%s", used ? ", " : "", j->y[i]);
  if (used < sizeof text && strcmp(j->axis_unit[axis - 1], " "))
    snprintf(text + used, sizeof text - used, " [%s]", j->axis_unit[axis - 1]);
  gp_str(f, text);
}

/* The legend entry of column i of run r, into text (k_entry_max); its length. */
enum { k_entry_max = k_label_max + 160 };
static size_t entry_text(char* text, const plot_job* j, int r, int i) {
  const char* side = j->axis_unit[1][0] && j->axis[i] == 2 ? " (right axis)" : "";
  if (j->o->n_logs > 1 && j->n_y > 1) snprintf(text, k_entry_max, "%s: %s%s", j->log[r].label, j->y[i], side);
  else if (j->o->n_logs > 1) snprintf(text, k_entry_max, "%s%s", j->log[r].label, side);
  else snprintf(text, k_entry_max, "%s%s", j->y[i], side);
  return strlen(text);
}

static void entry(FILE* f, const plot_job* j, int r, int i) {
  char text[k_entry_max];
  entry_text(text, j, r, i);
  gp_str(f, text);
}

/* The key below the plot (report_figs.h REPORT_GP_KEY_BELOW): two columns while the longest entry
 * fits in half the width, one run's entries together (the first half of them in the first column);
 * the room under the axis for its rows. */
static void key_below(FILE* f, const plot_job* j) {
  char text[k_entry_max];
  size_t longest = 0;
  int n = 0;
  for (int r = 0; r < j->o->n_logs; r++)
    for (int i = 0; i < j->n_y; i++, n++) {
      size_t len = entry_text(text, j, r, i);
      longest = len > longest ? len : longest;
    }
  /* half of the figure's width in characters of the 10 pt font (about 7 px each), less a sample */
  int cols = n > 1 && longest * 7 < (size_t)k_width_px / 2 - 60 ? 2 : 1;
  report_gp_key_below(f, cols, (n + cols - 1) / cols);
}

/* The data range of the columns of one axis, into lo/hi gnuplot variables, with gnuplot's stats. */
static void axis_stats(FILE* f, const plot_job* j, int axis, const char* x, const char* lo, const char* hi) {
  fprintf(f, "%s = 0; %s = 0\n", lo, hi);
  for (int r = 0; r < j->o->n_logs; r++)
    for (int i = 0; i < j->n_y; i++) {
      if (j->axis[i] != axis) continue;
      fputs("stats [t0:t1] ", f);
      gp_str(f, j->log[r].path);
      fputs(" using ", f);
      gp_str(f, x);
      fputc(':', f);
      gp_str(f, j->y[i]);
      fprintf(f, " name 'S' nooutput\n%s = S_min_y < %s ? S_min_y : %s; %s = S_max_y > %s ? S_max_y : %s\n", lo, lo, lo,
              hi, hi, hi);
    }
}

static void write_script(FILE* f, const plot_job* j) {
  const report_plot_opts* o = j->o;
  const char* x = o->x ? o->x : DEFAULT_X;
  char xunit[32];
  report_plot_unit(x, xunit, sizeof xunit);
  fprintf(f, "# mmcsim plot: %d log(s), --y %s; `gnuplot FIG.gp` from this folder draws it again\n", o->n_logs, o->y);
  fprintf(f, "fmt = '%s'\n", j->fmt);
  report_gp_terminal(f, k_width_px, k_height_px);
  fputs("if (!exists('outfile')) outfile = ", f);
  gp_str(f, o->out);
  fputs("\nset output outfile\nset termoption noenhanced\n"
        "set datafile separator ','\nset datafile commentschars '#'\nset grid\n",
        f);
  key_below(f, j);
  fputs("t0 = ", f);
  if (isnan(o->t0)) fputs("-1e300", f);
  else fprintf(f, "%.17g", o->t0);
  fputs("\nt1 = ", f);
  if (isnan(o->t1)) fputs("1e300", f);
  else fprintf(f, "%.17g", o->t1);
  fputs("\n", f);
  if (!isnan(o->t0) || !isnan(o->t1)) {
    fputs("set xrange [", f);
    if (!isnan(o->t0)) fprintf(f, "%.17g", o->t0);
    fputc(':', f);
    if (!isnan(o->t1)) fprintf(f, "%.17g", o->t1);
    fputs("]\n", f);
  }
  char xl[256];
  snprintf(xl, sizeof xl, xunit[0] ? "%s [%s]" : "%s", x, xunit);
  fputs("set xlabel ", f);
  gp_str(f, xl);
  fputs("\nset ylabel ", f);
  axis_label(f, j, 1);
  fputc('\n', f);
  if (o->n_logs == 1) {
    fputs("set title ", f);
    gp_str(f, j->log[0].label);
    fputc('\n', f);
  }
  if (j->axis_unit[1][0]) {
    fputs("set y2label ", f);
    axis_label(f, j, 2);
    fputs("\nset ytics nomirror\nset y2tics\n", f);
    axis_stats(f, j, 1, x, "y1lo", "y1hi");
    axis_stats(f, j, 2, x, "y2lo", "y2hi");
    report_gp_align_zero(f);
  }
  fputs("plot ", f);
  int k = 0;
  for (int r = 0; r < o->n_logs; r++)
    for (int i = 0; i < j->n_y; i++) {
      if (k++) fputs(", \\\n  ", f);
      gp_str(f, j->log[r].path);
      fputs(" using ", f);
      gp_str(f, x);
      fputc(':', f);
      gp_str(f, j->y[i]);
      /* colour per column when there are several, else per run; several of both: dashes per run */
      int lc = j->n_y > 1 ? i + 1 : r + 1, dt = j->n_y > 1 && o->n_logs > 1 ? r + 1 : 1;
      fprintf(f, " axes x1y%d with lines lw 1.5 lc %d dt %d title ", j->axis[i], lc, dt);
      entry(f, j, r, i);
    }
  fputc('\n', f);
}

/* The script beside the figure: FIG.gp. */
static int script_path(const plot_job* j, char* buf, size_t n, mmc_err* e) {
  const char* dot = strrchr(j->o->out, '.');
  if (mmc_fs_path(buf, n, "%.*s.gp", (int)(dot - j->o->out), j->o->out) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "--out '%.64s...': path too long", j->o->out);
  return 0;
}

/* gnuplot draws the script into the figure's temporary, renamed into place when it succeeded. */
static int draw(const plot_job* j, const char* gp, mmc_err* e) {
  char err[1200];
  mmc_fs_file fig;
  if (mmc_fs_open_fd(&fig, j->o->out, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  char def[MMC_FS_PATH_MAX + 32];
  size_t m = (size_t)snprintf(def, sizeof def, "outfile = '");
  for (const char* s = fig.tmp; *s && m + 3 < sizeof def; s++) {
    if (*s == '\'') def[m++] = '\'';
    def[m++] = *s;
  }
  snprintf(def + m, sizeof def - m, "'");
  char* argv[] = {"gnuplot", "-e", def, (char*)gp, NULL};
  int rc = report_exec(argv, NULL, NULL, NULL, e);
  if (rc != 0) {
    mmc_fs_abort(&fig);
    if (rc == 127) return mmc_err_set(e, MMC_ERR_TOOL, "gnuplot is not installed (Debian: gnuplot-nox)");
    if (rc > 0) return mmc_err_set(e, MMC_ERR_TOOL, "gnuplot failed (exit %d) drawing %s with %s", rc, j->o->out, gp);
    return -1;
  }
  if (mmc_fs_commit(&fig, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  return 0;
}

int report_plot_make(const report_plot_opts* o, mmc_err* e) {
  plot_job* j = calloc(1, sizeof *j);
  if (!j) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  j->o = o;
  int rc = check_opts(j, e);
  if (rc == 0) rc = parse_y(j, e);
  for (int r = 0; rc == 0 && r < o->n_logs; r++) {
    plot_log* lg = &j->log[r];
    lg->path = o->logs[r];
    rc = read_header(lg, e);
    if (rc == 0 && !has_col(lg, o->x ? o->x : DEFAULT_X)) rc = unknown_col(lg, "--x", o->x ? o->x : DEFAULT_X, e);
    for (int i = 0; rc == 0 && i < j->n_y; i++)
      if (!has_col(lg, j->y[i])) rc = unknown_col(lg, "--y", j->y[i], e);
    if (rc == 0) run_label(lg);
  }
  char gp[MMC_FS_PATH_MAX], err[1200];
  if (rc == 0) {
    distinct_labels(j);
    rc = script_path(j, gp, sizeof gp, e);
  }
  if (rc == 0) {
    mmc_fs_file a;
    FILE* f = mmc_fs_open(&a, gp, err, sizeof err);
    if (!f) rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
    if (f) write_script(f, j);
    if (f && mmc_fs_commit(&a, err, sizeof err) != 0) rc = mmc_err_set(e, MMC_ERR_IO, "%s", err);
  }
  if (rc == 0) rc = draw(j, gp, e);
  for (int r = 0; r < o->n_logs && r < REPORT_PLOT_LOGS_MAX; r++) free(j->log[r].header);
  free(j);
  return rc;
}
