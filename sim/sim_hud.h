/* sim_hud: the head-up display of a simulation, as text: time, the Euler angles and height with
 * their references, the mass positions against their stops, the rotor speeds.  Drawn over
 * rendered frames and videos (sim_frames.h, --hud) and over the viewer's window (view/view.c).
 *
 * Two columns, one line each (MuJoCo's mjr_overlay takes the labels and the values as two texts):
 * the state is read from d's kinematics (an after-kinematics hook: the state at the tick's time),
 * the references are those in force at the tick before (sim_last_row). */
#ifndef SIM_HUD_H
#define SIM_HUD_H

#include <stddef.h>

#include "sim.h"

enum { SIM_HUD_TEXT_MAX = 1024 };

typedef struct sim_hud {
  char labels[SIM_HUD_TEXT_MAX]; /* "time\nroll\n..." */
  char values[SIM_HUD_TEXT_MAX]; /* "12.34 s\n+4.98 deg (ref +5.00)\n..." */
} sim_hud;

/* The HUD of s now; status (NULL: none) adds a last line "status". */
void sim_hud_make(sim_hud* h, const sim* s, const char* status);

#endif
