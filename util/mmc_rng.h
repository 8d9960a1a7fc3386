/* mmc_rng: seeded random numbers that are the same on every machine (same seed, same log).
 *
 * splitmix64 (Steele, Lea, Flood 2014): a full-period 64-bit generator, state advanced by the
 * golden-ratio increment and mixed.  mmc_rng_hash is the same mixing of one value, for streams
 * that must depend only on an index (a sweep's draw of case i does not depend on the draws before
 * it).  Normal samples by Box-Muller (two uniforms, two independent normals).  Pure C, no
 * allocation, no global state. */
#ifndef MMC_RNG_H
#define MMC_RNG_H

#include <stdint.h>

typedef struct mmc_rng {
  uint64_t state; /* splitmix64 state */
  double spare;   /* the second Box-Muller sample */
  int has_spare;
} mmc_rng;

void mmc_rng_seed(mmc_rng* r, uint64_t seed);
/* The next 64 random bits. */
uint64_t mmc_rng_u64(mmc_rng* r);
/* Uniform in the open interval (0, 1): 53 random bits, never 0 or 1. */
double mmc_rng_uniform(mmc_rng* r);
/* A standard normal sample (Box-Muller; every second call returns the spare). */
double mmc_rng_gauss(mmc_rng* r);

/* splitmix64 of one value: x + 0x9E3779B97F4A7C15, then the mixing; a stateless hash. */
uint64_t mmc_rng_hash(uint64_t x);
/* Uniform in [0, 1) from the top 53 bits of x. */
double mmc_rng_u01(uint64_t x);
/* Box-Muller of u1 in (0, 1] and u2 in [0, 1): returns sqrt(-2 ln u1) cos(2 pi u2); *second (when
 * not NULL) gets sqrt(-2 ln u1) sin(2 pi u2). */
double mmc_rng_box_muller(double u1, double u2, double* second);

#endif
