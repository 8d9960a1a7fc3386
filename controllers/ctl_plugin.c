/* A user's controller as a control law (ctl_plugin.h). */
#include "ctl_plugin.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef struct ctl_plugin {
  void* dl;                      /* the shared object, or NULL (a table in process) */
  const mmcsim_controller* api;
  void* inst;                    /* what api->init returned */
  ctl_flight builtin;            /* the commands api does not claim */
  char what[CTL_PLUGIN_PATH_MAX + 96]; /* "NAME (PATH)" for messages */
} ctl_plugin;

int ctl_plugin_check_api(const mmcsim_controller* api, char* err, size_t errsz) {
  if (!api) return snprintf(err, errsz, "%s() returned NULL", MMCSIM_CONTROLLER_SYMBOL), -1;
  if (api->abi_version != MMCSIM_CONTROLLER_ABI_VERSION)
    return snprintf(err, errsz, "controller ABI version %d, this mmcsim takes version %d (rebuild it against "
                    "mmcsim/controller.h)", api->abi_version, MMCSIM_CONTROLLER_ABI_VERSION), -1;
  if (!api->init || !api->reset || !api->update)
    return snprintf(err, errsz, "the controller table lacks %s", !api->init ? "init" : !api->reset ? "reset" : "update"),
           -1;
  if (!api->outputs || (api->outputs & ~(unsigned)(MMCSIM_CTL_MASSES | MMCSIM_CTL_ROTORS)))
    return snprintf(err, errsz, "outputs = %u (allowed: MMCSIM_CTL_MASSES %d, MMCSIM_CTL_ROTORS %d or both)",
                    api->outputs, MMCSIM_CTL_MASSES, MMCSIM_CTL_ROTORS), -1;
  return 0;
}

/* dlopen path and check its table: the handle (caller closes), or NULL with err. */
static void* load(const char* path, const mmcsim_controller** api, char* err, size_t errsz) {
  void* dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!dl) {
    snprintf(err, errsz, "cannot load: %s", dlerror());
    return NULL;
  }
  mmcsim_controller_get_fn get;
  void* sym = dlsym(dl, MMCSIM_CONTROLLER_SYMBOL);
  memcpy(&get, &sym, sizeof get); /* POSIX: a function's address through void* */
  if (!sym) {
    snprintf(err, errsz, "no function %s in it (a controller exports const mmcsim_controller* %s(void))",
             MMCSIM_CONTROLLER_SYMBOL, MMCSIM_CONTROLLER_SYMBOL);
    dlclose(dl);
    return NULL;
  }
  *api = get();
  if (ctl_plugin_check_api(*api, err, errsz) != 0) {
    dlclose(dl);
    return NULL;
  }
  return dl;
}

int ctl_plugin_check(const char* path, char* err, size_t errsz) {
  const mmcsim_controller* api;
  void* dl = load(path, &api, err, errsz);
  if (!dl) return -1;
  dlclose(dl);
  return 0;
}

static void plugin_close(void* state) {
  ctl_plugin* c = state;
  if (c->inst && c->api->destroy) c->api->destroy(c->inst);
  c->inst = NULL;
  if (c->dl) dlclose(c->dl);
  c->dl = NULL;
}

static int plugin_open(void* state, const void* cfg_, const mmc_params* p, const ctl_law_env* env, char* err,
                       size_t errsz) {
  ctl_plugin* c = state;
  const ctl_plugin_cfg* cfg = cfg_;
  char why[1024];
  memset(c, 0, sizeof *c);
  if (cfg->api) {
    c->api = cfg->api;
    if (ctl_plugin_check_api(c->api, why, sizeof why) != 0)
      return snprintf(err, errsz, "controller: %s", why), -1;
  } else if (!(c->dl = load(cfg->path, &c->api, why, sizeof why))) {
    return snprintf(err, errsz, "controller.plugin %s: %s", cfg->path, why), -1;
  }
  snprintf(c->what, sizeof c->what, "%.64s (%s)", c->api->name ? c->api->name : "unnamed",
           cfg->api ? "in process" : cfg->path);
  mmcsim_ctl_param vehicle[64], params[CTL_PLUGIN_PARAMS_MAX];
  int nv = 0;
  for (int i = 0; i < mmc_param_count() && nv < 64; i++)
    vehicle[nv++] = (mmcsim_ctl_param){mmc_param_table()[i].name, mmc_param_get(p, i)};
  for (int i = 0; i < cfg->n_params; i++) params[i] = (mmcsim_ctl_param){cfg->param_name[i], cfg->param_value[i]};
  mmcsim_ctl_config cc = {.T_s = p->T_s, .vehicle = vehicle, .n_vehicle = nv, .params = params,
                          .n_params = cfg->n_params, .height_locked = env->height_locked,
                          .yaw_locked = env->yaw_locked};
  why[0] = '\0';
  c->inst = c->api->init(&cc, cfg->user, why, sizeof why);
  if (!c->inst) {
    snprintf(err, errsz, "controller %s: init failed: %s", c->what, why[0] ? why : "(no reason given)");
    plugin_close(c);
    return -1;
  }
  return 0;
}

