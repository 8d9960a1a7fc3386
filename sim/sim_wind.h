/* sim_wind: the air around the vehicle: a steady wind, discrete 1-cosine gusts, seeded Dryden
 * turbulence, and the rotors' drag in forward flight (docs/MODEL.md section 2).
 *
 * The air velocity at time t (world frame, m/s):
 *   w(t) = w_steady + sum_i g_i(t) d_i + R_turb (u(t), v(t), w(t))
 * a gust (the standard 1-cosine shape, amplitude A, duration D = duration_s or length_m / V, start t0,
 * unit direction d):
 *   g(t) = A/2 (1 - cos(2 pi (t - t0) / D))   for t0 <= t <= t0 + D, else 0
 * and the turbulence the Dryden model (MIL-F-8785C) in the frame of the mean wind (u along the steady
 * wind's horizontal direction, or world x when it has none; v horizontal to its left; w up), with
 * Taylor's frozen field at the airspeed V (airspeed_m_s, by default |w_steady|):
 *   H_u(s) = sigma_u sqrt(2 T_u) / (1 + T_u s)
 *   H_v(s) = sigma_v sqrt(T_v) (1 + sqrt(3) T_v s) / (1 + T_v s)^2,   T = L / V, w like v
 * driven by unit white noise: the variance of each component is sigma^2, its autocorrelation
 * exp(-V tau / L_u) (u) and (1 - V tau / (2 L)) exp(-V tau / L) (v, w).  The filters are sampled
 * exactly at the physics step h (zero-order sampling of the continuous process: the state advanced
 * by Phi = exp(A h), plus noise of covariance Q_d = int_0^h exp(A s) B B^T exp(A^T s) ds, both by
 * Van Loan's matrix exponential, gsl_linalg_exponential_ss, and the Cholesky factor of Q_d), started
 * in the stationary distribution; the normal samples are GSL's (mt19937, ziggurat), seeded by the
 * scenario's seed: same seed, same air.
 *
 * The air acts through MuJoCo's fluid model: opt.density (the block's density_kg_m3) and opt.wind =
 * w(t) every physics step; the vehicle's drag shape is the `drag` ellipsoid of
 * models/vehicle_body.xml (the masses: MuJoCo's inertia-box model).  Rotor drag (plugin/mmc_rotor.h):
 * each rotor's hub velocity relative to the air, in the rotor plane, gives H = -k_H |Omega| v_perp at
 * the hub, applied to body `vehicle` (xfrc_applied, its force and the moment about its CoG), so
 * rotors above the CoG (z_r) pitch the vehicle.
 *
 * The scenario block (free flight only):
 *   wind:
 *     velocity_m_s: [5, 0, 0]     # steady, world frame
 *     density_kg_m3: 1.225        # the air (ISA sea level); 0 turns the fluid forces off
 *     rotor_drag: 1.1e-3          # k_H, N / ((rad/s) (m/s)) per rotor; 0 = off
 *     gusts:                      # at most SIM_WIND_GUSTS_MAX
 *       - {t_s: 20, amplitude_m_s: 3, duration_s: 2, direction: [0, 1, 0]}   # or length_m: 10
 *     turbulence: {sigma_m_s: [1.5, 1.5, 0.77], length_m: [36.5, 36.5, 5], airspeed_m_s: 5}
 * Without the block the air is still and has no density: no fluid force, no rotor drag. */
#ifndef SIM_WIND_H
#define SIM_WIND_H

#include <gsl/gsl_rng.h>
#include <stdint.h>

#include "sim_scenario.h"

enum { SIM_WIND_GUSTS_MAX = 8 };

/* The air's density at sea level (ISA), kg/m^3; the rotor-drag coefficient's default (MODEL.md
 * section 2: RotorS's rotor_drag_coefficient scaled to the MORUS rotors). */
#define SIM_WIND_DENSITY_ISA 1.225
#define SIM_WIND_ROTOR_DRAG_DEFAULT 1.1e-3

typedef struct sim_gust {
  double t_s;            /* start, s */
  double amplitude_m_s;  /* peak, m/s */
  double duration_s;     /* D, s (from length_m / V when the file gives a length) */
  double dir[3];         /* unit direction, world */
} sim_gust;

typedef struct sim_wind_cfg {
  double steady_w_m_s[3];       /* steady wind, world, m/s */
  double density_kg_m3;         /* MuJoCo's opt.density */
  double rotor_drag;            /* k_H, N / ((rad/s) (m/s)) */
  int n_gusts;
  sim_gust gust[SIM_WIND_GUSTS_MAX];
  int turbulence;               /* 1: Dryden turbulence on */
  double sigma_m_s[3];          /* intensities u, v, w, m/s */
  double length_m[3];           /* scale lengths L_u, L_v, L_w, m */
  double airspeed_m_s;          /* V of Taylor's hypothesis, m/s */
  double h_s;                   /* the sampling step (physics step), s; set when a run opens */
  uint64_t seed;
} sim_wind_cfg;

/* One Dryden component: x_{n+1} = Phi x_n + Lq n, y = gain C x (1 or 2 states). */
typedef struct sim_dryden_axis {
  int n;                 /* states: 1 (u) or 2 (v, w) */
  double phi[4], lq[4];  /* Phi and the Cholesky factor of Q_d, row-major n x n */
  double c[2];           /* output row, times the gain sigma sqrt(2 T) or sigma sqrt(T) */
  double p0[2];          /* standard deviations of the stationary states (they are uncorrelated) */
  double x[2];
} sim_dryden_axis;

typedef struct sim_wind {
  sim_wind_cfg cfg;
  double frame[9];        /* turbulence frame to world: columns u, v, w (row-major 3x3) */
  sim_dryden_axis axis[3];
  gsl_rng* rng;           /* GSL's mt19937 (owned) */
  long n;                 /* the step index the turbulence stands at (-1: not started) */
  double turb_w[3];       /* its value there, world */
} sim_wind;

/* Set up (the filters discretised at cfg->h_s, the generator allocated) and reset; 0, or -1 when
 * out of memory.  sim_wind_free releases the generator. */
int sim_wind_init(sim_wind* w, const sim_wind_cfg* cfg);
void sim_wind_free(sim_wind* w);
/* Reseed, the turbulence drawn again from its stationary distribution at t = 0. */
void sim_wind_reset(sim_wind* w);

/* The 1-cosine gust's speed at t (m/s, along its direction). */
double sim_gust_speed(const sim_gust* g, double t_s);

/* The air velocity at t (world, m/s); the turbulence is advanced to the physics step nearest t (so
 * times must not go back; the same step twice gives the same value). */
void sim_wind_at(sim_wind* w, double t_s, double air_w_m_s[3]);

/* The wind: block (sim_scenario.h); its configuration is a sim_wind_cfg. */
extern const sim_block sim_wind_block;

#endif
