/* ana_tf: rational transfer functions, continuous (T_s = 0) or discrete (T_s > 0).
 *
 * G = num / den, polynomials highest power first, den monic after
 * ana_tf_normalize (every constructor here normalises).  Caller-owned, no
 * allocation except GSL workspaces inside the numerical routines.
 */
#ifndef ANA_TF_H
#define ANA_TF_H

#include <complex.h>

#include "ana_poly.h"


typedef struct ana_tf {
  ana_poly num, den;
  double T_s; /* sample time, s; 0 = continuous (variable s), > 0 = discrete (variable z) */
} ana_tf;

/* Build num/den (arrays highest power first) and normalise. */
int ana_tf_set(ana_tf* g, int nn, const double* num, int nd, const double* den, double T_s);
/* Drop leading zeros, make den monic.  -1 if den is zero. */
int ana_tf_normalize(ana_tf* g);
/* Value at a complex point of the transfer function's own variable (s or z). */
double complex ana_tf_eval(const ana_tf* g, double complex x);
/* Frequency response at w rad/s: G(j w) or G(e^{j w T_s}). */
double complex ana_tf_freq(const ana_tf* g, double w_rad_s);
/* out = a b; out = a + b; out = a / (1 + a h) (negative feedback); out = k g. */
int ana_tf_mul(const ana_tf* a, const ana_tf* b, ana_tf* out);
int ana_tf_add(const ana_tf* a, const ana_tf* b, ana_tf* out);
int ana_tf_feedback(const ana_tf* a, const ana_tf* h, ana_tf* out);
int ana_tf_scale(const ana_tf* g, double k, ana_tf* out);
/* Poles and zeros (re, im arrays of ANA_POLY_CAP); returns their count or -1. */
int ana_tf_poles(const ana_tf* g, double* re, double* im);
int ana_tf_zeros(const ana_tf* g, double* re, double* im);
/* DC gain: G(0) continuous, G(1) discrete (may be inf). */
double ana_tf_dc_gain(const ana_tf* g);

/* ---- state space (single input, single output) ---- */
enum { ANA_SS_CAP = 12 };
typedef struct ana_ss {
  int n;                            /* states */
  double A[ANA_SS_CAP][ANA_SS_CAP]; /* x' = A x + B u (or x+ = A x + B u) */
  double B[ANA_SS_CAP];
  double C[ANA_SS_CAP];             /* y = C x + D u */
  double D;
  double T_s;                       /* 0 continuous */
} ana_ss;

/* Controllable canonical realisation of a proper G.  -1 if improper. */
int ana_tf_to_ss(const ana_tf* g, ana_ss* s);
/* Exact ZOH of a continuous system: [Ad Bd; 0 1] = expm([A B; 0 0] T_s) (GSL). */
int ana_ss_c2d_zoh(const ana_ss* c, double T_s, ana_ss* d);
/* Eigenvalues of an n x n matrix (GSL nonsymmetric eigensolver); 0 or -1. */
int ana_eigs(int n, const double A[][ANA_SS_CAP], double* re, double* im);
/* Largest eigenvalue modulus of A. */
double ana_spectral_radius(int n, const double A[][ANA_SS_CAP]);
/* Characteristic polynomial det(x I - A) of an n x n matrix (row-major, leading
 * dimension ANA_SS_CAP) from its eigenvalues (GSL nonsymmetric eigensolver). */
int ana_charpoly(int n, const double A[][ANA_SS_CAP], ana_poly* p);
/* Transfer function of a state-space system: den = det(xI-A),
 * num = det(xI - A + B C) - det(xI - A) + D det(xI - A) (SISO identity). */
int ana_ss_to_tf(const ana_ss* s, ana_tf* g);
/* Exact ZOH discretisation of a proper continuous G (state space + matrix
 * exponential: poles at s = 0 and repeated poles need no special case), as a sampled controller sees
 * the plant: its output measured at k T_s before the input of k T_s is applied.  A biproper G (a
 * direct feedthrough D, e.g. the PID servo's D on the error: its reference kick moves the body at
 * once) then gives C (zI - Ad)^-1 Bd + D z^-1: the jump is seen at the next sample, never in the same
 * one (which would close an algebraic loop through the controller).  Strictly proper G: D = 0. */
int ana_tf_c2d_zoh(const ana_tf* g, double T_s, ana_tf* out);

