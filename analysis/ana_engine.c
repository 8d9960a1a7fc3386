#include "ana_engine.h"

#include <math.h>

#include "ana_vehicle.h"

int ana_pade_delay(double tau_s, ana_tf* g) {
  double t = tau_s, t2 = t * t, t3 = t2 * t;
  double num[4] = {-t3 / 120.0, t2 / 10.0, -t / 2.0, 1.0};
  double den[4] = {t3 / 120.0, t2 / 10.0, t / 2.0, 1.0};
  if (!(t > 0.0)) {
    double one = 1.0;
    return ana_tf_set(g, 1, &one, 1, &one, 0.0);
  }
  return ana_tf_set(g, 4, num, 4, den, 0.0);
}

/* The outer loop Kp_out C G_int / (1 + C G) without the common factors: ZOH[g / s] has the poles of
 * ZOH[g] and z = 1 (den(G_int) = (z - 1) den(G)), so
 *   L_out = Kp_out num(C) num(G_int) / ((z - 1) (den(C) den(G) + num(C) num(G))),
 * the one integrator of the angle and no near-cancelled pair at z = 1 (which a product of the
 * computed polynomials leaves, with a spurious phase near w = 0).  A biproper g (ana_tf_c2d_zoh: its
 * jump seen one sample later) gives den(G) = z P: G_int, strictly proper, is then taken as
 * z num(G_int) / (z den(G_int)), the same pole at z = 0 in both.  -1 when the computed den(G_int) is not
 * (z - 1) den(G) to 1e-9. */
int ana_outer_loop(const ana_tf* C, const ana_tf* G, const ana_tf* G_int, double Kp_out, ana_tf* L) {
  ana_poly zm1, dint, cg_den, cg_num, one_plus;
  double c[2] = {1.0, -1.0}, zc[2] = {1.0, 0.0};
  ana_poly_set(&zm1, 2, c);
  ana_tf gi = *G_int;
  if (ana_poly_mul(&zm1, &G->den, &dint)) return -1;
  if (dint.n == G_int->den.n + 1) { /* the z of a biproper G's delayed jump */
    ana_poly z;
    ana_poly_set(&z, 2, zc);
    if (ana_poly_mul(&z, &G_int->num, &gi.num) || ana_poly_mul(&z, &G_int->den, &gi.den)) return -1;
  }
  if (dint.n != gi.den.n) return -1;
  for (int i = 0; i < dint.n; i++)
    if (fabs(dint.c[i] - gi.den.c[i]) > 1e-9 * (1.0 + fabs(dint.c[i]))) return -1;
  if (ana_poly_mul(&C->den, &G->den, &cg_den) || ana_poly_mul(&C->num, &G->num, &cg_num) ||
      ana_poly_add(&cg_den, &cg_num, &one_plus))
    return -1;
  if (ana_poly_mul(&C->num, &gi.num, &L->num) || ana_poly_mul(&zm1, &one_plus, &L->den)) return -1;
  L->T_s = G->T_s;
  if (ana_tf_normalize(L)) return -1;
  return ana_tf_scale(L, Kp_out, L);
}

int ana_cascade_margins_compute(const ana_tf* plant_c, double T_s, double tau_s, double Kp_in, double Ki_in,
                                double Kp_out, ana_cascade_margins* m) {
  ana_tf delay, g, g_int, integ, G, G_int, C, L_in, L_out;
  double one = 1.0, s_den[2] = {1.0, 0.0};
  if (ana_pade_delay(tau_s, &delay) || ana_tf_mul(plant_c, &delay, &g)) return -1;
  if (ana_tf_set(&integ, 1, &one, 2, s_den, 0.0) || ana_tf_mul(&g, &integ, &g_int)) return -1;
  if (ana_tf_c2d_zoh(&g, T_s, &G) || ana_tf_c2d_zoh(&g_int, T_s, &G_int)) return -1;
  double c_num[2] = {Kp_in, Ki_in * T_s - Kp_in}, c_den[2] = {1.0, -1.0};
  int rc = Ki_in > 0.0 ? ana_tf_set(&C, 2, c_num, 2, c_den, T_s) : ana_tf_set(&C, 1, &Kp_in, 1, &one, T_s);
  if (rc || ana_tf_mul(&C, &G, &L_in) || ana_margins_compute(&L_in, &m->inner)) return -1;
  m->inner_crit_gain = m->inner.gm * Kp_in;
  if (ana_outer_loop(&C, &G, &G_int, Kp_out, &L_out) || ana_margins_compute(&L_out, &m->outer)) return -1;
  m->outer_crit_gain = m->outer.gm * Kp_out;
  return 0;
}

/* K / (s (T_r s + 1)) */
static int lag_integrator(double K, double T_r, ana_tf* g) {
  double d[3] = {T_r, 1.0, 0.0};
  return ana_tf_set(g, 1, &K, 3, d, 0.0);
}

int ana_plant_rotor_pitch(const mmc_params* p, ana_tf* g) {
  return lag_integrator(4.0 * p->b_f * mmc_params_hover_omega(p) * p->L / p->I_yy, p->T_r, g);
}

int ana_plant_climb(const mmc_params* p, ana_tf* g) {
  return lag_integrator(8.0 * p->b_f * mmc_params_hover_omega(p) / p->M, p->T_r, g);
}

int ana_plant_yaw(const mmc_params* p, ana_tf* g) {
  return lag_integrator(8.0 * p->b_m * p->b_f * mmc_params_hover_omega(p) / p->I_zz, p->T_r, g);
}

int ana_engine_point_compute(const mmc_params* p, double T_r_s, ana_engine_point* pt) {
  mmc_params q = *p;
  ana_tf g;
  q.T_r = T_r_s;
  pt->T_r_s = T_r_s;
  if (ana_plant_rotor_pitch(&q, &g) ||
      ana_cascade_margins_compute(&g, q.T_s, q.T_dead, q.Kp_in_rotor, 0.0, q.Kp_out_rotor, &pt->rotor))
    return -1;
  if (ana_plant_climb(&q, &g) || ana_cascade_margins_compute(&g, q.T_s, q.T_dead, q.Kp_vz, q.Ki_vz, q.Kp_z, &pt->height))
    return -1;
  if (ana_plant_yaw(&q, &g) ||
      ana_cascade_margins_compute(&g, q.T_s, q.T_dead, q.Kp_yaw_rate, 0.0, q.Kp_yaw, &pt->yaw))
    return -1;
  return 0;
}

int ana_engine_mmc_compute(const mmc_params* p, ana_cascade_margins* m) {
  mmc_params ff;
  ana_tf g;
  ana_free_flight_servo(p, &ff);
  /* the masses: no rotor in the loop, so neither T_r nor the engine's dead time */
  if (ana_g_mm(&ff, 0, &g) || ana_cascade_margins_compute(&g, p->T_s, 0.0, p->Kp_in, 0.0, p->Kp_out, m)) return -1;
  return 0;
}

int ana_engine_study_compute(const mmc_params* p, ana_engine_study* st) {
  st->T_dead_s = p->T_dead;
  if (ana_engine_mmc_compute(p, &st->mmc)) return -1;
  st->n = ANA_ENGINE_NT;
  for (int i = 0; i < st->n; i++)
    if (ana_engine_point_compute(p, ANA_ENGINE_T_R_LO_S + i * ANA_ENGINE_T_R_STEP_S, &st->pt[i])) return -1;
  return 0;
}
