#include "sim_modules.h"

#include <stddef.h>

extern const sim_module sim_module_sensors; /* sim_sensors.c */
extern const sim_module sim_module_wind;    /* sim_wind.c */
extern const sim_module sim_module_forces;  /* sim_forces.c */
extern const sim_module sim_module_payload; /* sim_payload.c */

/* The modules, in the order they are attached (and their hooks run). */
static const sim_module* const k_modules[] = {
    &sim_module_sensors,
    &sim_module_wind,
    &sim_module_forces,
    &sim_module_payload,
};

int sim_module_count(void) { return (int)(sizeof k_modules / sizeof k_modules[0]); }

const sim_module* sim_module_at(int i) { return i >= 0 && i < sim_module_count() ? k_modules[i] : NULL; }
