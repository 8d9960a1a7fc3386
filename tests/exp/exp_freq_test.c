/* Experiment 1: the crossover measured on the nonlinear simulation
 * (scenarios/crossover_mmc.yaml, crossover_rotor.yaml) against the continuous
 * analytical crossover of the same loop (analysis/, same parameters, (38) with the free-flight
 * servo omega_mm / sqrt(1 - 2 mu), zeta_mm / sqrt(1 - 2 mu)), at the
 * nominal parameters and three others (z_m = -0.1: minimum-phase zeros; I_yy = 4:
 * a lighter vehicle, crossover moved up; m = 2: masses twice as heavy, the body's recoil doubled).  The expected values are computed by
 * analysis/ (ana_g_mm (38), ana_g_r (48), ana_margins_compute), not by the code
 * under test.
 *
 * Tolerance 0.2 % for the masses (scenarios/crossover_mmc.yaml: RK4 at the 1 ms step, its integration
 * error below 1e-5: the same crossover to 5e-6 at 10 ms): what separates the two once the free-flight
 * servo is in the model is (a) the rails' rotation with the body and the masses' CoG motion (the
 * MuJoCo linearisation is within 0.1 % of the free-flight plant at the crossover), (b) the ZOH's
 * magnitude error O((wT)^2) ~ 1e-4 and its aliases, (c) the secant interpolation (< 1e-3 after two
 * runs near |G| = 1).  Measured: -0.064 % (Table 1), +0.084 % (z_m = -0.1), -0.121 % (I_yy = 4),
 * -0.136 % (m = 2); MuJoCo's Euler step at 1 ms: -0.104, +0.058, -0.231, -0.297 %; against (38) as
 * printed: -0.26, -0.04, -0.65, -1.58 %.  5 % for the rotors (the terms (48) leaves out; measured < 0.1 %).
 * A sign or factor-2 error anywhere (mixer, u, rate, DFT) breaks 5 % by far. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ana_vehicle.h"
#include "exp.h"
#include "exp_freq.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

TEST_EXP_RUNNER(run_freq, exp_freq, exp_freq_result)

/* The matching analytical crossover, built here from the parameters of the run. */
static double ana_crossover(const mmc_params* p, int rotor) {
  ana_tf g;
  if (rotor) {
    mmc_params q = *p;
    q.nu = 1.0;                              /* the simulated vehicle: overall inertia I_yy */
    q.omega_0 = sqrt(q.M * q.g / (4.0 * q.b_f)); /* its hover speed */
    ana_g_r(&q, &g);
  } else { /* (38) with the servo the flying masses have: the body recoils, so the PT2S's stiffness
            * and damping act on m (1 - 2 mu) (two pitch masses against M - 2 m) */
    mmc_params q = *p;
    double k = 1.0 / sqrt(1.0 - 2.0 * p->m / p->M);
    q.omega_mm *= k;
    q.zeta_mm *= k;
    ana_g_mm(&q, 0, &g);
  }
  ana_margins m;
  ana_margins_compute(&g, &m);
  return m.gc_rad_s;
}

int main(void) {
  static exp_freq_result r;
  mmc_err err;
  /* I_yy = 4 with I_zz = 10: a real body (I_zz <= I_xx + I_yy = 10.8); I_zz plays no part in pitch */
  const char* sets_list[4][2] = {{NULL}, {"z_m=-0.1"}, {"I_yy=4", "I_zz=10"}, {"m=2"}};
  const int n_sets[4] = {0, 1, 2, 1};
  double wc_nominal[2] = {NAN, NAN};
  for (int rotor = 0; rotor < 2; rotor++) {
    if (test_source_scenario(rotor ? "scenarios/crossover_rotor.yaml" : "scenarios/crossover_mmc.yaml", &sc) != 0) return 1;
    CHECK(!strcmp(sc.kind_name, "frequency_response") && exp_kind_of(&sc) == exp_kind_find("frequency_response"));
    if (!rotor)
      CHECK(sc.timestep_s == 0.001 && sc.integrator == SIM_INTEGRATOR_RK4); /* the default step, RK4 */
    for (int k = 0; k < (rotor ? 3 : 4); k++) {
      int n = n_sets[k];
      int rc = run_freq(&sc, (const char* const*)sets_list[k], n, NULL, &r, &err);
      CHECK(rc == 0);
      if (rc != 0) {
        fprintf(stderr, "%s\n", err.msg);
        continue;
      }
      double wa = ana_crossover(&r.p, rotor);
      printf("%s %s: simulated %.5g, linearised %.5g, analytical %.5g rad/s (%+.3f %%), as printed %.5g (%+.3f %%)\n",
             rotor ? "rotor" : "mmc", k ? sets_list[k][0] : "nominal", r.crossover_rad_s, r.crossover_lin_rad_s, wa,
             100.0 * (r.crossover_rad_s - wa) / wa, r.crossover_printed_rad_s,
             100.0 * (r.crossover_rad_s / r.crossover_printed_rad_s - 1.0));
      /* 0.2 % for the masses (against the free-flight plant; measured -0.064, +0.084, -0.121, -0.136 %),
       * 5 % for the rotors (see the header; measured < 0.1 %) */
      CHECK_REL(r.crossover_rad_s, wa, rotor ? 0.05 : 0.002);
      CHECK_REL(r.crossover_ana_rad_s, wa, 1e-9); /* the runner used the same model and parameters */
      CHECK_REL(r.crossover_lin_rad_s, wa, 0.05); /* the MuJoCo linearisation, the same reasons */
      /* the measured points follow the model's magnitude within 5 % wherever the
       * excitation was (grid from 1/3 to 3x the crossover) */
      for (int i = 0; i < r.n; i++) CHECK_REL(r.pt[i].mag, r.pt[i].mag_ana, 0.05);
      /* linear regime: the plant input stayed far below the mass travel (mmc) or
       * the differential bound of 100 rad/s (rotor) */
      CHECK(r.max_u < (rotor ? 1.0 : 0.05 * r.p.dl));
      if (k == 0) wc_nominal[rotor] = r.crossover_rad_s;
    }
  }
  /* roll: the same experiment on the other axis, (38) with I_xx; checks the roll
   * mixer's sign (y2 = y4 = -u) end to end: a wrong sign would make the loop
   * positive feedback and the vehicle diverge */
  if (test_source_scenario("scenarios/crossover_mmc.yaml", &sc) == 0) {
    exp_freq_cfg* fc = test_block(&sc, &exp_freq_block);
    CHECK(fc != NULL);
    if (fc) fc->axis = SIM_AXIS_ROLL;
    int rc = fc ? run_freq(&sc, NULL, 0, NULL, &r, &err) : -1;
    CHECK(rc == 0);
    if (rc == 0) {
      mmc_params q = r.p;
      q.I_yy = q.I_xx;
      double wa = ana_crossover(&q, 0);
      printf("mmc roll: simulated %.5g, analytical %.5g rad/s\n", r.crossover_rad_s, wa);
      CHECK_REL(r.crossover_rad_s, wa, 0.05); /* as for pitch */
      CHECK(wa < wc_nominal[0]);              /* I_xx > I_yy: roll crosses lower */
    } else if (fc) {
      fprintf(stderr, "%s\n", err.msg);
    }
  }
  /* the paper's main claim (section 3, (49)): MMC crosses over more than 10x higher */
  printf("mmc / rotor crossover: %.4g\n", wc_nominal[0] / wc_nominal[1]);
  CHECK(wc_nominal[0] > 10.0 * wc_nominal[1]);
  return TEST_SUMMARY();
}
