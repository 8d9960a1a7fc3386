/* mmcsim analyze: the paper's linear analysis (MODEL.md sections 3, 4, 6) for the
 * parameter set of a model, as a paper-vs-ours table, JSON, or plot data. */
#include <cjson/cJSON.h>
#include <complex.h>
#include <errno.h>
#include <math.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ana_report.h"
#include "ana_vehicle.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_paper.h"
#include "mmc_params.h"
#include "cli.h"
#include "exp_presets.h"
#include "mmc_json.h"
#include "sim_setup.h"

#ifndef MMC_SOURCE_DIR
#define MMC_SOURCE_DIR "."
#endif

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim analyze [--model FILE] [--set NAME=VALUE]... [--gimbal] [--json] [--plot-data DIR]\n"
          "\n"
          "The paper's linear analysis for the model's parameters (its <custom><numeric> values):\n"
          "G_mm (38) and its ZOH (39), PT1 variant, G_r (48), margins and crossovers, critical\n"
          "gains of the rate loop, of (61) and of the exact sampled-data cascade, step metrics,\n"
          "design studies A3-A8.  Default output: a table, the paper's value beside ours.\n"
          "\n"
          "  --model FILE      MJCF model to take the parameters from\n"
          "                    (default %s/models/mmc_quad.xml, else models/ beside the executable)\n"
          "  --set NAME=VALUE  override a canonical parameter (see 'mmcsim params'); repeatable\n"
          "  --gimbal          the testbed model G_gb (47) (mu = 0) in place of G_mm (38)\n"
          "  --gazebo          add block G1: Table 1 against the authors' released Gazebo\n"
          "                    simulator's set (models/morus_gazebo.xml) side by side: check-model's\n"
          "                    mass properties, each set's loops (its servo law, its angle PI),\n"
          "                    the 1 deg pitch step analysed and flown (scenarios/pitch_step_table1.yaml,\n"
          "                    pitch_step_gazebo.yaml, and the Gazebo vehicle under Table 1's gains,\n"
          "                    pitch_step_gazebo_t1gains.yaml; --set applies to all); --json: presets\n"
          "  --json            one JSON object on stdout (gain margin null when infinite)\n"
          "  --plot-data DIR   CSV data of Figs. 4, 5, 7, 8, 9, 10-12, 13, 14, of E2 (compare_actuators.csv)\n"
          "                    and E1 (engine_lag.csv) into DIR (with --gazebo also gazebo_steps.csv: G1's\n"
          "                    steps, flown and analysed)\n",
          MMC_SOURCE_DIR);
}

/* A file of the tree (rel: "models/mmc_quad.xml"): the source tree's (the build tree's binary knows
 * it), else next to the executable (../, ../../, ../share/mmcsim/).  Into buf. */
static const char* tree_file(const char* rel_path, char* buf, size_t bufsz) {
  snprintf(buf, bufsz, "%s/%s", MMC_SOURCE_DIR, rel_path);
  FILE* f = fopen(buf, "r");
  if (f) {
    fclose(f);
    return buf;
  }
  char src[1024];
  snprintf(src, sizeof src, "%s", buf);
  char exe[1024];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    exe[n] = '\0';
    char* slash = strrchr(exe, '/');
    if (slash) *slash = '\0';
    const char* rel[] = {"/../", "/../../", "/../share/mmcsim/"};
    for (size_t i = 0; i < sizeof(rel) / sizeof(rel[0]); i++) {
      snprintf(buf, bufsz, "%s%s%s", exe, rel[i], rel_path);
      f = fopen(buf, "r");
      if (f) {
        fclose(f);
        return buf;
      }
    }
  }
  snprintf(buf, bufsz, "%s", src); /* the error message then names the source-tree path */
  return buf;
}

/* The default model: models/mmc_quad.xml of the tree. */
static const char* default_model(char* buf, size_t bufsz) { return tree_file("models/mmc_quad.xml", buf, bufsz); }

/* The paper's printed values come from params/mmc_paper.h only; this file copies none of them. */
static double paper(mmc_paper_id id) { return mmc_paper(id); }

/* The printed polynomial poly ((39) or (61)) into c, highest power first; its length. */
static int paper_poly(mmc_paper_poly_id poly, double c[MMC_PAPER_POLY_MAX]) {
  return mmc_paper_poly(poly, c, MMC_PAPER_POLY_MAX);
}

/* ---------------- table ---------------- */

static int g_differs; /* rows differing by more than 1 % (counted for the footer) */

