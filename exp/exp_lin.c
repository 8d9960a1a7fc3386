/* Linearisation of the simulation: mjd_transitionFD about hover.
 *
 * The state of MuJoCo's transition is x = [dq (nv, tangent space), qvel (nv),
 * act (na)]: with the free joint and four slides nv = 10, and na = 4 (the rotor
 * speeds; the servos are stateless, see mmc_plugin.h).
 * The input of the pitch channel is the mass reference u (x1_ref = x3_ref = u,
 * so B_u = B[:, servo1] + B[:, servo3]; roll: y2_ref = y4_ref = -u) or, for the
 * classic controller, the differential rotor speed (Omega_1 = w - dO,
 * Omega_3 = w + dO; roll Omega_2 = w + dO, Omega_4 = w - dO).  The output is the
 * body rate, qvel of the free joint's angular dof (body frame in MuJoCo).
 *
 * The transition is discrete with the physics step h (semi-implicit Euler);
 * the finite differences use h = 1e-4 s so that the mapping s = ln(z) / h is
 * within ~1e-3 of the continuous dynamics for the fastest mode of the channel
 * (the servo, |s| = 17 rad/s: h |s| = 1.7e-3).
 *
 * Reduction (for poles and zeros): the states that influence the output
 * (backward closure over A's nonzero pattern) and that the input reaches
 * (forward closure from B_u); then coinciding pole-zero pairs (modes that the
 * pattern connects but the numbers do not, e.g. the anti-symmetric motion of
 * the two masses) are cancelled.  The frequency response uses the full system.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_units.h"
#include "ana_vehicle.h"
#include "exp_lin.h"
#include "exp_freq.h" /* the axis of the frequency_response: block */
#include "sim_metrics.h"

typedef struct lin_sys {
  int n;        /* 2 nv + na */
  double* A;    /* n x n, row-major */
  double* B;    /* n: the channel's input column */
  int out;      /* index of the output state */
  double h;
} lin_sys;

static void lin_free(lin_sys* L) {
  free(L->A);
  free(L->B);
  L->A = L->B = NULL;
}

/* Linearise s about hover with step h; the model's step is restored. */
static int lin_build(sim* s, int axis, int rotor_input, double h, lin_sys* L, char* err, size_t errsz) {
  mjModel* m = s->m;
  memset(L, 0, sizeof *L);
  const int nv = m->nv, na = m->na, nu = m->nu, n = 2 * nv + na;
  double* A = malloc(sizeof(double) * (size_t)n * (size_t)n);
  double* Bf = malloc(sizeof(double) * (size_t)n * (size_t)nu);
  double* B = malloc(sizeof(double) * (size_t)n);
  if (!A || !Bf || !B) {
    free(A);
    free(Bf);
    free(B);
    snprintf(err, errsz, "out of memory for the linearisation");
    return -1;
  }
  double h0 = m->opt.timestep;
  m->opt.timestep = h;
  sim_reset(s); /* hover: rotors at sqrt(M g / (4 b_f)), masses at mid-arm, ctrl at those */
  mjd_transitionFD(m, s->d, 1e-6, 1, A, Bf, NULL, NULL);
  m->opt.timestep = h0;
  sim_reset(s);
  const mmc_vehicle* v = &s->v;
  int c1, c2;
  double s1, s2;
  if (!rotor_input) {
    c1 = v->act_servo[axis == SIM_AXIS_ROLL ? 1 : 0];
    c2 = v->act_servo[axis == SIM_AXIS_ROLL ? 3 : 2];
    s1 = s2 = axis == SIM_AXIS_ROLL ? -1.0 : 1.0;
  } else if (axis == SIM_AXIS_PITCH) {
    c1 = v->act_rotor[0];
    c2 = v->act_rotor[2];
    s1 = -1.0;
    s2 = 1.0;
  } else {
    c1 = v->act_rotor[1];
    c2 = v->act_rotor[3];
    s1 = 1.0;
    s2 = -1.0;
  }
  for (int i = 0; i < n; i++) B[i] = s1 * Bf[(size_t)i * (size_t)nu + (size_t)c1] + s2 * Bf[(size_t)i * (size_t)nu + (size_t)c2];
  free(Bf);
  L->n = n;
  L->A = A;
  L->B = B;
  L->out = nv + m->jnt_dofadr[v->jnt_free] + 3 + (axis == SIM_AXIS_ROLL ? 0 : 1);
  L->h = h;
  return 0;
}

