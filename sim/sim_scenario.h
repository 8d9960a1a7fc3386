/* sim_scenario: a scenario file (YAML, libcyaml schema) loaded into a typed,
 * validated struct.
 *
 * Format (every number in SI units or degrees, as its key says):
 *
 *   name: flight_steps            # optional; default: the file name without .yaml
 *   kind: flight                  # flight | frequency_response | gain_ramp | critical_gain |
 *                                 # rate_steps | linearize (see run_exp.h) |
 *                                 # gimbal_steps | identify_inertia | identify_servo (run_ident.h)
 *   model: ../models/mmc_quad.xml # MJCF, relative to the scenario file
 *   duration_s: 40                # simulated time
 *   timestep_s: 0.001             # physics step; > 0, <= T_s, T_s an integer multiple of it
 *   controller: mmc               # mmc (roll/pitch by masses) | rotor (classic rotor speeds)
 *   seed: 1                       # optional, for seeded noise (default 0)
 *   params:                       # optional overrides of canonical parameters (`mmcsim params`)
 *     Kp_in: 0.7
 *   initial:                      # optional initial state (default 0 each)
 *     height_m: 5
 *     roll_deg: 0
 *     pitch_deg: 0
 *     yaw_deg: 0
 *   schedule:                     # optional reference steps, times strictly increasing
 *     - {t_s: 2, roll_deg: 5}     # absent keys keep the previous reference
 *     - {t_s: 8, roll_deg: 0, pitch_deg: -10}
 *
 * Before the first schedule entry the references equal the initial state.
 * Numbers are parsed here with full strtod end-pointer checks (libcyaml 1.3.1
 * accepts "3x" as 3), NaN and Inf are rejected, every range is checked, and an
 * error names the file, the line and the field and its allowed range.
 */
#ifndef SIM_SCENARIO_H
#define SIM_SCENARIO_H

#include <stddef.h>

#include "mmc_params.h"
#include "sim_sensors.h" /* [issue 5] */

enum { SIM_PATH_MAX = 1024, SIM_NAME_MAX = 128, SIM_SCHEDULE_MAX = 256 };

/* Scenario kinds.  To add one: an enum value here, a row in k_kinds[] of
 * sim_scenario.c, and (optional) its own YAML block (a struct below, a schema and
 * a converter in sim_scenario.c, named after the kind); cmd_run.c dispatches on it. */
typedef enum sim_kind {
  SIM_KIND_FLIGHT = 0, /* free flight (models/mmc_quad.xml) */
  /* [issue 4: experiments] */
  SIM_KIND_FREQUENCY_RESPONSE, /* sinusoidal excitation in hover, G(jw) and crossover */
  SIM_KIND_GAIN_RAMP,          /* Kp_out ramped until sustained oscillation (Fig. 17) */
  SIM_KIND_CRITICAL_GAIN,      /* fixed-gain runs, bisected stable/unstable */
  SIM_KIND_RATE_STEPS,         /* rate-loop P steps over z_m (Fig. 13) */
  SIM_KIND_LINEARIZE,          /* mjd_transitionFD about hover, pitch input -> rate */
  /* [/issue 4] */
  /* [issue 5: gimbal testbed] models/mmc_gimbal.xml */
  SIM_KIND_GIMBAL_STEPS,       /* flight-like steps on the testbed (Figs. 22, 23) */
  SIM_KIND_IDENTIFY_INERTIA,   /* A12: free rotation, double integrator (62) fit (run_ident.h) */
  SIM_KIND_IDENTIFY_SERVO,     /* A13: mass reference step, PT2S fit */
  /* [/issue 5] */
  SIM_KIND_COUNT
} sim_kind;

/* [issue 4: experiment blocks] optional YAML blocks named after their kind. */
enum { EXP_LIST_MAX = 32 };

/* frequency_response: {axis: pitch, amplitude: 0.005, w_rad_s: [1, 2, 4], settle_s: 6, periods: 3,
 *                      Kp_out: 0.5, refine: 2} */
typedef struct exp_freq_cfg {
  int axis;                        /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double amplitude;                /* excitation of u: m (mmc) or rad/s (rotor) */
  int n_w;                         /* frequencies in w_rad_s[] */
  double w_rad_s[EXP_LIST_MAX]; /* excitation frequencies, rad/s */
  double settle_s;                 /* transient before the DFT window, s */
  int periods;                     /* whole periods in the DFT window */
  int refine;                      /* extra runs at the interpolated crossover (secant steps) */
} exp_freq_cfg;

/* gain_ramp: {axis: pitch, k_start: 1.4, k_step: 1, period_s: 10, ref_deg: 1}
 * critical_gain: {axis: pitch, k_lo: 4, k_hi: 12, rel_tol: 0.01, ref_deg: 1, window_s: 30} */
typedef struct exp_gain_cfg {
  int axis;             /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double k_start;       /* ramp: first Kp_out, 1/s */
  double k_step;        /* ramp: Kp_out added every period_s, 1/s */
  double period_s;      /* ramp: time per gain level, s */
  double ref_deg;       /* small reference step (ramp: sign alternates each level), deg */
  double k_lo, k_hi;    /* bisection bracket of Kp_out, 1/s */
  double rel_tol;       /* bisection stops when (k_hi - k_lo) / k_lo < rel_tol */
  double window_s;      /* critical_gain: length of each fixed-gain run, s */
} exp_gain_cfg;

