/* sim_servo: the PID mass servo's held terms (plugin/mmc_servo.h, servo_law 1) in a run.
 *
 * With servo_law 1 sim_open attaches one substep hook (after the engine's): before each physics step
 * it advances the integral of servo j, d->userdata[j], by mmc_servo_integrate with the step's
 * reference d->ctrl and the mass's position, the discrete integrator of the authors' Gazebo servo
 * (ros_control's PID at the physics rate), and sets the D's reference kick d->userdata[4 + j] =
 * mmc_servo_d_kick(reference, previous step's reference d->userdata[8 + j], h) (control_toolbox's
 * differenced error: nonzero only in the step after a reference change); the plugin's force reads
 * both through the step.  At reset all twelve are 0 (masses and references at rest).  With the PT2S
 * (servo_law 0, the default) nothing is attached.  sim_open_bare's identifications do not attach it
 * either (their servo would be the PID without its integral and kick: the identify_servo kind refuses
 * servo_law 1). */
#ifndef SIM_SERVO_H
#define SIM_SERVO_H

#include "mmc_err.h"

struct sim;

/* Nothing with the PT2S; else the hook.  MMC_ERR_NOMEM. */
int sim_servo_attach(struct sim* s, mmc_err* e);

#endif
