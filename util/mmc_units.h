/* mmc_units: the constants and conversions every layer shares.  SI inside; degrees only at the
 * boundary (YAML, logs, tables).  One spelling of pi for the whole project. */
#ifndef MMC_UNITS_H
#define MMC_UNITS_H

#define MMC_PI 3.14159265358979323846
#define MMC_TWO_PI 6.283185307179586          /* 2 pi, the same double as 2.0 * MMC_PI */
#define MMC_DEG_PER_RAD 57.29577951308232     /* 180 / pi: degrees = radians * this, radians = degrees / this */

/* x limited to [lo, hi] (lo <= hi); NaN stays NaN. */
static inline double mmc_clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

#endif