/* rate_steps: {axis: pitch, Kp_rate: 1.5, rate_deg_s: 5, z_m: [-0.2, 0, 0.2]} */
typedef struct exp_rate_cfg {
  int axis;                        /* SIM_AXIS_ROLL or SIM_AXIS_PITCH */
  double Kp_rate;                  /* rate-loop P gain, m per rad/s */
  double rate_deg_s;               /* rate reference step, deg/s */
  int n_z;                         /* values in z_m[] */
  double z_m[EXP_LIST_MAX];    /* mass-plane heights, m */
} exp_rate_cfg;
/* [/issue 4] */

/* [issue 5: gimbal blocks]
 * sensors: {gyro_noise_rad_s: 0.005, gyro_bias_rad_s: [0, 0, 0], att_noise_rad: 0.0005,
 *           att_bias_rad: [0, 0, 0], vib_gain: 0.002, vib_freq_hz: 25}   (any kind; seeded by seed:)
 * identify: {runs: 4, hold_s: 1, window_s: 0.8, step_m: 0.1}           (identify_inertia / _servo) */
typedef struct exp_ident_scn {
  int runs;        /* identify_inertia: runs per axis */
  double hold_s;   /* masses driven (inertia) or settled (servo) while the vehicle is held, s */
  double window_s; /* fit window, s */
  double step_m;   /* identify_servo: reference step, m */
} exp_ident_scn;
/* [/issue 5] */

typedef enum sim_controller {
  SIM_CTL_MMC = 0,   /* roll/pitch by moving masses */
  SIM_CTL_ROTOR = 1, /* roll/pitch by differential rotor speeds */
} sim_controller;

/* Which references a schedule entry sets (bit mask). */
enum { SIM_REF_ROLL = 1, SIM_REF_PITCH = 2, SIM_REF_YAW = 4, SIM_REF_HEIGHT = 8 };

/* Reference axes, indices into sim_ref_point.ref. */
enum { SIM_AXIS_ROLL = 0, SIM_AXIS_PITCH = 1, SIM_AXIS_YAW = 2, SIM_AXIS_HEIGHT = 3, SIM_AXIS_COUNT = 4 };

/* One resolved schedule entry: every reference is filled (absent = previous). */
typedef struct sim_ref_point {
  double t_s;                 /* time the references take effect, s */
  double ref[SIM_AXIS_COUNT]; /* roll, pitch, yaw (deg), height (m) */
  unsigned set_mask;          /* RUN_REF_* keys present in the file */
} sim_ref_point;

typedef struct sim_scenario {
  char path[SIM_PATH_MAX];       /* the scenario file as given */
  char name[SIM_NAME_MAX];       /* scenario name (default out dir out/<name>) */
  char model_path[SIM_PATH_MAX]; /* resolved model path */
  sim_kind kind;
  sim_controller controller;
  double duration_s;             /* simulated time, s */
  double timestep_s;             /* physics step, s */
  int timestep_line;             /* its line in the file (for later timing errors), 0 if unknown */
  unsigned long long seed;       /* noise seed */
  int param_set[64];             /* 1 where params[] overrides parameter i (mmc_param_table order) */
  double param_value[64];        /* the override values */
  double init_height_m;          /* initial height of the vehicle origin, m */
  double init_euler_deg[3];      /* initial roll, pitch, yaw, deg */
  int n_schedule;                /* entries in schedule[] */
  sim_ref_point schedule[SIM_SCHEDULE_MAX];
  /* [issue 4] experiment blocks (defaults filled when absent) */
  exp_freq_cfg freq;             /* kind frequency_response */
  exp_gain_cfg gain;             /* kinds gain_ramp, critical_gain */
  exp_rate_cfg rate;             /* kind rate_steps */
  /* [/issue 4] */
  /* [issue 5] */
  int sensors_on;                /* 1 if a sensors: block was given (else the truth is measured) */
  sim_sensors_cfg sensors;       /* its values; T_s set at run time, seed = seed: */
  exp_ident_scn ident;           /* identify: block (defaults when absent) */
  /* [/issue 5] */
} sim_scenario;

/* Load and validate a scenario file.  Returns 0, or -1 with a message
 * "FILE:LINE: field: problem (allowed ...)" in err. */
int sim_scenario_load(const char* path, sim_scenario* sc, char* err, size_t errsz);

/* Apply the scenario's params: overrides to p (values already range-checked). */
void sim_scenario_apply_params(const sim_scenario* sc, mmc_params* p);

/* Check the physics step against the controller period T_s once the parameters
 * are final: 0 < timestep_s <= T_s, T_s an integer multiple of timestep_s (to
 * 1e-9 relative).  Returns 0, or -1 with a message naming the file and field. */
int sim_scenario_check_timing(const sim_scenario* sc, double T_s, char* err, size_t errsz);

/* [issue 7] Line (1-based) of "key:" in the scenario file, searched from the
 * line of "under:" when under is not NULL (e.g. key "dl" under "params"); 0 when
 * not found or the file cannot be read again.  For errors found after loading
 * (parameters checked together with the model's and --set's). */
int sim_scenario_key_line(const sim_scenario* sc, const char* under, const char* key);

/* References in force at time t_s (initial state before the first entry). */
void sim_scenario_refs_at(const sim_scenario* sc, double t_s, double ref[SIM_AXIS_COUNT]);

const char* sim_controller_name(sim_controller c);
const char* sim_kind_name(sim_kind k);

#endif
