/* Testbed vs free flight: the frequency_response experiment (G = pitch rate / mass reference u,
 * by DFT, closed loop) on models/mmc_quad.xml and on models/mmc_gimbal.xml.
 *
 *  - Free flight agrees with (38) (mu = m / M): within 2 % at 1..8 rad/s (the experiment's own test
 *    measures <= 1.1 %: ZOH and sinc corrected, the rest is the cascade's nonlinearity).
 *  - The testbed with (45) holding (x_b = z_b = 0) agrees with (47) near and above the crossover, but
 *    not at low frequency: the linear testbed keeps a gravity stiffness that (47) drops,
 *       I_p theta'' = (2 m g - 2 m (z_m + z_b) s^2) u_x + k theta,
 *       k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2,   I_p = I_yy + M (z_c + z_b)^2 + ring
 *    (the CoG of the mass plane and body above the point, and the masses pushed down their tilted rails
 *    against the servos), so G_tb(s) = s (2 m g - 2 m (z_m + z_b) s^2) / ((I_p s^2 - k) PT2S(s)) (the masses'
 *    reaction acts at their height above the point): ana_g_testbed (analysis/ana_vehicle.h).
 *    The sim must match G_tb within 2 % at every frequency; it must match (47) within 5 % at 4 and
 *    8 rad/s (k / (I w^2) <= 4 %) and differ from it by more than 20 % at 1 rad/s (k / I = 0.40).
 *  - z_b = 0.05 m: k grows to 19.3 N m/rad: up to 2 rad/s the testbed is more than 20 % off (47) and
 *    free flight, and G_tb still predicts it within 2 %: both directions checked.
 *    (With the nominal gains it falls over: k > K = 2 m g Kp_in Kp_out; measured with Kp_out = 3.) */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ana_vehicle.h"
#include "exp.h"
#include "exp_freq.h"
#include "test_exp.h"
#include "test_util.h"

TEST_EXP_RUNNER(freq, exp_freq, exp_freq_result)

static void run(const char* model, const char* const* sets, int n, exp_freq_result* r) {
  static sim_scenario sc;
  mmc_err err;
  CHECK(test_scenario(MMC_SOURCE_DIR "/tests/data/gimbal_freq.yaml", &sc) == 0);
  snprintf(sc.model_path, sizeof sc.model_path, "%s/models/%s", MMC_SOURCE_DIR, model);
  int rc = freq(&sc, sets, n, NULL, r, &err);
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0 && r->n == 4);
}

/* G_tb (analysis/ana_vehicle.h), with the ring of models/mmc_gimbal.xml */
static double complex g_tb(const mmc_params* p, double w) {
  ana_testbed tb;
  ana_tf g;
  ana_testbed_from_params(p, ANA_GIMBAL_RING_I_KGM2, &tb);
  CHECK(ana_g_testbed(p, &tb, &g) == 0);
  return ana_tf_freq(&g, w);
}

