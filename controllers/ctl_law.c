#include "ctl_law.h"

#include <string.h>

extern const ctl_law ctl_law_mmc;   /* ctl_flight.c */
extern const ctl_law ctl_law_rotor; /* ctl_flight.c */
extern const ctl_law ctl_law_hybrid; /* ctl_flight.c */
extern const ctl_law ctl_law_adaptive; /* ctl_flight.c */

/* The table: a scenario's controller: names one of these (the first is the default of --help). */
static const ctl_law* const k_laws[] = {
    &ctl_law_mmc,
    &ctl_law_rotor,
    &ctl_law_hybrid,
    &ctl_law_adaptive,
};

int ctl_law_count(void) { return (int)(sizeof k_laws / sizeof k_laws[0]); }

const ctl_law* ctl_law_at(int i) { return i >= 0 && i < ctl_law_count() ? k_laws[i] : NULL; }

const ctl_law* ctl_law_find(const char* name) {
  for (int i = 0; name && i < ctl_law_count(); i++)
    if (!strcmp(k_laws[i]->name, name)) return k_laws[i];
  return NULL;
}
