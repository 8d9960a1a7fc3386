/* report_plot: `mmcsim plot`, columns of one or more run logs overlaid in one figure, drawn by
 * gnuplot through the report's driver (report_figs.h: report_exec, report_gp_terminal).
 *
 * Each log is a CSV whose first line that is not a comment ('#') names its columns (a log with a
 * status comment at its end, or none, reads the same).  Every column asked for must be in every
 * log; an unknown one is refused (MMC_ERR_INPUT) naming the log and listing its columns, with a
 * did-you-mean.  A run's legend is the scenario name and the --set options of the summary.json
 * beside its log ("scenario", "sets"; without one, the log's path).  Units come from the column
 * names: the log's own column table (sim/sim_log.h) first, else the name's SI suffix (_deg, _m,
 * _rad_s, ...).  Columns of one unit share the left axis; a second unit goes on the right axis,
 * its zero at the height of the left one's; a third unit is refused.
 *
 * The figure's format is its file's extension (.png, .svg, .pdf).  It is written whole or not at
 * all (a temporary renamed into place), and the gnuplot script that draws it is kept beside it
 * (FIG.gp; `gnuplot FIG.gp` from the same folder draws it again). */
#ifndef REPORT_PLOT_H
#define REPORT_PLOT_H

#include "mmc_err.h"

enum { REPORT_PLOT_LOGS_MAX = 16, REPORT_PLOT_COLS_MAX = 16 };

typedef struct report_plot_opts {
  const char* const* logs; /* the CSV logs, 1 to REPORT_PLOT_LOGS_MAX */
  int n_logs;
  const char* y;     /* "COL[,COL...]": the columns drawn, 1 to REPORT_PLOT_COLS_MAX */
  const char* x;     /* the abscissa's column (NULL: t_s) */
  double t0, t1;     /* the abscissa's range (NAN: the data's) */
  const char* out;   /* FIG.png, FIG.svg or FIG.pdf */
} report_plot_opts;

/* Draw the figure.  0, or -1 and e: MMC_ERR_INPUT (a log that cannot be read, an unknown column, a
 * bad range or extension, three units), MMC_ERR_TOOL (gnuplot missing or failing), MMC_ERR_IO. */
int report_plot_make(const report_plot_opts* o, mmc_err* e);

/* The unit of a column from its name ("roll_deg" -> "deg", "omega1_rad_s" -> "rad/s", "t_s" ->
 * "s"); "" when the name says none.  Returns buf. */
const char* report_plot_unit(const char* column, char* buf, int n);

#endif