/* y/u at z = e^{j w h}: solve (z I - A) x = B (complex Gauss, partial pivoting). */
static int lin_eval(const lin_sys* L, double w, double complex* G) {
  const int n = L->n;
  double complex* M = malloc(sizeof(double complex) * (size_t)n * (size_t)(n + 1));
  if (!M) return -1;
  double complex z = cexp(I * w * L->h);
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) M[i * (n + 1) + j] = (i == j ? z : 0.0) - L->A[i * n + j];
    M[i * (n + 1) + n] = L->B[i];
  }
  for (int c = 0; c < n; c++) {
    int piv = c;
    for (int i = c + 1; i < n; i++)
      if (cabs(M[i * (n + 1) + c]) > cabs(M[piv * (n + 1) + c])) piv = i;
    if (cabs(M[piv * (n + 1) + c]) == 0.0) {
      free(M);
      return -1;
    }
    if (piv != c)
      for (int j = 0; j <= n; j++) {
        double complex t = M[c * (n + 1) + j];
        M[c * (n + 1) + j] = M[piv * (n + 1) + j];
        M[piv * (n + 1) + j] = t;
      }
    for (int i = c + 1; i < n; i++) {
      double complex f = M[i * (n + 1) + c] / M[c * (n + 1) + c];
      if (f == 0.0) continue;
      for (int j = c; j <= n; j++) M[i * (n + 1) + j] -= f * M[c * (n + 1) + j];
    }
  }
  double complex x = 0.0;
  for (int i = n - 1; i >= 0; i--) {
    double complex acc = M[i * (n + 1) + n];
    for (int j = i + 1; j < n; j++) acc -= M[i * (n + 1) + j] * M[j * (n + 1) + n]; /* solution stored in col n */
    M[i * (n + 1) + n] = acc / M[i * (n + 1) + i];
    if (i == L->out) x = M[i * (n + 1) + n];
  }
  free(M);
  /* the held input over one step: the same half-sample and sinc correction as
   * the frequency-response runs (h = 1e-4 makes it ~1e-8 anyway) */
  double xh = 0.5 * w * L->h;
  *G = x * cexp(I * xh) * xh / sin(xh);
  return 0;
}

static int lin_freq(sim* s, int axis, int rotor_input, double h_s, int n_w, const double* w_rad_s,
                    double* mag, double* phase_deg, char* err, size_t errsz) {
  lin_sys L;
  if (lin_build(s, axis, rotor_input, h_s, &L, err, errsz) != 0) return -1;
  for (int i = 0; i < n_w; i++) {
    double complex G;
    if (lin_eval(&L, w_rad_s[i], &G) != 0) {
      snprintf(err, errsz, "linearisation: singular at w = %g rad/s", w_rad_s[i]);
      lin_free(&L);
      return -1;
    }
    mag[i] = cabs(G);
    phase_deg[i] = carg(G) * 180.0 / MMC_PI;
  }
  lin_free(&L);
  return 0;
}

static int lin_crossover(sim* s, int axis, int rotor_input, double h_s, double w_lo, double w_hi,
                         double* wc_rad_s, char* err, size_t errsz) {
  lin_sys L;
  if (lin_build(s, axis, rotor_input, h_s, &L, err, errsz) != 0) return -1;
  double complex G;
  int rc = 0;
  *wc_rad_s = NAN;
  if (lin_eval(&L, w_lo, &G) != 0 || cabs(G) < 1.0 || lin_eval(&L, w_hi, &G) != 0 || cabs(G) >= 1.0) {
    snprintf(err, errsz, "linearisation: |G| = 1 not bracketed by [%g, %g] rad/s", w_lo, w_hi);
    rc = -1;
  }
  for (int it = 0; rc == 0 && it < 50; it++) { /* bisection in log w to 1e-15 relative */
    double mid = sqrt(w_lo * w_hi);
    if (lin_eval(&L, mid, &G) != 0) {
      rc = -1;
      break;
    }
    if (cabs(G) >= 1.0) w_lo = mid;
    else w_hi = mid;
  }
  if (rc == 0) *wc_rad_s = sqrt(w_lo * w_hi);
  lin_free(&L);
  return rc;
}

