/* Tests of util/mmc_parse: what strtod alone would let through is refused; denormals are numbers;
 * values print with the digits that read back. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_parse.h"
#include "test_util.h"

int main(void) {
  double v = -1.0;
  CHECK(mmc_parse_double("0.25", &v) == MMC_PARSE_OK && v == 0.25);
  CHECK(mmc_parse_double("-1e-3", &v) == MMC_PARSE_OK && v == -1e-3);
  CHECK(mmc_parse_double("4\t ", &v) == MMC_PARSE_OK && v == 4.0); /* trailing blanks: YAML leaves them */
  v = 7.0;
  CHECK(mmc_parse_double("3x", &v) == MMC_PARSE_NOT_A_NUMBER); /* strtod would give 3 */
  CHECK(mmc_parse_double("", &v) == MMC_PARSE_NOT_A_NUMBER);   /* strtod would give 0 */
  CHECK(mmc_parse_double(NULL, &v) == MMC_PARSE_NOT_A_NUMBER);
  CHECK(mmc_parse_double("abc", &v) == MMC_PARSE_NOT_A_NUMBER);
  CHECK(mmc_parse_double("1e999", &v) == MMC_PARSE_NOT_A_NUMBER); /* ERANGE */
  CHECK(mmc_parse_double("nan", &v) == MMC_PARSE_NOT_FINITE);
  CHECK(mmc_parse_double("-inf", &v) == MMC_PARSE_NOT_FINITE);
  /* whole decimal integers in a range: the command-line counts */
  long n = -5;
  CHECK(mmc_parse_long("12", 1, 1024, &n) == 0 && n == 12);
  CHECK(mmc_parse_long("0", 0, 3, &n) == 0 && n == 0);
  n = 7;
  CHECK(mmc_parse_long("1025", 1, 1024, &n) == -1 && n == 7); /* beyond the range: left alone */
  CHECK(mmc_parse_long("0", 1, 1024, &n) == -1 && n == 7);
  CHECK(mmc_parse_long("2x", 1, 1024, &n) == -1 && n == 7);   /* strtol would give 2 */
  CHECK(mmc_parse_long("", 0, 1024, &n) == -1 && n == 7);     /* strtol would give 0 */
  CHECK(mmc_parse_long("2.5", 1, 1024, &n) == -1 && n == 7);
  CHECK(mmc_parse_long(NULL, 0, 1, &n) == -1 && n == 7);
  CHECK(mmc_parse_long("99999999999999999999", 1, 1024, &n) == -1 && n == 7); /* ERANGE: LONG_MAX, above hi */
  CHECK(mmc_parse_double("Infinity", &v) == MMC_PARSE_NOT_FINITE);
  CHECK(v == 7.0); /* a refused string leaves the value alone */
  /* underflow (strtod's ERANGE towards 0) gives the nearest double: the smallest denormal is a number */
  CHECK(mmc_parse_double("4.9e-324", &v) == MMC_PARSE_OK && v == 4.9406564584124654e-324 && v > 0.0);
  CHECK(mmc_parse_double("2.2250738585072009e-308", &v) == MMC_PARSE_OK && v < DBL_MIN); /* largest denormal */
  CHECK(mmc_parse_double("1e-400", &v) == MMC_PARSE_OK && v == 0.0); /* below every denormal: 0 */
  CHECK(mmc_parse_double("-1e999", &v) == MMC_PARSE_NOT_A_NUMBER);   /* overflow stays refused */

  /* mmc_num_str: %g's 6 digits when they read back, as many as needed (up to 17) when not */
  CHECK(!strcmp(mmc_num_str(0.25).s, "0.25"));
  CHECK(!strcmp(mmc_num_str(1e6).s, "1e+06"));
  CHECK(!strcmp(mmc_num_str(1000000.0000001).s, "1000000.0000001")); /* not "1e+06": the reason it is > 1e6 */
  CHECK(!strcmp(mmc_num_str(0.1).s, "0.1"));
  CHECK(!strcmp(mmc_num_str(4.9e-324).s, "4.94066e-324"));
  const double k[] = {1.0 / 3.0, 2.0 / 3.0, 1e-300, 123456789.123, -0.0001234567890123, 6.02214076e23, DBL_MAX};
  for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) CHECK(strtod(mmc_num_str(k[i]).s, NULL) == k[i]);
  CHECK(!strcmp(mmc_num_str(NAN).s, "nan") && !strcmp(mmc_num_str(-INFINITY).s, "-inf"));
  return TEST_SUMMARY();
}
