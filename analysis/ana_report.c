#include "mmc_units.h"
#include "ana_report.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mmc_fs.h"

static int fail(char* err, size_t errsz, const char* what) {
  snprintf(err, errsz, "analysis: %s failed", what);
  return -1;
}

/* closed loop k G / (1 + k G) */
static int close_p(const ana_tf* g, double k, ana_tf* cl) {
  ana_tf kg, one;
  double u = 1.0;
  ana_tf_scale(g, k, &kg);
  ana_tf_set(&one, 1, &u, 1, &u, g->T_s);
  return ana_tf_feedback(&kg, &one, cl);
}

/* Samples of the step horizon at T_s (bounded: T_s is at least 1e-4 s here). */
static int horizon_samples(double T_s) {
  double n = ANA_STEP_HORIZON_S / T_s + 1.0;
  return n > 100000.0 ? 100000 : (int)n;
}

enum { LOCI_NZ = 11 };

/* The z_m of the rate-loop root loci (A7, Figs. 10-12): the paper's extremes and its smallest
 * nonzero |z_m| (params/mmc_paper.h), with our own points between them.  wide: the plot data's
 * LOCI_NZ (with +-0.15), else A7's ANA_A7_NZ.  Returns their number. */
static int root_locus_z_m(int wide, double z[LOCI_NZ]) {
  double lo = mmc_paper(MMC_PAPER_A7_Z_M_LO_M), hi = mmc_paper(MMC_PAPER_A7_Z_M_HI_M);
  double e = mmc_paper(MMC_PAPER_A7_Z_M_ABS_MIN_M);
  const double all[LOCI_NZ] = {lo, -0.15, -0.1, -0.05, -e, 0.0, e, 0.05, 0.1, 0.15, hi};
  int n = 0;
  for (int i = 0; i < LOCI_NZ; i++)
    if (wide || fabs(all[i]) != 0.15) z[n++] = all[i];
  return n;
}

static int step_of(const ana_tf* cl, ana_step_info* s) {
  int n = horizon_samples(cl->T_s);
  double* y = malloc(sizeof(double) * (size_t)n);
  int st = !y || ana_step_response(cl, n, y) || ana_step_metrics(y, n, cl->T_s, ana_tf_dc_gain(cl), s);
  free(y);
  return st ? -1 : 0;
}

/* (38) with the free-flight servo: its margins and the exact critical gains.  NANs on the gimbal. */
static int free_flight(const mmc_params* p, int gimbal, ana_results* r) {
  if (gimbal) {
    r->ff_omega_mm_rad_s = r->ff_zeta_mm = r->ff_inner_critical_gain = r->ff_outer_critical_gain_exact = NAN;
    r->m_ff.gc_rad_s = r->mc_ff.gc_rad_s = NAN;
    r->pos_att.gc_rad_s = r->pos_vel.gc_rad_s = r->pos_pos.gc_rad_s = NAN;
    r->pos_dist_peak_m_per_m_s2 = r->pos_dist_peak_t_s = NAN;
    return 0;
  }
  mmc_params q;
  ana_free_flight_servo(p, &q);
  r->ff_omega_mm_rad_s = q.omega_mm;
  r->ff_zeta_mm = q.zeta_mm;
  if (ana_g_mm(&q, 0, &r->ff_c) || ana_tf_c2d_zoh(&r->ff_c, p->T_s, &r->ff_d)) return -1;
  ana_margins_compute(&r->ff_d, &r->m_ff);
  ana_margins_compute(&r->ff_c, &r->mc_ff);
  ana_position_loops pl;
  if (ana_position_loops_build(&q, &pl) ||
      ana_position_disturbance_peak(&pl, 0.01, ANA_POSITION_HORIZON_S, &r->pos_dist_peak_m_per_m_s2,
                                    &r->pos_dist_peak_t_s))
    return -1;
  ana_margins_compute(&pl.L_att, &r->pos_att);
  ana_margins_compute(&pl.L_v, &r->pos_vel);
  ana_margins_compute(&pl.L_p, &r->pos_pos);
  return ana_critical_gain(&r->ff_d, &r->ff_inner_critical_gain) ||
                 ana_cascade_exact_critical_gain(&r->ff_c, p->T_s, p->Kp_in, &r->ff_outer_critical_gain_exact)
             ? -1
             : 0;
}

