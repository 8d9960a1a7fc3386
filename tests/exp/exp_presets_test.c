/* The side by side of Table 1 and the authors' released Gazebo simulator's set (exp/exp_presets.h,
 * `mmcsim analyze --gazebo`), the Gazebo set's analysis against its simulation:
 *  - the plant's crossover of the Gazebo set (the PID servo on effort, ana_g_flight) against the
 *    crossover measured on the nonlinear model (scenarios/crossover_gazebo.yaml, RK4 at 1 ms), built
 *    here from the PID's equation (not ana_loops'), and the kind's analytical column equal to it;
 *  - the released Gazebo gains: stable in the analysis (the servo's D on the error) and in flight;
 *  - for Table 1, the released Gazebo set and the Gazebo vehicle under Table 1's gains, the angle's 1 deg
 *    step flown (scenarios/pitch_step_*.yaml) against the exact
 *    sampled-data analysis of the same loops: rise and overshoot (tolerances below, from the
 *    measured differences and their causes);
 *  - Table 1's angle-loop critical gain from ana_loops' transfer functions equal to the state-space
 *    exact cascade's (ana_cascade_exact_critical_gain), two independent routes; the same for the
 *    released set's biproper plant (the PID's kick moves the body at once: measured before the input
 *    of its instant acts, a z^-1 in the transfer functions, one more state in the state space);
 *  - the critical_gain kind's bisection on the released set (Ki_out 0) against that analysis;
 *  - the mass properties of each model as check-model measures them (34 / 34.8 kg). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ana_loops.h"
#include "ana_vehicle.h"
#include "exp.h"
#include "exp_freq.h"
#include "exp_gain.h"
#include "exp_presets.h"
#include "test_exp.h"
#include "test_util.h"

static sim_scenario sc;

TEST_EXP_RUNNER(run_freq, exp_freq, exp_freq_result)
TEST_EXP_RUNNER(run_gain, exp_gain, exp_gain_result)

/* |G(j w)| of the Gazebo set's free-flight plant, from the PID servo's equation on the reduced mass
 * m_e = m (1 - 2 mu), D on the error:  S = (K_d s^2 + K_p s + K_i) / (m_e s^3 + (c_d + K_d) s^2 + K_p s + K_i). */
static double mag_pid(const mmc_params* p, double w) {
  double mu = p->m / p->M, m_e = p->m * (1.0 - 2.0 * mu);
  double complex s = I * w;
  double complex S = (p->servo_Kd * s * s + p->servo_Kp * s + p->servo_Ki) /
                     (m_e * s * s * s + (p->c_d + p->servo_Kd) * s * s + p->servo_Kp * s + p->servo_Ki);
  double complex B = (2.0 * p->m * p->g - 2.0 * p->m * (1.0 - 4.0 * mu) * p->z_m * s * s) / (p->I_yy * s);
  return cabs(S * B);
}

