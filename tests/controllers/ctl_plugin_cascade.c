/* The built-in MMC cascade (ctl_flight, mode mmc) behind the plugin ABI of mmcsim/controller.h, built
 * as a shared object by the tests: its parameters rebuilt from the names init is given, its input
 * from the plugin's, every command its own (masses and rotors).  ctl_plugin_test flies it against
 * `controller: mmc` and compares the logs byte for byte. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ctl_flight.h"
#include "mmc_params.h"
#include "mmcsim/controller.h"

static void* cascade_init(const mmcsim_ctl_config* c, void* user, char* err, size_t errsz) {
  (void)user;
  mmc_params p;
  memset(&p, 0, sizeof p);
  for (int i = 0; i < c->n_vehicle; i++) {
    int k = mmc_param_find(c->vehicle[i].name);
    if (k < 0) return snprintf(err, errsz, "unknown vehicle parameter %s", c->vehicle[i].name), NULL;
    mmc_param_set(&p, k, c->vehicle[i].value);
  }
  ctl_flight_cfg cfg;
  ctl_flight_cfg_from_params(&p, CTL_ATT_MMC, &cfg);
  if (c->height_locked) cfg.height_enabled = 0;
  if (c->yaw_locked) cfg.yaw_enabled = 0;
  ctl_flight* f = malloc(sizeof *f);
  if (!f) return snprintf(err, errsz, "out of memory"), NULL;
  ctl_flight_init(f, &cfg);
  return f;
}

static void cascade_reset(void* state) { ctl_flight_reset(state); }

static void cascade_update(void* state, const mmcsim_ctl_input* in, mmcsim_ctl_output* out) {
  ctl_flight_input fi;
  memset(&fi, 0, sizeof fi);
  for (int a = 0; a < 3; a++) {
    fi.euler_rad[a] = in->euler_rad[a];
    fi.rate_b_rad_s[a] = in->rate_b_rad_s[a];
    fi.ref_euler_rad[a] = in->ref_euler_rad[a];
  }
  fi.height_m = in->pos_w_m[2];
  fi.vz_m_s = in->vel_w_m_s[2];
  fi.ref_height_m = in->ref_height_m;
  ctl_flight_output fo;
  ctl_flight_step(state, &fi, &fo);
  memcpy(out->mass_ref_m, fo.mass_ref_m, sizeof out->mass_ref_m);
  memcpy(out->omega_ref_rad_s, fo.omega_ref_rad_s, sizeof out->omega_ref_rad_s);
  memcpy(out->rate_ref_rad_s, fo.rate_ref_rad_s, sizeof out->rate_ref_rad_s);
}

static const mmcsim_controller k_cascade = {
    .abi_version = MMCSIM_CONTROLLER_ABI_VERSION,
    .name = "cascade_plugin",
    .outputs = MMCSIM_CTL_MASSES | MMCSIM_CTL_ROTORS,
    .init = cascade_init,
    .reset = cascade_reset,
    .update = cascade_update,
    .destroy = free,
};

const mmcsim_controller* mmcsim_controller_get(void) { return &k_cascade; }
