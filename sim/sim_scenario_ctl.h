/* sim_scenario_ctl: the scenario file's controller field, inside sim/ (sim_scenario.c is its only user).
 * controller: a name of the table of control laws, or {plugin: PATH.so, params: {NAME: VALUE}}. libcyaml
 * has no "either", so this one field is read from the text with libyaml, after libcyaml has checked the
 * file's syntax and keys. */
#ifndef SIM_SCENARIO_CTL_H
#define SIM_SCENARIO_CTL_H

#include <stddef.h>

#include "mmc_yaml.h"
#include "sim_scenario.h"

/* sc->controller and sc->controller_cfg from doc's text, or from set (a value given from outside the
 * file, a name or the mapping in flow style) when set is not NULL.  0, or -1 with err ("PATH:LINE: ..."). */
int sim_scenario_parse_controller(const mmc_yaml_doc* doc, const char* set, sim_scenario* sc, char* err,
                                  size_t errsz);

/* out = model, relative to the scenario file's directory unless absolute. */
void sim_scenario_resolve_path(const char* scenario_path, const char* model, char* out, size_t outsz);

#endif