/* A1, A2, A9, A10, A11: the plants, their ZOH, the margins, the critical gains, the cascade steps. */
static int compute_loops(const mmc_params* p, int gimbal, ana_results* r, char* err, size_t errsz) {
  double T = p->T_s;
  if (ana_g_mm(p, gimbal, &r->plant_c) || ana_tf_c2d_zoh(&r->plant_c, T, &r->plant_d))
    return fail(err, errsz, "G_mm and its ZOH");
  if (ana_g_mm_pt1(p, gimbal, &r->pt1_c) || ana_tf_c2d_zoh(&r->pt1_c, T, &r->pt1_d))
    return fail(err, errsz, "G_mm with PT1 servo");
  if (ana_g_r(p, &r->rotor_c) || ana_tf_c2d_zoh(&r->rotor_c, T, &r->rotor_d)) return fail(err, errsz, "G_r");
  if (ana_outer_plant(&r->plant_d, p->Kp_in, &r->outer)) return fail(err, errsz, "outer plant (61)");
  ana_margins_compute(&r->plant_d, &r->m_mmc);
  ana_margins_compute(&r->pt1_d, &r->m_pt1);
  ana_margins_compute(&r->rotor_d, &r->m_rotor);
  ana_margins_compute(&r->plant_c, &r->mc_mmc);
  ana_margins_compute(&r->pt1_c, &r->mc_pt1);
  ana_margins_compute(&r->rotor_c, &r->mc_rotor);
  if (ana_critical_gain(&r->plant_d, &r->inner_critical_gain) ||
      ana_critical_gain(&r->outer, &r->outer_critical_gain) ||
      ana_cascade_exact_critical_gain(&r->plant_c, T, p->Kp_in, &r->outer_critical_gain_exact))
    return fail(err, errsz, "critical gains");
  if (free_flight(p, gimbal, r)) return fail(err, errsz, "the free-flight plant");
  ana_tf cl;
  if (close_p(&r->outer, p->Kp_out, &cl) || step_of(&cl, &r->cascade_step))
    return fail(err, errsz, "cascade step (61)");
  {
    int n = horizon_samples(T);
    double* y = malloc(sizeof(double) * (size_t)n);
    ana_ss cs;
    int st = !y || ana_cascade_exact(&r->plant_c, T, p->Kp_in, p->Kp_out, &cs) || ana_ss_step(&cs, n, y) ||
             ana_step_metrics(y, n, T, 1.0, &r->cascade_step_exact);
    free(y);
    if (st) return fail(err, errsz, "exact cascade step");
  }
  return 0;
}

/* A3, A4, A5: the arm-length metric, the minimum omega_mm, the servo demand. */
static int compute_design(const mmc_params* p, ana_results* r, char* err, size_t errsz) {
  r->I_b_yy = ana_a3_body_inertia_yy(p);
  r->I_b_yy_nu = ana_rigid_inertia_yy(p);
  r->I_b_yy_points = ana_rigid_inertia_yy_points(p);
  r->max_ang_acc_rad_s2 = ana_a3_max_ang_acc(p, r->I_b_yy, p->m, p->L);
  if (ana_a3_optimal_arm_length(p, r->I_b_yy, p->m, &r->optimal_arm_length_m)) r->optimal_arm_length_m = NAN;
  r->max_ang_acc_opt_rad_s2 = ana_a3_max_ang_acc(p, r->I_b_yy, p->m, r->optimal_arm_length_m);
  r->ang_acc_rail_rad_s2 = ana_a3_ang_acc(p, r->I_b_yy, p->m, p->L, p->dl);
  mmc_params q = *p;
  q.z_m = 0.0;
  if (ana_omega_mm_min(p, ANA_A4_I_YY, ANA_A4_ZETA, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG, ANA_A4_W_LO,
                       ANA_A4_W_HI, &r->omega_mm_min_rad_s) ||
      ana_omega_mm_min(&q, ANA_A4_I_YY, ANA_A4_ZETA, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG, ANA_A4_W_LO,
                       ANA_A4_W_HI, &r->omega_mm_min_zm0_rad_s))
    return fail(err, errsz, "omega_mm study (A4)");
  /* A5: a step of dl (the paper's step equals Table 1's dl), 1 s at 10 us (the speed peaks after
   * ~acos(zeta)/w_d) */
  if (ana_servo_demand_compute(p, p->dl, 100000, 1e-5, NULL, NULL, NULL, &r->servo))
    return fail(err, errsz, "servo demand (A5)");
  return 0;
}