static void fmt(char* b, size_t n, double v) {
  if (isnan(v))
    snprintf(b, n, "-");
  else if (isinf(v))
    snprintf(b, n, v > 0 ? "inf" : "-inf");
  else
    snprintf(b, n, "%.5g", v);
}

static void row(const char* what, double paper, double ours, const char* note) {
  char a[32], b[32], d[32] = "";
  fmt(a, sizeof a, paper);
  fmt(b, sizeof b, ours);
  const char* flag = "";
  if (isfinite(paper) && isfinite(ours) && paper != 0.0) {
    double rel = (ours - paper) / fabs(paper);
    snprintf(d, sizeof d, "%+.2f%%", 100.0 * rel);
    if (fabs(rel) > 0.01) {
      flag = "  DIFFERS by more than 1%";
      g_differs++;
    }
  } else if (isinf(paper) && isinf(ours)) {
    snprintf(d, sizeof d, "same");
  } else if (!isnan(paper) && !isnan(ours)) {
    snprintf(d, sizeof d, "n/a");
  }
  printf("  %-44s %11s %11s %9s%s\n", what, a, b, d, flag);
  if (note && *note) printf("  %-44s   %s\n", "", note);
}

/* A1: the ZOH rate plant against (39). */
static void table_a1(const ana_results* r) {
  char buf[160];
  double num[MMC_PAPER_POLY_MAX], den[MMC_PAPER_POLY_MAX];
  paper_poly(MMC_PAPER_POLY_EQ39_NUM, num);
  paper_poly(MMC_PAPER_POLY_EQ39_DEN, den);
  printf("A1  ZOH of the rate plant at T_s = %g s, (39)\n", r->p.T_s);
  const char* cn[3] = {"num z^2", "num z^1", "num z^0"};
  for (int i = 0; i < 3; i++) {
    snprintf(buf, sizeof buf, "(39) %s", cn[i]);
    row(buf, num[i], i < r->plant_d.num.n ? r->plant_d.num.c[r->plant_d.num.n - 3 + i] : NAN, NULL);
  }
  for (int i = 1; i < 4; i++) {
    snprintf(buf, sizeof buf, "(39) den z^%d", 3 - i);
    row(buf, den[i], r->plant_d.den.n == 4 ? r->plant_d.den.c[i] : NAN, NULL);
  }
}

/* A2: crossovers and margins of the open loops; with --gimbal, the testbed's plant (A2t). */
static void table_a2(const ana_results* r) {
  printf("A2  open loops with unit gain: crossover, margins\n");
  row("crossover MMC (38), continuous [rad/s]", paper(MMC_PAPER_CROSSOVER_MMC_RAD_S), r->mc_mmc.gc_rad_s,
      "reason not found: (38) with Table 1 crosses where |G| = 1 near 2 m g / I_yy = 3.02 rad/s");
  row("crossover MMC, ZOH loop [rad/s]", NAN, r->m_mmc.gc_rad_s, NULL);
  if (!r->gimbal) {
    char note[160];
    snprintf(note, sizeof note, "(38) with the servo as it flies: omega_mm %.4g rad/s, zeta_mm %.4g; %+.2f %% from (38)",
             r->ff_omega_mm_rad_s, r->ff_zeta_mm, 100.0 * (r->mc_ff.gc_rad_s / r->mc_mmc.gc_rad_s - 1.0));
    row("crossover MMC free flight, continuous", NAN, r->mc_ff.gc_rad_s, note);
    row("crossover MMC free flight, ZOH loop", NAN, r->m_ff.gc_rad_s, NULL);
  }
  row("crossover MMC with PT1 servo, continuous", NAN, r->mc_pt1.gc_rad_s, "paper: similar to PT2S");
  row("crossover MMC with PT1 servo, ZOH loop", NAN, r->m_pt1.gc_rad_s, NULL);
  row("crossover rotor (48), continuous [rad/s]", paper(MMC_PAPER_CROSSOVER_ROTOR_RAD_S), r->mc_rotor.gc_rad_s,
      "not found for sure: (48) with Table 1 is an integrator of 0.1095 1/s; a second factor 1/nu would give 0.119 (a guess)");
  row("crossover rotor (48), ZOH loop [rad/s]", NAN, r->m_rotor.gc_rad_s, NULL);
  row("phase margin MMC, continuous [deg]", NAN, r->mc_mmc.pm_deg, NULL);
  row("phase margin MMC, ZOH [deg]", NAN, r->m_mmc.pm_deg, NULL);
  row("phase margin MMC PT1, continuous [deg]", NAN, r->mc_pt1.pm_deg, "paper: PT2S has the lower one");
  row("phase margin MMC PT1, ZOH [deg]", NAN, r->m_pt1.pm_deg, NULL);
  row("phase margin rotor, continuous [deg]", NAN, r->mc_rotor.pm_deg, NULL);
  row("gain margin MMC, continuous [abs]", NAN, r->mc_mmc.gm, "paper: finite for PT2S");
  row("gain margin MMC, ZOH [abs]", NAN, r->m_mmc.gm, NULL);
  row("gain margin MMC PT1, continuous [abs]", paper(MMC_PAPER_GAIN_MARGIN_MMC_PT1), r->mc_pt1.gm,
      "the phase tends to -180 deg only as w -> inf");
  row("gain margin MMC PT1, ZOH [abs]", NAN, r->m_pt1.gm, "finite once sampled: phase -180 at pi/T_s");
  row("gain margin rotor, continuous [abs]", NAN, r->mc_rotor.gm, NULL);
  row("gain margin rotor, ZOH [abs]", NAN, r->m_rotor.gm, NULL);
  ana_testbed_plant tp;
  if (r->gimbal && ana_testbed_plant_compute(r, &tp) == 0) {
    printf("A2t the testbed's plant with its gravity stiffness, G_tb = s (2 m g - 2 m (z_m + z_b) s^2) / "
           "((I_p s^2 - k) PT2S)\n");
    row("stiffness k [N m/rad]", NAN, tp.tb.k_nm_rad, "g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2; (47) has k = 0");
    row("stiffness of (44) as printed [N m/rad]", NAN, tp.tb.k_printed_nm_rad,
        "-g (2 m z_m + m_b z_b): two masses, restoring sign, no servo term (docs/MODEL.md section 4)");
    row("inertia about the point I_p [kg m^2]", NAN, tp.tb.I_p_kgm2, NULL);
    row("crossover G_tb, continuous [rad/s]", NAN, tp.gc_rad_s, NULL);
    row("crossover G_gb (47), continuous [rad/s]", NAN, r->mc_mmc.gc_rad_s, NULL);
    row("|G_tb| / |G_gb| at 1 rad/s", NAN, tp.ratio_1_rad_s, "the simulated testbed follows G_tb (tests/exp/exp_gimbal_freq_test.c)");
  }
}