static int cmp_root(const void* a, const void* b) {
  const double* x = a;
  const double* y = b;
  double mx = x[0] * x[0] + x[1] * x[1], my = y[0] * y[0] + y[1] * y[1];
  return (mx > my) - (mx < my);
}

/* The states of the pitch channel: those that reach the output (backwards through A) and that the
 * input reaches (forwards through A, from B), to tol.  Their count into *nr (-1: more than
 * ANA_SS_CAP). */
static int reduce(const lin_sys* L, int idx[ANA_SS_CAP], int* nr) {
  const int n = L->n;
  /* pattern threshold: FD noise (centred, eps 1e-6) is ~1e-10 of the entries */
  double amax = 0.0;
  for (int i = 0; i < n * n; i++) {
    double a = fabs(L->A[i] - ((i / n) == (i % n) ? 1.0 : 0.0));
    if (a > amax) amax = a;
  }
  const double tol = 1e-7 * amax;
  int* back = calloc((size_t)n, sizeof(int));
  int* fwd = calloc((size_t)n, sizeof(int));
  if (!back || !fwd) {
    free(back);
    free(fwd);
    return -1;
  }
  back[L->out] = 1;
  for (int changed = 1; changed;) { /* j influences i (A[i][j] != 0) and i is in the set */
    changed = 0;
    for (int i = 0; i < n; i++)
      if (back[i])
        for (int j = 0; j < n; j++)
          if (!back[j] && i != j && fabs(L->A[i * n + j]) > tol) back[j] = changed = 1;
  }
  for (int i = 0; i < n; i++) fwd[i] = fabs(L->B[i]) > tol * 1e-3;
  for (int changed = 1; changed;) {
    changed = 0;
    for (int j = 0; j < n; j++)
      if (fwd[j])
        for (int i = 0; i < n; i++)
          if (!fwd[i] && i != j && fabs(L->A[i * n + j]) > tol) fwd[i] = changed = 1;
  }
  *nr = 0;
  for (int i = 0; i < n; i++)
    if (back[i] && fwd[i]) {
      if (*nr == ANA_SS_CAP) {
        *nr = -1;
        break;
      }
      idx[(*nr)++] = i;
    }
  free(back);
  free(fwd);
  return 0;
}

/* The kept roots of gc into r, sorted by magnitude: coinciding pole-zero pairs cancelled (modes the
 * pattern connects but the numbers do not: the two masses' anti-symmetric motion; 1e-3 relative is
 * far above the FD noise and far below the distance of distinct roots here). */
