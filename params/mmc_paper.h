/* mmc_paper: the values Haus, Orsag and Bogdan (2017) PRINT, as one table.
 *
 * Every number of the paper that mmcsim compares with, shows beside its own
 * result, or uses as a study condition of the paper's analyses (docs/MODEL.md
 * sections 3, 6 and 6.1: the ZOH plant (39), the crossovers (49), the arm-length
 * design (53)-(57), the Fig. 7 criteria, the cascade design and (61), the
 * critical gains, the identified inertias and servo) lives here and only here.
 * Nothing else in the product may hand-copy a paper value: a table, a JSON
 * "paper" field, a report row, a test that compares with the paper calls
 * mmc_paper() (or mmc_paper_poly() for the coefficients of (39) and (61)).
 *
 * Not in this table: Table 1's parameter values.  They are the model's
 * numerics (models/, <custom><numeric>) and reach the code as mmc_params.  The
 * identified I_xx, I_yy (A12) and omega_mm, zeta_mm (A13) are here as RESULTS
 * of those experiments, to compare an identification with; a model's nominal
 * value is still its numeric.  Our own derived numbers are not here either.
 *
 * Values are exactly as printed (no rounding, no correction: where ours
 * differs, the caller prints both and the reason).  Each row's `what` starts
 * with its kind:
 *   "result:"     a number the paper obtained (compare ours with it)
 *   "condition:"  a condition the paper states for one of its studies
 *   "constant:"   a model constant the paper gives for its own equations
 *   "claim:"      a stated fact coded as a number (INFINITY, 1 = yes)
 *
 * Pure C11, no allocation, no MuJoCo; the table is static and read-only.
 */
#ifndef MMC_PAPER_H
#define MMC_PAPER_H

/* One id per printed value, in table order (row i has id i): MMC_PAPER_ followed by the row's name in
 * capitals, from mmc_paper_list.h (A1 the ZOH plant (39), A2 the crossovers (49), A3 the arm-length
 * design, A4 the Fig. 7 criteria, A5 the servo demand, A7-A10 the rate and cascade loops and (61), A11
 * free flight, A12-A13 the identifications). */
typedef enum mmc_paper_id {
#define MMC_PAPER_ROW(id, name, value, unit, where, what) MMC_PAPER_##id,
#include "mmc_paper_list.h"
#undef MMC_PAPER_ROW
  MMC_PAPER_COUNT /* number of rows; not an id */
} mmc_paper_id;

/* One printed value. */
typedef struct mmc_paper_value {
  mmc_paper_id id;
  const char* name;  /* stable snake_case key (JSON, --json output, lookups); never renamed */
  double value;      /* as printed; INFINITY / 1 for a "claim:" row */
  const char* unit;  /* SI, as mmc_params writes units; "1" when dimensionless */
  const char* where; /* the paper's equation, figure or analysis: "(49)", "Fig. 7", "A12, (62)" */
  const char* what;  /* one line, starting with its kind (see above) */
} mmc_paper_value;

/* The whole table, in id order; *count (when not NULL) gets MMC_PAPER_COUNT. */
const mmc_paper_value* mmc_paper_table(int* count);

/* The value of id; NAN for an id outside [0, MMC_PAPER_COUNT). */
double mmc_paper(mmc_paper_id id);

/* The row of id; NULL for an id outside [0, MMC_PAPER_COUNT). */
const mmc_paper_value* mmc_paper_row(mmc_paper_id id);

/* The row with this exact name; NULL when unknown (or name is NULL). */
const mmc_paper_value* mmc_paper_find(const char* name);

/* The printed polynomials of (39) and (61). */
typedef enum mmc_paper_poly_id {
  MMC_PAPER_POLY_EQ39_NUM, /* 3 coefficients, z^2 .. z^0 */
  MMC_PAPER_POLY_EQ39_DEN, /* 4 coefficients, z^3 .. z^0, monic */
  MMC_PAPER_POLY_EQ61_NUM, /* 3 coefficients, z^2 .. z^0 */
  MMC_PAPER_POLY_EQ61_DEN, /* 5 coefficients, z^4 .. z^0, monic */
  MMC_PAPER_POLY_COUNT
} mmc_paper_poly_id;

/* Copy the coefficients of poly, highest power first, into c[0..cap-1].
 * Returns their number, or -1 (c untouched) when poly is unknown, c is NULL
 * or cap is too small.  MMC_PAPER_POLY_MAX is enough for any of them. */
enum { MMC_PAPER_POLY_MAX = 5 };
int mmc_paper_poly(mmc_paper_poly_id poly, double* c, int cap);

/* The id of the poly's first (highest-power) coefficient; the others follow
 * in id order.  -1 when poly is unknown. */
int mmc_paper_poly_first(mmc_paper_poly_id poly, int* n);

#endif
