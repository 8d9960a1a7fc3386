/* The hybrid attitude controller (controller: hybrid, controllers/ctl_hybrid.h) against its analysis
 * (analysis/ana_hybrid.h), and the flight kind's compare: block (exp/exp_flight.c):
 *  - a steady pitch torque within the masses' reach (a 2 N m body-frame torque from 5 s): the masses
 *    first take it, u = tau / (2 m g), then return to mid-rail at the rate of the analysis' handover
 *    pole, and the rotor differential ends at tau / (4 b_f w_h L);
 *  - scenarios/hybrid_offset_payload.yaml: a payload whose moment exceeds the masses' reach; the
 *    hybrid ends level with the masses near mid-rail and the differential m_p g x_p / (4 b_f w' L), the
 *    masses alone (the compare: run) reach their stop and lose the attitude. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ana_hybrid.h"
#include "exp.h"
#include "exp_flight.h"
#include "sim.h"
#include "test_exp.h"
#include "test_util.h"

extern const exp_kind exp_kind_flight; /* exp/exp_flight.c */

static const double k_tau_nm = 2.0, k_t_on_s = 5.0;

static void torque_step(const char* dir) {
  static sim_scenario sc;
  char path[512], text[1024];
  snprintf(text, sizeof text,
           "kind: flight\nmodel: %s/models/mmc_quad.xml\nduration_s: 40\ntimestep_s: 0.001\ncontroller: hybrid\n"
           "initial: {height_m: 5}\n"
           "forces: {pulses: [{t_s: %g, duration_s: 100, torque_nm: [0, %g, 0], frame: body}]}\n",
           MMC_SOURCE_DIR, k_t_on_s, k_tau_nm);
  test_write_in(dir, "step.yaml", text);
  snprintf(path, sizeof path, "%s/step.yaml", dir);
  if (test_scenario(path, &sc) != 0) {
    CHECK(0);
    return;
  }
  sim s;
  test_ctx t;
  if (test_sim_open(&s, &sc, NULL, 0, &t) != 0) {
    fprintf(stderr, "%s\n", t.e.msg);
    CHECK(0);
    return;
  }
  const mmc_params* p = &s.p;
  ana_hybrid h;
  CHECK(ana_hybrid_compute(p, &h) == 0);
  mmc_err e;
  CHECK(sim_begin(&s, NULL, 0, 0, &e) == 0);
  /* the fit of ln|mass mean| against t over [t_on + 5, t_on + 20] s (least squares), the peak, the end */
  double sx = 0, sy = 0, sxx = 0, sxy = 0, peak = 0.0, dO_end = 0.0, mass_end = 0.0;
  long n = 0, n_end = 0;
  int rc = 1;
  while (rc > 0) {
    rc = sim_tick(&s, &e);
    const sim_log_row* r = sim_last_row(&s);
    double mass = 0.5 * (r->mass1_m + r->mass3_m), dO = 0.5 * (r->omega3_rad_s - r->omega1_rad_s);
    if (fabs(mass) > peak) peak = fabs(mass);
    double dt = r->t_s - k_t_on_s;
    if (dt >= 5.0 && dt <= 20.0 && mass != 0.0) {
      double y = log(fabs(mass));
      sx += dt, sy += y, sxx += dt * dt, sxy += dt * y, n++;
    }
    if (r->t_s >= 38.0) dO_end += dO, mass_end += mass, n_end++;
  }
  CHECK(rc == 0);
  sim_result res;
  sim_end(&s, 1, &res, NULL);
  sim_result_free(&res);
  sim_close(&s);
  test_ctx_close(&t);
  CHECK(n > 100 && n_end > 10);
  if (n < 2 || n_end < 1) return;
  double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), amp = exp((sy - slope * sx) / n);
  printf("torque step: peak mass %.5f m, the slow mode's amplitude at the step %.5f m (tau/(2 m g) %.5f), decay %.5f 1/s (analysis %.5f), dO end %.4f rad/s "
         "(tau/(4 b_f w_h L) %.4f), mass end %.2e m\n",
         peak, amp, k_tau_nm / (2 * p->m * p->g), -slope, h.handover_pole_rad_s, dO_end / n_end,
         k_tau_nm / (4 * p->b_f * mmc_params_hover_omega(p) * p->L), mass_end / n_end);
  /* the slow mode extrapolated back to the step: the masses take the whole moment at first, u = tau /
   * (2 m g) (the rotor lag's and the cascade's faster modes make the peak, which overshoots it); 3 %:
   * the handover pole's own share of the fast modes (omega_h / 1.3 rad/s of the cascade, squared) */
  CHECK_REL(amp, k_tau_nm / (2 * p->m * p->g), 0.03);
  /* the decay: the closed cascade's slowest pole; 5 %: the window starts a time constant after the
   * step, where the faster modes (cascade 1.3 rad/s, rotor lag 5 1/s) are below 1 % of it */
  CHECK_REL(-slope, h.handover_pole_rad_s, 0.05);
  /* the end, 33 s = 6.6 time constants after the step: the masses within e^-6.6 = 0.14 % of the peak
   * of mid-rail, so the rotors carry the torque within that share */
  CHECK(fabs(mass_end / n_end) < 0.005 * peak + 1e-6);
  CHECK_REL(-dO_end / n_end, k_tau_nm / (4 * p->b_f * mmc_params_hover_omega(p) * p->L), 0.005);
}

