/* ctl_plugin: a user's controller (the C ABI of include/mmcsim/controller.h) as a control law.
 *
 * A scenario's `controller: {plugin: PATH.so, params: {NAME: VALUE, ...}}` becomes a ctl_plugin_cfg
 * (sim_scenario.c); ctl_plugin_check, at load, opens the file, finds MMCSIM_CONTROLLER_SYMBOL and
 * checks the table's ABI version, so that a bad plugin is an input error before anything runs.
 * The law (ctl_law_plugin) opens the file again for each simulation (dlopen counts references),
 * calls the table's init with the run's parameters and the scenario's params, and every tick update;
 * the commands the table does not claim (outputs) are those of the built-in `mmc` flight
 * controller, which runs beside it.  A table given in process (api, from mmcsim_open_controller)
 * takes the place of the file. */
#ifndef CTL_PLUGIN_H
#define CTL_PLUGIN_H

#include <stddef.h>

#include "ctl_law.h"
#include "mmcsim/controller.h"

enum { CTL_PLUGIN_PATH_MAX = 1024, CTL_PLUGIN_PARAMS_MAX = 32, CTL_PLUGIN_NAME_MAX = 64 };

typedef struct ctl_plugin_cfg {
  char path[CTL_PLUGIN_PATH_MAX];          /* the shared object; "" when api is given */
  const mmcsim_controller* api;            /* a table in process, or NULL */
  void* user;                              /* passed to api->init */
  int n_params;
  char param_name[CTL_PLUGIN_PARAMS_MAX][CTL_PLUGIN_NAME_MAX];
  double param_value[CTL_PLUGIN_PARAMS_MAX];
} ctl_plugin_cfg;

/* Open path, find its table, check the version and the functions, close it again.  0, or -1 with
 * err: "cannot load: REASON", "no function mmcsim_controller_get (...)", "ABI version 2, this
 * mmcsim takes 1", "init, reset or update missing". */
int ctl_plugin_check(const char* path, char* err, size_t errsz);
/* The same checks on a table (api given in process). */
int ctl_plugin_check_api(const mmcsim_controller* api, char* err, size_t errsz);

extern const ctl_law ctl_law_plugin;

#endif