/* A6, A7, A8: the studies over z_m. */
static int compute_z_m_studies(const mmc_params* p, int gimbal, ana_results* r, char* err, size_t errsz) {
  double T = p->T_s;
  mmc_params q;
  double zs[LOCI_NZ];
  if (root_locus_z_m(0, zs) != ANA_A7_NZ) return fail(err, errsz, "root-locus study (A7): z_m list");
  for (int i = 0; i < ANA_A7_NZ; i++) {
    q = *p;
    q.z_m = zs[i];
    ana_tf g, gd;
    r->a7_z_m[i] = zs[i];
    if (ana_g_mm(&q, gimbal, &g) || ana_tf_c2d_zoh(&g, T, &gd) || ana_critical_gain(&gd, &r->a7_critical_gain[i]) ||
        ana_critical_gain(&g, &r->a7_critical_gain_continuous[i]))
      return fail(err, errsz, "root-locus study (A7)");
  }
  /* A6: our own z_m points (the paper's table states no condition for (60)) */
  const double z6[ANA_A6_NZ] = {-0.2, -0.05, 0.05, 0.2};
  for (int i = 0; i < ANA_A6_NZ; i++) {
    q = *p;
    q.z_m = z6[i];
    ana_tf s;
    double re[ANA_POLY_CAP], im[ANA_POLY_CAP];
    r->a6_z_m[i] = z6[i];
    r->a6_peak_rad_s[i] = NAN;
    if (ana_s_z(&q, gimbal, &s)) return fail(err, errsz, "sensitivity (A6)");
    int np = ana_tf_poles(&s, re, im);
    for (int k = 0; k < np; k++)
      if (fabs(re[k]) < 1e-9 * fmax(1.0, fabs(im[k])) && im[k] > 0) r->a6_peak_rad_s[i] = im[k];
  }
  /* A8: the paper's stable z_m, its design z_m, its stability boundary */
  const double z8[ANA_A8_NZ] = {mmc_paper(MMC_PAPER_A8_Z_M_STABLE_M), mmc_paper(MMC_PAPER_A8_Z_M_DESIGN_M),
                                mmc_paper(MMC_PAPER_A8_Z_M_BOUNDARY_M)};
  for (int i = 0; i < ANA_A8_NZ; i++) {
    q = *p;
    q.z_m = z8[i];
    ana_tf g, gd, c8;
    r->a8_z_m[i] = z8[i];
    if (ana_g_mm(&q, gimbal, &g) || ana_tf_c2d_zoh(&g, T, &gd) || close_p(&gd, ANA_A8_KP, &c8) ||
        ana_critical_gain(&gd, &r->a8_critical_gain[i]))
      return fail(err, errsz, "rate-loop steps (A8)");
    /* an unstable or marginal loop has no meaningful DC gain: metrics stay NAN */
    if (ana_tf_is_stable(&c8) == 1) {
      step_of(&c8, &r->a8_step[i]);
    } else {
      r->a8_step[i].final = r->a8_step[i].rise_s = r->a8_step[i].settling_s = NAN;
      r->a8_step[i].overshoot_pct = r->a8_step[i].undershoot = NAN;
    }
  }
  return 0;
}

int ana_results_compute(const mmc_params* p, int gimbal, ana_results* r, char* err, size_t errsz) {
  memset(r, 0, sizeof(*r));
  r->p = *p;
  r->gimbal = gimbal;
  if (compute_loops(p, gimbal, r, err, errsz) || compute_design(p, r, err, errsz) ||
      compute_z_m_studies(p, gimbal, r, err, errsz))
    return -1;
  r->has_hybrid = !gimbal && p->omega_h > 0.0 && ana_hybrid_compute(p, &r->hybrid) == 0;
  /* the engine-lag study (ana_engine.h): free flight only, the testbed's rotors give no thrust; a
   * parameter set whose loops it cannot take (a zero gain) goes without it (n = 0: not printed) */
  if (gimbal || ana_engine_study_compute(p, &r->engine) != 0) r->engine.n = 0;
  return 0;
}

