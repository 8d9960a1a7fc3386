/* Bad plugins for ctl_plugin_test, one per build (compile definitions): BAD_ABI (a table of ABI
 * version 999), NO_SYMBOL (the entry point under another name), NAN_AFTER_1S (masses at mid-arm,
 * then NaN commands from t = 1 s). */
#include <math.h>
#include <stddef.h>

#include "mmcsim/controller.h"

static int k_state;

static void* bad_init(const mmcsim_ctl_config* c, void* user, char* err, size_t errsz) {
  (void)c, (void)user, (void)err, (void)errsz;
  return &k_state;
}
static void bad_reset(void* state) { (void)state; }
static void bad_update(void* state, const mmcsim_ctl_input* in, mmcsim_ctl_output* out) {
  (void)state;
  if (in->t_s >= 1.0) out->mass_ref_m[0] = NAN;
}

static const mmcsim_controller k_bad = {
#ifdef BAD_ABI
    .abi_version = 999,
#else
    .abi_version = MMCSIM_CONTROLLER_ABI_VERSION,
#endif
    .name = "nan_after_1s",
    .outputs = MMCSIM_CTL_MASSES,
    .init = bad_init,
    .reset = bad_reset,
    .update = bad_update,
};

#ifdef NO_SYMBOL
const mmcsim_controller* controller_get(void) { return &k_bad; }
#else
const mmcsim_controller* mmcsim_controller_get(void) { return &k_bad; }
#endif