static void plugin_reset(void* state) {
  ctl_plugin* c = state;
  ctl_flight_reset(&c->builtin);
  c->api->reset(c->inst);
}

static void plugin_init(void* state, const mmc_params* p, const ctl_law_env* env) {
  ctl_plugin* c = state;
  ctl_flight_cfg cfg;
  ctl_flight_cfg_from_params(p, CTL_ATT_MMC, &cfg);
  if (env->height_locked) cfg.height_enabled = 0; /* as the built-in law does */
  if (env->yaw_locked) cfg.yaw_enabled = 0;
  ctl_flight_init(&c->builtin, &cfg);
  c->api->reset(c->inst);
}

static void plugin_step(void* state, const ctl_flight_input* in, ctl_flight_output* out) {
  ctl_plugin* c = state;
  ctl_flight_step(&c->builtin, in, out);
  mmcsim_ctl_input ui;
  ui.t_s = in->t_s;
  for (int a = 0; a < 3; a++) {
    ui.euler_rad[a] = in->euler_rad[a];
    ui.rate_b_rad_s[a] = in->rate_b_rad_s[a];
    ui.pos_w_m[a] = in->pos_w_m[a];
    ui.vel_w_m_s[a] = in->vel_w_m_s[a];
    ui.ref_euler_rad[a] = in->ref_euler_rad[a];
  }
  ui.pos_w_m[2] = in->height_m; /* measured */
  ui.vel_w_m_s[2] = in->vz_m_s;
  ui.ref_height_m = in->ref_height_m;
  memcpy(ui.mass_pos_m, in->mass_pos_m, sizeof ui.mass_pos_m);
  memcpy(ui.omega_rad_s, in->omega_rad_s, sizeof ui.omega_rad_s);
  mmcsim_ctl_output uo;
  memset(&uo, 0, sizeof uo);
  c->api->update(c->inst, &ui, &uo);
  if (c->api->outputs & MMCSIM_CTL_MASSES) {
    memcpy(out->mass_ref_m, uo.mass_ref_m, sizeof out->mass_ref_m);
    memcpy(out->rate_ref_rad_s, uo.rate_ref_rad_s, sizeof out->rate_ref_rad_s);
    out->u_att[CTL_AXIS_ROLL] = -uo.mass_ref_m[1]; /* the mixer's convention: y2 = y4 = -u_phi */
    out->u_att[CTL_AXIS_PITCH] = uo.mass_ref_m[0];
  }
  if (c->api->outputs & MMCSIM_CTL_ROTORS) memcpy(out->omega_ref_rad_s, uo.omega_ref_rad_s, sizeof out->omega_ref_rad_s);
}

static const char* plugin_describe(const void* state) { return ((const ctl_plugin*)state)->what; }

const ctl_law ctl_law_plugin = {
    .name = "plugin",
    .desc = "a user's controller: controller: {plugin: PATH.so, params: {...}} (mmcsim/controller.h)",
    .u_kind = CTL_U_MASS_M,
    .state_size = sizeof(ctl_plugin),
    .flight = 0,
    .init = plugin_init,
    .reset = plugin_reset,
    .step = plugin_step,
    .open = plugin_open,
    .close = plugin_close,
    .describe = plugin_describe,
};
