#include "mmc_rng.h"

#include <math.h>
#include <stddef.h>

#include "mmc_units.h"

static const uint64_t k_gamma = 0x9E3779B97F4A7C15ull;

static uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint64_t mmc_rng_hash(uint64_t x) { return mix(x + k_gamma); }

double mmc_rng_u01(uint64_t x) { return (double)(x >> 11) * (1.0 / 9007199254740992.0); }

double mmc_rng_box_muller(double u1, double u2, double* second) {
  double r = sqrt(-2.0 * log(u1));
  if (second) *second = r * sin(MMC_TWO_PI * u2);
  return r * cos(MMC_TWO_PI * u2);
}

void mmc_rng_seed(mmc_rng* r, uint64_t seed) {
  r->state = seed;
  r->spare = 0.0;
  r->has_spare = 0;
}

uint64_t mmc_rng_u64(mmc_rng* r) { return mix(r->state += k_gamma); }

double mmc_rng_uniform(mmc_rng* r) { return ((double)(mmc_rng_u64(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

double mmc_rng_gauss(mmc_rng* r) {
  if (r->has_spare) {
    r->has_spare = 0;
    return r->spare;
  }
  double u1 = mmc_rng_uniform(r), u2 = mmc_rng_uniform(r);
  r->has_spare = 1;
  return mmc_rng_box_muller(u1, u2, &r->spare);
}
