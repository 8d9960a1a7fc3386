/* The paper's MMC attitude cascade, written against mmcsim/controller.h alone: a starting point for
 * one's own moving-mass attitude controller.  Per axis (roll, pitch), every T_s:
 *
 *   e        = ref - angle
 *   rate_ref = Kp_out e + I,              I += Ki_out T_s e   (held while u is at its bound and e pushes it)
 *   rate_f  += alpha (rate - rate_f),     alpha = 1 - exp(-T_s / T_f)   (T_f = 0: no filter)
 *   u        = clamp(Kp_in (rate_ref - rate_f), -dl, dl)
 *
 * and the masses x1 = x3 = u_pitch, y2 = y4 = -u_roll.  Kp_out, Ki_out, Kp_in, T_f and dl are the
 * run's vehicle parameters (`mmcsim params`, `--set`), so this controller flies whatever the scenario
 * sets.  It claims the masses only: mmcsim's built-in height and yaw loops keep the rotors.  It is the
 * built-in `controller: mmc` operation for operation, so a run with it writes the same log.csv, digit
 * for digit (ctest ctl_plugin: flight_steps and gimbal_steps).
 *
 *   cc -shared -fPIC -O2 $(pkg-config --cflags mmcsim) mmc_cascade.c -o libmmc_cascade.so -lm
 *   controller: {plugin: libmmc_cascade.so}
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmcsim/controller.h"

typedef struct axis_state {
  double integ;  /* the angle integrator, rad/s */
  double rate_f; /* the filtered rate, rad/s */
} axis_state;

typedef struct cascade {
  double Kp_out, Ki_out, Kp_in, T_s, alpha, u_max;
  axis_state ax[2];
} cascade;

static int vehicle_param(const mmcsim_ctl_config* c, const char* name, double* v) {
  for (int i = 0; i < c->n_vehicle; i++)
    if (!strcmp(c->vehicle[i].name, name)) {
      *v = c->vehicle[i].value;
      return 0;
    }
  return -1;
}

static void* cascade_init(const mmcsim_ctl_config* c, void* user, char* err, size_t errsz) {
  (void)user;
  double T_f;
  cascade k = {.T_s = c->T_s};
  if (vehicle_param(c, "Kp_out", &k.Kp_out) || vehicle_param(c, "Ki_out", &k.Ki_out) ||
      vehicle_param(c, "Kp_in", &k.Kp_in) || vehicle_param(c, "T_f", &T_f) || vehicle_param(c, "dl", &k.u_max)) {
    snprintf(err, errsz, "the vehicle parameters lack Kp_out, Ki_out, Kp_in, T_f or dl");
    return NULL;
  }
  if (c->n_params > 0) {
    snprintf(err, errsz, "params.%s: this controller takes no params (its gains are the vehicle's)", c->params[0].name);
    return NULL;
  }
  k.alpha = T_f > 0.0 ? 1.0 - exp(-k.T_s / T_f) : 1.0; /* exact ZOH discretisation of 1 / (T_f s + 1) */
  cascade* s = malloc(sizeof *s);
  if (!s) {
    snprintf(err, errsz, "out of memory");
    return NULL;
  }
  *s = k;
  return s;
}

static void cascade_reset(void* state) {
  cascade* s = state;
  memset(s->ax, 0, sizeof s->ax);
}

/* One axis: the saturated command u. */
static double axis_step(const cascade* k, axis_state* a, double ref, double angle, double rate, double* rate_ref) {
  double e = ref - angle;
  *rate_ref = k->Kp_out * e + a->integ;
  a->rate_f += k->alpha * (rate - a->rate_f);
  double u = k->Kp_in * (*rate_ref - a->rate_f);
  int sat = 0;
  if (u > k->u_max) {
    u = k->u_max;
    sat = 1;
  } else if (u < -k->u_max) {
    u = -k->u_max;
    sat = -1;
  }
  double di = k->Ki_out * k->T_s * e; /* conditional integration: not further into the bound */
  if (!((di > 0.0 && sat > 0) || (di < 0.0 && sat < 0))) a->integ += di;
  return u;
}

static void cascade_update(void* state, const mmcsim_ctl_input* in, mmcsim_ctl_output* out) {
  cascade* s = state;
  double u[2];
  for (int i = 0; i < 2; i++)
    u[i] = axis_step(s, &s->ax[i], in->ref_euler_rad[i], in->euler_rad[i], in->rate_b_rad_s[i], &out->rate_ref_rad_s[i]);
  out->mass_ref_m[0] = u[1];  /* x1: pitch */
  out->mass_ref_m[1] = -u[0]; /* y2: roll */
  out->mass_ref_m[2] = u[1];  /* x3 */
  out->mass_ref_m[3] = -u[0]; /* y4 */
}

static const mmcsim_controller k_cascade = {
    .abi_version = MMCSIM_CONTROLLER_ABI_VERSION,
    .name = "mmc_cascade",
    .outputs = MMCSIM_CTL_MASSES,
    .init = cascade_init,
    .reset = cascade_reset,
    .update = cascade_update,
    .destroy = free,
};

const mmcsim_controller* mmcsim_controller_get(void) { return &k_cascade; }
