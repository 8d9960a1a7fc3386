/* report_figs: the figures of `mmcsim report`, as one table.
 *
 * Each entry is one PNG: figure id, the paper's figure number, a one-line
 * caption, what produces its CSV (an experiment of `mmcsim analyze --plot-data`
 * or `mmcsim run`), the CSV's path inside the report folder, and the gnuplot
 * script (pngcairo) that draws it.  A figure whose CSV is absent is listed in
 * the report as "not yet available: needs <kind>", never drawn from made-up data.
 *
 * The scripts are written to DIR/gp/<id>.gp and run with the report folder as
 * working directory, so `cd DIR && gnuplot gp/fig4.gp` redraws a figure.  Each
 * script begins with a preamble that sets the terminal, the output
 * fig/<id>.png, the CSV separator and gnuplot variables of the parameter set
 * (m_kg, L_m, z_m, dl_m, Kp_in, Kp_out). */
#ifndef REPORT_FIGS_H
#define REPORT_FIGS_H

#include <stddef.h>
#include <stdio.h>

#include "mmc_err.h"
#include "mmc_fs.h"
#include "mmc_params.h"

typedef struct report_fig {
  const char* id;      /* file stem: fig/<id>.png, gp/<id>.gp */
  const char* label;   /* "Fig. 4" */
  const char* caption; /* one line */
  const char* needs;   /* what produces the data (shown when it is missing) */
  const char* data;    /* CSV path relative to the report folder */
  int width_px, height_px;
  const char* script;  /* gnuplot commands after the preamble */
} report_fig;

/* The table (every figure the report knows, present or not). */
const report_fig* report_figs(int* count);

/* The id of the page's section that shows figure f ("engine": Engine dynamics), NULL: the figures'. */
const char* report_fig_section(const report_fig* f);

/* Write DIR/gp/<id>.gp for figure f with parameters p.  0, or -1 and e (MMC_ERR_IO). */
int report_fig_script(const char* dir, const report_fig* f, const mmc_params* p, mmc_err* e);

/* The terminal of a figure script, chosen by the gnuplot variable fmt ('png' unless given, e.g.
 * `gnuplot -e "fmt='svg'" gp/fig4.gp`): pngcairo, svg or pdfcairo, of the same size in pixels (the
 * PDF at 72 pixels per inch) and the same font. */
void report_gp_terminal(FILE* o, int width_px, int height_px);

/* gnuplot commands that set yrange and y2range so that both axes have their zero at the same
 * height: from the variables y1lo, y1hi, y2lo, y2hi (each axis' data range, which the ranges set
 * contain, with 5 % room). */
void report_gp_align_zero(FILE* o);
/* Its text: zero at the fraction fz of each axis' height; each axis then spans R = the smallest
 * length that holds its data below and above that zero.  The data of an axis whose own zero is at
 * the fraction p (-lo / (hi - lo)) fill fz / p of its height for fz below p, (1 - fz) / (1 - p) above;
 * fz = pb / (pb + 1 - pa) (pa <= pb the two axes' p) gives both the same share, 1 / (pb + 1 - pa), the
 * largest the smaller of the two can be (pa = pb: fz = p, both full), kept off the edges. */
#define REPORT_GP_ALIGN_ZERO                                                                                        \
  "y1lo = y1lo < 0 ? y1lo : 0; y1hi = y1hi > 0 ? y1hi : 0; y2lo = y2lo < 0 ? y2lo : 0; y2hi = y2hi > 0 ? y2hi : 0\n" \
  "fz1 = y1hi > y1lo ? -y1lo / (y1hi - y1lo) : 0.5; fz2 = y2hi > y2lo ? -y2lo / (y2hi - y2lo) : 0.5\n"            \
  "fa = fz1 < fz2 ? fz1 : fz2; fb = fz1 < fz2 ? fz2 : fz1; fz = fb / (fb + 1 - fa)\n"                               \
  "fz = fz < 0.05 ? 0.05 : (fz > 0.95 ? 0.95 : fz)\n"                                                              \
  "R1 = 1.05 * (-y1lo / fz > y1hi / (1 - fz) ? -y1lo / fz : y1hi / (1 - fz)); R1 = R1 > 0 ? R1 : 1\n"              \
  "R2 = 1.05 * (-y2lo / fz > y2hi / (1 - fz) ? -y2lo / fz : y2hi / (1 - fz)); R2 = R2 > 0 ? R2 : 1\n"              \
  "set yrange [-fz * R1 : (1 - fz) * R1]\nset y2range [-fz * R2 : (1 - fz) * R2]\n"

