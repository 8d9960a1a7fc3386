#include "sim_hud.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "mmc_units.h"

/* Within this of +-dl a mass is at its stop (the rail's soft limit lets it go ~0.1 mm in, sim.h). */
#define AT_STOP_M 0.001

typedef struct hud_out {
  sim_hud* h;
  size_t nl, nv;
} hud_out;

static void line(hud_out* o, const char* label, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
static void line(hud_out* o, const char* label, const char* fmt, ...) {
  sim_hud* h = o->h;
  if (o->nl < sizeof h->labels)
    o->nl += (size_t)snprintf(h->labels + o->nl, sizeof h->labels - o->nl, "%s%s", o->nl ? "\n" : "", label);
  if (o->nv < sizeof h->values && o->nv) o->nv += (size_t)snprintf(h->values + o->nv, sizeof h->values - o->nv, "\n");
  if (o->nv < sizeof h->values) {
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(h->values + o->nv, sizeof h->values - o->nv, fmt, ap);
    va_end(ap);
    o->nv += k > 0 ? (size_t)k : 0;
  }
}

void sim_hud_make(sim_hud* h, const sim* s, const char* status) {
  memset(h, 0, sizeof *h);
  hud_out o = {h, 0, 0};
  mmc_state st;
  mmc_state_read(s->m, s->d, &s->v, &s->p, &st);
  const sim_log_row* r = sim_last_row(s);
  const double deg = MMC_DEG_PER_RAD;
  line(&o, "time", "%.2f s", (double)s->d->time);
  line(&o, "roll", "%+7.2f deg  (ref %+.2f)", st.euler_rad[0] * deg, r->roll_ref_deg);
  line(&o, "pitch", "%+7.2f deg  (ref %+.2f)", st.euler_rad[1] * deg, r->pitch_ref_deg);
  line(&o, "yaw", "%+7.2f deg  (ref %+.2f)", st.euler_rad[2] * deg, r->yaw_ref_deg);
  if (!s->gimbal) line(&o, "height", "%7.2f m  (ref %.2f)", st.pos_w_m[2], r->height_ref_m);
  static const char* const names[4] = {"mass x1", "mass y2", "mass x3", "mass y4"};
  for (int j = 0; j < 4; j++) {
    double x = st.mass_pos_m[j];
    line(&o, names[j], "%+6.3f m  of +-%.3f%s", x, s->p.dl, fabs(x) >= s->p.dl - AT_STOP_M ? "  AT STOP" : "");
  }
  line(&o, "rotors", "%.0f %.0f %.0f %.0f rad/s", st.omega_rad_s[0], st.omega_rad_s[1], st.omega_rad_s[2],
       st.omega_rad_s[3]);
  if (status) line(&o, "status", "%s", status);
}