int main(void) {
  static exp_freq_result fl, gb, gz;
  run(("mmc_quad.xml"), NULL, 0, &fl);
  run(("mmc_gimbal.xml"), NULL, 0, &gb);
  /* z_b = 0.05: the pendulum stiffness k = 19.3 N m/rad exceeds the cascade's static gain
   * K = 2 m g Kp_in Kp_out = 19.2 N m/rad: with the nominal gains the testbed falls over (checked below);
   * the plant is measured with Kp_out = 3 (K = 41), which does not change G */
  static exp_freq_result fall;
  {
    static sim_scenario sc;
    mmc_err err;
    CHECK(test_scenario(MMC_SOURCE_DIR "/tests/data/gimbal_freq.yaml", &sc) == 0);
    const char* zb0[] = {"z_b=0.05"};
    CHECK(freq(&sc, zb0, 1, NULL, &fall, &err) != 0 && strstr(err.msg, "diverged") != NULL);
  }
  const char* zb[] = {"z_b=0.05", "Kp_out=3"};
  run(("mmc_gimbal.xml"), zb, 2, &gz);
  ana_tf g38, g47, g47z;
  CHECK(ana_g_mm(&fl.p, 0, &g38) == 0);
  CHECK(ana_g_mm(&gb.p, 1, &g47) == 0);
  CHECK(ana_g_mm(&gz.p, 1, &g47z) == 0);
  for (int i = 0; i < 4; i++) {
    double w = fl.pt[i].w_rad_s;
    double m38 = cabs(ana_tf_freq(&g38, w));
    printf("w %.3f: flight %.4f (38) %.4f | testbed %.4f (47) %.4f G_tb %.4f | z_b 0.05: %.4f (47) %.4f G_tb %.4f\n",
           w, fl.pt[i].mag, m38, gb.pt[i].mag, cabs(ana_tf_freq(&g47, gb.pt[i].w_rad_s)),
           cabs(g_tb(&gb.p, gb.pt[i].w_rad_s)), gz.pt[i].mag, cabs(ana_tf_freq(&g47z, gz.pt[i].w_rad_s)),
           cabs(g_tb(&gz.p, gz.pt[i].w_rad_s)));
    CHECK_REL(fl.pt[i].mag, m38, 0.02);
    CHECK_REL(gb.pt[i].mag, cabs(g_tb(&gb.p, gb.pt[i].w_rad_s)), 0.02);
    CHECK_REL(gz.pt[i].mag, cabs(g_tb(&gz.p, gz.pt[i].w_rad_s)), 0.02);
    /* the experiment's own testbed column is that model (same function, same parameters) */
    CHECK_REL(gb.pt[i].mag_tb, cabs(g_tb(&gb.p, gb.pt[i].w_rad_s)), 1e-12);
    CHECK_REL(gz.pt[i].mag_tb, cabs(g_tb(&gz.p, gz.pt[i].w_rad_s)), 1e-12);
    CHECK(isnan(fl.pt[i].mag_tb)); /* free flight has no testbed column */
  }
  /* the crossover (log-log interpolated over the 2-4 rad/s octave, refine 0): within 2 % of G_tb's (the
   * magnitudes agree within 2 %, the slope there is about -1, plus the interpolation); (47)'s lies higher:
   * |G_tb| / |G_47| = I_yy w^2 / (I_p w^2 + k) = 0.955 at 3 rad/s (k = 2.63, I = 6.5), i.e. about 4 % in
   * w at slope -1: the measured crossover must be more than 2 % below (47)'s */
  CHECK(isfinite(gb.crossover_tb_rad_s));
  CHECK_REL(gb.crossover_rad_s, gb.crossover_tb_rad_s, 0.02);
  CHECK(gb.crossover_rad_s < 0.98 * gb.crossover_ana_rad_s);
  CHECK(isnan(fl.crossover_tb_rad_s));
  /* (47) near and above the crossover (pt 2, 3: 4 and 8 rad/s), not at 1 rad/s */
  CHECK_REL(gb.pt[2].mag, cabs(ana_tf_freq(&g47, gb.pt[2].w_rad_s)), 0.05);
  CHECK_REL(gb.pt[3].mag, cabs(ana_tf_freq(&g47, gb.pt[3].w_rad_s)), 0.05);
  CHECK(gb.pt[0].mag < 0.8 * cabs(ana_tf_freq(&g47, gb.pt[0].w_rad_s)));
  /* z_b = 0.05: off (47) and off free flight by > 20 % at 1 and 2 rad/s */
  for (int i = 0; i < 2; i++) {
    CHECK(gz.pt[i].mag < 0.8 * cabs(ana_tf_freq(&g47z, gz.pt[i].w_rad_s)));
    CHECK(gz.pt[i].mag < 0.8 * fl.pt[i].mag);
  }
  return TEST_SUMMARY();
}