TEST_EXP_RUNNER(run_flight, exp_kind_flight.run, exp_flight_result)

static void offset_payload(void) {
  static sim_scenario sc;
  if (test_source_scenario("scenarios/hybrid_offset_payload.yaml", &sc) != 0) {
    CHECK(0);
    return;
  }
  static exp_flight_result r;
  mmc_err e;
  memset(&r, 0, sizeof r);
  int rc = run_flight(&sc, NULL, 0, NULL, &r, &e);
  CHECK(rc == 0);
  if (rc != 0) {
    fprintf(stderr, "%s\n", e.msg);
    return;
  }
  CHECK(r.compared && r.other && !strcmp(r.other_sc->controller->name, "mmc"));
  const mmc_params* p = &r.sum.params;
  /* the payload: 5 kg, 0.12 m forward; its moment exceeds the masses' 2 m g dl */
  double mp = 5.0, xp = 0.12, M1 = p->M + mp;
  CHECK(mp * p->g * xp > 2 * p->m * p->g * p->dl);
  double w1 = sqrt(M1 * p->g / (4 * p->b_f));
  double dO = mp * p->g * xp / (4 * p->b_f * w1 * p->L);
  const sim_hold_metrics* h = &r.sum.hold;
  printf("offset payload: hybrid %s, end pitch error %.4f deg, masses %.5f m, dO %.4f rad/s (m_p g x_p / (4 b_f w' L) "
         "%.4f); mmc %s, largest mass %.4f m\n",
         r.sum.status, h->final_err_deg[1], h->final_mass_m[1], h->final_domega_rad_s[1], -dO, r.other->status,
         r.other->hold.mass_max_m);
  CHECK(!r.sum.diverged);
  /* 45 s after the pickup, 9 handover time constants: the masses back within 2 % of the rail (what
   * is left is the position loop's slow return, 0.22 rad/s, no faster than the handover) */
  CHECK(fabs(h->final_mass_m[1]) < 0.02 * p->dl);
  CHECK(fabs(h->final_err_deg[1]) < 0.1);
  /* the rotors carry the payload's moment: 1 % for the masses' rest (2 m g 0.005 m = 1.7 % of the
   * moment at the bound, 0.1 % as flown) and the collective's departure from w' (the differential's
   * own 2 b_f dO^2 of thrust: 0.03 %) */
  CHECK_REL(h->final_domega_rad_s[1], -dO, 0.01);
  /* the masses alone: a mass at its stop and the attitude lost (the run stops at 80 deg) */
  CHECK(r.other->diverged);
  CHECK(r.other->hold.mass_max_m >= p->dl - 1e-3);
  exp_kind_flight.free(&r);
}

int main(void) {
  char dir[] = "/tmp/exp_hybrid_XXXXXX";
  if (!mkdtemp(dir)) return 2;
  torque_step(dir);
  offset_payload();
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return TEST_SUMMARY();
}
