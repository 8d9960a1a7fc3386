#include "sim_wind.h"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_rotor.h"
#include "mmc_units.h"
#include "mmc_yaml.h"
#include "sim.h"
#include "sim_modules.h"

double sim_gust_speed(const sim_gust* g, double t_s) {
  double x = (t_s - g->t_s) / g->duration_s;
  if (!(x >= 0.0 && x <= 1.0)) return 0.0;
  return 0.5 * g->amplitude_m_s * (1.0 - cos(MMC_TWO_PI * x));
}

/* Phi = exp(A h) and the Cholesky factor of Q_d = int_0^h exp(A s) B B^T exp(A^T s) ds (Van Loan:
 * exp([[-A, B B^T], [0, A^T]] h) = [[., F12], [0, F22]], Phi = F22^T, Q_d = Phi F12). */
static int discretise(sim_dryden_axis* ax, const double* a, const double* b, double h) {
  int n = ax->n, n2 = 2 * n;
  gsl_matrix* mv = gsl_matrix_calloc((size_t)n2, (size_t)n2);
  gsl_matrix* ev = gsl_matrix_alloc((size_t)n2, (size_t)n2);
  gsl_matrix* q = gsl_matrix_alloc((size_t)n, (size_t)n);
  int rc = -1;
  if (!mv || !ev || !q) goto done;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      gsl_matrix_set(mv, (size_t)i, (size_t)j, -a[i * n + j] * h);
      gsl_matrix_set(mv, (size_t)i, (size_t)(n + j), b[i] * b[j] * h);
      gsl_matrix_set(mv, (size_t)(n + i), (size_t)(n + j), a[j * n + i] * h);
    }
  if (gsl_linalg_exponential_ss(mv, ev, GSL_PREC_DOUBLE) != 0) goto done;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) ax->phi[i * n + j] = gsl_matrix_get(ev, (size_t)(n + j), (size_t)(n + i));
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double s = 0.0;
      for (int k = 0; k < n; k++) s += ax->phi[i * n + k] * gsl_matrix_get(ev, (size_t)k, (size_t)(n + j));
      gsl_matrix_set(q, (size_t)i, (size_t)j, s);
    }
  for (int i = 0; i < n; i++) /* symmetric by construction up to rounding */
    for (int j = 0; j < i; j++) {
      double s = 0.5 * (gsl_matrix_get(q, (size_t)i, (size_t)j) + gsl_matrix_get(q, (size_t)j, (size_t)i));
      gsl_matrix_set(q, (size_t)i, (size_t)j, s);
      gsl_matrix_set(q, (size_t)j, (size_t)i, s);
    }
  if (gsl_linalg_cholesky_decomp1(q) != 0) goto done;
  memset(ax->lq, 0, sizeof ax->lq);
  for (int i = 0; i < n; i++)
    for (int j = 0; j <= i; j++) ax->lq[i * n + j] = gsl_matrix_get(q, (size_t)i, (size_t)j);
  rc = 0;
done:
  gsl_matrix_free(mv);
  gsl_matrix_free(ev);
  gsl_matrix_free(q);
  return rc;
}

/* The Dryden forming filters as state space driven by unit-intensity white noise, sampled at h:
 * u: x' = (-x + n) / T, y = sigma sqrt(2 T) x (stationary variance of x: 1 / (2 T));
 * v, w: x1'' + 2 x1' / T + x1 / T^2 = n, y = sigma sqrt(T) (x1 / T^2 + sqrt(3) x1' / T)
 * (stationary: var x1 = T^3 / 4, var x1' = T / 4, uncorrelated; var of the bracket 1 / T). */