/* A3: our angular-acceleration metric and the arm length; A4: the minimum omega_mm. */
static void table_a3_a4(const ana_results* r) {
  const mmc_params* p = &r->p;
  char buf[160], note[160];
  printf("A3  maximum angular acceleration (56), the paper's arm-length design (50)-(57), m = %g kg, L = %g m\n",
         p->m, p->L);
  row("I_b,yy from (57) [kg m^2]", NAN, r->I_b_yy, "(56) = 0.93 rad/s^2 at (1 kg, 0.84 m); not printed");
  snprintf(buf, sizeof buf, "a third reading: I_yy minus the point masses at mid-arm = %.4g (nu = %.4g)",
           r->I_b_yy_points, r->I_b_yy_points / p->I_yy);
  row("I_b,yy = nu I_yy (Table 1) [kg m^2]", NAN, r->I_b_yy_nu, buf);
  row("(56) at (m, L) [rad/s^2]", paper(MMC_PAPER_MAX_ANG_ACC_RAD_S2),
      r->max_ang_acc_rad_s2, "equal by construction at Table 1: I_b,yy is solved from it");
  row("optimal arm L_e for m, root of the cubic [m]", paper(MMC_PAPER_OPTIMAL_ARM_LENGTH_M),
      r->optimal_arm_length_m, "the check of (50)-(57): the paper reads 0.84 off Fig. 5");
  row("(56) at (m, L_e) [rad/s^2]", NAN, r->max_ang_acc_opt_rad_s2, NULL);
  row("(50), masses at +dl of this rail [rad/s^2]", NAN, r->ang_acc_rail_rad_s2,
      "(50) at x = dl instead of L/2: what the configured travel gives");
  printf("A4  minimum omega_mm (I = %g, zeta = %g, GM >= %g, PM >= %g deg, continuous (38))\n", ANA_A4_I_YY,
         ANA_A4_ZETA, ANA_A4_GM_MIN, ANA_A4_PM_MIN_DEG);
  snprintf(buf, sizeof buf, "omega_mm_min at z_m = %g [rad/s]", p->z_m);
  snprintf(note, sizeof note, "never met: with z_m > 0 the gain margin peaks below %g (Fig. 7 must have z_m = 0)",
           ANA_A4_GM_MIN);
  row(buf, paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S), r->omega_mm_min_rad_s, isnan(r->omega_mm_min_rad_s) ? note : NULL);
  snprintf(note, sizeof note, "exact limit %g m g / (zeta I) with z_m = 0; the paper rounds it up to %g",
           ANA_A4_GM_MIN, paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S));
  row("omega_mm_min at z_m = 0 [rad/s]", paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S), r->omega_mm_min_zm0_rad_s, note);
}

