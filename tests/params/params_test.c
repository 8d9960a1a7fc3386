/* Tests of params/mmc_params: parsing, ranges, suggestions, cross-field rules. */
#include <math.h>
#include <string.h>

#include "mmc_params.h"
#include "test_util.h"

static void fill_valid(mmc_params* p) {
  /* Any in-range set; the values themselves are not under test here. */
  for (int i = 0; i < mmc_param_count(); i++) {
    const mmc_param_info* t = &mmc_param_table()[i];
    double v = t->lo > 0.0 ? t->lo * 2.0 : 0.5 * (t->lo + t->hi);
    if (t->lo == 0.0) v = 0.01;
    mmc_param_set(p, i, v);
  }
  p->M = 34.0;
  p->m = 1.0;
  p->L = 0.84;
  p->dl = 0.25;
  p->l_m = 0.0; /* the masses at mid-arm, L/2 */
  p->servo_law = 0.0; /* PT2S */
}

int main(void) {
  mmc_params p;
  char err[256];
  fill_valid(&p);
  CHECK(mmc_params_validate(&p, err, sizeof err) == 0);

  /* the travel must stay below the masses' rest position: L/2, or l_m when given */
  p.l_m = 0.2;
  CHECK(mmc_params_validate(&p, err, sizeof err) == -1);
  CHECK(strstr(err, "dl") && strstr(err, "l_m"));
  p.l_m = 0.5;
  CHECK(mmc_params_validate(&p, err, sizeof err) == 0);
  CHECK(mmc_params_mass_rest(&p) == 0.5);
  p.l_m = 0.0;
  CHECK(mmc_params_mass_rest(&p) == 0.42);

  CHECK(mmc_param_find("z_m") >= 0);
  CHECK(mmc_param_find("nope") == -1);

  CHECK(mmc_params_set_assignment(&p, "z_m=-0.1", err, sizeof err) == 0);
  CHECK(p.z_m == -0.1);
  CHECK(mmc_params_set_assignment(&p, "I_yy=4", err, sizeof err) == 0);
  CHECK(p.I_yy == 4.0);

  /* Not a number: full end-pointer check, so "0.1x" and "" are rejected. */
  CHECK(mmc_params_set_assignment(&p, "z_m=0.1x", err, sizeof err) == -1);
  CHECK(strstr(err, "z_m") && strstr(err, "not a number"));
  CHECK(mmc_params_set_assignment(&p, "z_m=", err, sizeof err) == -1);
  CHECK(mmc_params_set_assignment(&p, "z_m", err, sizeof err) == -1);

  /* Out of range, NaN and Inf, with the range in the message. */
  CHECK(mmc_params_set_assignment(&p, "m=0", err, sizeof err) == -1);
  CHECK(strstr(err, "m=0") && strstr(err, "(0,"));
  CHECK(mmc_params_set_assignment(&p, "zeta_mm=-0.1", err, sizeof err) == -1);
  CHECK(mmc_params_set_assignment(&p, "T_s=0", err, sizeof err) == -1);
  double g_before = p.g;
  CHECK(mmc_params_set_assignment(&p, "g=nan", err, sizeof err) == -1);
  CHECK(strstr(err, "g=nan: not a finite number") && strstr(err, "[0, 100]")); /* not "out of range" */
  CHECK(mmc_params_set_assignment(&p, "g=inf", err, sizeof err) == -1);
  CHECK(strstr(err, "not a finite number") && !strstr(err, "out of range"));
  CHECK(mmc_params_set_assignment(&p, "g=-Infinity", err, sizeof err) == -1);
  CHECK(strstr(err, "not a finite number"));
  CHECK(mmc_params_set_assignment(&p, "g=1e999", err, sizeof err) == -1); /* overflow: not a number (ERANGE) */
  CHECK(strstr(err, "is not a number"));
  CHECK(p.g == g_before); /* a rejected assignment leaves the value alone */

  /* Unknown names get a did-you-mean. */
  CHECK(mmc_params_set_assignment(&p, "Z_m=1", err, sizeof err) == -1); /* names are case-sensitive */
  CHECK(strstr(err, "did you mean 'z_m'"));
  CHECK(mmc_params_set_assignment(&p, "omega_m=1", err, sizeof err) == -1);
  CHECK(strstr(err, "did you mean"));
  CHECK(mmc_param_suggest("Kp_inn") && strcmp(mmc_param_suggest("Kp_inn"), "Kp_in") == 0);

  /* Cross-field rules. */
  fill_valid(&p);
  p.dl = 0.5;
  CHECK(mmc_params_validate(&p, err, sizeof err) == -1 && strstr(err, "dl"));
  fill_valid(&p);
  p.m = 10.0;
  CHECK(mmc_params_validate(&p, err, sizeof err) == -1 && strstr(err, "M > 4 m"));

  /* Hover speed from the formula: b_f w^2 = M g / 4. */
  fill_valid(&p);
  p.M = 34.0;
  p.g = 9.81;
  p.b_f = 4.56e-4;
  double w = mmc_params_hover_omega(&p);
  CHECK_REL(4.0 * p.b_f * w * w, p.M * p.g, 1e-12); /* exact up to rounding */
  return TEST_SUMMARY();
}
