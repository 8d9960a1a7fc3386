#include "ana_loops.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ana_engine.h"
#include "ana_vehicle.h"

/* PID servo on the reduced mass (ana_loops.h) times (2 m g - 2 m (1 - 4 mu) z_m s^2) / (I_yy s). */
static int g_pid(const mmc_params* p, ana_tf* g) {
  double mu = ana_mu(p, 0), m_e = p->m * (1.0 - 2.0 * mu);
  double sn[3] = {p->servo_Kd, p->servo_Kp, p->servo_Ki}; /* D on the error */
  double sd[4] = {m_e, p->c_d + p->servo_Kd, p->servo_Kp, p->servo_Ki};
  double bn[3] = {-2.0 * p->m * (1.0 - 4.0 * mu) * p->z_m, 0.0, 2.0 * p->m * p->g}, bd[2] = {p->I_yy, 0.0};
  ana_tf servo, body;
  if (ana_tf_set(&servo, 3, sn, 4, sd, 0.0) || ana_tf_set(&body, 3, bn, 2, bd, 0.0)) return -1;
  return ana_tf_mul(&servo, &body, g);
}

int ana_g_flight(const mmc_params* p, ana_tf* g) {
  if (p->servo_law == 1.0) return g_pid(p, g);
  mmc_params q;
  ana_free_flight_servo(p, &q);
  return ana_g_mm(&q, 0, g);
}

/* The angle loop without its outer gains: Kp_in G_int / (1 + Kp_in G), and the outer PI as a factor. */
static int angle_loop(const mmc_params* p, double Kp_out, ana_tf* L) {
  ana_tf g, g_int, integ, G, G_int, C, L0, Co;
  double one = 1.0, s_den[2] = {1.0, 0.0};
  if (ana_g_flight(p, &g) || ana_tf_set(&integ, 1, &one, 2, s_den, 0.0) || ana_tf_mul(&g, &integ, &g_int) ||
      ana_tf_c2d_zoh(&g, p->T_s, &G) || ana_tf_c2d_zoh(&g_int, p->T_s, &G_int) ||
      ana_tf_set(&C, 1, &p->Kp_in, 1, &one, p->T_s) || ana_outer_loop(&C, &G, &G_int, 1.0, &L0))
    return -1;
  double cn[2] = {Kp_out, p->Ki_out * p->T_s - Kp_out}, cd[2] = {1.0, -1.0};
  int rc = p->Ki_out > 0.0 ? ana_tf_set(&Co, 2, cn, 2, cd, p->T_s) : ana_tf_set(&Co, 1, &Kp_out, 1, &one, p->T_s);
  return rc || ana_tf_mul(&Co, &L0, L);
}

typedef struct crit_ctx {
  const mmc_params* p;
} crit_ctx;

/* Stable closed angle loop at Kp_out = k (Ki_out held)? */
static int angle_stable(const void* ctx, double k) {
  const crit_ctx* c = ctx;
  ana_tf L;
  if (angle_loop(c->p, k, &L)) return -1;
  ana_poly ch;
  if (ana_poly_add(&L.den, &L.num, &ch)) return -1;
  return ana_poly_is_stable(&ch, 1);
}

int ana_loops_step(const mmc_params* p, int n, double* y) {
  ana_tf L, one, T;
  double u = 1.0;
  if (angle_loop(p, p->Kp_out, &L) || ana_tf_set(&one, 1, &u, 1, &u, p->T_s) || ana_tf_feedback(&L, &one, &T))
    return -1;
  return ana_step_response(&T, n, y);
}

int ana_loops_compute(const mmc_params* p, ana_loops* r, char* err, size_t errsz) {
  ana_tf g, G, L_in, L_out;
  ana_margins pm;
  if (ana_g_flight(p, &g) || ana_margins_compute(&g, &pm) || ana_tf_c2d_zoh(&g, p->T_s, &G) ||
      ana_tf_scale(&G, p->Kp_in, &L_in) || ana_margins_compute(&L_in, &r->rate) || ana_critical_gain(&G, &r->kp_in_crit) ||
      angle_loop(p, p->Kp_out, &L_out) || ana_margins_compute(&L_out, &r->angle)) {
    snprintf(err, errsz, "the loops of the parameter set could not be computed (numerical failure)");
    return -1;
  }
  r->plant_gc_rad_s = pm.gc_rad_s;
  crit_ctx c = {.p = p};
  /* with Ki_out the stable Kp_out form an interval above 0: its upper end from the set's gain when the
   * set is stable there (else from 1e-4, 0 if unstable there too) */
  int s0 = p->Kp_out > 0.0 ? angle_stable(&c, p->Kp_out) : 0;
  if (s0 < 0 || ana_stability_limit(angle_stable, &c, s0 ? p->Kp_out : 1e-4, 1e4, &r->kp_out_crit) != 0) {
    snprintf(err, errsz, "the angle loop's critical gain could not be computed (numerical failure)");
    return -1;
  }
  r->stable = p->Kp_in < r->kp_in_crit && p->Kp_out < r->kp_out_crit;
  if (!r->stable) {
    r->step = (ana_step_info){.final = 1.0, .rise_s = NAN, .overshoot_pct = NAN, .settling_s = NAN, .undershoot = NAN};
    return 0;
  }
  int n = (int)lround(30.0 / p->T_s) + 1;
  double* y = malloc(sizeof *y * (size_t)n);
  if (!y) {
    snprintf(err, errsz, "out of memory for the angle loop's step");
    return -1;
  }
  int rc = ana_loops_step(p, n, y);
  if (rc == 0) rc = ana_step_metrics(y, n, p->T_s, 1.0, &r->step);
  free(y);
  if (rc != 0) snprintf(err, errsz, "the angle loop's step could not be computed (numerical failure)");
  return rc;
}