/* A5: the servo's speed-torque demand; A6: the sensitivity to z_m. */
static void table_a5_a6(const ana_results* r) {
  const mmc_params* p = &r->p;
  char buf[160];
  double inside = paper(MMC_PAPER_SERVO_INSIDE_CURVE); /* a claim: 1 = yes */
  printf("A5  servo demand of a %g m step through the PT2S (58)-(59)\n", p->dl);
  row("peak torque m a r [N m]", NAN, r->servo.peak_torque_nm, NULL);
  row("peak speed v / r [rad/s]", NAN, r->servo.peak_speed_rad_s, NULL);
  snprintf(buf, sizeof buf, "paper: %s the stepper's curve; ours: %s (stall %g N m, no-load %g rad/s)",
           inside == 1.0 ? "inside" : "NOT inside", r->servo.inside ? "inside" : "NOT inside", p->servo_torque_max,
           p->servo_speed_max);
  row("inside the speed-torque curve [1 = yes]", inside, r->servo.inside, buf);
  printf("A6  sensitivity S_z (60): |S_z| is infinite where S_z has poles on s = jw (G_mm's zeros there)\n");
  for (int i = 0; i < ANA_A6_NZ; i++) {
    snprintf(buf, sizeof buf, "|S_z| peak at z_m = %+g [rad/s]", r->a6_z_m[i]);
    row(buf, NAN, r->a6_peak_rad_s[i], r->a6_z_m[i] > 0 ? "no peak: |S_z| rises monotonically to 1" : NULL);
  }
}

/* A7: the rate loop's critical gain vs z_m; A8: its steps with the paper's gain. */
static void table_a7_a8(const ana_results* r) {
  char buf[160], note[160];
  printf("A7  critical gain of the rate loop vs z_m, ZOH and continuous (paper: finite in every case;\n"
         "    for z_m < 0 only because of the discretisation)\n");
  for (int i = 0; i < ANA_A7_NZ; i++) {
    snprintf(buf, sizeof buf, "critical Kp_in at z_m = %+g (ZOH)", r->a7_z_m[i]);
    snprintf(note, sizeof note, "without sampling: %.5g", r->a7_critical_gain_continuous[i]);
    row(buf, NAN, r->a7_critical_gain[i], note);
  }
  printf("A8  rate-loop steps with Kp = %g (paper: %+g stable, %+g at the stability boundary)\n", ANA_A8_KP,
         paper(MMC_PAPER_A8_Z_M_STABLE_M), paper(MMC_PAPER_A8_Z_M_BOUNDARY_M));
  for (int i = 0; i < ANA_A8_NZ; i++) {
    snprintf(buf, sizeof buf, "critical Kp_in at z_m = %+g", r->a8_z_m[i]);
    snprintf(note, sizeof note, "Kp %g is %s; overshoot %.3g %%, undershoot %.3g, settling %.3g s",
             ANA_A8_KP, ANA_A8_KP < r->a8_critical_gain[i] ? "stable" : "UNSTABLE", r->a8_step[i].overshoot_pct,
             r->a8_step[i].undershoot, r->a8_step[i].settling_s);
    row(buf, NAN, r->a8_critical_gain[i], note);
  }
}

/* A9: the outer plant against (61). */
static void table_a9(const ana_results* r) {
  char buf[160];
  double num[MMC_PAPER_POLY_MAX], den[MMC_PAPER_POLY_MAX];
  paper_poly(MMC_PAPER_POLY_EQ61_NUM, num);
  paper_poly(MMC_PAPER_POLY_EQ61_DEN, den);
  printf("A9  outer plant (61) = Kp_in G/(1 + Kp_in G) * T_s/(z - 1), Kp_in = %g\n", r->p.Kp_in);
  for (int i = 0; i < 3; i++) {
    snprintf(buf, sizeof buf, "(61) num z^%d", 2 - i);
    row(buf, num[i], r->outer.num.n == 3 ? r->outer.num.c[i] : NAN, NULL);
  }
  for (int i = 1; i < 5; i++) {
    snprintf(buf, sizeof buf, "(61) den z^%d", 4 - i);
    row(buf, den[i], r->outer.den.n == 5 ? r->outer.den.c[i] : NAN, NULL);
  }
}