static int kept_roots(const ana_tf* gc, exp_lin_result* r, char* err, size_t errsz) {
  double pre[ANA_POLY_CAP], pim[ANA_POLY_CAP], zre[ANA_POLY_CAP], zim[ANA_POLY_CAP];
  int np = ana_tf_poles(gc, pre, pim), nz = ana_tf_zeros(gc, zre, zim);
  if (np < 0 || nz < 0) {
    snprintf(err, errsz, "linearisation: roots failed");
    return -1;
  }
  int pk[ANA_POLY_CAP], zk[ANA_POLY_CAP];
  for (int i = 0; i < np; i++) pk[i] = 1;
  for (int j = 0; j < nz; j++) zk[j] = 1;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < np; i++)
      if (pk[i] && hypot(pre[i] - zre[j], pim[i] - zim[j]) < 1e-3 * fmax(1.0, hypot(pre[i], pim[i]))) {
        pk[i] = zk[j] = 0;
        break;
      }
  r->n_poles = r->n_zeros = 0;
  for (int i = 0; i < np; i++)
    if (pk[i]) {
      r->pole_re[r->n_poles] = fabs(pre[i]) < 1e-6 ? 0.0 : pre[i];
      r->pole_im[r->n_poles++] = pim[i];
    }
  for (int j = 0; j < nz; j++)
    if (zk[j]) {
      r->zero_re[r->n_zeros] = zre[j];
      r->zero_im[r->n_zeros++] = zim[j];
    }
  double buf[ANA_POLY_CAP][2];
  for (int i = 0; i < r->n_poles; i++) buf[i][0] = r->pole_re[i], buf[i][1] = r->pole_im[i];
  qsort(buf, (size_t)r->n_poles, sizeof buf[0], cmp_root);
  for (int i = 0; i < r->n_poles; i++) r->pole_re[i] = buf[i][0], r->pole_im[i] = buf[i][1];
  for (int i = 0; i < r->n_zeros; i++) buf[i][0] = r->zero_re[i], buf[i][1] = r->zero_im[i];
  qsort(buf, (size_t)r->n_zeros, sizeof buf[0], cmp_root);
  for (int i = 0; i < r->n_zeros; i++) r->zero_re[i] = buf[i][0], r->zero_im[i] = buf[i][1];
  return 0;
}

/* The minimal model from the kept roots (gain: gc's leading numerator coefficient), and its DC slope
 * lim s->0 s G(s): the integrator's gain (the pole at s = 0 removed). */
static void minimal_model(const ana_tf* gc, exp_lin_result* r) {
  ana_poly num, den;
  ana_poly_from_roots(&num, r->n_zeros, r->zero_re, r->zero_im);
  ana_poly_from_roots(&den, r->n_poles, r->pole_re, r->pole_im);
  ana_poly_scale(&num, gc->num.c[0]);
  memset(&r->g_lin, 0, sizeof r->g_lin);
  r->g_lin.num = num;
  r->g_lin.den = den;
  r->g_lin.T_s = 0.0;
  ana_tf_normalize(&r->g_lin);
  double complex acc = gc->num.c[0];
  for (int j = 0; j < r->n_zeros; j++) acc *= -(r->zero_re[j] + I * r->zero_im[j]);
  double complex dd = 1.0;
  int skipped = 0;
  for (int i = 0; i < r->n_poles; i++) {
    double complex pp = r->pole_re[i] + I * r->pole_im[i];
    if (!skipped && cabs(pp) < 1e-3) {
      skipped = 1;
      continue;
    }
    dd *= -pp;
  }
  r->dc_slope_lin = creal(acc / dd);
}

static int linearize(sim* s, int axis, double h_s, exp_lin_result* r, char* err, size_t errsz) {
  lin_sys L;
  if (lin_build(s, axis, 0, h_s, &L, err, errsz) != 0) return -1;
  const int n = L.n;
  r->n_full = n;
  r->h_s = h_s;
  int idx[ANA_SS_CAP], nr = 0;
  if (reduce(&L, idx, &nr) != 0) {
    lin_free(&L);
    snprintf(err, errsz, "out of memory");
    return -1;
  }
  if (nr <= 0) {
    lin_free(&L);
    snprintf(err, errsz, "linearisation: the reduced pitch channel has %s states", nr ? "too many" : "no");
    return -1;
  }
  /* continuous model of the reduced channel: A = I + h A_c + O(h^2) for
   * MuJoCo's semi-implicit Euler, so A_c = (A - I) / h, B_c = B / h (relative
   * error ~ h |s| / 2 < 1e-3 for |s| <= 20 rad/s at h = 1e-4).  Working in s
   * avoids the discrete polynomial, whose roots all crowd at z = 1 at this h. */
  ana_ss ss;
  memset(&ss, 0, sizeof ss);
  ss.n = nr;
  ss.T_s = 0.0;
  for (int a = 0; a < nr; a++) {
    for (int b = 0; b < nr; b++) ss.A[a][b] = (L.A[idx[a] * n + idx[b]] - (a == b ? 1.0 : 0.0)) / h_s;
    ss.B[a] = L.B[idx[a]] / h_s;
    ss.C[a] = idx[a] == L.out ? 1.0 : 0.0;
  }
  lin_free(&L);
  r->n_red = nr;
  ana_tf gc;
  if (ana_ss_to_tf(&ss, &gc) != 0) {
    snprintf(err, errsz, "linearisation: state space to transfer function failed");
    return -1;
  }
  if (kept_roots(&gc, r, err, errsz) != 0) return -1;
  minimal_model(&gc, r);
  return 0;
}

