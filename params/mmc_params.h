/* mmc_params: the one parameter set every part of mmcsim speaks.
 *
 * Filled once, in this order: the MJCF model's <custom><numeric> values (the
 * paper's Table 1 for models/mmc_quad.xml), the scenario's `params:` overrides,
 * then `--set NAME=VALUE` from the command line.  The simulation edits the
 * compiled model to match it; the analysis takes the very same struct.
 *
 * Pure C, no MuJoCo: controllers and analysis build and test without it.
 */
#ifndef MMC_PARAMS_H
#define MMC_PARAMS_H

#include <stddef.h>

enum { MMC_LO_OPEN = 1, MMC_HI_OPEN = 2 };

typedef struct mmc_params {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) double name;
#include "mmc_params_list.h"
#undef MMC_PARAM
} mmc_params;

/* One row of the canonical table. */
typedef struct mmc_param_info {
  const char* name;   /* canonical name, as in MODEL.md, MJCF, YAML, --set, JSON */
  const char* unit;   /* SI unit, "1" when dimensionless */
  double lo, hi;      /* allowed range */
  int flags;          /* MMC_LO_OPEN, MMC_HI_OPEN */
  const char* desc;   /* one-line meaning */
  size_t offset;      /* offsetof(mmc_params, name) */
} mmc_param_info;

/* Number of canonical parameters and their table (in list order). */
int mmc_param_count(void);
const mmc_param_info* mmc_param_table(void);

/* Index of a parameter by exact name, or -1. */
int mmc_param_find(const char* name);

/* Closest canonical name to a misspelt one (edit distance <= 3), or NULL. */
const char* mmc_param_suggest(const char* name);

/* Read / write a parameter by index. */
double mmc_param_get(const mmc_params* p, int idx);
void mmc_param_set(mmc_params* p, int idx, double value);

/* Is value inside parameter idx's range (NaN and Inf never are)? */
int mmc_param_in_range(int idx, double value);

/* The range of parameter idx as text, e.g. "(0, 1e+04]", into buf. */
const char* mmc_param_range_str(int idx, char* buf, size_t bufsz);

/* Parse "NAME=VALUE" (--set: full strtod end-pointer check, range check): the parameter's index
 * and the value.  0, or -1 with a message naming the option, the parameter (did-you-mean) and the
 * allowed range. */
int mmc_params_parse_assignment(const char* assignment, int* index, double* value, char* err, size_t errsz);
/* The same, and the value applied to p. */
int mmc_params_set_assignment(mmc_params* p, const char* assignment, char* err, size_t errsz);

/* Every parameter in range, and the cross-field rules (M > 4 m, dl < L/2, ...).
 * Returns 0, or -1 with a message in err naming the field(s) and the rule. */
int mmc_params_validate(const mmc_params* p, char* err, size_t errsz);

/* Rotor speed at which the four rotors carry M g: sqrt(M g / (4 b_f)). */
double mmc_params_hover_omega(const mmc_params* p);

/* The masses' rest position from the centre along their arms, m: l_m, or L/2 (mid-arm) when l_m = 0. */
double mmc_params_mass_rest(const mmc_params* p);
/* The rotor differential that gives the moment of a metre of mass reference, (rad/s) per m:
 * k_m / k_r, k_m = 2 m g (N m per m: both masses of an axis), k_r = 4 b_f w_h L (N m per rad/s of
 * rotor differential at the hover speed w_h).  The hybrid controller's slow-path gain
 * (controllers/ctl_hybrid.h) is K_h = omega_h k_m / k_r. */
double mmc_params_mass_rotor_ratio(const mmc_params* p);

#endif
