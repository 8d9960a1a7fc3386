/* Tests of params/mmc_paper: the table of the paper's printed values.
 *  - structure: one row per id, in id order; names unique snake_case keys; every
 *    row has unit, where and a what that starts with its kind; lookups round-trip;
 *  - the values: printed with the paper's digits they reproduce the text of
 *    docs/MODEL.md (sections 3, 6, 6.1) character for character;
 *  - consistency the paper's own algebra demands: (61) follows from (39) with
 *    Kp_in and the forward-Euler integrator, (39) has the integrator pole at z = 1,
 *    and its servo poles have the identified servo's damping (A13). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mmc_paper.h"
#include "test_util.h"

/* Table 1's sample time (MODEL.md section 1), the one (39) and (61) were computed with. */
#define TABLE1_T_S 0.01

static int is_key(const char* s) {
  if (!s || !((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z'))) return 0;
  for (const char* c = s; *c; c++) {
    int ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_';
    if (!ok || (c[0] == '_' && (c[1] == '_' || c[1] == '\0'))) return 0;
  }
  return 1;
}

static int has_kind(const char* what) {
  static const char* const kinds[] = {"result: ", "condition: ", "constant: ", "claim: "};
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
    if (strncmp(what, kinds[k], strlen(kinds[k])) == 0) return 1;
  return 0;
}

/* "c0 z^n + c1 z^(n-1) ... + cn", leading 1 omitted, as MODEL.md prints a polynomial. */
static void poly_text(const double* c, int n, char* buf, size_t bufsz) {
  size_t u = 0;
  buf[0] = '\0';
  for (int i = 0; i < n && u < bufsz; i++) {
    int pw = n - 1 - i;
    double a = fabs(c[i]);
    const char* sign = c[i] < 0 ? (i ? " - " : "-") : (i ? " + " : "");
    char coef[32] = "", zp[16] = "";
    if (!(a == 1.0 && pw > 0)) snprintf(coef, sizeof coef, "%g%s", a, pw > 0 ? " " : "");
    if (pw > 1) snprintf(zp, sizeof zp, "z^%d", pw);
    else if (pw == 1) snprintf(zp, sizeof zp, "z");
    u += (size_t)snprintf(buf + u, bufsz - u, "%s%s%s", sign, coef, zp);
  }
}

static double poly_at(const double* c, int n, double z) {
  double v = 0.0;
  for (int i = 0; i < n; i++) v = v * z + c[i];
  return v;
}

static void test_structure(void) {
  int n = -1;
  const mmc_paper_value* t = mmc_paper_table(&n);
  CHECK(t != NULL);
  CHECK(n == MMC_PAPER_COUNT);
  CHECK(mmc_paper_table(NULL) == t);
  for (int i = 0; i < n; i++) {
    const mmc_paper_value* r = &t[i];
    CHECK(r->id == (mmc_paper_id)i); /* ids in table order */
    CHECK(mmc_paper_row((mmc_paper_id)i) == r);
    CHECK(mmc_paper((mmc_paper_id)i) == r->value);
    CHECK(is_key(r->name));
    CHECK(r->unit && r->unit[0]);
    CHECK(r->where && r->where[0]);
    CHECK(r->what && has_kind(r->what) && strlen(r->what) > strlen("condition: ") + 10);
    CHECK(strchr(r->what, '\n') == NULL); /* one line */
    /* only a claim may be a coded non-number (INFINITY); nothing is NaN */
    CHECK(!isnan(r->value));
    if (!isfinite(r->value)) CHECK(strncmp(r->what, "claim: ", 7) == 0);
    CHECK(mmc_paper_find(r->name) == r); /* round trip */
    for (int j = 0; j < i; j++) CHECK(strcmp(t[j].name, r->name) != 0); /* unique */
  }
  CHECK(mmc_paper_find(NULL) == NULL);
  CHECK(mmc_paper_find("") == NULL);
  CHECK(mmc_paper_find("no_such_value") == NULL);
  CHECK(mmc_paper_find("CROSSOVER_MMC_RAD_S") == NULL); /* exact names only */
  CHECK(mmc_paper_find("crossover_mmc_rad_s ") == NULL);
  CHECK(mmc_paper_row(MMC_PAPER_COUNT) == NULL);
  CHECK(mmc_paper_row((mmc_paper_id)-1) == NULL);
  CHECK(isnan(mmc_paper(MMC_PAPER_COUNT)));
  CHECK(isnan(mmc_paper((mmc_paper_id)-1)));
}

static void test_polys(void) {
  double c[MMC_PAPER_POLY_MAX + 1];
  const int want[MMC_PAPER_POLY_COUNT] = {3, 4, 3, 5};
  for (int p = 0; p < MMC_PAPER_POLY_COUNT; p++) {
    int n = -1;
    int first = mmc_paper_poly_first((mmc_paper_poly_id)p, &n);
    CHECK(n == want[p] && n <= MMC_PAPER_POLY_MAX);
    CHECK(mmc_paper_poly((mmc_paper_poly_id)p, c, MMC_PAPER_POLY_MAX) == n);
    for (int i = 0; i < n; i++) CHECK(c[i] == mmc_paper((mmc_paper_id)(first + i)));
    c[0] = 42.0;
    CHECK(mmc_paper_poly((mmc_paper_poly_id)p, c, n - 1) == -1 && c[0] == 42.0); /* too small: untouched */
    CHECK(mmc_paper_poly((mmc_paper_poly_id)p, NULL, n) == -1);
  }
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_COUNT, c, MMC_PAPER_POLY_MAX) == -1);
  CHECK(mmc_paper_poly_first(MMC_PAPER_POLY_COUNT, NULL) == -1);
  /* the denominators are monic, as printed */
  CHECK(mmc_paper(MMC_PAPER_EQ39_DEN_Z3) == 1.0 && mmc_paper(MMC_PAPER_EQ61_DEN_Z4) == 1.0);
}

/* The reference's text, reproduced from the table with the paper's own digits. */
static void test_printed(void) {
  double n39[5], d39[5], n61[5], d61[5];
  char a[160], b[160], s[400];
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ39_NUM, n39, 5) == 3 && mmc_paper_poly(MMC_PAPER_POLY_EQ39_DEN, d39, 5) == 4);
  CHECK(mmc_paper_poly(MMC_PAPER_POLY_EQ61_NUM, n61, 5) == 3 && mmc_paper_poly(MMC_PAPER_POLY_EQ61_DEN, d61, 5) == 5);
  /* MODEL.md section 3, (39), and section 6, A9, (61) */
  static const char k39[] = "(-0.03377 z^2 + 0.06832 z - 0.03379) / (z^3 - 2.724 z^2 + 2.473 z - 0.749)";
  static const char k61[] =
      "(-0.0002364 z^2 + 0.0004782 z - 0.0002365) / (z^4 - 3.748 z^3 + 5.268 z^2 - 3.293 z + 0.7727)";
  poly_text(n39, 3, a, sizeof a);
  poly_text(d39, 4, b, sizeof b);
  snprintf(s, sizeof s, "(%s) / (%s)", a, b);
  CHECK(strcmp(s, k39) == 0);
  if (strcmp(s, k39)) printf("(39) from the table: %s\n", s);
  poly_text(n61, 3, a, sizeof a);
  poly_text(d61, 5, b, sizeof b);
  snprintf(s, sizeof s, "(%s) / (%s)", a, b);
  CHECK(strcmp(s, k61) == 0);
  if (strcmp(s, k61)) printf("(61) from the table: %s\n", s);

  /* single values, as MODEL.md prints them (section 6 and 6.1) */
  static const struct {
    const char* name;
    const char* printed;
    const char* where;
  } spots[] = {
      {"crossover_mmc_rad_s", "2.68", "(49)"},
      {"crossover_rotor_rad_s", "0.12", "(49)"},
      {"gain_margin_mmc_pt1", "inf", "A2, Fig. 4"},
      {"kappa_1", "0.1404", "(53)"},
      {"lambda_3", "2.0159", "(54)"},
      {"lambda_1", "0.0702", "(54)"},
      {"max_ang_acc_rad_s2", "0.93", "(57)"},
      {"optimal_arm_length_m", "0.84", "Fig. 5, (56)"},
      {"a4_zeta_mm", "0.7", "Fig. 7"},
      {"a4_I_yy_kgm2", "6", "Fig. 7"},
      {"a4_gain_margin_min", "5", "Fig. 7"},
      {"a4_phase_margin_min_deg", "60", "Fig. 7"},
      {"a4_omega_mm_lo_rad_s", "1", "Fig. 7"},
      {"a4_omega_mm_hi_rad_s", "50", "Fig. 7"},
      {"a4_I_yy_lo_kgm2", "2", "Fig. 7"},
      {"a4_I_yy_hi_kgm2", "10", "Fig. 7"},
      {"omega_mm_min_rad_s", "12", "Fig. 7"},
      {"a5_step_m", "0.25", "(58)-(59), Fig. 8"},
      {"servo_inside_curve", "1", "Fig. 8"},
      {"a7_z_m_lo_m", "-0.2", "Figs. 10-12"},
      {"a7_z_m_hi_m", "0.2", "Figs. 10-12"},
      {"a7_z_m_abs_min_m", "0.01", "Figs. 10-12"},
      {"a8_rate_kp", "1.5", "Fig. 13"},
      {"a8_z_m_design_m", "0", "Fig. 13"},
      {"a8_z_m_stable_m", "-0.2", "Fig. 13"},
      {"a8_z_m_boundary_m", "0.2", "Fig. 13"},
      {"design_kp_in", "0.7", "A9, (61)"},
      {"design_kp_out", "1.4", "A9, (61)"},
      {"outer_critical_gain", "8.2", "(61), A10"},
      {"outer_critical_gain_simulation", "7.5", "Figs. 17, 18"},
      {"a10_ramp_step", "1", "Figs. 17, 18"},
      {"a10_ramp_period_s", "10", "Figs. 17, 18"},
      {"cascade_rise_s_simulation", "1", "Figs. 15, 16"},
      {"identified_I_xx_kgm2", "6.8", "A12, (62)"},
      {"identified_I_yy_kgm2", "6.5", "A12, (62)"},
      {"identified_omega_mm_rad_s", "17", "A13, (29)"},
      {"identified_zeta_mm", "0.85", "A13, (29)"},
  };
  for (size_t i = 0; i < sizeof spots / sizeof spots[0]; i++) {
    const mmc_paper_value* r = mmc_paper_find(spots[i].name);
    CHECK(r != NULL);
    if (!r) {
      printf("missing row %s\n", spots[i].name);
      continue;
    }
    char v[32];
    snprintf(v, sizeof v, "%g", r->value);
    CHECK(strcmp(v, spots[i].printed) == 0);
    CHECK(strcmp(r->where, spots[i].where) == 0);
    if (strcmp(v, spots[i].printed) || strcmp(r->where, spots[i].where))
      printf("%s: %s %s, reference %s %s\n", r->name, v, r->where, spots[i].printed, spots[i].where);
  }
  /* every id is MMC_PAPER_ + its name in capitals: spot-check a few ids against their names */
  CHECK(strcmp(mmc_paper_row(MMC_PAPER_CROSSOVER_MMC_RAD_S)->name, "crossover_mmc_rad_s") == 0);
  CHECK(strcmp(mmc_paper_row(MMC_PAPER_A4_I_YY_KGM2)->name, "a4_I_yy_kgm2") == 0);
  CHECK(strcmp(mmc_paper_row(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION)->name, "outer_critical_gain_simulation") == 0);
  CHECK(strcmp(mmc_paper_row(MMC_PAPER_IDENTIFIED_ZETA_MM)->name, "identified_zeta_mm") == 0);
  CHECK(strcmp(mmc_paper_row(MMC_PAPER_EQ61_DEN_Z0)->name, "eq61_den_z0") == 0);
}

