/* mmcsim check-model (sim/sim_check_model.h): expected numbers from the geometry, by hand.
 *  - models/mmc_quad.xml and models/mmc_gimbal.xml: every part present, mass 34 kg and I_xx, I_yy of
 *    Table 1 about the CoG (mmc_model_apply's construction; 1e-9), the whole +-0.25 m travel clear
 *    (inner face at 0.13 vs the hub's 0.125, outer at 0.71 vs the stop at 0.715).
 *  - --set dl=0.3 on the flight model: the inner face L/2 + x - 0.04 meets the hub (radius 0.125) at
 *    x = -0.255 (masses 1, 2; +0.255 for 3, 4, whose axes point inward); the stops move with dl.
 *  - tests/data/check_hub.xml (a collar of radius 0.2): usable inward travel 0.18 m.
 *  Tolerance 0.1 mm: the bisection stops at 0.05 mm, libccd's GJK tolerance is 1e-6.
 *  - models/morus_gazebo.xml: the mass properties derived here again from the Gazebo model's own numbers
 *    (base link 30 kg, diag(5.5, 5.5, 6.5) about its origin; four 0.2 kg rotor links at 0.895 m, 0.15 m
 *    up; four 1 kg cubes of 0.08 m resting 0.5 m out, 0.05 m up) by the parallel-axis theorem, against
 *    what check-model measures on the compiled model (1e-9 relative: the model's numerics carry 12
 *    digits); the whole +-0.3 m travel clear.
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

/* The Gazebo model's overall mass properties about the system CoG, masses at rest, from its own numbers
 * (spec: the released simulator's URDF); z measured from the base link's origin. */
static void gazebo_expected(double* mass_kg, double inertia[3], double* cog_above_base_m) {
  const double m_base = 30.0, i_base[3] = {5.5, 5.5, 6.5}, m_rot = 0.2, l_rot = 0.895, z_rot = 0.15;
  const double m_mass = 1.0, cube = 0.08, l_rest = 0.5, z_mass = 0.05;
  const double dir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  double pts[9][4] = {{m_base, 0, 0, 0}}; /* mass, x, y, z */
  for (int j = 0; j < 4; j++) {
    double r1[4] = {m_rot, dir[j][0] * l_rot, dir[j][1] * l_rot, z_rot};
    double r2[4] = {m_mass, dir[j][0] * l_rest, dir[j][1] * l_rest, z_mass};
    memcpy(pts[1 + j], r1, sizeof r1);
    memcpy(pts[5 + j], r2, sizeof r2);
  }
  double mt = 0.0, mz = 0.0;
  for (int i = 0; i < 9; i++) {
    mt += pts[i][0];
    mz += pts[i][0] * pts[i][3];
  }
  double zc = mz / mt, i_cube = m_mass * cube * cube / 6.0;
  for (int k = 0; k < 3; k++) inertia[k] = i_base[k] + 4.0 * i_cube;
  for (int i = 0; i < 9; i++) {
    double x = pts[i][1], y = pts[i][2], z = pts[i][3] - zc, mi = pts[i][0];
    inertia[0] += mi * (y * y + z * z);
    inertia[1] += mi * (x * x + z * z);
    inertia[2] += mi * (x * x + y * y);
  }
  *mass_kg = mt;
  *cog_above_base_m = zc;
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

  double gz_mass, gz_inertia[3], gz_cog;
  gazebo_expected(&gz_mass, gz_inertia, &gz_cog);
  CHECK(sim_check_model(MMC_SOURCE_DIR "/models/morus_gazebo.xml", NULL, &r, &e) == 0);
  printf("morus_gazebo: M %.9g (%.9g), I %.9g %.9g %.9g (%.9g %.9g %.9g)\n", r.mass_kg, gz_mass, r.inertia_kgm2[0],
         r.inertia_kgm2[1], r.inertia_kgm2[2], gz_inertia[0], gz_inertia[1], gz_inertia[2]);
  CHECK(r.parts_ok && r.n_problems == 0);
  CHECK_NEAR(r.mass_kg, gz_mass, 1e-9 * gz_mass);
  for (int k = 0; k < 3; k++) CHECK_NEAR(r.inertia_kgm2[k], gz_inertia[k], 1e-9 * gz_inertia[k]);
  /* the CoG from the rigid body's CoG (0.12 / 30.8 above the base origin) */
  CHECK_NEAR(r.cog_b_m[2], gz_cog - 0.2 * 4 * 0.15 / 30.8, 1e-9);
  CHECK_NEAR(r.p.l_m, 0.5, 0.0);
  expect("models/morus_gazebo.xml", NULL, 0, 0.3);

  CHECK(sim_check_model(MMC_SOURCE_DIR "/tests/plugin/broken_elements.xml", NULL, &r, &e) == 0);
  printf("broken_elements: %s", r.problems);
  CHECK(!r.parts_ok && r.n_problems > 0 && strstr(r.problems, "model lacks") != NULL);
  CHECK(sim_check_model(MMC_SOURCE_DIR "/tests/plugin/broken_numerics.xml", NULL, &r, &e) == 0);
  printf("broken_numerics: %s", r.problems);
  CHECK(!r.parts_ok && strstr(r.problems, "Ki_out") && strstr(r.problems, "thrust_scale"));
  CHECK(sim_check_model("/nonexistent.xml", NULL, &r, &e) == -1);
  return TEST_SUMMARY();
}
