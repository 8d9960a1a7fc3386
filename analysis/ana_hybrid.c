#include "ana_hybrid.h"

#include <complex.h>
#include <math.h>

#include "ana_vehicle.h"
#include "mmc_json.h"
#include "mmc_units.h"

/* p / (z - 1) by synthetic division; -1 when z = 1 is not a root (relative remainder > 1e-9). */
static int deflate_one(const ana_poly* p, ana_poly* q) {
  if (p->n < 2) return -1;
  double scale = 0.0, acc = 0.0;
  for (int i = 0; i < p->n; i++) scale = fmax(scale, fabs(p->c[i]));
  q->n = p->n - 1;
  for (int i = 0; i < q->n; i++) q->c[i] = acc = p->c[i] + acc;
  return fabs(p->c[p->n - 1] + acc) > 1e-9 * scale ? -1 : 0;
}

/* The simulated vehicle's rotor path 4 b_f w_h L / (I_yy s (T_r s + 1)), continuous. */
static int rotor_vehicle(const mmc_params* p, ana_tf* g) {
  double k = 4.0 * p->b_f * mmc_params_hover_omega(p) * p->L / p->I_yy;
  double den[3] = {p->T_r, 1.0, 0.0};
  return ana_tf_set(g, 1, &k, 3, den, 0.0);
}

typedef struct paths {
  ana_tf mm, rv; /* G_mm(z), K_h T_s / (z - 1) G_rv(z) */
} paths;

static double log_ratio(double w, void* ctx) {
  const paths* q = ctx;
  return log(cabs(ana_tf_freq(&q->rv, w))) - log(cabs(ana_tf_freq(&q->mm, w)));
}

static int outer_margins(const ana_tf* g, const mmc_params* p, ana_margins* m, double* kcrit) {
  ana_tf o, l;
  if (ana_outer_plant(g, p->Kp_in, &o) || ana_tf_scale(&o, p->Kp_out, &l) || ana_margins_compute(&l, m)) return -1;
  return kcrit ? ana_critical_gain(&o, kcrit) : 0;
}

int ana_hybrid_compute(const mmc_params* p, ana_hybrid* h) {
  mmc_params q;
  ana_tf c, rc, rd, l;
  paths pa;
  h->omega_h_rad_s = p->omega_h;
  h->K_h = p->omega_h * mmc_params_mass_rotor_ratio(p);
  ana_free_flight_servo(p, &q);
  if (ana_g_mm(&q, 0, &c) || ana_tf_c2d_zoh(&c, p->T_s, &pa.mm)) return -1;
  if (rotor_vehicle(p, &rc) || ana_tf_c2d_zoh(&rc, p->T_s, &rd)) return -1;
  double in[1] = {h->K_h * p->T_s}, id[2] = {1.0, -1.0};
  ana_tf integ;
  if (ana_tf_set(&integ, 1, in, 2, id, p->T_s) || ana_tf_mul(&integ, &rd, &pa.rv)) return -1;
  /* G_mm = n1 / ((z-1) e1), the rotor path n2 / ((z-1)^2 e2): G_h = (n1 (z-1) e2 + n2 e1) / ((z-1)^2 e1 e2) */
  ana_poly e1, e2once, e2d, zm1, a, b, den;
  if (deflate_one(&pa.mm.den, &e1) || deflate_one(&pa.rv.den, &e2once) || deflate_one(&e2once, &e2d)) return -1;
  ana_poly_set(&zm1, 2, id);
  if (ana_poly_mul(&pa.mm.num, &e2d, &a) || ana_poly_mul(&a, &zm1, &a) || ana_poly_mul(&pa.rv.num, &e1, &b) ||
      ana_poly_add(&a, &b, &h->g_h.num))
    return -1;
  if (ana_poly_mul(&e1, &e2d, &den) || ana_poly_mul(&den, &zm1, &den) || ana_poly_mul(&den, &zm1, &den)) return -1;
  h->g_h.den = den;
  h->g_h.T_s = p->T_s;
  if (ana_tf_normalize(&h->g_h)) return -1;

  /* the two paths' magnitudes cross once: the rotor path falls as 1/w^2, the masses' as 1/w */
  h->handover_rad_s = NAN;
  double lo = 1e-3 * p->omega_h, hi = fmin(100.0 * p->omega_h, 0.5 * MMC_PI / p->T_s);
  if (log_ratio(lo, &pa) > 0.0 && log_ratio(hi, &pa) < 0.0 &&
      ana_brent(log_ratio, &pa, lo, hi, 1e-12, 200, &h->handover_rad_s) != 0)
    h->handover_rad_s = NAN;

  if (ana_tf_scale(&h->g_h, p->Kp_in, &l) || ana_margins_compute(&l, &h->rate)) return -1;
  if (ana_tf_scale(&pa.mm, p->Kp_in, &l) || ana_margins_compute(&l, &h->rate_mmc)) return -1;
  if (ana_critical_gain(&h->g_h, &h->kp_in_crit)) return -1;
  if (outer_margins(&h->g_h, p, &h->outer, &h->kp_out_crit) || outer_margins(&pa.mm, p, &h->outer_mmc, NULL))
    return -1;

  /* the closed cascade's slowest real pole */
  ana_tf o, ko, one, cl;
  double u = 1.0, re[ANA_POLY_CAP], im[ANA_POLY_CAP];
  ana_tf_set(&one, 1, &u, 1, &u, p->T_s);
  if (ana_outer_plant(&h->g_h, p->Kp_in, &o) || ana_tf_scale(&o, p->Kp_out, &ko) || ana_tf_feedback(&ko, &one, &cl))
    return -1;
  int n = ana_tf_poles(&cl, re, im);
  if (n < 0) return -1;
  double zmax = -1.0;
  for (int i = 0; i < n; i++)
    if (fabs(im[i]) < 1e-12 && re[i] > 0.0 && re[i] < 1.0 && re[i] > zmax) zmax = re[i];
  h->handover_pole_rad_s = zmax > 0.0 ? -log(zmax) / p->T_s : NAN;
  h->separation = h->outer.gc_rad_s / h->handover_rad_s;
  return 0;
}

static void jm(cJSON* o, const char* name, const ana_margins* m) {
  cJSON* e = cJSON_AddObjectToObject(o, name);
  mmc_json_add(e, "crossover_rad_s", m->gc_rad_s);
  mmc_json_add(e, "phase_margin_deg", m->pm_deg);
  mmc_json_add(e, "gain_margin", m->gm);
  mmc_json_add(e, "phase_crossover_rad_s", m->pc_rad_s);
}

cJSON* ana_hybrid_json(const ana_hybrid* h) {
  cJSON* o = cJSON_CreateObject();
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "model",
                          "G_h(z) = G_mm(z) + K_h T_s/(z-1) G_rv(z): the masses (free-flight servo) and the slow rotor path");
  mmc_json_add(o, "omega_h_rad_s", h->omega_h_rad_s);
  mmc_json_add(o, "K_h", h->K_h);
  mmc_json_add(o, "handover_rad_s", h->handover_rad_s);
  mmc_json_add(o, "handover_pole_rad_s", h->handover_pole_rad_s);
  mmc_json_add(o, "separation", h->separation);
  jm(o, "rate_loop", &h->rate);
  jm(o, "rate_loop_mmc", &h->rate_mmc);
  jm(o, "outer_loop", &h->outer);
  jm(o, "outer_loop_mmc", &h->outer_mmc);
  mmc_json_add(o, "kp_in_crit", h->kp_in_crit);
  mmc_json_add(o, "kp_out_crit", h->kp_out_crit);
  return o;
}