/* The numerical routines above say what failed in a buffer; out of memory or not, it is ours. */
static int lin_failed(mmc_err* e, const char* err) {
  return mmc_err_set(e, strstr(err, "out of memory") ? MMC_ERR_NOMEM : MMC_ERR_INTERNAL, "%s", err);
}

int exp_lin_freq(sim* s, int axis, int rotor_input, double h_s, int n_w, const double* w_rad_s, double* mag,
                 double* phase_deg, mmc_err* e) {
  char err[512] = "";
  return lin_freq(s, axis, rotor_input, h_s, n_w, w_rad_s, mag, phase_deg, err, sizeof err) == 0 ? 0
                                                                                                  : lin_failed(e, err);
}

int exp_lin_crossover(sim* s, int axis, int rotor_input, double h_s, double w_lo, double w_hi, double* wc_rad_s,
                      mmc_err* e) {
  char err[512] = "";
  return lin_crossover(s, axis, rotor_input, h_s, w_lo, w_hi, wc_rad_s, err, sizeof err) == 0 ? 0 : lin_failed(e, err);
}

int exp_linearize_sim(sim* s, int axis, double h_s, exp_lin_result* r, mmc_err* e) {
  char err[512] = "";
  return linearize(s, axis, h_s, r, err, sizeof err) == 0 ? 0 : lin_failed(e, err);
}

int exp_lin(const exp_ctx* c, exp_lin_result* r, mmc_err* e) {
  memset(r, 0, sizeof *r);
  sim s;
  if (exp_open(&s, c, NULL, 0, e) != 0) return -1;
  if (s.p.servo_law == 1.0) {
    sim_close(&s);
    return mmc_err_set(e, MMC_ERR_INPUT,
                       "%s: kind linearize: parameter servo_law = 1 (the PID servo) has states MuJoCo's linearisation "
                       "cannot see (its integral and D kick, outside qpos, qvel, act): allowed servo_law 0; the "
                       "frequency_response kind measures the PID servo's plant",
                       c->sc->path);
  }
  r->p = s.p;
  r->axis = ((const exp_freq_cfg*)exp_block(c, &exp_freq_block))->axis;
  int rc = exp_linearize_sim(&s, r->axis, 1e-4, r, e);
  if (rc == 0) {
    mmc_params pa = s.p;
    if (r->axis == SIM_AXIS_ROLL) pa.I_yy = pa.I_xx;
    ana_g_mm(&pa, 0, &r->g_ana);
    r->n_poles_ana = ana_tf_poles(&r->g_ana, r->pole_ana_re, r->pole_ana_im);
    r->n_zeros_ana = ana_tf_zeros(&r->g_ana, r->zero_ana_re, r->zero_ana_im);
    r->dc_slope_ana = 2.0 * pa.m * pa.g / pa.I_yy;
    ana_margins mg;
    ana_margins_compute(&r->g_ana, &mg);
    r->crossover_ana_rad_s = mg.gc_rad_s;
    ana_margins_compute(&r->g_lin, &mg);
    r->crossover_lin_rad_s = mg.gc_rad_s;
  }
  sim_close(&s);
  return rc;
}

static void print_roots(FILE* f, const char* what, int n, const double* re, const double* im) {
  fprintf(f, "  %-22s", what);
  for (int i = 0; i < n; i++) fprintf(f, " %s%.5g%+.5gj", i ? "," : "", re[i], im[i]);
  if (n == 0) fprintf(f, " none");
  fprintf(f, "\n");
}

