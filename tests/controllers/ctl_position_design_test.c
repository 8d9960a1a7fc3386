/* The design check of the horizontal position loop (ctl_position.h, docs/MODEL.md section 5),
 * recomputed with the analysis on the linear near-hover models:
 *   attitude: the paper's cascade on (38), L_att = Kp_out T_rate / s, T_rate the closed rate loop
 *             Kp_in G_mm / (1 + Kp_in G_mm); T_att = L_att / (1 + L_att)
 *   velocity: small tilts, a = g theta: L_v = (Kp_vxy + Ki_vxy / s) T_att / s (g cancels: the
 *             controller asks for theta = atan(a / g))
 *   position: L_p = Kp_xy T_v / s, T_v = L_v / (1 + L_v)
 * Criteria: phase margin >= 45 deg and gain margin >= 2 (6 dB) in each loop; each loop's crossover
 * below the one it commands (the velocity loop's below the attitude loop's, the position loop's at
 * most a quarter of the attitude loop's); the controller's 1.5 T_s of delay (hold and computation)
 * costs w_c 1.5 T_s rad, under 2 deg at these crossovers (1.1 deg at the attitude loop's). */
#include <math.h>
#include <stdio.h>

#include "ana_tf.h"
#include "ana_vehicle.h"
#include "ctl_flight.h"
#include "ctl_test_params.h"
#include "mmc_units.h"
#include "test_util.h"

static void loop(const char* name, const ana_tf* L, ana_margins* m) {
  CHECK(ana_margins_compute(L, m) == 0);
  printf("%-9s crossover %.3f rad/s, phase margin %.1f deg, gain margin %.2f\n", name, m->gc_rad_s, m->pm_deg, m->gm);
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  ctl_flight_cfg cfg;
  ctl_flight_cfg_from_params(&p, CTL_ATT_MMC, &cfg);
  /* the nominal gains of models/vehicle_defs.xml (ctl_test_params holds Table 1 and the others) */
  cfg.position.Kp_xy = 0.2;
  cfg.position.Kp_vxy = 0.7;
  cfg.position.Ki_vxy = 0.05;
  const ctl_position_cfg* pc = &cfg.position;

  ana_tf G, one, integ, t1, t2, rate_cl, L_att, T_att, C_v, L_v, T_v, L_p;
  const double k1[1] = {1.0}, s1[2] = {1.0, 0.0};
  CHECK(ana_g_mm(&p, 0, &G) == 0);
  ana_tf_set(&one, 1, k1, 1, k1, 0.0);
  ana_tf_set(&integ, 1, k1, 2, s1, 0.0); /* 1 / s */
  ana_tf_scale(&G, cfg.Kp_in, &t1);
  ana_tf_feedback(&t1, &one, &rate_cl);
  ana_tf_mul(&rate_cl, &integ, &t2);
  ana_tf_scale(&t2, cfg.Kp_out, &L_att);
  ana_tf_feedback(&L_att, &one, &T_att);
  const double cv[2] = {pc->Kp_vxy, pc->Ki_vxy};
  ana_tf_set(&C_v, 2, cv, 2, s1, 0.0); /* (Kp_vxy s + Ki_vxy) / s */
  ana_tf_mul(&C_v, &T_att, &t1);
  ana_tf_mul(&t1, &integ, &L_v);
  ana_tf_feedback(&L_v, &one, &T_v);
  ana_tf_mul(&T_v, &integ, &t1);
  ana_tf_scale(&t1, pc->Kp_xy, &L_p);

  ana_margins ma, mv, mp;
  loop("attitude", &L_att, &ma);
  loop("velocity", &L_v, &mv);
  loop("position", &L_p, &mp);
  const ana_margins* all[3] = {&ma, &mv, &mp};
  for (int i = 0; i < 3; i++) {
    CHECK(all[i]->pm_deg >= 45.0);
    CHECK(all[i]->gm >= 2.0);
    CHECK(all[i]->gc_rad_s * 1.5 * p.T_s * MMC_DEG_PER_RAD < 2.0);
  }
  CHECK(mv.gc_rad_s < ma.gc_rad_s);
  CHECK(mp.gc_rad_s <= 0.25 * ma.gc_rad_s);
  CHECK(mp.gc_rad_s < mv.gc_rad_s);
  return TEST_SUMMARY();
}
