/* The design check of ctl_flight.h, recomputed: crossover and phase margin of the
 * height, yaw and classic-attitude loops with the nominal gains, on the linear
 * near-hover plants
 *   climb rate:  vz / dO_z   = (8 b_f w_h / M)           / (s (T_r s + 1))
 *   yaw rate:    r / dO_psi  = (8 b_m b_f w_h / I_zz)    / (s (T_r s + 1))
 *   pitch rate:  q / dO      = (4 b_f w_0 L / (nu I_yy)) / (s (T_r s + 1))   (48)
 * and each outer loop Kp / s times the closed inner loop.  The numeric margins are
 * checked against the closed form for the P loops, then against design criteria
 * (phase margin >= 45 deg, inner loop faster than outer). */
#include <complex.h>
#include <math.h>

#include "mmc_units.h"
#include "ctl_flight.h"
#include "ctl_test_params.h"
#include "test_util.h"


typedef struct loop {
  double K, T;        /* plant K / (s (T s + 1)) */
  double Kp, Ki;      /* inner controller Kp + Ki / s */
  double Kp_out;      /* outer P on the angle / height (0: inner loop only) */
} loop;

static double complex inner_L(const loop* l, double w) {
  double complex s = I * w;
  return (l->Kp + l->Ki / s) * l->K / (s * (l->T * s + 1.0));
}

static double complex open_L(const loop* l, double w, int outer) {
  double complex Li = inner_L(l, w);
  if (!outer) return Li;
  return l->Kp_out * (Li / (1.0 + Li)) / (I * w);
}

/* Crossover (|L| = 1, scanning up from 1e-3 rad/s, then bisection) and phase margin
 * in degrees. */
static void margins(const loop* l, int outer, double* wc, double* pm_deg) {
  double lo = 1e-3, hi = lo;
  while (cabs(open_L(l, hi, outer)) > 1.0 && hi < 1e4) {
    lo = hi;
    hi *= 1.01;
  }
  for (int i = 0; i < 200; i++) {
    double mid = 0.5 * (lo + hi);
    if (cabs(open_L(l, mid, outer)) > 1.0)
      lo = mid;
    else
      hi = mid;
  }
  *wc = 0.5 * (lo + hi);
  double ph = carg(open_L(l, *wc, outer));
  if (ph > 0.0) ph -= 2.0 * MMC_PI; /* phase below -180 deg */
  *pm_deg = 180.0 + ph * 180.0 / MMC_PI;
}

/* Closed form for K Kp / (s (T s + 1)): w^2 (1 + T^2 w^2) = (K Kp)^2. */
static double p_loop_crossover(double KKp, double T) {
  return sqrt((sqrt(1.0 + 4.0 * T * T * KKp * KKp) - 1.0) / (2.0 * T * T));
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  ctl_flight_cfg cm, cr;
  ctl_flight_cfg_from_params(&p, CTL_ATT_MMC, &cm);
  ctl_flight_cfg_from_params(&p, CTL_ATT_ROTOR, &cr);
  const double w_h = cm.omega_hover_rad_s;

  /* plant gains: linearise the rotor laws about hover; d(4 b_f W^2)/dW = 8 b_f W */
  const double K_vz = 8.0 * p.b_f * w_h / p.M;
  const double K_yaw = 8.0 * p.b_m * p.b_f * w_h / p.I_zz;
  const double K_pitch = 4.0 * p.b_f * p.omega_0 * p.L / (p.nu * p.I_yy);
  const double K_roll = 4.0 * p.b_f * p.omega_0 * p.L / (p.nu * p.I_xx);
  /* hand values from the formulas with Table 1 (4 digits): 0.04588, 0.001300, 0.1095 */
  CHECK_REL(K_vz, 0.04588, 1e-3);
  CHECK_REL(K_yaw, 0.001300, 1e-3);
  CHECK_REL(K_pitch, 0.1095, 1e-3);

  loop L[4] = {
      {K_vz, p.T_r, cm.Kp_vz, cm.Ki_vz, cm.Kp_z},
      {K_yaw, p.T_r, cm.Kp_yaw_rate, 0.0, cm.Kp_yaw},
      {K_pitch, p.T_r, cr.Kp_in, 0.0, cr.Kp_out},
      {K_roll, p.T_r, cr.Kp_in, 0.0, cr.Kp_out},
  };
  const char* names[4] = {"height", "yaw", "pitch (rotor)", "roll (rotor)"};
  for (int i = 0; i < 4; i++) {
    double wi, pmi, wo, pmo;
    margins(&L[i], 0, &wi, &pmi);
    margins(&L[i], 1, &wo, &pmo);
    printf("%-14s inner: crossover %.3f rad/s, PM %.1f deg; outer: %.3f rad/s, PM %.1f deg\n",
           names[i], wi, pmi, wo, pmo);
    if (L[i].Ki == 0.0) {
      /* P loop: the numeric search agrees with the closed form (bisection to 1e-9) */
      double w = p_loop_crossover(L[i].K * L[i].Kp, L[i].T);
      CHECK_REL(wi, w, 1e-9);
      CHECK_NEAR(pmi, 90.0 - atan(L[i].T * w) * 180.0 / MMC_PI, 1e-6);
    }
    /* design criteria: PM >= 45 deg in each loop, the inner loop faster */
    CHECK(pmi >= 45.0);
    CHECK(pmo >= 45.0);
    CHECK(wi > wo);
    /* the controller runs at T_s with ZOH: about 1.5 T_s of delay (half a sample of
     * hold, one of computation), which costs w_c 1.5 T_s rad of phase: < 3 deg here */
    CHECK(wi * 1.5 * p.T_s * 180.0 / MMC_PI < 3.0);
  }
  return TEST_SUMMARY();
}