/* The key (legend) outside the plot area, so that it never covers a curve: below it (in at most
 * COLS columns, filled column by column, e.g. the left axis' curves in the first; the room of
 * BMARGIN text lines under the axis set by hand, the rows + 4: gnuplot 5.4's own estimate lays the
 * key's first row over the x label), or to its right (the plot's left and right margins fixed,
 * LMARGIN and RMARGIN text widths, so that the panels of a multiplot stand one above the other with
 * their x axes aligned). */
#define REPORT_GP_KEY_BELOW(cols, bmargin) \
  "set key outside bottom center horizontal Left reverse samplen 3 maxcols " #cols "\nset bmargin " #bmargin "\n"
/* REPORT_GP_KEY_BELOW written out, for a key of ROWS rows (BMARGIN rows + 4: the tics, the x label, a gap). */
void report_gp_key_below(FILE* o, int cols, int rows);
#define REPORT_GP_KEY_RIGHT(lmargin, rmargin)                                                         \
  "set key outside right top vertical Left reverse samplen 3\nset lmargin " #lmargin "\nset rmargin " #rmargin \
  "\n"

/* Run argv[0] (searched on PATH unless it contains '/') with argv, in
 * directory cwd (NULL: unchanged), stdout to stdout_path (NULL: inherited),
 * stderr to stderr_path (NULL: inherited), stdin from /dev/null.  The two
 * paths are relative to the caller's directory, not to cwd; each is written through its temporary
 * (util/mmc_fs.h: never through a link planted at its name) and renamed into place when the child
 * has ended.
 * Returns the exit status (0..255), 127 if it could not be started, -1 and e
 * (MMC_ERR_TOOL; e may be NULL) when it could not be forked or waited for, or was killed by a signal. */
int report_exec(char* const argv[], const char* cwd, const char* stdout_path, const char* stderr_path, mmc_err* e);

/* The band of a Monte Carlo sweep's column (DIR/envelope.csv of `mmcsim sweep`, columns COL_min,
 * COL_max, COL_mean and COL_qP for the quantiles quant[n_quant]) as DIR/envelope_COL.png: min to max
 * shaded light, the first to the last quantile darker, the median (q = 0.5, when asked for) and the
 * mean as lines, against t_s.  Its script: DIR/gp/envelope_COL.gp (redraw: cd DIR && gnuplot
 * gp/envelope_COL.gp).  0, or -1 with e (gnuplot failed: MMC_ERR_TOOL, its log gp/envelope_COL.log). */
int report_band_figure(const char* dir, const char* column, const double* quant, int n_quant, mmc_err* e);

/* report_exec in two halves, for children that run at once (the report's --jobs): report_spawn
 * starts it (0, or -1 and e), report_wait waits for it and commits its outputs (report_exec's
 * result).  Every spawned child must be waited for. */
typedef struct report_child {
  int pid;
  const char* name;      /* argv[0], for messages */
  mmc_fs_file out, err;  /* its stdout and stderr files, through their temporaries */
  double t_start_s;      /* when it was started (mmc_now_s) */
  double wall_s, cpu_s;  /* once waited for: its wall time, its CPU time (user + system, with the
                          * children it waited for: ffmpeg) */
  char label[128];       /* what it is, for the report's progress lines (the caller's; "" none) */
} report_child;
int report_spawn(report_child* c, char* const argv[], const char* cwd, const char* stdout_path,
                 const char* stderr_path, mmc_err* e);
/* report_spawn with env: NULL, or "NAME=VALUE" strings ending in NULL, each put in the child's
 * environment unless it already has NAME. */
int report_spawn_env(report_child* c, char* const argv[], const char* const* env, const char* cwd,
                     const char* stdout_path, const char* stderr_path, mmc_err* e);
int report_wait(report_child* c, mmc_err* e);
/* Wait for whichever of the n children cs ends first: *which its index (-1 when none could be
 * waited for), the result as report_wait's. */
int report_wait_any(report_child* const* cs, int n, int* which, mmc_err* e);

/* 1 if gnuplot is on PATH and has the pngcairo terminal, else 0. */
int report_have_pngcairo(void);

/* 1 if path is a readable PNG with luminance variance > min_variance (not blank). */
int report_png_ok(const char* path, double min_variance, double* variance);

#endif