/* The paper's numbers agree with one another where its algebra ties them. */
static void test_consistency(void) {
  double n39[3], d39[4], n61[3], d61[5];
  mmc_paper_poly(MMC_PAPER_POLY_EQ39_NUM, n39, 3);
  mmc_paper_poly(MMC_PAPER_POLY_EQ39_DEN, d39, 4);
  mmc_paper_poly(MMC_PAPER_POLY_EQ61_NUM, n61, 3);
  mmc_paper_poly(MMC_PAPER_POLY_EQ61_DEN, d61, 5);
  const double kp = mmc_paper(MMC_PAPER_DESIGN_KP_IN), T = TABLE1_T_S;

  /* (38) has an integrator: (39)'s denominator vanishes at z = 1.  Four coefficients
   * rounded to 3 decimals: at most 4 * 5e-4 off. */
  CHECK_NEAR(poly_at(d39, 4, 1.0), 0.0, 2e-3);

  /* (61) = Kp_in G / (1 + Kp_in G) * T_s / (z - 1) with G = (39) (forward Euler, MODEL.md
   * section 6):  num(61) = Kp_in T_s num(39).  Both rounded to 4 significant digits:
   * relative 5e-5 / 2.364 + 5e-6 / 0.03377 < 4e-4. */
  for (int i = 0; i < 3; i++) CHECK_REL(n61[i], kp * T * n39[i], 4e-4);
  /* den(61) = (z - 1) (den(39) + Kp_in num(39)); each coefficient sums two rounded (39)
   * coefficients (+-5e-4 each) and is itself rounded (+-5e-4): 1.5e-3 absolute. */
  double q[4] = {d39[0], d39[1] + kp * n39[0], d39[2] + kp * n39[1], d39[3] + kp * n39[2]};
  double e[5] = {q[0], q[1] - q[0], q[2] - q[1], q[3] - q[2], -q[3]};
  for (int i = 0; i < 5; i++) CHECK_NEAR(d61[i], e[i], 1.5e-3);

  /* (39)'s servo poles: den(39) = (z - 1)(z^2 + a z + b), b = -den_z0 = |p|^2 = exp(-2 zeta
   * omega T_s) for the PT2S poles.  With the identified servo (A13, = Table 1's):
   * zeta omega = 14.45 1/s.  b = 0.749 +- 5e-4 gives zeta omega to 2.3e-3 relative; 3e-3. */
  double zw = -log(-d39[3]) / (2.0 * T);
  CHECK_REL(zw, mmc_paper(MMC_PAPER_IDENTIFIED_ZETA_MM) * mmc_paper(MMC_PAPER_IDENTIFIED_OMEGA_MM_RAD_S), 3e-3);

  /* A4: the exact limit of the gain margin at z_m = 0 is 5 m g / (zeta I) = 11.68 rad/s
   * (cli analyze's note; Table 1 m = 1 kg, g = 9.81); the paper's 12 is it rounded up. */
  double lim = mmc_paper(MMC_PAPER_A4_GAIN_MARGIN_MIN) * 1.0 * 9.81 /
               (mmc_paper(MMC_PAPER_A4_ZETA_MM) * mmc_paper(MMC_PAPER_A4_I_YY_KGM2));
  CHECK(mmc_paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S) >= lim && mmc_paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S) - lim < 1.0);

  /* orderings the rows' meanings imply */
  CHECK(mmc_paper(MMC_PAPER_A4_OMEGA_MM_LO_RAD_S) < mmc_paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S));
  CHECK(mmc_paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S) < mmc_paper(MMC_PAPER_A4_OMEGA_MM_HI_RAD_S));
  CHECK(mmc_paper(MMC_PAPER_A4_I_YY_LO_KGM2) < mmc_paper(MMC_PAPER_A4_I_YY_KGM2));
  CHECK(mmc_paper(MMC_PAPER_A4_I_YY_KGM2) < mmc_paper(MMC_PAPER_A4_I_YY_HI_KGM2));
  CHECK(mmc_paper(MMC_PAPER_A7_Z_M_LO_M) < -mmc_paper(MMC_PAPER_A7_Z_M_ABS_MIN_M));
  CHECK(mmc_paper(MMC_PAPER_A7_Z_M_ABS_MIN_M) < mmc_paper(MMC_PAPER_A7_Z_M_HI_M));
  CHECK(mmc_paper(MMC_PAPER_DESIGN_KP_OUT) < mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION));
  CHECK(mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION) < mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN));
  CHECK(mmc_paper(MMC_PAPER_CROSSOVER_ROTOR_RAD_S) < mmc_paper(MMC_PAPER_CROSSOVER_MMC_RAD_S));
}

int main(void) {
  test_structure();
  test_polys();
  test_printed();
  test_consistency();
  return TEST_SUMMARY();
}