int ana_results_compare(ana_results* r, char* err, size_t errsz) {
  r->has_compare = 0;
  if (r->gimbal) return 0;
  if (ana_compare_compute(&r->p, &r->compare) != 0) {
    snprintf(err, errsz, "the actuators' comparison: a loop could not be tuned for PM %g deg, GM %g", ANA_TUNE_PM_DEG,
             ANA_TUNE_GM);
    return -1;
  }
  r->has_compare = 1;
  return 0;
}

/* ---------------- plot data ---------------- */

/* Each plot-data CSV is written through a temporary and renamed (util/mmc_fs.h):
 * a failed or interrupted run leaves no half-written file. */
/* DIR/name opened through a temporary (mmc_fs), its header line written (NULL: the caller writes one). */
static FILE* open_csv(mmc_fs_file* a, const char* dir, const char* name, const char* header, char* err,
                      size_t errsz) {
  char path[4096], ferr[1200];
  snprintf(path, sizeof(path), "%s/%s", dir, name);
  FILE* f = mmc_fs_open(a, path, ferr, sizeof ferr);
  if (!f) snprintf(err, errsz, "--plot-data: %s", ferr);
  else if (header) fputs(header, f);
  return f;
}

static int close_csv(mmc_fs_file* a, char* err, size_t errsz) {
  char ferr[1200];
  if (mmc_fs_commit(a, ferr, sizeof ferr) == 0) return 0;
  snprintf(err, errsz, "--plot-data: %s", ferr);
  return -1;
}

static double mag_db(double complex z) { return 20.0 * log10(cabs(z)); }

/* phase in degrees, unwrapped against the previous value */
static double unwrap_deg(double complex z, double prev) {
  double ph = carg(z) * 180.0 / MMC_PI;
  if (isnan(prev)) return ph;
  while (ph - prev > 180.0) ph -= 360.0;
  while (ph - prev < -180.0) ph += 360.0;
  return ph;
}

static int write_bode(const ana_results* r, const char* dir, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig4_bode.csv",
                     "w_rad_s,mmc_db,mmc_deg,mmc_pt1_db,mmc_pt1_deg,rotor_db,rotor_deg,"
                     "mmc_zoh_db,mmc_zoh_deg,mmc_pt1_zoh_db,mmc_pt1_zoh_deg,rotor_zoh_db,rotor_zoh_deg\n",
                     err, errsz);
  if (!f) return -1;
  const ana_tf* g[6] = {&r->plant_c, &r->pt1_c, &r->rotor_c, &r->plant_d, &r->pt1_d, &r->rotor_d};
  double prev[6];
  for (int j = 0; j < 6; j++) prev[j] = NAN;
  double w_nyq = MMC_PI / r->p.T_s;
  for (int i = 0; i <= 600; i++) {
    double w = 1e-3 * pow(10.0, i / 100.0); /* 1e-3 .. 1e3 rad/s */
    fprintf(f, "%.6g", w);
    for (int j = 0; j < 6; j++) {
      if (j >= 3 && w >= w_nyq) {
        fprintf(f, ",,");
        continue;
      }
      double complex z = ana_tf_freq(g[j], w);
      prev[j] = unwrap_deg(z, prev[j]);
      fprintf(f, ",%.6g,%.6g", mag_db(z), prev[j]);
    }
    fprintf(f, "\n");
  }
  return close_csv(&a, err, errsz);
}

static int write_surface(const ana_results* r, const char* dir, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig5_surface.csv", "m_kg,L_m,max_ang_acc_rad_s2\n", err, errsz);
  if (!f) return -1;
  for (int i = 0; i <= 30; i++)
    for (int j = 0; j <= 40; j++) {
      double m = 0.1 + i * 0.1, L = 0.2 + j * 0.05;
      fprintf(f, "%.4g,%.4g,%.6g\n", m, L, ana_a3_max_ang_acc(&r->p, r->I_b_yy, m, L));
    }
  return close_csv(&a, err, errsz);
}

