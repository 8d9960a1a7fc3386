/* mmcsim check-model (sim/sim_check_model.h): expected numbers from the geometry, by hand.
 *  - models/mmc_quad.xml and models/mmc_gimbal.xml: every part present, mass 34 kg and I_xx, I_yy of
 *    Table 1 about the CoG (mmc_model_apply's construction; 1e-9), the whole +-0.25 m travel clear
 *    (inner face at 0.13 vs the hub's 0.125, outer at 0.71 vs the stop at 0.715).
 *  - --set dl=0.3 on the flight model: the inner face L/2 + x - 0.04 meets the hub (radius 0.125) at
 *    x = -0.255 (masses 1, 2; +0.255 for 3, 4, whose axes point inward); the stops move with dl.
 *  - tests/data/check_hub.xml (a collar of radius 0.2): usable inward travel 0.18 m.
 *  Tolerance 0.1 mm: the bisection stops at 0.05 mm, libccd's GJK tolerance is 1e-6.
 *  - tests/plugin/broken_*.xml: the missing parts are named. */
#include <stdio.h>
#include <string.h>

#include "sim_check_model.h"
#include "test_util.h"

static void expect(const char* rel, const char* const* sets, int n, double inward) {
  static sim_check_model_result r;
  char path[1024];
  mmc_err e;
  sim_overrides ov;
  sim_overrides_clear(&ov);
  snprintf(path, sizeof path, "%s/%s", MMC_SOURCE_DIR, rel);
  CHECK(sim_overrides_parse(&ov, sets, n, &e) == 0);
  CHECK(sim_check_model(path, &ov, &r, &e) == 0);
  CHECK(r.parts_ok && r.n_problems == 0);
  double dl = r.p.dl;
  for (int j = 0; j < 4; j++) {
    const sim_check_travel* t = &r.travel[j];
    int axis_inward_neg = j < 2; /* masses 1, 2 slide along +x, +y: inward is negative */
    double lo = axis_inward_neg ? -inward : -dl, hi = axis_inward_neg ? dl : inward;
    printf("%s mass %d: %.5f .. %.5f (%s | %s), expected %.5f .. %.5f\n", rel, j + 1, t->lo_m, t->hi_m, t->lo_by,
           t->hi_by, lo, hi);
    CHECK(!t->blocked_at_rest);
    CHECK_NEAR(t->lo_m, lo, 1e-4);
    CHECK_NEAR(t->hi_m, hi, 1e-4);
  }
  CHECK(r.travel_reduced == (inward < dl - 1e-9));
}

int main(void) {
  static sim_check_model_result r;
  mmc_err e;
  /* a model MuJoCo cannot load: its message (several lines from tinyxml2) on
   * one line, as run prints it (sim_load_model) */
  CHECK(sim_check_model(MMC_SOURCE_DIR "/tests/bad_inputs/models/malformed.xml", NULL, &r, &e) == -1);
  CHECK(strstr(e.msg, "cannot load '") && strstr(e.msg, "XML parse error"));
  CHECK(strchr(e.msg, '\n') == NULL);
  CHECK(sim_check_model(MMC_SOURCE_DIR "/models/mmc_quad.xml", NULL, &r, &e) == 0);
  CHECK_NEAR(r.mass_kg, 34.0, 1e-9);
  CHECK_NEAR(r.inertia_kgm2[0], 6.8, 1e-9);
  CHECK_NEAR(r.inertia_kgm2[1], 6.5, 1e-9);
  CHECK_NEAR(r.cog_b_m[2], 4 * 1.0 * 0.05 / 34.0, 1e-12);
  expect("models/mmc_quad.xml", NULL, 0, 0.25);
  expect("models/mmc_gimbal.xml", NULL, 0, 0.25);
  CHECK(sim_check_model(MMC_SOURCE_DIR "/models/mmc_gimbal.xml", NULL, &r, &e) == 0);
  CHECK(r.is_gimbal);
  CHECK_NEAR(r.mass_kg, 34.0, 1e-9); /* the ring is not the vehicle */
  const char* wide[] = {"dl=0.3"};
  expect("models/mmc_quad.xml", wide, 1, 0.125 + 0.04 - 0.42 < 0 ? 0.42 - 0.04 - 0.125 : 0);
  expect("tests/data/check_hub.xml", NULL, 0, 0.42 - 0.04 - 0.2);

  CHECK(sim_check_model(MMC_SOURCE_DIR "/tests/plugin/broken_elements.xml", NULL, &r, &e) == 0);
  printf("broken_elements: %s", r.problems);
  CHECK(!r.parts_ok && r.n_problems > 0 && strstr(r.problems, "model lacks") != NULL);
  CHECK(sim_check_model(MMC_SOURCE_DIR "/tests/plugin/broken_numerics.xml", NULL, &r, &e) == 0);
  printf("broken_numerics: %s", r.problems);
  CHECK(!r.parts_ok && strstr(r.problems, "Ki_out") && strstr(r.problems, "thrust_scale"));
  CHECK(sim_check_model("/nonexistent.xml", NULL, &r, &e) == -1);
  return TEST_SUMMARY();
}
