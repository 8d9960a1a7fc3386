/* util/mmc_rng: splitmix64 and Box-Muller, reproducible on every machine. */
#include <math.h>
#include <stdint.h>

#include "mmc_rng.h"
#include "mmc_units.h"
#include "test_util.h"

int main(void) {
  /* splitmix64's published first outputs for seed 0 (Vigna's reference splitmix64.c) */
  mmc_rng r;
  mmc_rng_seed(&r, 0);
  CHECK(mmc_rng_u64(&r) == 0xE220A8397B1DCDAFull);
  CHECK(mmc_rng_u64(&r) == 0x6E789E6AA1B965F4ull);
  CHECK(mmc_rng_hash(0) == 0xE220A8397B1DCDAFull); /* the stateless form: the first output of seed x */

  /* same seed, same sequence; reseeding restarts it (a log depends only on the seed) */
  mmc_rng a, b;
  mmc_rng_seed(&a, 2017);
  mmc_rng_seed(&b, 2017);
  int same = 1;
  for (int i = 0; i < 1000; i++) same &= mmc_rng_gauss(&a) == mmc_rng_gauss(&b);
  CHECK(same);

  /* uniform: the open interval, mean 1/2 and variance 1/12; gauss: mean 0, variance 1.
   * n = 200000 draws: the standard error of a mean is sigma / sqrt(n) (0.00065 uniform, 0.0022 gauss),
   * of a variance about sigma^2 sqrt(2 / n) (0.0032 gauss); tolerances are 5 standard errors. */
  enum { n = 200000 };
  mmc_rng_seed(&r, 7);
  double su = 0, su2 = 0, sg = 0, sg2 = 0;
  int open = 1;
  for (int i = 0; i < n; i++) {
    double u = mmc_rng_uniform(&r);
    open &= u > 0.0 && u < 1.0;
    su += u;
    su2 += u * u;
    double g = mmc_rng_gauss(&r);
    sg += g;
    sg2 += g * g;
  }
  CHECK(open);
  double mu = su / n, vu = su2 / n - mu * mu, mg = sg / n, vg = sg2 / n - mg * mg;
  CHECK_NEAR(mu, 0.5, 5 * sqrt(1.0 / 12.0 / n));
  CHECK_NEAR(vu, 1.0 / 12.0, 5 * sqrt(1.0 / 180.0 / n)); /* var of u^2-based estimate: 1/180 */
  CHECK_NEAR(mg, 0.0, 5 * sqrt(1.0 / n));
  CHECK_NEAR(vg, 1.0, 5 * sqrt(2.0 / n));

  /* Box-Muller: u1 = exp(-1/2) gives radius 1; u2 = 1/8 the angle pi/4 */
  double second;
  CHECK_NEAR(mmc_rng_box_muller(exp(-0.5), 0.125, &second), cos(MMC_PI / 4), 1e-15); /* rounding only */
  CHECK_NEAR(second, sin(MMC_PI / 4), 1e-15);
  /* u01 from bits: 0 -> 0, all ones -> 1 - 2^-53 */
  CHECK(mmc_rng_u01(0) == 0.0);
  CHECK(mmc_rng_u01(UINT64_MAX) == 1.0 - 1.0 / 9007199254740992.0);
  return TEST_SUMMARY();
}
