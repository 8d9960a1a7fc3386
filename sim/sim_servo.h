/* sim_servo: the PID mass servo's integrals (plugin/mmc_servo.h, servo_law 1) in a run.
 *
 * With servo_law 1 sim_open attaches one substep hook (after the engine's): before each physics step
 * it advances the integral of servo j, d->userdata[j], by mmc_servo_integrate with the step's
 * reference d->ctrl and the mass's position, the discrete integrator of the authors' Gazebo servo
 * (ros_control's PID at the physics rate); the plugin's force reads it through the step.  At reset the
 * integrals are 0.  With the PT2S (servo_law 0, the default) nothing is attached.  sim_open_bare's
 * identifications do not attach it either (their servo is then the PID without its integral). */
#ifndef SIM_SERVO_H
#define SIM_SERVO_H

#include "mmc_err.h"

struct sim;

/* Nothing with the PT2S; else the hook.  MMC_ERR_NOMEM. */
int sim_servo_attach(struct sim* s, mmc_err* e);

#endif