/* Its unit-gain crossover by bisection on [1, 10] rad/s (|G| falls through 1 once there). */
static double crossover_pid(const mmc_params* p) {
  double lo = 1.0, hi = 10.0;
  for (int i = 0; i < 100; i++) {
    double mid = 0.5 * (lo + hi);
    if (mag_pid(p, mid) > 1.0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

int main(void) {
  static exp_freq_result fr;
  mmc_err err;
  if (test_source_scenario("scenarios/crossover_gazebo.yaml", &sc) != 0) return 1;
  int rc = run_freq(&sc, NULL, 0, NULL, &fr, &err);
  CHECK(rc == 0);
  if (rc != 0) fprintf(stderr, "%s\n", err.msg);
  double wa = crossover_pid(&fr.p);
  CHECK(fr.p.servo_law == 1.0 && fr.p.servo_Kp == 80.0 && fr.p.servo_Ki == 100.0 && fr.p.servo_Kd == 8.0);
  printf("gazebo plant crossover: simulated %.5f, analytical %.5f rad/s (%+.3f %%)\n", fr.crossover_rad_s, wa,
         100.0 * (fr.crossover_rad_s / wa - 1.0));
  CHECK_REL(fr.crossover_ana_rad_s, wa, 1e-6); /* the kind's column is this equation (bisection to 1e-9) */
  /* 0.3 %: RK4 at 1 ms, as crossover_mmc (Table 1: -0.064 % against its free-flight plant), the servo's
   * integral held through each 1 ms step (Gazebo's discrete PID) and the 5 mm excitation's
   * nonlinearity, and the D kick a 1 ms pulse where the analysis has an impulse; measured -0.165 % */
  CHECK_REL(fr.crossover_rad_s, wa, 0.003);
  for (int i = 0; i < fr.n; i++) CHECK_REL(fr.pt[i].mag, fr.pt[i].mag_ana, 0.05);

  static exp_presets r;
  const char* scen[EXP_PRESETS_N] = {MMC_SOURCE_DIR "/scenarios/pitch_step_table1.yaml",
                                     MMC_SOURCE_DIR "/scenarios/pitch_step_gazebo.yaml",
                                     MMC_SOURCE_DIR "/scenarios/pitch_step_gazebo_t1gains.yaml"};
  rc = exp_presets_run(scen, NULL, &r, &err);
  CHECK(rc == 0);
  if (rc != 0) {
    fprintf(stderr, "%s\n", err.msg);
    return TEST_SUMMARY();
  }
  exp_presets_print(stdout, &r);
  CHECK_NEAR(r.set[0].mass_kg, 34.0, 1e-9);
  CHECK_NEAR(r.set[1].mass_kg, 34.8, 1e-9);
  CHECK_NEAR(r.set[2].mass_kg, 34.8, 1e-9);
  CHECK_REL(r.set[1].lin.plant_gc_rad_s, wa, 1e-6);
  /* the released gains on the released servo (D on the error, docs/MODEL.md 7.1): the rate loop and the
   * angle loop with its integral both stable, below their critical gains */
  CHECK(r.set[1].lin.stable);
  CHECK(r.set[1].p.Kp_in < r.set[1].lin.kp_in_crit && r.set[1].p.Kp_out < r.set[1].lin.kp_out_crit);
  /* Table 1 (Ki_out = 0): the angle loop's critical Kp_out of ana_loops (transfer functions, the
   * characteristic polynomial) against the exact cascade's state space (its spectral radius) */
  mmc_params q;
  ana_tf g;
  double k_ss;
  ana_free_flight_servo(&r.set[0].p, &q);
  CHECK(ana_g_mm(&q, 0, &g) == 0 && ana_cascade_exact_critical_gain(&g, q.T_s, q.Kp_in, &k_ss) == 0);
  printf("table1 critical Kp_out: loops %.6f, exact cascade %.6f\n", r.set[0].lin.kp_out_crit, k_ss);
  CHECK_REL(r.set[0].lin.kp_out_crit, k_ss, 1e-6);
  for (int i = 0; i < EXP_PRESETS_N; i++) {
    const exp_preset* s = &r.set[i];
    CHECK(s->lin.stable && !s->sim_limit_cycle);
    printf("%s: rise %.4f s (analysis %.4f, %+.2f %%), overshoot %.2f %% (analysis %.2f)\n", s->name,
           s->sim.rise_time_s, s->lin.step.rise_s, 100.0 * (s->sim.rise_time_s / s->lin.step.rise_s - 1.0),
           s->sim.overshoot_pct, s->lin.step.overshoot_pct);
    CHECK(s->step_deg == 1.0);
    CHECK(s->sim_mass_max_m < s->p.dl); /* linear: no mass at its stop */
    /* 1 % on the rise and 0.5 points of overshoot: the nonlinear vehicle under Euler at 1 ms (first order,
     * Table 1's crossover 0.1-0.3 % low with it), the released set's D kick a 1 ms pulse where the
     * analysis has an impulse, and the 1 deg step against the exact sampled-data linear loops (the
     * released set's masses 0.09 m out: its pitch inertia up by 4 m x^2 = 0.03 kg m^2, 0.5 %); measured
     * rise +0.10 % (Table 1), -0.16 % (released), +0.11 % (Gazebo vehicle), overshoot -0.03, -0.23, -0.00 */
    CHECK_REL(s->sim.rise_time_s, s->lin.step.rise_s, 0.01);
    CHECK_NEAR(s->sim.overshoot_pct, s->lin.step.overshoot_pct, 0.5);
  }

  /* the critical_gain kind on the released Gazebo set without its angle integral
   * (scenarios/critical_gain_gazebo.yaml, Ki_out 0): its analytical column is ana_loops' critical Kp_out
   * with the PID servo, and the bisected flight finds it */
  static exp_gain_result gr;
  if (test_source_scenario("scenarios/critical_gain_gazebo.yaml", &sc) != 0) return 1;
  rc = run_gain(&sc, NULL, 0, NULL, &gr, &err);
  CHECK(rc == 0);
  if (rc != 0) fprintf(stderr, "%s\n", err.msg);
  printf("gazebo critical Kp_out: simulated %.5f, analysis %.5f (%+.3f %%)\n", gr.critical_gain, gr.analytical_exact,
         100.0 * gr.rel_diff);
  ana_loops gl;
  char gerr[256];
  CHECK(gr.p.servo_law == 1.0 && gr.p.Kp_in == 2.5 && gr.p.Ki_out == 0.0);
  CHECK(ana_loops_compute(&gr.p, &gl, gerr, sizeof gerr) == 0);
  CHECK_REL(gr.analytical_exact, gl.kp_out_crit, 1e-9); /* the same loops, the same parameters */
  CHECK(isnan(gr.analytical_printed) && isnan(gr.linearised_exact)); /* no PT2S or linearised column */
  /* the biproper plant by the second route: the state-space cascade with the previous input as a state */
  ana_tf gg;
  double kg_ss;
  CHECK(ana_g_flight(&gr.p, &gg) == 0 && gg.num.n == gg.den.n); /* biproper: the kick's direct term */
  CHECK(ana_cascade_exact_critical_gain(&gg, gr.p.T_s, gr.p.Kp_in, &kg_ss) == 0);
  printf("gazebo critical Kp_out: loops %.6f, exact cascade %.6f\n", gl.kp_out_crit, kg_ss);
  CHECK_REL(gl.kp_out_crit, kg_ss, 1e-6);
  /* the bracket's ends both linear: the last stable trial and the first unstable one swing below
   * EXP_GAIN_LINEAR_P2P times the step (a swing bounded by the stops is not a stable loop) */
  for (int i = 0; i < gr.n_trials; i++)
    if (gr.trial[i].Kp_out == gr.bracket_lo || gr.trial[i].Kp_out == gr.bracket_hi) CHECK(!gr.trial[i].beyond_linear);
  /* 0.5 %: the bisection's 0.2 % bracket, RK4 at 1 ms (Table 1's critical_gain.yaml: +0.08 % against its
   * exact value) and the D kick as a 1 ms pulse (the crossover above: -0.165 %); measured +0.03 % */
  CHECK_REL(gr.critical_gain, gr.analytical_exact, 0.005);
  return TEST_SUMMARY();
}