/* A10: the critical gains; A11: the cascade's angle step. */
static void table_a10_a11(const ana_results* r) {
  char note[160];
  double crit = paper(MMC_PAPER_OUTER_CRITICAL_GAIN), crit_sim = paper(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION);
  double rise = paper(MMC_PAPER_CASCADE_RISE_S_SIMULATION);
  printf("A10 critical gains\n");
  row("inner (rate) loop critical Kp_in", NAN, r->inner_critical_gain, NULL);
  snprintf(note, sizeof note, "the paper reads %g off its root-locus plot; ours is the exact root of (61)", crit);
  row("outer critical Kp_out, (61) convention", crit, r->outer_critical_gain, note);
  snprintf(note, sizeof note,
           "paper: ~%g in a nonlinear simulation (gain ramp %+g per %g s, masses saturating): not a linear quantity",
           crit_sim, paper(MMC_PAPER_A10_RAMP_STEP), paper(MMC_PAPER_A10_RAMP_PERIOD_S));
  row("outer critical Kp_out, exact sampled cascade", crit_sim, r->outer_critical_gain_exact, note);
  if (!r->gimbal) {
    snprintf(note, sizeof note, "the free-flight servo (A2): %+.2f %% from (38) as printed; the simulation's plant",
             100.0 * (r->ff_outer_critical_gain_exact / r->outer_critical_gain_exact - 1.0));
    row("outer critical Kp_out, exact, free flight", NAN, r->ff_outer_critical_gain_exact, note);
    row("inner critical Kp_in, free flight", NAN, r->ff_inner_critical_gain, NULL);
  }
  printf("A11 angle step, cascade Kp_out = %g, Kp_in = %g\n", r->p.Kp_out, r->p.Kp_in);
  snprintf(note, sizeof note, "paper: ~%g s read off the nonlinear simulation (Figs. 15, 16)", rise);
  row("rise time 10-90 %, (61) loop [s]", rise, r->cascade_step.rise_s, note);
  row("rise time 10-90 %, exact cascade [s]", rise, r->cascade_step_exact.rise_s, NULL);
  row("overshoot, (61) loop [%]", NAN, r->cascade_step.overshoot_pct, NULL);
  row("settling time (2 %), (61) loop [s]", NAN, r->cascade_step.settling_s, NULL);
  row("wrong-way undershoot, (61) loop [fraction]", NAN, r->cascade_step.undershoot, "paper: small wrong-way start");
  row("wrong-way undershoot, exact cascade [fraction]", NAN, r->cascade_step_exact.undershoot, NULL);
}

/* Beyond the paper: the position loop over the cascade, near hover, on the free-flight plant. */
static void table_position(const ana_results* r) {
  if (r->gimbal) return;
  char note[160];
  printf("P1 horizontal position loop (Kp_xy %g, Kp_vxy %g, Ki_vxy %g) on the free-flight plant, near hover\n",
         r->p.Kp_xy, r->p.Kp_vxy, r->p.Ki_vxy);
  const char* name[3] = {"attitude", "velocity", "position"};
  const ana_margins* m[3] = {&r->pos_att, &r->pos_vel, &r->pos_pos};
  for (int i = 0; i < 3; i++) {
    char what[64];
    snprintf(note, sizeof note, "phase margin %.1f deg, gain margin %.2f", m[i]->pm_deg, m[i]->gm);
    snprintf(what, sizeof what, "%s loop crossover [rad/s]", name[i]);
    row(what, NAN, m[i]->gc_rad_s, note);
  }
  snprintf(note, sizeof note, "at %.2f s; a held force F moves it F / M times this (M = %g kg)", r->pos_dist_peak_t_s,
           r->p.M);
  row("peak displacement per 1 m/s^2 held disturbance [m]", NAN, r->pos_dist_peak_m_per_m_s2, note);
  snprintf(note, sizeof note, "= %.1f N: the largest held push (a wind's onset) kept within 1 m",
           r->p.M / r->pos_dist_peak_m_per_m_s2);
  row("held disturbance kept within 1 m [m/s^2]", NAN, 1.0 / r->pos_dist_peak_m_per_m_s2, note);
}