static int write_sweep(const ana_results* r, const char* dir, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig7_sweep.csv",
                     "z_m,I_yy_kgm2,omega_mm_rad_s,gain_margin,gain_margin_db,phase_margin_deg,crossover_rad_s\n", err,
                     errsz);
  if (!f) return -1;
  /* the parameter set's z_m and z_m = 0 (what the paper's Fig. 7 evidently used, README A4) */
  double zs[2] = {r->p.z_m, 0.0};
  /* the paper's inertias and omega_mm range (ANA_A4_*), our grid: NI curves, omega_mm every W_STEP */
  enum { NI = 5 };
  const double W_STEP = 0.5;
  const double I_step = (ANA_A4_I_HI - ANA_A4_I_LO) / (NI - 1);
  const int nw = (int)floor((ANA_A4_W_HI - ANA_A4_W_LO) / W_STEP + 0.5);
  for (int iz = 0; iz < (r->p.z_m == 0.0 ? 1 : 2); iz++) {
    mmc_params q = r->p;
    q.z_m = zs[iz];
    for (int k = 0; k < NI; k++) {
      double I_kgm2 = ANA_A4_I_LO + I_step * k;
      for (int i = 0; i <= nw; i++) {
        double w = ANA_A4_W_LO + i * W_STEP;
        ana_sweep_point s;
        if (ana_omega_mm_point(&q, I_kgm2, w, ANA_A4_ZETA, &s)) continue;
        fprintf(f, "%g,%g,%g,%.6g,%.6g,%.6g,%.6g\n", q.z_m, I_kgm2, w, s.gm, 20 * log10(s.gm), s.pm_deg,
                s.gc_rad_s);
      }
    }
  }
  return close_csv(&a, err, errsz);
}

static int write_servo(const ana_results* r, const char* dir, char* err, size_t errsz) {
  enum { N = 1000 };
  double t[N], sp[N], tq[N];
  ana_servo_demand sd;
  if (ana_servo_demand_compute(&r->p, r->p.dl, N, 1e-3, t, sp, tq, &sd)) return -1;
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig8_speed_torque.csv", "t_s,speed_rad_s,torque_nm,curve_torque_nm_at_speed\n", err,
                     errsz);
  if (!f) return -1;
  for (int i = 0; i < N; i++)
    fprintf(f, "%.6g,%.6g,%.6g,%.6g\n", t[i], sp[i], tq[i],
            r->p.servo_torque_max * (1.0 - sp[i] / r->p.servo_speed_max));
  return close_csv(&a, err, errsz);
}

static int write_sensitivity(const ana_results* r, const char* dir, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig9_sensitivity.csv", NULL, err, errsz);
  if (!f) return -1;
  const double zs[6] = {-0.2, -0.1, -0.05, 0.05, 0.1, 0.2};
  ana_tf s[6];
  fprintf(f, "w_rad_s");
  for (int j = 0; j < 6; j++) {
    mmc_params q = r->p;
    q.z_m = zs[j];
    ana_s_z(&q, r->gimbal, &s[j]);
    fprintf(f, ",S_db_zm_%g", zs[j]);
  }
  fprintf(f, "\n");
  for (int i = 0; i <= 500; i++) {
    double w = 1e-1 * pow(10.0, i / 125.0); /* 0.1 .. 1e3 rad/s */
    fprintf(f, "%.6g", w);
    for (int j = 0; j < 6; j++) fprintf(f, ",%.6g", mag_db(ana_tf_freq(&s[j], w)));
    fprintf(f, "\n");
  }
  return close_csv(&a, err, errsz);
}

