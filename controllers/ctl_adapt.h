/* ctl_adapt: the adaptive MMC controller's rate-plant estimator and gain schedule (controller:
 * adaptive), one axis.  Pure C, no allocation.
 *
 * Plant (38) in the time domain, with the masses' measured displacement x of the axis (pitch:
 * (x1 + x3) / 2, roll: -(y2 + y4) / 2) as its input instead of the command:
 *
 *     I w' = 2 m g x - 2 m z x''        (z = (1 - 4 mu) z_m, the coefficient of (38))
 *
 * Both sides through the same state-variable filter F(s) = w_f^2 / (s + w_f)^2 (exact, the input
 * taken as straight between samples),
 * which gives s F w, F x and s^2 F x without differentiating a sample:
 *
 *     y = s F w = a (F x) + b (s^2 F x / w_s^2),   a = 2 m g / I,   b = -2 m z w_s^2 / I
 *
 * (w_s the nominal free-flight servo frequency: it scales the second regressor like the first).
 * Recursive least squares with forgetting lambda on theta = (a, b):
 *     K = P phi / (lambda + phi' P phi),  theta += K (y - phi' theta),  P = (P - K phi' P) / lambda,
 * run only while the regressor carries information (|phi| above phi_min: in a still hover nothing
 * is learned and nothing forgotten) and with trace(P) held at most p_max (no covariance wind-up).
 * The estimates I = 2 m g / a, z = -b g / (a w_s^2).
 *
 * Why RLS on the signals, not the payload event: the controller is told nothing of a payload (its
 * mass, CoG, the moment it is taken), and the same estimator follows any change of the plant (fuel,
 * a sling, a gimbal offset); the mass positions it needs are measured anyway (the servo's encoder).
 *
 * Schedule: the rate loop's critical gain of (38) with the servo PT2S (Routh; the sampled loop's is
 * close to a fixed fraction of it) is k_c = 2 zeta_s w_s I / (2 m g + 2 m z w_s^2), so keeping the
 * gain margin k_c / Kp_in at its design value means
 *
 *     Kp_in = Kp_in0 (I / I_0) (g + z_0 w_s^2) / (g + z w_s^2)
 *
 * (I_0, z_0 the nominal plant the design gain Kp_in0 was chosen for), bounded to [kp_lo, kp_hi]
 * times Kp_in0 and moved towards its target through a first-order lag of time constant T_k. */
#ifndef CTL_ADAPT_H
#define CTL_ADAPT_H

typedef struct ctl_adapt_cfg {
  double T_s;              /* sample time, s */
  double m, g;             /* each mass, kg; gravity, m/s^2 */
  double I0_kgm2, z0_m;    /* the nominal plant: inertia of the axis, z = (1 - 4 mu) z_m */
  double w_s_rad_s;        /* nominal free-flight servo frequency (scales the second regressor) */
  double w_f_rad_s;        /* state-variable filter bandwidth */
  double lambda;           /* forgetting factor, (0, 1] */
  double p0, p_max;        /* initial covariance (times the identity), bound of its trace */
  double phi_min;          /* least regressor norm that updates the estimate (m) */
  double Kp_in0;           /* the design gain for I0, z0 */
  double kp_lo, kp_hi;     /* the scheduled gain's bounds as factors of Kp_in0 */
  double T_k_s;            /* the gain's lag towards its target, s (0: at once) */
} ctl_adapt_cfg;

typedef struct ctl_adapt {
  ctl_adapt_cfg cfg;
  double fw[2], fx[2];     /* filter states (F, s F) of the rate and of the mass displacement */
  double last_rate, last_mass; /* the last samples (the filters interpolate from them) */
  int started;             /* a sample has been taken */
  double theta[2];         /* a, b */
  double P[2][2];
  double I_kgm2, z_m;      /* the estimates */
  double Kp_in;            /* the scheduled gain */
  long n_updates;          /* RLS updates so far */
} ctl_adapt;

void ctl_adapt_init(ctl_adapt* a, const ctl_adapt_cfg* cfg); /* reset included */
/* Estimates back to the nominal plant, filters and covariance as at init, Kp_in = Kp_in0. */
void ctl_adapt_reset(ctl_adapt* a);
/* One tick with the measured body rate of the axis and the masses' displacement of the axis;
 * returns the gain for this tick. */
double ctl_adapt_step(ctl_adapt* a, double rate_rad_s, double mass_m);
/* The target gain Kp_in0 (I / I0) (g + z0 w_s^2) / (g + z w_s^2), unbounded. */
double ctl_adapt_gain(const ctl_adapt_cfg* cfg, double I_kgm2, double z_m);

#endif
