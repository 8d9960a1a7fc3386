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

  mmc_params q = p; /* the controller's gains into the parameters the analysis reads */
  q.Kp_in = cfg.Kp_in;
  q.Kp_out = cfg.Kp_out;
  q.Kp_xy = pc->Kp_xy;
  q.Kp_vxy = pc->Kp_vxy;
  q.Ki_vxy = pc->Ki_vxy;
  ana_position_loops pl;
  CHECK(ana_position_loops_build(&q, &pl) == 0);
  const ana_tf *L_att = &pl.L_att, *L_v = &pl.L_v, *L_p = &pl.L_p;
  ana_margins ma, mv, mp;
  loop("attitude", L_att, &ma);
  loop("velocity", L_v, &mv);
  loop("position", L_p, &mp);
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