/* poles of k L over a log grid of k in [1e-3, 1e2] * scale, plus k = 0 */
static void locus_rows(FILE* f, const char* tag, double tagval, const ana_tf* L, double scale) {
  enum { NK = 301 };
  double k[NK];
  double(*re)[ANA_POLY_CAP] = malloc(sizeof(double[NK][ANA_POLY_CAP]));
  double(*im)[ANA_POLY_CAP] = malloc(sizeof(double[NK][ANA_POLY_CAP]));
  k[0] = 0.0;
  for (int i = 1; i < NK; i++) k[i] = scale * 1e-3 * pow(10.0, 5.0 * (i - 1) / (NK - 2));
  int np = re && im ? ana_root_locus(L, NK, k, re, im) : -1;
  for (int i = 0; i < NK && np > 0; i++)
    for (int j = 0; j < np; j++) fprintf(f, "%s,%g,%.6g,%d,%.8g,%.8g\n", tag, tagval, k[i], j, re[i][j], im[i][j]);
  free(re);
  free(im);
}

static const char k_loci_header[] = "loop,z_m,k,pole,re,im\n";

static int write_loci(const ana_results* r, const char* dir, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig10_12_root_loci.csv", k_loci_header, err, errsz);
  if (!f) return -1;
  double zs[LOCI_NZ];
  int nz = root_locus_z_m(1, zs);
  for (int i = 0; i < nz; i++) {
    mmc_params q = r->p;
    q.z_m = zs[i];
    ana_tf g, gd;
    if (ana_g_mm(&q, r->gimbal, &g) || ana_tf_c2d_zoh(&g, q.T_s, &gd)) continue;
    locus_rows(f, "rate", zs[i], &gd, 1.0);
  }
  if (close_csv(&a, err, errsz)) return -1;
  f = open_csv(&a, dir, "fig14_root_loci_design.csv", k_loci_header, err, errsz);
  if (!f) return -1;
  locus_rows(f, "inner", r->p.z_m, &r->plant_d, 1.0);
  locus_rows(f, "outer", r->p.z_m, &r->outer, 10.0);
  return close_csv(&a, err, errsz);
}

static int write_steps(const ana_results* r, const char* dir, char* err, size_t errsz) {
  enum { N = 501 };
  double y[ANA_A8_NZ][N];
  for (int j = 0; j < ANA_A8_NZ; j++) {
    mmc_params q = r->p;
    q.z_m = r->a8_z_m[j];
    ana_tf g, gd, cl, kg, one;
    double u = 1.0;
    if (ana_g_mm(&q, r->gimbal, &g) || ana_tf_c2d_zoh(&g, q.T_s, &gd)) return -1;
    ana_tf_scale(&gd, ANA_A8_KP, &kg);
    ana_tf_set(&one, 1, &u, 1, &u, q.T_s);
    ana_tf_feedback(&kg, &one, &cl);
    ana_step_response(&cl, N, y[j]);
  }
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "fig13_rate_steps.csv", NULL, err, errsz);
  if (!f) return -1;
  fprintf(f, "t_s");
  for (int j = 0; j < ANA_A8_NZ; j++) fprintf(f, ",omega_zm_%g", r->a8_z_m[j]);
  fprintf(f, "\n");
  for (int i = 0; i < N; i++) {
    fprintf(f, "%.6g", i * r->p.T_s);
    for (int j = 0; j < ANA_A8_NZ; j++) fprintf(f, ",%.8g", y[j][i]);
    fprintf(f, "\n");
  }
  return close_csv(&a, err, errsz);
}

/* The comparison: per T_r the rotor path's tuned gains, bandwidth and step against the mass path's
 * (constant), with the crossing T_r as columns of every row (NaN: none). */
static int write_compare(const ana_results* r, const char* dir, char* err, size_t errsz) {
  if (!r->has_compare) return 0;
  const ana_compare* c = &r->compare;
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "compare_actuators.csv",
                     "T_r_s,rotor_Kp_in,rotor_Kp_out,rotor_bandwidth_rad_s,rotor_rise_s,rotor_overshoot_pct,"
                     "rotor_settling_s,mmc_Kp_in,mmc_Kp_out,mmc_bandwidth_rad_s,mmc_rise_s,mmc_overshoot_pct,"
                     "mmc_settling_s,cross_bandwidth_T_r_s,cross_rise_T_r_s\n",
                     err, errsz);
  if (!f) return -1;
  const ana_tuned* m = &c->mmc;
  for (int i = 0; i < c->n; i++) {
    const ana_tuned* t = &c->rotor[i];
    fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", c->T_r_s[i], t->Kp_in,
            t->Kp_out, t->bandwidth_rad_s, t->step.rise_s, t->step.overshoot_pct, t->step.settling_s, m->Kp_in,
            m->Kp_out, m->bandwidth_rad_s, m->step.rise_s, m->step.overshoot_pct, m->step.settling_s,
            c->cross_bandwidth_T_r_s, c->cross_rise_T_r_s);
  }
  return close_csv(&a, err, errsz);
}

