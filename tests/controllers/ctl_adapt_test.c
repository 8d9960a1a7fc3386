/* ctl_adapt (controllers/ctl_adapt.h): the RLS estimate of the rate plant on signals of the linear
 * plant (38) itself.  The masses follow a rich reference through the servo PT2S; the body rate obeys
 * I w' = 2 m g x - 2 m z x'' exactly (integrated at 0.1 ms with RK4, sampled every T_s = 10 ms); the
 * estimator starts from the nominal plant (I 6.5, z 0.0441) and must find the carrying plant of
 * scenarios/adaptive_pickup.yaml (I 9.28, z 0.182), and the schedule's gain must follow. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ctl_adapt.h"
#include "test_util.h"

typedef struct plant {
  double I, z, m, g, w, zeta; /* inertia, z = (1 - 4 mu) z_m, mass, gravity, servo PT2S */
} plant;

/* state: x, x', omega; the servo x'' = w^2 (u - x) - 2 zeta w x' */
static void deriv(const plant* p, const double s[3], double u, double d[3]) {
  double xdd = p->w * p->w * (u - s[0]) - 2.0 * p->zeta * p->w * s[1];
  d[0] = s[1];
  d[1] = xdd;
  d[2] = (2.0 * p->m * p->g * s[0] - 2.0 * p->m * p->z * xdd) / p->I;
}

static void rk4(const plant* p, double s[3], double u, double h) {
  double k1[3], k2[3], k3[3], k4[3], t[3];
  deriv(p, s, u, k1);
  for (int i = 0; i < 3; i++) t[i] = s[i] + 0.5 * h * k1[i];
  deriv(p, t, u, k2);
  for (int i = 0; i < 3; i++) t[i] = s[i] + 0.5 * h * k2[i];
  deriv(p, t, u, k3);
  for (int i = 0; i < 3; i++) t[i] = s[i] + h * k3[i];
  deriv(p, t, u, k4);
  for (int i = 0; i < 3; i++) s[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

int main(void) {
  const double T_s = 0.01, m = 1.0, g = 9.81, M0 = 34.0, mu0 = m / M0;
  const double w_s = 17.0 / sqrt(1.0 - 2.0 * mu0);
  ctl_adapt_cfg cfg = {.T_s = T_s, .m = m, .g = g, .I0_kgm2 = 6.5, .z0_m = (1.0 - 4.0 * mu0) * 0.05,
                       .w_s_rad_s = w_s, .w_f_rad_s = 10.0, .lambda = 0.995, .p0 = 1e3, .p_max = 1e5,
                       .phi_min = 1e-3, .Kp_in0 = 2.0, .kp_lo = 0.2, .kp_hi = 2.0, .T_k_s = 0.2};
  ctl_adapt a;
  ctl_adapt_init(&a, &cfg);
  CHECK(a.Kp_in == 2.0 && a.I_kgm2 == 6.5 && a.z_m == cfg.z0_m);
  /* the schedule at the nominal plant is the design gain, and it scales as (38)'s critical gain:
   * proportional to I, inversely to g + z w_s^2 */
  CHECK_REL(ctl_adapt_gain(&cfg, 6.5, cfg.z0_m), 2.0, 1e-15);
  CHECK_REL(ctl_adapt_gain(&cfg, 13.0, cfg.z0_m), 4.0, 1e-15);
  /* the carrying plant of scenarios/adaptive_pickup.yaml (10 kg, 0.6 m below: docs/MODEL.md 5) */
  const double M1 = 44.0;
  plant p = {.I = 9.28, .z = (1.0 - 4.0 * m / M1) * 0.2, .m = m, .g = g, .w = 17.0 / sqrt(1.0 - 2.0 * m / M1),
             .zeta = 0.85 / sqrt(1.0 - 2.0 * m / M1)};
  /* a still hover first: no excitation, no update, nothing forgotten */
  double s[3] = {0, 0, 0};
  for (int k = 0; k < 500; k++) ctl_adapt_step(&a, s[2], s[0]);
  CHECK(a.n_updates == 0 && a.I_kgm2 == 6.5);
  /* then a reference of three sines (1.3, 3.1, 7.7 rad/s, 2 cm each) for 20 s */
  const int sub = 100;
  for (int k = 0; k < 2000; k++) {
    double t = k * T_s;
    double u = 0.02 * (sin(1.3 * t) + sin(3.1 * t + 1.0) + sin(7.7 * t + 2.0));
    ctl_adapt_step(&a, s[2], s[0]);
    for (int j = 0; j < sub; j++) rk4(&p, s, u, T_s / sub);
  }
  printf("estimates I %.4f (plant %.4f), z %.5f (plant %.5f), Kp_in %.4f (target %.4f), %ld updates\n", a.I_kgm2,
         p.I, a.z_m, p.z, a.Kp_in, ctl_adapt_gain(&cfg, p.I, p.z), a.n_updates);
  CHECK(a.n_updates > 1000);
  /* tolerances: the filters join the samples by straight lines, which the signals are not: an error
   * of order (w T_s)^2 / 12 at the servo's w_s ~ 17.4 rad/s on the second-derivative regressor (0.3 %
   * once the line, not a hold, is taken; a hold would lag h / 2 and miss z by 9 %), less on the
   * first; so 0.5 % for I, 1 % for z and the gain */
  CHECK_REL(a.I_kgm2, p.I, 0.005);
  CHECK_REL(a.z_m, p.z, 0.01);
  CHECK_REL(a.Kp_in, ctl_adapt_gain(&cfg, p.I, p.z), 0.01);
  /* reset: back to the nominal plant and the design gain */
  ctl_adapt_reset(&a);
  CHECK(a.Kp_in == 2.0 && a.I_kgm2 == 6.5 && a.n_updates == 0);
  return TEST_SUMMARY();
}