static int setup_axis(sim_dryden_axis* ax, int k, double sigma, double length, double v, double h) {
  double T = length / v;
  memset(ax, 0, sizeof *ax);
  if (k == 0) {
    double a[1] = {-1.0 / T}, b[1] = {1.0 / T};
    ax->n = 1;
    ax->c[0] = sigma * sqrt(2.0 * T);
    ax->p0[0] = sqrt(1.0 / (2.0 * T));
    return discretise(ax, a, b, h);
  }
  double a[4] = {0.0, 1.0, -1.0 / (T * T), -2.0 / T}, b[2] = {0.0, 1.0};
  ax->n = 2;
  ax->c[0] = sigma * sqrt(T) / (T * T);
  ax->c[1] = sigma * sqrt(T) * sqrt(3.0) / T;
  ax->p0[0] = sqrt(T * T * T / 4.0);
  ax->p0[1] = sqrt(T / 4.0);
  return discretise(ax, a, b, h);
}

int sim_wind_init(sim_wind* w, const sim_wind_cfg* cfg) {
  memset(w, 0, sizeof *w);
  w->cfg = *cfg;
  /* the turbulence frame: u along the steady wind's horizontal direction (world x without one) */
  double ux = cfg->steady_w_m_s[0], uy = cfg->steady_w_m_s[1], nh = hypot(ux, uy);
  if (!(nh > 1e-9)) ux = 1.0, uy = 0.0, nh = 1.0;
  ux /= nh;
  uy /= nh;
  double f[9] = {ux, -uy, 0.0, uy, ux, 0.0, 0.0, 0.0, 1.0}; /* columns u, v = z x u, w = z */
  memcpy(w->frame, f, sizeof f);
  if (cfg->turbulence) {
    for (int k = 0; k < 3; k++)
      if (setup_axis(&w->axis[k], k, cfg->sigma_m_s[k], cfg->length_m[k], cfg->airspeed_m_s, cfg->h_s) != 0)
        return -1;
    if (!(w->rng = gsl_rng_alloc(gsl_rng_mt19937))) return -1;
  }
  sim_wind_reset(w);
  return 0;
}

void sim_wind_free(sim_wind* w) {
  if (w->rng) gsl_rng_free(w->rng);
  w->rng = NULL;
}

/* The turbulence's value (world) from the filters' states. */
static void turb_out(sim_wind* w) {
  double y[3];
  for (int k = 0; k < 3; k++) {
    const sim_dryden_axis* ax = &w->axis[k];
    y[k] = ax->c[0] * ax->x[0] + (ax->n == 2 ? ax->c[1] * ax->x[1] : 0.0);
  }
  for (int i = 0; i < 3; i++) w->turb_w[i] = w->frame[3 * i] * y[0] + w->frame[3 * i + 1] * y[1] + w->frame[3 * i + 2] * y[2];
}

void sim_wind_reset(sim_wind* w) {
  w->n = 0;
  memset(w->turb_w, 0, sizeof w->turb_w);
  if (!w->cfg.turbulence) return;
  /* GSL seeds with an unsigned long; 0 is its default seed, so shift it (seed 0 stays valid) */
  gsl_rng_set(w->rng, (unsigned long)(w->cfg.seed + 1u));
  for (int k = 0; k < 3; k++) {
    sim_dryden_axis* ax = &w->axis[k];
    for (int i = 0; i < ax->n; i++) ax->x[i] = ax->p0[i] * gsl_ran_gaussian_ziggurat(w->rng, 1.0);
  }
  turb_out(w);
}

static void turb_advance(sim_wind* w) {
  for (int k = 0; k < 3; k++) {
    sim_dryden_axis* ax = &w->axis[k];
    double nz[2] = {gsl_ran_gaussian_ziggurat(w->rng, 1.0), ax->n == 2 ? gsl_ran_gaussian_ziggurat(w->rng, 1.0) : 0.0};
    if (ax->n == 1) {
      ax->x[0] = ax->phi[0] * ax->x[0] + ax->lq[0] * nz[0];
    } else {
      double x0 = ax->phi[0] * ax->x[0] + ax->phi[1] * ax->x[1] + ax->lq[0] * nz[0];
      double x1 = ax->phi[2] * ax->x[0] + ax->phi[3] * ax->x[1] + ax->lq[2] * nz[0] + ax->lq[3] * nz[1];
      ax->x[0] = x0;
      ax->x[1] = x1;
    }
  }
  w->n++;
  turb_out(w);
}