/* The engine-lag study (E1) on a finer grid for its curves, T_r = 0.05, 0.06, ... 0.5 s: per row the
 * phase margin (deg) and gain margin of each loop through the rotors (classic pitch rate and angle,
 * climb rate and height, yaw rate and yaw), the classic critical Kp_out_rotor, and the mass loop's
 * (the same on every row: (38) has no T_r), with the gains they are computed at. */
enum { ENGINE_PLOT_N = 46 };
#define ENGINE_PLOT_STEP_S 0.01

static void engine_cols(FILE* f, const ana_cascade_margins* m) {
  const ana_margins* l[2] = {&m->inner, &m->outer};
  for (int k = 0; k < 2; k++) {
    fprintf(f, isfinite(l[k]->pm_deg) ? ",%.9g" : ",NaN", l[k]->pm_deg);
    fprintf(f, isfinite(l[k]->gm) ? ",%.9g" : ",NaN", l[k]->gm);
  }
}

static int write_engine(const ana_results* r, const char* dir, char* err, size_t errsz) {
  if (r->engine.n == 0) return 0; /* the testbed: its rotors give no thrust */
  ana_cascade_margins mmc;
  if (ana_engine_mmc_compute(&r->p, &mmc)) return -1;
  mmc_fs_file a;
  FILE* f = open_csv(&a, dir, "engine_lag.csv",
                     "T_r_s,rotor_rate_pm_deg,rotor_rate_gm,rotor_angle_pm_deg,rotor_angle_gm,climb_rate_pm_deg,"
                     "climb_rate_gm,height_pm_deg,height_gm,yaw_rate_pm_deg,yaw_rate_gm,yaw_pm_deg,yaw_gm,"
                     "mmc_rate_pm_deg,mmc_rate_gm,mmc_angle_pm_deg,mmc_angle_gm,rotor_kp_out_crit,mmc_kp_out_crit,"
                     "Kp_out_rotor,Kp_out,T_dead_s\n",
                     err, errsz);
  if (!f) return -1;
  for (int i = 0; i < ENGINE_PLOT_N; i++) {
    ana_engine_point pt;
    if (ana_engine_point_compute(&r->p, ANA_ENGINE_T_R_LO_S + i * ENGINE_PLOT_STEP_S, &pt)) {
      mmc_fs_abort(&a);
      snprintf(err, errsz, "--plot-data: engine_lag.csv: the loops at T_r = %g s could not be computed", pt.T_r_s);
      return -1;
    }
    fprintf(f, "%.9g", pt.T_r_s);
    engine_cols(f, &pt.rotor);
    engine_cols(f, &pt.height);
    engine_cols(f, &pt.yaw);
    engine_cols(f, &mmc);
    fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g\n", pt.rotor.outer_crit_gain, mmc.outer_crit_gain, r->p.Kp_out_rotor,
            r->p.Kp_out, r->p.T_dead);
  }
  return close_csv(&a, err, errsz);
}

int ana_plot_data_write(const ana_results* r, const char* dir, char* err, size_t errsz) {
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    snprintf(err, errsz, "--plot-data: cannot create directory %s: %s", dir, strerror(errno));
    return -1;
  }
  int (*w[])(const ana_results*, const char*, char*, size_t) = {write_bode, write_surface, write_sweep,
                                                                 write_servo, write_sensitivity, write_loci,
                                                                 write_steps, write_compare, write_engine};
  for (size_t i = 0; i < sizeof(w) / sizeof(w[0]); i++) {
    err[0] = '\0';
    if (w[i](r, dir, err, errsz)) {
      if (!err[0]) snprintf(err, errsz, "--plot-data: writing into %s failed", dir);
      return -1;
    }
  }
  return 0;
}