void exp_lin_print(FILE* f, const exp_lin_result* r) {
  fprintf(f, "linearisation of the MuJoCo model about hover (mjd_transitionFD, h = %g s), %s mass input -> body rate\n",
          r->h_s, sim_axis_name(r->axis));
  fprintf(f, "  states: %d in the transition, %d in the reduced channel\n", r->n_full, r->n_red);
  print_roots(f, "poles, linearised", r->n_poles, r->pole_re, r->pole_im);
  print_roots(f, "poles, (38)", r->n_poles_ana, r->pole_ana_re, r->pole_ana_im);
  print_roots(f, "zeros, linearised", r->n_zeros, r->zero_re, r->zero_im);
  print_roots(f, "zeros, (38)", r->n_zeros_ana, r->zero_ana_re, r->zero_ana_im);
  fprintf(f, "  %-22s %12s %12s %12s\n", "quantity", "analytical", "linearised", "rel diff");
  fprintf(f, "  %-22s %12.6g %12.6g %+12.3e\n", "DC slope 2 m g / I", r->dc_slope_ana, r->dc_slope_lin,
          (r->dc_slope_lin - r->dc_slope_ana) / r->dc_slope_ana);
  fprintf(f, "  %-22s %12.6g %12.6g %+12.3e\n", "crossover, rad/s", r->crossover_ana_rad_s, r->crossover_lin_rad_s,
          (r->crossover_lin_rad_s - r->crossover_ana_rad_s) / r->crossover_ana_rad_s);
}

static cJSON* roots_json(int n, const double* re, const double* im) {
  cJSON* a = cJSON_CreateArray();
  for (int i = 0; a && i < n; i++) {
    cJSON* p = cJSON_CreateArray();
    if (!p) break;
    cJSON_AddItemToArray(p, cJSON_CreateNumber(re[i]));
    cJSON_AddItemToArray(p, cJSON_CreateNumber(im[i]));
    cJSON_AddItemToArray(a, p);
  }
  return a;
}

cJSON* exp_lin_json(const exp_lin_result* r) {
  cJSON* o = exp_json_doc("linearize");
  if (!o) return NULL;
  cJSON_AddNumberToObject(o, "h_s", r->h_s);
  cJSON_AddNumberToObject(o, "states_full", r->n_full);
  cJSON_AddNumberToObject(o, "states_reduced", r->n_red);
  cJSON_AddItemToObject(o, "poles_linearised", roots_json(r->n_poles, r->pole_re, r->pole_im));
  cJSON_AddItemToObject(o, "poles_analytical", roots_json(r->n_poles_ana, r->pole_ana_re, r->pole_ana_im));
  cJSON_AddItemToObject(o, "zeros_linearised", roots_json(r->n_zeros, r->zero_re, r->zero_im));
  cJSON_AddItemToObject(o, "zeros_analytical", roots_json(r->n_zeros_ana, r->zero_ana_re, r->zero_ana_im));
  cJSON_AddNumberToObject(o, "dc_slope_linearised", r->dc_slope_lin);
  cJSON_AddNumberToObject(o, "dc_slope_analytical", r->dc_slope_ana);
  if (isfinite(r->crossover_lin_rad_s)) cJSON_AddNumberToObject(o, "crossover_linearised_rad_s", r->crossover_lin_rad_s);
  if (isfinite(r->crossover_ana_rad_s)) cJSON_AddNumberToObject(o, "crossover_analytical_rad_s", r->crossover_ana_rad_s);
  return o;
}

EXP_KIND_ADAPT(exp_lin)

const exp_kind exp_kind_linearize = {
    EXP_KIND("linearize", SIM_MODEL_FREE | SIM_MODEL_GIMBAL, NULL, exp_lin_result, exp_lin_run_any, exp_lin_print_any,
             exp_lin_json_any,
             "mjd_transitionFD about hover: poles, zeros, DC slope vs (38) (axis from frequency_response:)"),
};
