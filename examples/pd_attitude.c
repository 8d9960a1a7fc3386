/* pd_attitude: a PD attitude controller for the moving masses, as a plugin (mmcsim/controller.h).
 *
 * Design from (38) at low frequency: omega_y / u = 2 m g / (I s), the masses' servo (omega_mm) taken
 * as fast, the wrong-way term of z_m neglected; so theta'' = k u with k = 2 m g / I.  The PD
 * u = Kp (theta_ref - theta) - Kd q (the rate from the measurement, no derivative kick) gives
 * s^2 + k Kd s + k Kp: Kp = omega_n^2 / k, Kd = 2 zeta omega_n / k.  The same for roll with I_xx and
 * the mixer's sign (y2 = y4 = -u_phi).  Commands saturated to the rail, +-dl.  Height and yaw: the
 * built-in controller's (outputs = MMCSIM_CTL_MASSES).
 *   cc -shared -fPIC pd_attitude.c $(pkg-config --cflags mmcsim) -o libpd_attitude.so
 *   controller: {plugin: libpd_attitude.so, params: {omega_n_rad_s: 2.0, zeta: 0.7}} */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mmcsim/controller.h>

typedef struct pd {
  double kp[2], kd[2]; /* roll, pitch */
  double dl_m;
} pd;

static double find(const mmcsim_ctl_param* p, int n, const char* name, double dflt) {
  for (int i = 0; i < n; i++)
    if (!strcmp(p[i].name, name)) return p[i].value;
  return dflt;
}

static void* pd_init(const mmcsim_ctl_config* c, void* user, char* err, size_t errsz) {
  (void)user;
  double wn = find(c->params, c->n_params, "omega_n_rad_s", 2.0), zeta = find(c->params, c->n_params, "zeta", 0.7);
  for (int i = 0; i < c->n_params; i++)
    if (strcmp(c->params[i].name, "omega_n_rad_s") && strcmp(c->params[i].name, "zeta"))
      return snprintf(err, errsz, "params.%s: unknown (allowed: omega_n_rad_s zeta)", c->params[i].name), NULL;
  if (!(wn > 0 && wn < 10)) return snprintf(err, errsz, "params.omega_n_rad_s = %g (allowed (0, 10) rad/s)", wn), NULL;
  if (!(zeta > 0 && zeta <= 2)) return snprintf(err, errsz, "params.zeta = %g (allowed (0, 2])", zeta), NULL;
  pd* s = calloc(1, sizeof *s);
  if (!s) return snprintf(err, errsz, "out of memory"), NULL;
  double m = find(c->vehicle, c->n_vehicle, "m", 0), g = find(c->vehicle, c->n_vehicle, "g", 0);
  double inertia[2] = {find(c->vehicle, c->n_vehicle, "I_xx", 0), find(c->vehicle, c->n_vehicle, "I_yy", 0)};
  for (int a = 0; a < 2; a++) {
    double k = 2 * m * g / inertia[a];
    s->kp[a] = wn * wn / k;
    s->kd[a] = 2 * zeta * wn / k;
  }
  s->dl_m = find(c->vehicle, c->n_vehicle, "dl", 0);
  return s;
}

static void pd_reset(void* state) { (void)state; /* no state: a static law */ }

static double clamp(double v, double lim) { return v > lim ? lim : v < -lim ? -lim : v; }

static void pd_update(void* state, const mmcsim_ctl_input* in, mmcsim_ctl_output* out) {
  const pd* s = state;
  double u[2];
  for (int a = 0; a < 2; a++) {
    double e = in->ref_euler_rad[a] - in->euler_rad[a];
    u[a] = clamp(s->kp[a] * e - s->kd[a] * in->rate_b_rad_s[a], s->dl_m);
  }
  out->mass_ref_m[0] = out->mass_ref_m[2] = u[1];  /* pitch: x1 = x3 */
  out->mass_ref_m[1] = out->mass_ref_m[3] = -u[0]; /* roll: y2 = y4 = -u_phi */
}

static const mmcsim_controller k_pd = {
    .abi_version = MMCSIM_CONTROLLER_ABI_VERSION,
    .name = "pd_attitude",
    .outputs = MMCSIM_CTL_MASSES,
    .init = pd_init,
    .reset = pd_reset,
    .update = pd_update,
    .destroy = free,
};

const mmcsim_controller* mmcsim_controller_get(void) { return &k_pd; }