void sim_wind_at(sim_wind* w, double t_s, double air_w_m_s[3]) {
  const sim_wind_cfg* c = &w->cfg;
  if (c->turbulence) {
    long n = (long)floor(t_s / c->h_s + 0.5);
    while (w->n < n) turb_advance(w);
  }
  for (int i = 0; i < 3; i++) air_w_m_s[i] = c->steady_w_m_s[i] + w->turb_w[i];
  for (int g = 0; g < c->n_gusts; g++) {
    double v = sim_gust_speed(&c->gust[g], t_s);
    for (int i = 0; i < 3; i++) air_w_m_s[i] += v * c->gust[g].dir[i];
  }
}

/* ---- the wind: block ---- */

typedef struct yaml_gust {
  char* t_s;
  char* amplitude_m_s;
  char* duration_s;
  char* length_m;
  char** direction;
  unsigned direction_count;
} yaml_gust;

typedef struct yaml_turb {
  char** sigma_m_s;
  unsigned sigma_m_s_count;
  char** length_m;
  unsigned length_m_count;
  char* airspeed_m_s;
} yaml_turb;

typedef struct yaml_wind {
  char** velocity_m_s;
  unsigned velocity_m_s_count;
  char* density_kg_m3;
  char* rotor_drag;
  yaml_gust* gusts;
  unsigned gusts_count;
  yaml_turb* turbulence;
} yaml_wind;

static const cyaml_schema_field_t k_gust_fields[] = {
    MMC_YAML_STR_REQ("t_s", yaml_gust, t_s),
    MMC_YAML_STR_REQ("amplitude_m_s", yaml_gust, amplitude_m_s),
    MMC_YAML_STR_OPT("duration_s", yaml_gust, duration_s),
    MMC_YAML_STR_OPT("length_m", yaml_gust, length_m),
    MMC_YAML_STR_LIST("direction", 0, yaml_gust, direction, 1, 32),
    CYAML_FIELD_END};
static const cyaml_schema_value_t k_gust_value = {CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, yaml_gust, k_gust_fields)};

static const cyaml_schema_field_t k_turb_fields[] = {
    MMC_YAML_STR_LIST("sigma_m_s", 0, yaml_turb, sigma_m_s, 1, 32),
    MMC_YAML_STR_LIST("length_m", 0, yaml_turb, length_m, 1, 32),
    MMC_YAML_STR_OPT("airspeed_m_s", yaml_turb, airspeed_m_s),
    CYAML_FIELD_END};

static const cyaml_schema_field_t k_fields[] = {
    MMC_YAML_STR_LIST("velocity_m_s", 0, yaml_wind, velocity_m_s, 1, 32),
    MMC_YAML_STR_OPT("density_kg_m3", yaml_wind, density_kg_m3),
    MMC_YAML_STR_OPT("rotor_drag", yaml_wind, rotor_drag),
    CYAML_FIELD_SEQUENCE("gusts", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_wind, gusts, &k_gust_value, 0,
                         SIM_WIND_GUSTS_MAX),
    CYAML_FIELD_MAPPING_PTR("turbulence", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, yaml_wind, turbulence,
                            k_turb_fields),
    CYAML_FIELD_END};

static const mmc_num_rule k_speed = {-100.0, 100.0, 0, 0, "m/s"};
static const mmc_num_rule k_density = {0.0, 2000.0, 0, 0, "kg/m^3"};
static const mmc_num_rule k_rotor_drag = {0.0, 1.0, 0, 0, "N / ((rad/s) (m/s))"};
static const mmc_num_rule k_time = {0.0, 1.0e6, 0, 0, "s"};
static const mmc_num_rule k_amp = {-100.0, 100.0, 0, 0, "m/s"};
static const mmc_num_rule k_dur = {0.0, 1.0e4, 1, 0, "s"};
static const mmc_num_rule k_len = {0.0, 1.0e5, 1, 0, "m"};
static const mmc_num_rule k_dir = {-1.0e3, 1.0e3, 0, 0, ""};
static const mmc_num_rule k_sigma = {0.0, 30.0, 0, 0, "m/s"};
static const mmc_num_rule k_airspeed = {0.0, 200.0, 1, 0, "m/s"};

