/* The tests' own closed form of the PT2S 1 / (s^2/w^2 + 2 z s/w + 1), z < 1 (independent of
 * analysis/'s ana_pt2s_step): its unit step response, the response's first two derivatives and the
 * first time it reaches a level (header-only, like test_util.h). */
#ifndef MMC_TEST_PT2S_H
#define MMC_TEST_PT2S_H

#include <math.h>

#include "mmc_units.h"

static inline double test_pt2s_step(double t, double w, double z) {
  double wd = w * sqrt(1.0 - z * z);
  return 1.0 - exp(-z * w * t) * (cos(wd * t) + z / sqrt(1.0 - z * z) * sin(wd * t));
}

static inline double test_pt2s_step_dot(double t, double w, double z) {
  double wd = w * sqrt(1.0 - z * z);
  return w / sqrt(1.0 - z * z) * exp(-z * w * t) * sin(wd * t);
}

/* y'' = w^2 (1 - y) - 2 z w y' */
static inline double test_pt2s_step_ddot(double t, double w, double z) {
  return w * w * (1.0 - test_pt2s_step(t, w, z)) - 2.0 * z * w * test_pt2s_step_dot(t, w, z);
}

/* The first time the step response reaches level y: bisection on [0, first peak], where it rises
 * (independent of any sampling). */
static inline double test_pt2s_time_to(double y, double w, double z) {
  double lo = 0.0, hi = MMC_PI / (w * sqrt(1.0 - z * z));
  for (int i = 0; i < 200; i++) {
    double mid = 0.5 * (lo + hi);
    if (test_pt2s_step(mid, w, z) < y) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

#endif
