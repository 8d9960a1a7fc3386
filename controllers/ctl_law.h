/* ctl_law: the controllers a scenario names with `controller: NAME`, as one table.
 *
 * A control law maps what the vehicle measures and the references (ctl_flight_input) to mass and
 * rotor commands (ctl_flight_output) once per tick T_s.  The simulation allocates its state
 * (state_size bytes, aligned for double) when a run opens, and calls init, reset and step; it
 * knows nothing else of the law.  The built-in laws are the paper's flight controller in its two
 * modes (ctl_flight.c): `mmc` (roll and pitch by the moving masses) and `rotor` (classic
 * differential rotor speeds); their state is a ctl_flight, whose setters the experiments use.
 *
 * A new controller: one file controllers/ctl_NAME.c that defines `const ctl_law ctl_law_NAME`,
 * one row in k_laws of controllers/ctl_law.c (with its extern declaration there), and the file in
 * controllers/CMakeLists.txt.  Pure C, no MuJoCo, no allocation in step. */
#ifndef CTL_LAW_H
#define CTL_LAW_H

#include <stddef.h>

#include "ctl_flight.h"
#include "mmc_params.h"

/* What a law's attitude command u_att is, for the experiments that excite or measure it. */
typedef enum ctl_u_kind {
  CTL_U_MASS_M = 0,      /* a mass position reference, m (both masses of the axis) */
  CTL_U_ROTOR_RAD_S = 1, /* a differential rotor speed, rad/s */
} ctl_u_kind;

/* What the vehicle's mounting takes away (on the gimbal testbed translation and yaw are locked), and
 * whether the scenario asks for position control. */
typedef struct ctl_law_env {
  int height_locked; /* 1: no height loop (the collective stays at hover) */
  int yaw_locked;    /* 1: no yaw loop */
  int position;      /* 1: the scenario flies to positions (x_m, y_m, waypoints): the roll and pitch
                        references come from the horizontal position loop (ctl_position.h) */
} ctl_law_env;

typedef struct ctl_law {
  const char* name;   /* controller: in a scenario, and in the summary */
  const char* desc;   /* one line for --help */
  ctl_u_kind u_kind;  /* the unit of out->u_att and in->u_att_add */
  size_t state_size;  /* bytes of state */
  int flight;         /* 1: the state is a ctl_flight (ctl_flight_set_* apply to it) */
  void (*init)(void* state, const mmc_params* p, const ctl_law_env* env); /* reset included */
  void (*reset)(void* state);                                             /* state cleared, gains kept */
  void (*step)(void* state, const ctl_flight_input* in, ctl_flight_output* out);
  /* A law with a configuration of its own (a user's controller, ctl_plugin.h), NULL for the others:
   * open (before init) takes cfg, the scenario's, and may fail (0, or -1 with err); close (at the
   * end) releases what open took; describe names the instance in messages. */
  int (*open)(void* state, const void* cfg, const mmc_params* p, const ctl_law_env* env, char* err, size_t errsz);
  void (*close)(void* state);
  const char* (*describe)(const void* state);
} ctl_law;

int ctl_law_count(void);
const ctl_law* ctl_law_at(int i);          /* NULL when out of range */
const ctl_law* ctl_law_find(const char* name); /* NULL when unknown */

#endif
