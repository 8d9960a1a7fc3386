/* The paper's printed values (see mmc_paper.h): the table of mmc_paper_list.h. */
#include "mmc_paper.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const mmc_paper_value k_rows[] = {
#define MMC_PAPER_ROW(id, name, value, unit, where, what) {MMC_PAPER_##id, #name, value, unit, where, what},
#include "mmc_paper_list.h"
#undef MMC_PAPER_ROW
};

_Static_assert(sizeof k_rows / sizeof k_rows[0] == MMC_PAPER_COUNT, "one row per mmc_paper_id");

const mmc_paper_value* mmc_paper_table(int* count) {
  if (count) *count = MMC_PAPER_COUNT;
  return k_rows;
}

const mmc_paper_value* mmc_paper_row(mmc_paper_id id) {
  return (unsigned)id < (unsigned)MMC_PAPER_COUNT ? &k_rows[(unsigned)id] : NULL;
}

double mmc_paper(mmc_paper_id id) {
  const mmc_paper_value* r = mmc_paper_row(id);
  return r ? r->value : NAN;
}

const mmc_paper_value* mmc_paper_find(const char* name) {
  if (!name) return NULL;
  for (int i = 0; i < MMC_PAPER_COUNT; i++)
    if (strcmp(k_rows[i].name, name) == 0) return &k_rows[i];
  return NULL;
}

static const struct {
  mmc_paper_id first;
  int n;
} k_polys[MMC_PAPER_POLY_COUNT] = {
    [MMC_PAPER_POLY_EQ39_NUM] = {MMC_PAPER_EQ39_NUM_Z2, 3},
    [MMC_PAPER_POLY_EQ39_DEN] = {MMC_PAPER_EQ39_DEN_Z3, 4},
    [MMC_PAPER_POLY_EQ61_NUM] = {MMC_PAPER_EQ61_NUM_Z2, 3},
    [MMC_PAPER_POLY_EQ61_DEN] = {MMC_PAPER_EQ61_DEN_Z4, 5},
};

int mmc_paper_poly_first(mmc_paper_poly_id poly, int* n) {
  if ((unsigned)poly >= (unsigned)MMC_PAPER_POLY_COUNT) return -1;
  if (n) *n = k_polys[(unsigned)poly].n;
  return (int)k_polys[(unsigned)poly].first;
}

int mmc_paper_poly(mmc_paper_poly_id poly, double* c, int cap) {
  int n = 0;
  int first = mmc_paper_poly_first(poly, &n);
  if (first < 0 || !c || cap < n) return -1;
  for (int i = 0; i < n; i++) c[i] = k_rows[first + i].value;
  return n;
}
