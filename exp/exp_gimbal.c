#include "mmc_units.h"
#include "exp_gimbal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ana_vehicle.h"
#include "sim.h"


/* The testbed's gravity stiffness k (N m/rad), from the analysis' testbed model (same about both
 * axes: the masses' plane and the body's offset are symmetric in roll and pitch). */
static double pendulum_stiffness(const mmc_params* p) {
  ana_testbed tb;
  ana_testbed_from_params(p, ANA_GIMBAL_RING_I_KGM2, &tb);
  return tb.k_nm_rad;
}

void exp_gimbal_static_error(const mmc_params* p, int axis, double r_deg, double* e_deg, double* band_deg) {
  double K = 2 * p->m * p->g * p->Kp_in * p->Kp_out;
  double k = pendulum_stiffness(p);
  double tau = axis == SIM_AXIS_PITCH ? p->M * p->g * p->x_b : -p->M * p->g * p->y_b;
  *e_deg = -(k * r_deg / MMC_DEG_PER_RAD + tau) / (K - k) * MMC_DEG_PER_RAD;
  *band_deg = p->gimbal_friction / (K - k) * MMC_DEG_PER_RAD;
}

cJSON* exp_gimbal_compare(const sim_scenario* sc, const char* const* sets, int n_sets, const sim_summary* sum,
                          FILE* t) {
  enum { k_max = 70 };
  const char* s2[k_max];
  int n = n_sets < k_max - 1 ? n_sets : k_max - 1;
  for (int i = 0; i < n; i++) s2[i] = sets[i];
  int had = sum->params.Ki_out > 0.0;
  s2[n++] = had ? "Ki_out=0" : "Ki_out=1";
  sim_summary* other = malloc(sizeof *other);
  char err[1024];
  if (!other || sim_fly(sc, s2, n, NULL, other, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim run: the run with the integrator %s: %s\n", had ? "off" : "on", other ? err : "out of memory");
    free(other);
    return NULL;
  }
  const sim_summary* with = had ? sum : other;
  const sim_summary* without = had ? other : sum;
  double K = 2 * sum->params.m * sum->params.g * sum->params.Kp_in * sum->params.Kp_out;
  double k = pendulum_stiffness(&sum->params);
  fprintf(t, "\nthe integrator (Ki_out = %g vs 0), static error = ref - final value per step, deg:\n",
          with->params.Ki_out);
  fprintf(t, "%4s %-6s %8s %12s %12s %20s\n", "step", "axis", "to", "with PI", "P only", "P only, statics");
  cJSON* o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "Ki_out", with->params.Ki_out);
  cJSON_AddNumberToObject(o, "static_gain_nm_rad", K);
  cJSON_AddNumberToObject(o, "pendulum_stiffness_nm_rad", k);
  cJSON_AddBoolToObject(o, "without_diverged", without->diverged);
  cJSON* arr = cJSON_AddArrayToObject(o, "steps");
  for (int i = 0; i < with->n_steps && i < without->n_steps; i++) {
    const sim_step_metrics* a = &with->steps[i];
    const sim_step_metrics* b = &without->steps[i];
    if (a->axis != SIM_AXIS_ROLL && a->axis != SIM_AXIS_PITCH) continue;
    double e, band;
    exp_gimbal_static_error(&sum->params, a->axis, a->ref_to, &e, &band);
    fprintf(t, "%4d %-6s %8.3g %12.4f %12.4f %11.4f +- %.4f\n", i + 1, a->axis == SIM_AXIS_ROLL ? "roll" : "pitch",
            a->ref_to, a->resp.ss_error, b->resp.ss_error, e, band);
    cJSON* s = cJSON_CreateObject();
    cJSON_AddNumberToObject(s, "step", i + 1);
    cJSON_AddStringToObject(s, "axis", a->axis == SIM_AXIS_ROLL ? "roll" : "pitch");
    cJSON_AddNumberToObject(s, "ref_deg", a->ref_to);
    if (isfinite(a->resp.ss_error)) cJSON_AddNumberToObject(s, "ss_error_pi_deg", a->resp.ss_error);
    if (isfinite(b->resp.ss_error)) cJSON_AddNumberToObject(s, "ss_error_p_deg", b->resp.ss_error);
    cJSON_AddNumberToObject(s, "ss_error_p_statics_deg", e);
    cJSON_AddNumberToObject(s, "friction_band_deg", band);
    cJSON_AddItemToArray(arr, s);
  }
  fprintf(t, "  statics: K = 2 m g Kp_in Kp_out = %.4g N m/rad against the offset's moment, the friction band and the\n"
             "  pendulum stiffness k = g (4 m z_m + M z_b) + 2 m g^2 / omega_mm^2 = %.4g N m/rad (sensor bias not included)%s\n",
          K, k, k >= K ? "; k >= K: the P-only testbed cannot hold itself up" : "");
  free(other);
  return o;
}