/* ---- stability, margins, critical gain ---- */
/* Closed-loop stability of a characteristic polynomial: all roots with Re < 0
 * (continuous) or |z| < 1 (discrete).  1 stable, 0 not, -1 error. */
int ana_poly_is_stable(const ana_poly* p, int discrete);
/* Poles of g all in the stable region. */
int ana_tf_is_stable(const ana_tf* g);
/* Largest spectral radius (discrete) or largest real part (continuous) of the roots. */
double ana_poly_stability_abscissa(const ana_poly* p, int discrete);

typedef struct ana_margins {
  double gc_rad_s;   /* gain crossover |L| = 1 (NAN if none) */
  double pm_deg;     /* phase margin at gc, degrees (NAN if no crossover) */
  double pc_rad_s;   /* phase crossover, arg L = -180 deg (NAN if none) */
  double gm;         /* gain margin, absolute factor 1/|L(pc)| (INFINITY if no phase crossover) */
  double gm_db;      /* 20 log10 gm (INFINITY if none) */
  int n_gc, n_pc;    /* how many crossovers were found */
} ana_margins;

/* Margins of the open loop L (unit negative feedback).  Crossovers found on a
 * log grid and refined with GSL's Brent solver; continuous over [w_lo, w_hi]
 * derived from L's poles and zeros, discrete over (0, pi/T_s] (the Nyquist
 * frequency itself included).  Several crossovers: the smallest phase margin;
 * the gain margin closest to 1 (in |log|).  A phase that reaches -180 deg only
 * asymptotically (w -> inf) is no crossover: gm = INFINITY. */
int ana_margins_compute(const ana_tf* L, ana_margins* m);

/* Critical gain of the P loop k L (closed-loop char. polynomial den + k num):
 * the largest k with the closed loop stable for every gain in (0, k], found by
 * a logarithmic scan (50 points per decade) over [1e-6, 1e6] times the loop's scale
 * max|den coef| / max|num coef|, and bisection to 1e-10 relative.
 * *k_crit = 0 if unstable at the bottom of that range, INFINITY if stable up to its top
 * (beyond it double precision cannot place roots near the boundary). */
int ana_critical_gain(const ana_tf* L, double* k_crit);

/* The search behind every critical gain: the largest k in [k_lo, k_hi] with stable(ctx, k') true for
 * all k' in [k_lo, k] (log scan, 50 points per decade, then bisection to 1e-10 relative).
 * stable returns 1 stable, 0 unstable, -1 error.  *k_crit is 0 when k_lo is already unstable and
 * INFINITY when k_hi is still stable.  Returns 0, or -1 when stable failed. */
typedef int (*ana_stable_fn)(const void* ctx, double k);
int ana_stability_limit(ana_stable_fn stable, const void* ctx, double k_lo, double k_hi, double* k_crit);

/* A root of f(x, ctx) in [lo, hi], where f changes sign, by GSL's Brent solver: iterations until the
 * bracket is abs_tol wide, at most max_iter.  0, or -1 when the solver failed (*root then holds its last
 * estimate) or could not be made (*root untouched). */
int ana_brent(double (*f)(double, void*), void* ctx, double lo, double hi, double abs_tol, int max_iter,
              double* root);

/* ---- time domain ---- */
/* Unit-step response of a discrete g, n samples (y[0] at t = 0). */
int ana_step_response(const ana_tf* g, int n, double* y);

typedef struct ana_step_info {
  double final;          /* final value used (DC gain) */
  double rise_s;         /* 10 % -> 90 % of final (NAN if never reached) */
  double overshoot_pct;  /* (max - final) / |final| * 100, >= 0 */
  double settling_s;     /* last time outside a +-2 % band around final, then inside to the end */
  double undershoot;     /* wrong-way excursion, max(0, -min(y sign(final))) / |final| (fraction) */
} ana_step_info;

/* Metrics of a sampled step response y[0..n-1] with sample time T_s. */
int ana_step_metrics(const double* y, int n, double T_s, double final, ana_step_info* info);

/* Root locus: closed-loop poles of k L for each gain k[i]; re/im are
 * nk x ANA_POLY_CAP arrays (row i holds the poles for k[i]).  Returns the number
 * of poles per row (den degree), or -1. */
int ana_root_locus(const ana_tf* L, int nk, const double* k, double (*re)[ANA_POLY_CAP],
                   double (*im)[ANA_POLY_CAP]);

#endif
