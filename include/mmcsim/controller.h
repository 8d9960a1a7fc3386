/* mmcsim/controller.h: the C ABI of a user's controller, loaded by mmcsim from a shared object that a
 * scenario names,
 *
 *   controller: {plugin: build/libmy_ctl.so, params: {omega_n_rad_s: 2.0, zeta: 0.7}}
 *
 * (the path relative to the scenario file), or given to the library in process
 * (mmcsim_open_controller in mmcsim/mmcsim.h: a program's or Python's own controller).
 *
 * The shared object exports one function, MMCSIM_CONTROLLER_SYMBOL:
 *
 *   const mmcsim_controller* mmcsim_controller_get(void);
 *
 * returning a table with abi_version = MMCSIM_CONTROLLER_ABI_VERSION (checked when the scenario is
 * loaded: a table of another version is refused, naming both) and the functions below.  Every tick
 * (T_s, the scenario's controller period) mmcsim calls update with the vehicle's state and the
 * references of that tick; the commands it returns are held for T_s (zero-order hold).  The
 * commands a controller does not claim (outputs) come from the built-in `mmc` controller run beside
 * it: an attitude controller alone leaves the rotor speeds (height and yaw) to it.  A non-finite
 * command stops the run ("controller NAME (PATH): non-finite ..."), the log keeping every tick
 * before it.
 *
 * Conventions: SI units, angles in radians; body rates in the body frame, positions and velocities in
 * the world frame (z up); masses x1, y2, x3, y4 (displacement from mid-arm along arms +x, +y, -x, -y),
 * rotors 1..4 on those arms (docs/MODEL.md).  Positive pitch moment needs x1 = x3 > 0, positive roll
 * moment y2 = y4 < 0.  The inputs are the truth, or the sensors' measurements where the scenario has
 * a sensors: block (euler_rad, rate_b_rad_s, pos_w_m[2], vel_w_m_s[2]).
 * Threads: one instance (one init's state) is used by one simulation; distinct simulations may run
 * in parallel, so a controller keeps its state in what init returns, not in globals.
 */
#ifndef MMCSIM_CONTROLLER_H
#define MMCSIM_CONTROLLER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MMCSIM_CONTROLLER_ABI_VERSION 1
#define MMCSIM_CONTROLLER_SYMBOL "mmcsim_controller_get"

/* What update writes (mmcsim_controller.outputs, bit mask). */
enum { MMCSIM_CTL_MASSES = 1, MMCSIM_CTL_ROTORS = 2 };

/* A named number: a vehicle parameter (the canonical names of `mmcsim params`) or one of the
 * scenario's controller params. */
typedef struct mmcsim_ctl_param {
  const char* name;
  double value;
} mmcsim_ctl_param;

/* What init gets; valid during init only (copy what is needed). */
typedef struct mmcsim_ctl_config {
  double T_s;                       /* controller period, s */
  const mmcsim_ctl_param* vehicle;  /* the run's parameters (Table 1 names: m, M, I_yy, z_m, dl, ...) */
  int n_vehicle;
  const mmcsim_ctl_param* params;   /* the scenario's controller params: {...}, in file order */
  int n_params;
  int height_locked, yaw_locked;    /* 1 on the gimbal testbed: no height or yaw to control */
} mmcsim_ctl_config;

typedef struct mmcsim_ctl_input {
  double t_s;                /* time of this tick, s */
  double euler_rad[3];       /* roll, pitch, yaw (ZYX) */
  double rate_b_rad_s[3];    /* body rates p, q, r */
  double pos_w_m[3];         /* vehicle origin, world */
  double vel_w_m_s[3];
  double mass_pos_m[4];      /* x1, y2, x3, y4 */
  double omega_rad_s[4];     /* rotor speeds */
  double ref_euler_rad[3];   /* roll, pitch, yaw references */
  double ref_height_m;
} mmcsim_ctl_input;

typedef struct mmcsim_ctl_output {
  double mass_ref_m[4];      /* x1, y2, x3, y4 position references (the servos follow them), m */
  double omega_ref_rad_s[4]; /* rotor speed references, rad/s */
  double rate_ref_rad_s[2];  /* optional, for the log (p_ref_deg_s, q_ref_deg_s); 0 by default */
} mmcsim_ctl_output;

typedef struct mmcsim_controller {
  int abi_version;           /* MMCSIM_CONTROLLER_ABI_VERSION */
  const char* name;          /* for messages and the summary */
  unsigned outputs;          /* MMCSIM_CTL_MASSES | MMCSIM_CTL_ROTORS: what update writes */
  /* A new instance for one simulation: its state, or NULL with err filled (a parameter missing or out
   * of range: "params.zeta = -1 must be > 0"); user is the pointer given to mmcsim_open_controller
   * (NULL for a plugin). */
  void* (*init)(const mmcsim_ctl_config* cfg, void* user, char* err, size_t errsz);
  void (*reset)(void* state);  /* back to the state of t = 0 (integrators, filters) */
  /* One tick: out holds zeros on entry. */
  void (*update)(void* state, const mmcsim_ctl_input* in, mmcsim_ctl_output* out);
  void (*destroy)(void* state); /* may be NULL */
} mmcsim_controller;

typedef const mmcsim_controller* (*mmcsim_controller_get_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