/* The hybrid controller (controller: hybrid): the combined loop of masses and the slow rotor path. */
static void table_hybrid(const ana_results* r) {
  if (!r->has_hybrid) return;
  const ana_hybrid* h = &r->hybrid;
  const mmc_params* p = &r->p;
  char note[200];
  printf("H1  hybrid attitude (controller: hybrid), pitch: masses + rotor differential dO = K_h T_s/(z-1) u (rails not reached),"
         " omega_h = %g rad/s\n", p->omega_h);
  row("slow-path gain K_h [(rad/s)/(m s)]", NAN, h->K_h, "omega_h 2 m g / (4 b_f w_h L)");
  row("handover |rotors| = |masses| [rad/s]", NAN, h->handover_rad_s, "below it the rotors carry the moment");
  row("handover pole, closed cascade [1/s]", NAN, h->handover_pole_rad_s,
      "the masses' mean returns to mid-rail as exp(-t times this)");
  snprintf(note, sizeof note, "masses alone: %.4g rad/s, PM %.4g deg, GM %.4g", h->rate_mmc.gc_rad_s,
           h->rate_mmc.pm_deg, h->rate_mmc.gm);
  row("rate loop Kp_in G_h crossover [rad/s]", NAN, h->rate.gc_rad_s, note);
  row("rate loop phase margin [deg]", NAN, h->rate.pm_deg, NULL);
  row("rate loop gain margin [abs]", NAN, h->rate.gm, NULL);
  snprintf(note, sizeof note, "masses alone: %.4g rad/s, PM %.4g deg, GM %.4g", h->outer_mmc.gc_rad_s,
           h->outer_mmc.pm_deg, h->outer_mmc.gm);
  row("angle loop Kp_out (61) crossover [rad/s]", NAN, h->outer.gc_rad_s, note);
  row("angle loop phase margin [deg]", NAN, h->outer.pm_deg, NULL);
  row("angle loop gain margin [abs]", NAN, h->outer.gm, NULL);
  row("separation: angle crossover / handover", NAN, h->separation, NULL);
  row("critical Kp_in of the hybrid rate loop", NAN, h->kp_in_crit, NULL);
  row("critical Kp_out (61) of the hybrid cascade", NAN, h->kp_out_crit, NULL);
}

/* E1: the loops through the rotors against the engine lag, the mass loop beside them. */
static void table_engine(const ana_results* r) {
  const ana_engine_study* st = &r->engine;
  if (st->n == 0) return;
  const ana_cascade_margins* m = &st->mmc;
  printf("E1 engine lag (beyond the paper): phase margin deg / gain margin of each sampled loop, dead time %g s "
         "(Pade 3)\n", st->T_dead_s);
  printf("  mass loop (38), no T_r: rate %.1f / %.3g, angle %.1f / %.3g, critical Kp_out %.4g (nominal %g)\n",
         m->inner.pm_deg, m->inner.gm, m->outer.pm_deg, m->outer.gm, m->outer_crit_gain, r->p.Kp_out);
  printf("  %6s | %-13s %-13s %9s | %-13s %-13s | %-13s %-13s\n", "T_r s", "rotor rate", "rotor angle",
         "Kp_out_cr", "climb rate", "height", "yaw rate", "yaw");
  for (int i = 0; i < st->n; i++) {
    const ana_engine_point* q = &st->pt[i];
    printf("  %6.2f | %5.1f / %-5.3g %5.1f / %-5.3g %9.4g | %5.1f / %-5.3g %5.1f / %-5.3g | %5.1f / %-5.3g %5.1f / %-5.3g\n",
           q->T_r_s, q->rotor.inner.pm_deg, q->rotor.inner.gm, q->rotor.outer.pm_deg, q->rotor.outer.gm,
           q->rotor.outer_crit_gain, q->height.inner.pm_deg, q->height.inner.gm, q->height.outer.pm_deg,
           q->height.outer.gm, q->yaw.inner.pm_deg, q->yaw.inner.gm, q->yaw.outer.pm_deg, q->yaw.outer.gm);
  }
  printf("  (gains held at Kp_in_rotor %g, Kp_out_rotor %g, Kp_vz %g, Ki_vz %g, Kp_z %g, Kp_yaw_rate %g, Kp_yaw %g; "
         "scenarios/sweep_engine_lag.yaml flies the critical Kp_out)\n",
         r->p.Kp_in_rotor, r->p.Kp_out_rotor, r->p.Kp_vz, r->p.Ki_vz, r->p.Kp_z, r->p.Kp_yaw_rate, r->p.Kp_yaw);
}

