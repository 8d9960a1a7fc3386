#include "mmc_params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_parse.h"
#include "mmc_suggest.h"

static const mmc_param_info k_table[] = {
#define MMC_PARAM(name, unit, lo, hi, flags, desc) \
  {#name, unit, lo, hi, flags, desc, offsetof(mmc_params, name)},
#include "mmc_params_list.h"
#undef MMC_PARAM
};

enum { k_count = (int)(sizeof(k_table) / sizeof(k_table[0])) };

int mmc_param_count(void) { return k_count; }

const mmc_param_info* mmc_param_table(void) { return k_table; }

int mmc_param_find(const char* name) {
  if (!name) return -1;
  for (int i = 0; i < k_count; i++) {
    if (strcmp(k_table[i].name, name) == 0) return i;
  }
  return -1;
}

const char* mmc_param_suggest(const char* name) {
  mmc_suggester s; /* util/mmc_suggest.h: at most MMC_SUGGEST_MAX_DISTANCE (3) edits, the closest first */
  mmc_suggest_init(&s, name, MMC_SUGGEST_MAX_DISTANCE, 0);
  for (int i = 0; i < k_count; i++) mmc_suggest_offer(&s, k_table[i].name);
  return s.best;
}

double mmc_param_get(const mmc_params* p, int idx) {
  return *(const double*)((const char*)p + k_table[idx].offset);
}

void mmc_param_set(mmc_params* p, int idx, double value) {
  *(double*)((char*)p + k_table[idx].offset) = value;
}

int mmc_param_in_range(int idx, double v) {
  const mmc_param_info* t = &k_table[idx];
  if (!isfinite(v)) return 0;
  if ((t->flags & MMC_LO_OPEN) ? !(v > t->lo) : !(v >= t->lo)) return 0;
  if ((t->flags & MMC_HI_OPEN) ? !(v < t->hi) : !(v <= t->hi)) return 0;
  return 1;
}

const char* mmc_param_range_str(int idx, char* buf, size_t bufsz) {
  const mmc_param_info* t = &k_table[idx];
  snprintf(buf, bufsz, "%c%g, %g%c", (t->flags & MMC_LO_OPEN) ? '(' : '[', t->lo, t->hi,
           (t->flags & MMC_HI_OPEN) ? ')' : ']');
  return buf;
}

int mmc_params_parse_assignment(const char* assignment, int* index, double* value, char* err, size_t errsz) {
  const char* eq = assignment ? strchr(assignment, '=') : NULL;
  if (!eq || eq == assignment) {
    snprintf(err, errsz, "--set expects NAME=VALUE, got '%s'", assignment ? assignment : "");
    return -1;
  }
  char name[64];
  size_t n = (size_t)(eq - assignment);
  if (n >= sizeof(name)) {
    snprintf(err, errsz, "--set: parameter name too long in '%s'", assignment);
    return -1;
  }
  memcpy(name, assignment, n);
  name[n] = '\0';
  int idx = mmc_param_find(name);
  if (idx < 0) {
    const char* s = mmc_param_suggest(name);
    if (s)
      snprintf(err, errsz, "--set: unknown parameter '%s' (did you mean '%s'?)", name, s);
    else
      snprintf(err, errsz, "--set: unknown parameter '%s' (see 'mmcsim params' for the list)", name);
    return -1;
  }
  const char* val = eq + 1;
  double v = 0.0;
  int rc = mmc_parse_double(val, &v);
  char range[64];
  mmc_param_range_str(idx, range, sizeof(range));
  if (rc == MMC_PARSE_NOT_A_NUMBER) {
    snprintf(err, errsz, "--set %s: '%s' is not a number (allowed range %s %s)", name, val, range,
             k_table[idx].unit);
    return -1;
  }
  if (rc == MMC_PARSE_NOT_FINITE) {
    snprintf(err, errsz, "--set %s=%s: not a finite number, allowed %s %s", name, val, range,
             k_table[idx].unit);
    return -1;
  }
  if (!mmc_param_in_range(idx, v)) {
    snprintf(err, errsz, "--set %s=%s: out of range, allowed %s %s", name, val, range,
             k_table[idx].unit);
    return -1;
  }
  *index = idx;
  *value = v;
  return 0;
}

int mmc_params_set_assignment(mmc_params* p, const char* assignment, char* err, size_t errsz) {
  int idx;
  double v;
  if (mmc_params_parse_assignment(assignment, &idx, &v, err, errsz) != 0) return -1;
  mmc_param_set(p, idx, v);
  return 0;
}

int mmc_params_validate(const mmc_params* p, char* err, size_t errsz) {
  char range[64];
  for (int i = 0; i < k_count; i++) {
    double v = mmc_param_get(p, i);
    if (!mmc_param_in_range(i, v)) {
      snprintf(err, errsz, "parameter %s = %s is out of range, allowed %s %s", k_table[i].name, mmc_num_str(v).s,
               mmc_param_range_str(i, range, sizeof(range)), k_table[i].unit);
      return -1;
    }
  }
  if (p->servo_law != 0.0 && p->servo_law != 1.0) {
    snprintf(err, errsz, "parameter servo_law = %s: allowed 0 (PT2S) or 1 (PID on effort)", mmc_num_str(p->servo_law).s);
    return -1;
  }
  if (!(p->M > 4.0 * p->m)) {
    snprintf(err, errsz, "parameters M = %g and m = %g: the vehicle must weigh more than its four masses (M > 4 m)",
             p->M, p->m);
    return -1;
  }
  /* A rigid body's principal moments obey the triangle rule: each at most the sum of the other two
   * (I_zz = sum m (x^2 + y^2) <= I_xx + I_yy = sum m (x^2 + y^2 + 2 z^2), and so on). */
  static const char* const k_axis[3] = {"I_xx", "I_yy", "I_zz"};
  double I[3] = {p->I_xx, p->I_yy, p->I_zz};
  for (int a = 0; a < 3; a++) {
    int b = (a + 1) % 3, c = (a + 2) % 3;
    if (I[a] > I[b] + I[c]) {
      snprintf(err, errsz,
               "parameters %s = %g kg m^2 > %s + %s = %g + %g = %g kg m^2: no rigid body has these moments of "
               "inertia (each must be at most the sum of the other two)",
               k_axis[a], I[a], k_axis[b], k_axis[c], I[b], I[c], I[b] + I[c]);
      return -1;
    }
  }
  double rest = mmc_params_mass_rest(p);
  if (!(p->dl < rest)) {
    if (p->l_m > 0.0)
      snprintf(err, errsz, "parameter dl = %g is beyond the rail: allowed (0, l_m) = (0, %g) m", p->dl, rest);
    else
      snprintf(err, errsz, "parameter dl = %g is beyond the rail: allowed (0, L/2) = (0, %g) m", p->dl, rest);
    return -1;
  }
  return 0;
}

double mmc_params_hover_omega(const mmc_params* p) { return sqrt(p->M * p->g / (4.0 * p->b_f)); }

double mmc_params_mass_rest(const mmc_params* p) { return p->l_m > 0.0 ? p->l_m : 0.5 * p->L; }

double mmc_params_mass_rotor_ratio(const mmc_params* p) {
  return 2.0 * p->m * p->g / (4.0 * p->b_f * mmc_params_hover_omega(p) * p->L);
}