static void block_defaults(void* cfg, const sim_scenario* sc) {
  sim_wind_cfg* o = cfg;
  memset(o, 0, sizeof *o);
  o->density_kg_m3 = SIM_WIND_DENSITY_ISA;
  o->rotor_drag = SIM_WIND_ROTOR_DRAG_DEFAULT;
  o->seed = sc->seed;
}

/* A list of exactly 3 numbers, or absent. */
static int vec3(const mmc_yaml_doc* d, const char* b, const char* key, char* const* text, unsigned n,
                const mmc_num_rule* r, double out[3], char* err, size_t errsz) {
  int got = 0;
  if (!text) return 0;
  if (n != 3)
    return mmc_yaml_fail(d, mmc_yaml_key_line(d->text, key, 0, mmc_yaml_key_line(d->text, "wind", 0, 1)), err,
                         errsz, "%s.%s: a list of 3 numbers (x, y, z) expected, found %u", b, key, n);
  return mmc_yaml_opt_list(d, b, key, text, n, r, out, &got, err, errsz);
}

static int convert_gust(const mmc_yaml_doc* d, const yaml_gust* y, int i, const sim_wind_cfg* o, sim_gust* g,
                        char* err, size_t errsz) {
  char b[32];
  snprintf(b, sizeof b, "wind.gusts[%d]", i);
  int line = mmc_yaml_key_line(d->text, "amplitude_m_s", i, mmc_yaml_key_line(d->text, "gusts", 0, 1));
  double len = 0.0;
  if (mmc_yaml_opt_number(d, b, "t_s", y->t_s, &k_time, &g->t_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "amplitude_m_s", y->amplitude_m_s, &k_amp, &g->amplitude_m_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "duration_s", y->duration_s, &k_dur, &g->duration_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "length_m", y->length_m, &k_len, &len, err, errsz) ||
      vec3(d, b, "direction", y->direction, y->direction_count, &k_dir, g->dir, err, errsz))
    return -1;
  if (!y->duration_s == !y->length_m)
    return mmc_yaml_fail(d, line, err, errsz, "%s: give exactly one of duration_s and length_m (the gust's length, "
                         "crossed at the airspeed)", b);
  double v = o->turbulence ? o->airspeed_m_s : hypot(o->steady_w_m_s[0], o->steady_w_m_s[1]);
  if (y->length_m) {
    if (!(v > 0.0))
      return mmc_yaml_fail(d, line, err, errsz, "%s.length_m: a length needs an airspeed (a steady horizontal wind "
                           "or turbulence.airspeed_m_s); give duration_s instead", b);
    g->duration_s = len / v;
  }
  if (!y->direction) { /* along the steady wind, or world x */
    double n = sqrt(o->steady_w_m_s[0] * o->steady_w_m_s[0] + o->steady_w_m_s[1] * o->steady_w_m_s[1] +
                    o->steady_w_m_s[2] * o->steady_w_m_s[2]);
    for (int k = 0; k < 3; k++) g->dir[k] = n > 0.0 ? o->steady_w_m_s[k] / n : (k == 0);
  }
  double n = sqrt(g->dir[0] * g->dir[0] + g->dir[1] * g->dir[1] + g->dir[2] * g->dir[2]);
  if (!(n > 0.0)) return mmc_yaml_fail(d, line, err, errsz, "%s.direction: must not be [0, 0, 0]", b);
  for (int k = 0; k < 3; k++) g->dir[k] /= n;
  return 0;
}