/* E2: the two actuator paths tuned for the same margins, as a function of T_r. */
static void table_compare(const ana_results* r) {
  if (!r->has_compare) return;
  const ana_compare* c = &r->compare;
  const ana_tuned* m = &c->mmc;
  printf("E2 the actuators compared, each tuned for PM %g deg and GM %g (rate gain, then angle gain, the largest "
         "that meet both)\n", ANA_TUNE_PM_DEG, ANA_TUNE_GM);
  printf("  %-10s %9s %9s %8s %8s %8s %10s %8s %9s\n", "path", "Kp_in", "Kp_out", "rate PM", "angle PM", "angle GM",
         "bw rad/s", "rise s", "overshoot");
  printf("  %-10s %9.4g %9.4g %8.1f %8.1f %8.3g %10.4g %8.4g %8.2f%%\n", "mass", m->Kp_in, m->Kp_out, m->m.inner.pm_deg,
         m->m.outer.pm_deg, m->m.outer.gm, m->bandwidth_rad_s, m->step.rise_s, m->step.overshoot_pct);
  for (int i = 0; i < c->n; i++) {
    const ana_tuned* t = &c->rotor[i];
    char name[32];
    snprintf(name, sizeof name, "rotor %.2f", c->T_r_s[i]);
    printf("  %-10s %9.4g %9.4g %8.1f %8.1f %8.3g %10.4g %8.4g %8.2f%%\n", name, t->Kp_in, t->Kp_out,
           t->m.inner.pm_deg, t->m.outer.pm_deg, t->m.outer.gm, t->bandwidth_rad_s, t->step.rise_s,
           t->step.overshoot_pct);
  }
  printf("  the rotors are the faster below T_r = %.4g s (bandwidth) and %.4g s (rise time); dead time %g s\n",
         c->cross_bandwidth_T_r_s, c->cross_rise_T_r_s, r->p.T_dead);
}

static void print_table(const ana_results* r, int changed) {
  printf("mmcsim analyze: the paper's linear analysis (Haus, Orsag, Bogdan 2017), %s\n",
         r->gimbal ? "gimbal testbed G_gb (47)" : "free flight G_mm (38)");
  if (changed)
    printf("NOTE: parameters were changed (--set/--gimbal); the paper column is for Table 1 in free flight.\n");
  printf("  %-44s %11s %11s %9s\n", "quantity", "paper", "ours", "rel.diff");
  table_a1(r);
  table_a2(r);
  table_a3_a4(r);
  table_a5_a6(r);
  table_a7_a8(r);
  table_a9(r);
  table_a10_a11(r);
  table_position(r);
  table_hybrid(r);
  table_engine(r);
  table_compare(r);
  printf("%d quantities differ from the paper's printed value by more than 1%% (see the notes).\n", g_differs);
}

typedef struct analyze_args {
  const char* model;    /* NULL: the default model */
  const char* plot_dir; /* NULL: no plot data */
  int json, gimbal, gazebo, nset;
  const char* sets[256];
} analyze_args;

/* One more --set; 0, or -1 with the message printed (too many are refused, not dropped). */
static int add_set(analyze_args* a, const char* v) {
  if (a->nset == (int)(sizeof(a->sets) / sizeof(a->sets[0]))) {
    fprintf(stderr, "mmcsim analyze: too many --set\n");
    return -1;
  }
  a->sets[a->nset++] = v;
  return 0;
}

/* The value of --model or --plot-data into *slot; given twice is a conflict.  0, or -1 printed. */
static int set_once(const char** slot, const char* opt, const char* v) {
  if (*slot) {
    fprintf(stderr, "mmcsim analyze: %s given twice ('%s' and '%s')\n", opt, *slot, v);
    return -1;
  }
  *slot = v;
  return 0;
}

/* argv into a; 1 to go on, else 0 with *code the exit code (--help, bad usage). */
static int analyze_parse(int argc, char** argv, analyze_args* a, int* code) {
  memset(a, 0, sizeof *a);
  *code = CLI_EXIT_USAGE;
  for (int i = 1; i < argc; i++) {
    const char* o = argv[i];
    if (!strcmp(o, "--help") || !strcmp(o, "-h")) {
      usage(stdout);
      *code = CLI_EXIT_OK;
      return 0;
    } else if (!strcmp(o, "--json")) {
      a->json = 1;
    } else if (!strcmp(o, "--gimbal")) {
      a->gimbal = 1;
    } else if (!strcmp(o, "--gazebo")) {
      a->gazebo = 1;
    } else if (!strcmp(o, "--set") || !strcmp(o, "--model") || !strcmp(o, "--plot-data")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "mmcsim analyze: %s needs a value\n", o);
        return 0;
      }
      const char* v = argv[++i];
      int rc = !strcmp(o, "--set")     ? add_set(a, v)
               : !strcmp(o, "--model") ? set_once(&a->model, "--model", v)
                                       : set_once(&a->plot_dir, "--plot-data", v);
      if (rc != 0) return 0;
    } else if (!strncmp(o, "--set=", 6)) {
      if (add_set(a, o + 6) != 0) return 0;
    } else {
      fprintf(stderr, "mmcsim analyze: unknown option '%s'\n", o);
      usage(stderr);
      return 0;
    }
  }
  return 1;
}

