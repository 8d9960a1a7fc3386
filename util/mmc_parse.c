#include "mmc_parse.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int mmc_parse_double(const char* s, double* out) {
  if (!s || !*s) return MMC_PARSE_NOT_A_NUMBER;
  char* end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s) return MMC_PARSE_NOT_A_NUMBER;
  /* ERANGE: beyond double's range (strtod gives +-HUGE_VAL) is refused; an underflow (a denormal
   * such as 4.9e-324, or 1e-400 read as 0) is the nearest double, a number like any other */
  if (errno == ERANGE && isinf(v)) return MMC_PARSE_NOT_A_NUMBER;
  while (*end == ' ' || *end == '\t') end++;
  if (*end != '\0') return MMC_PARSE_NOT_A_NUMBER;
  if (!isfinite(v)) return MMC_PARSE_NOT_FINITE;
  *out = v;
  return MMC_PARSE_OK;
}

int mmc_parse_long(const char* s, long lo, long hi, long* out) {
  if (!s) return -1;
  char* end;
  long v = strtol(s, &end, 10);
  if (end == s || *end || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

mmc_num_text mmc_num_str(double v) {
  mmc_num_text t;
  for (int digits = 6; digits <= 17; digits++) { /* %g's usual 6 when they suffice */
    snprintf(t.s, sizeof t.s, "%.*g", digits, v);
    if (!isfinite(v) || strtod(t.s, NULL) == v) break;
  }
  return t;
}