static int block_convert(const mmc_yaml_doc* d, const void* raw, void* cfg, const sim_scenario* sc, char* err,
                         size_t errsz) {
  const yaml_wind* v = raw;
  sim_wind_cfg* o = cfg;
  const char* b = "wind";
  (void)sc;
  if (vec3(d, b, "velocity_m_s", v->velocity_m_s, v->velocity_m_s_count, &k_speed, o->steady_w_m_s, err, errsz) ||
      mmc_yaml_opt_number(d, b, "density_kg_m3", v->density_kg_m3, &k_density, &o->density_kg_m3, err, errsz) ||
      mmc_yaml_opt_number(d, b, "rotor_drag", v->rotor_drag, &k_rotor_drag, &o->rotor_drag, err, errsz))
    return -1;
  if (v->turbulence) {
    const yaml_turb* t = v->turbulence;
    const char* bt = "wind.turbulence";
    int line = mmc_yaml_key_line(d->text, "turbulence", 0, mmc_yaml_key_line(d->text, b, 0, 1));
    if (!t->sigma_m_s || !t->length_m)
      return mmc_yaml_fail(d, line, err, errsz, "%s: needs sigma_m_s and length_m (lists of 3: u, v, w)", bt);
    if (vec3(d, bt, "sigma_m_s", t->sigma_m_s, t->sigma_m_s_count, &k_sigma, o->sigma_m_s, err, errsz) ||
        vec3(d, bt, "length_m", t->length_m, t->length_m_count, &k_len, o->length_m, err, errsz))
      return -1;
    o->airspeed_m_s = hypot(o->steady_w_m_s[0], o->steady_w_m_s[1]);
    if (mmc_yaml_opt_number(d, bt, "airspeed_m_s", t->airspeed_m_s, &k_airspeed, &o->airspeed_m_s, err, errsz))
      return -1;
    if (!(o->airspeed_m_s > 0.0))
      return mmc_yaml_fail(d, line, err, errsz, "%s: the Dryden model needs the airspeed that carries the frozen "
                           "turbulence past the vehicle: give airspeed_m_s (> 0) when there is no steady horizontal "
                           "wind", bt);
    o->turbulence = 1;
  }
  o->n_gusts = (int)v->gusts_count;
  for (int i = 0; i < o->n_gusts; i++)
    if (convert_gust(d, &v->gusts[i], i, o, &o->gust[i], err, errsz) != 0) return -1;
  return 0;
}

const sim_block sim_wind_block =
    SIM_BLOCK("wind", k_fields, yaml_wind, sim_wind_cfg, block_defaults, block_convert,
              "  wind: {velocity_m_s: [5, 0, 0], density_kg_m3: 1.225, rotor_drag: 1.1e-3,\n"
              "         gusts: [{t_s: 20, amplitude_m_s: 3, duration_s: 2, direction: [0, 1, 0]}],\n"
              "         turbulence: {sigma_m_s: [1.5, 1.5, 0.77], length_m: [36.5, 36.5, 5], airspeed_m_s: 5}}\n"
              "    free flight: steady wind (world), 1-cosine gusts (duration_s or length_m), seeded Dryden\n"
              "    turbulence, through MuJoCo's fluid model (the drag ellipsoid of the vehicle); rotor drag\n"
              "    H = -rotor_drag |Omega| v_perp at each hub (0: off); gust direction default: the wind's\n");

/* ---- the wind module (sim_modules.h) ---- */

typedef struct wind_module {
  sim_wind w;
  double k_H;
} wind_module;

/* The rotors' H-forces at t (the free joint's state), as a force at body `vehicle`'s CoG and the
 * moment about it, world frame. */