/* --gazebo: block G1 (exp/exp_presets.h) into r.  0, or -1 with e. */
static int gazebo(const analyze_args* a, exp_presets* r, mmc_err* e) {
  char b0[1024], b1[1024], b2[1024];
  const char* sc[EXP_PRESETS_N] = {tree_file("scenarios/pitch_step_table1.yaml", b0, sizeof b0),
                                   tree_file("scenarios/pitch_step_gazebo.yaml", b1, sizeof b1),
                                   tree_file("scenarios/pitch_step_gazebo_t1gains.yaml", b2, sizeof b2)};
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (sim_overrides_parse(&ov, a->sets, a->nset, e) != 0) return -1;
  return exp_presets_run(sc, &ov, r, e);
}

/* --plot-data DIR: not too long, created, claimed (one process at a time; the previous command's
 * files there that this one does not write again removed), written.  The exit code. */
static int plot_data(const ana_results* r, const exp_presets* pr, const char* dir, int argc, char** argv) {
  char err[4096], cmd[2048];
  mmc_err e;
  mmc_err_clear(&e);
  if (mmc_fs_dir_fits(dir, 0, "--plot-data", err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim analyze: %s\n", err);
    return CLI_EXIT_USAGE;
  }
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "mmcsim analyze: --plot-data: cannot create directory %s: %s\n", dir, strerror(errno));
    return CLI_EXIT_FAIL;
  }
  cli_command_line(cmd, sizeof cmd, argc, argv);
  if (mmc_outdir_claim(dir, NULL, cmd, &e) != 0) return cli_outputs_end(cli_fail("analyze", &e), 0);
  int rc = ana_plot_data_write(r, dir, err, sizeof err);
  char path[4096];
  if (rc == 0 && pr) { /* --gazebo: G1's steps */
    rc = mmc_fs_path(path, sizeof path, "%s/gazebo_steps.csv", dir);
    if (rc != 0) snprintf(err, sizeof err, "--plot-data %s: path too long", dir);
    else rc = exp_presets_write_steps(pr, path, err, sizeof err);
  }
  if (rc) fprintf(stderr, "mmcsim analyze: %s\n", err);
  return cli_outputs_end(rc ? CLI_EXIT_FAIL : CLI_EXIT_OK, rc == 0);
}

int cli_cmd_analyze(int argc, char** argv) {
  analyze_args a;
  int code;
  if (!analyze_parse(argc, argv, &a, &code)) return code;
  char model_buf[1024];
  const char* model = a.model ? a.model : default_model(model_buf, sizeof(model_buf));
  char err[4096];
  mmc_params p;
  mmc_err e;
  sim_overrides ov; /* the setup path of every run: the model's numerics, then --set, validated */
  sim_overrides_clear(&ov);
  sim_model mdl;
  if (sim_overrides_parse(&ov, a.sets, a.nset, &e) != 0 || sim_model_load(&mdl, model, NULL, &e) != 0)
    return cli_fail("analyze", &e);
  int prc = sim_params_resolve(&mdl.params, NULL, &ov, &p, &e);
  sim_model_free(&mdl);
  if (prc != 0) return cli_fail("analyze", &e);
  ana_results r;
  if (ana_results_compute(&p, a.gimbal, &r, err, sizeof err) || ana_results_compare(&r, err, sizeof err)) {
    fprintf(stderr, "mmcsim analyze: %s\n", err);
    return CLI_EXIT_FAIL;
  }

  static exp_presets pr;
  if (a.gazebo && gazebo(&a, &pr, &e) != 0) return cli_fail("analyze", &e);
  if (a.plot_dir && (code = plot_data(&r, a.gazebo ? &pr : NULL, a.plot_dir, argc, argv)) != CLI_EXIT_OK) return code;
  if (a.json) {
    cJSON* o = ana_results_json(&r);
    if (a.gazebo) cJSON_AddItemToObject(o, "presets", exp_presets_json(&pr));
    char* s = cJSON_Print(o);
    if (!s) {
      cJSON_Delete(o);
      fprintf(stderr, "mmcsim analyze: JSON output failed\n");
      return CLI_EXIT_FAIL;
    }
    puts(s);
    free(s);
    cJSON_Delete(o);
  } else {
    print_table(&r, a.nset > 0 || a.gimbal);
    if (a.gazebo) {
      printf("\n");
      exp_presets_print(stdout, &pr);
    }
  }
  return CLI_EXIT_OK;
}