static void rotor_drag(const sim* s, const double air_w[3], double f_w[3], double tau_w[3], double k_H) {
  const mjModel* m = s->m;
  const mjData* d = s->d;
  int va = m->jnt_dofadr[s->v.jnt_free];
  double R[9];
  sim_vehicle_rotation(s, R);
  const double* v_w = d->qvel + va;     /* body origin, world */
  const double* om_b = d->qvel + va + 3; /* body frame */
  double rel_w[3] = {v_w[0] - air_w[0], v_w[1] - air_w[1], v_w[2] - air_w[2]}, rel_b[3];
  mju_mulMatTVec(rel_b, R, rel_w, 3, 3);
  const double* ipos = m->body_ipos + 3 * s->v.body;
  memset(f_w, 0, 3 * sizeof *f_w);
  memset(tau_w, 0, 3 * sizeof *tau_w);
  for (int j = 0; j < 4; j++) {
    const double* r_b = m->site_pos + 3 * s->v.site_rotor[j];
    double wxr[3], vh[2], h_b[3] = {0.0, 0.0, 0.0}, h_w[3], lever_b[3], lever_w[3], t[3];
    mju_cross(wxr, om_b, r_b);
    vh[0] = rel_b[0] + wxr[0];
    vh[1] = rel_b[1] + wxr[1];
    mmc_rotor_h_force(k_H, d->act[s->v.actadr_rotor[j]], vh, h_b);
    mju_mulMatVec(h_w, R, h_b, 3, 3);
    for (int k = 0; k < 3; k++) lever_b[k] = r_b[k] - ipos[k];
    mju_mulMatVec(lever_w, R, lever_b, 3, 3);
    mju_cross(t, lever_w, h_w);
    for (int k = 0; k < 3; k++) {
      f_w[k] += h_w[k];
      tau_w[k] += t[k];
    }
  }
}

/* What acts at t: the air velocity, the rotor drag. */
static void loads_at(wind_module* wm, const sim* s, double t_s, double air[3], double f[3], double tau[3]) {
  sim_wind_at(&wm->w, t_s, air);
  if (wm->k_H > 0.0) {
    rotor_drag(s, air, f, tau, wm->k_H);
  } else {
    memset(f, 0, 3 * sizeof *f);
    memset(tau, 0, 3 * sizeof *tau);
  }
}

static int module_after_kinematics(void* ctx, const sim* s, double t_s, mmc_err* e) {
  (void)e;
  double air[3], f[3], tau[3];
  loads_at(ctx, s, t_s, air, f, tau);
  sim_loads_add(s->loads, air, f, tau);
  return 0;
}

static int module_substep(void* ctx, sim* s, double t_s, mmc_err* e) {
  (void)e;
  double air[3], f[3], tau[3];
  loads_at(ctx, s, t_s, air, f, tau);
  for (int k = 0; k < 3; k++) s->m->opt.wind[k] = air[k];
  double* x = s->d->xfrc_applied + 6 * s->v.body;
  for (int k = 0; k < 3; k++) {
    x[k] += f[k];
    x[3 + k] += tau[k];
  }
  return 0;
}

static void module_reset(void* ctx, sim* s) {
  wind_module* wm = ctx;
  sim_wind_reset(&wm->w);
  double air[3];
  sim_wind_at(&wm->w, 0.0, air); /* the air of t = 0 already in the first tick's kinematics */
  for (int k = 0; k < 3; k++) s->m->opt.wind[k] = air[k];
}

static void module_close(void* ctx) {
  wind_module* wm = ctx;
  sim_wind_free(&wm->w);
  free(wm);
}

static int module_attach(sim* s, const void* cfg, mmc_err* e) {
  if (s->free_qpos < 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: wind: needs a free-flying vehicle (model %s holds it on a testbed)",
                       s->sc->path, s->sc->model_path);
  wind_module* wm = calloc(1, sizeof *wm);
  if (!wm) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the wind");
  sim_wind_cfg c = *(const sim_wind_cfg*)cfg;
  c.h_s = s->m->opt.timestep;
  c.seed = s->sc->seed;
  if (sim_wind_init(&wm->w, &c) != 0) {
    sim_wind_free(&wm->w);
    free(wm);
    return mmc_err_set(e, MMC_ERR_NOMEM, "wind: the turbulence filters could not be set up (out of memory)");
  }
  wm->k_H = c.rotor_drag;
  s->m->opt.density = c.density_kg_m3; /* the run's own working model */
  sim_hooks h = {.name = "wind", .ctx = wm, .after_kinematics = module_after_kinematics,
                 .substep = module_substep, .reset = module_reset, .close = module_close};
  if (sim_hook_add(s, &h, e) == 0) return 0;
  module_close(wm);
  return -1;
}

const sim_module sim_module_wind = {.block = &sim_wind_block, .attach = module_attach};
