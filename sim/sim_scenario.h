/* sim_scenario: a scenario file (YAML, libcyaml schema) loaded into a typed, validated struct.
 *
 * Format (every number in SI units or degrees, as its key says):
 *
 *   name: flight_steps            # optional; default: the file name without .yaml
 *   kind: flight                  # what is simulated: one of the kinds the loader is given
 *                                 # (exp/exp_kinds.c: flight, frequency_response, gain_ramp, ...)
 *   model: ../models/mmc_quad.xml # MJCF, relative to the scenario file
 *   duration_s: 40                # simulated time
 *   timestep_s: 0.001             # physics step; > 0, <= T_s, T_s an integer multiple of it
 *   integrator: rk4               # optional: euler (MuJoCo's semi-implicit Euler) or rk4 (its
 *                                 # 4th-order Runge-Kutta); default: the model file's <option>
 *   controller: mmc               # a control law of controllers/ctl_law.c: mmc | rotor, or a user's
 *                                 # {plugin: PATH.so, params: {NAME: VALUE}} (ctl_plugin.h)
 *   seed: 1                       # optional, for seeded noise (default 0)
 *   params:                       # optional overrides of canonical parameters (`mmcsim params`)
 *     Kp_in: 0.7
 *   initial:                      # optional initial state (default 0 each)
 *     height_m: 5
 *     roll_deg: 0
 *     pitch_deg: 0
 *     yaw_deg: 0
 *     x_m: 0                      # world position; x_m or y_m here or in the schedule switches
 *     y_m: 0                      # the horizontal position loop on (roll, pitch then its outputs)
 *   schedule:                     # optional reference steps, times strictly increasing
 *     - {t_s: 2, roll_deg: 5}     # absent keys keep the previous reference
 *     - {t_s: 8, roll_deg: 0, pitch_deg: -10}
 *   BLOCK: {...}                  # optional blocks (sim_block): the simulation's own (sensors:, see
 *                                 # sim_sensors.h) and those of the kinds (frequency_response: ...)
 *
 * Before the first schedule entry the references equal the initial state.
 * Numbers are parsed with full strtod end-pointer checks (libcyaml 1.3.1 accepts "3x" as 3), NaN
 * and Inf are rejected, every range is checked, and an error names the file, the line and the
 * field and its allowed range (MMC_ERR_INPUT).
 *
 * Blocks: a block is a YAML mapping of its own (a sim_block: its key, the libcyaml fields of its raw
 * text, its typed configuration with defaults and a converter).  The loader is given the blocks a
 * file may hold (sim_scenario_schema); a block present in the file is converted and checked
 * whatever the kind; sim_scenario_block() returns a block's configuration (its defaults when the
 * file has none).  A new block (a disturbance, a payload) is a sim_block in its own file, added to
 * the schema's list: the loader itself does not change.
 */
#ifndef SIM_SCENARIO_H
#define SIM_SCENARIO_H

#include <cyaml/cyaml.h>
#include <stddef.h>

#include "ctl_law.h"
#include "ctl_plugin.h"
#include "mmc_err.h"
#include "mmc_params.h"
#include "mmc_yaml.h"

enum {
  SIM_PATH_MAX = 1024,
  SIM_NAME_MAX = 128,
  SIM_SCHEDULE_MAX = 256,
  SIM_WAYPOINTS_MAX = 64,
  SIM_BLOCKS_MAX = 16,      /* blocks one schema may name */
  SIM_BLOCK_CFG_MAX = 1024, /* bytes of one block's typed configuration */
  SIM_KIND_NAME_MAX = 32
};

/* Which references a schedule entry sets (bit mask). */
enum { SIM_REF_ROLL = 1, SIM_REF_PITCH = 2, SIM_REF_YAW = 4, SIM_REF_HEIGHT = 8, SIM_REF_X = 16, SIM_REF_Y = 32 };

/* Reference axes, indices into sim_ref_point.ref. */
enum {
  SIM_AXIS_ROLL = 0,
  SIM_AXIS_PITCH = 1,
  SIM_AXIS_YAW = 2,
  SIM_AXIS_HEIGHT = 3,
  SIM_AXIS_X = 4, /* world x position, m (x_m) */
  SIM_AXIS_Y = 5, /* world y position, m (y_m) */
  SIM_AXIS_COUNT = 6
};

/* The models a kind runs on (bit mask). */
enum { SIM_MODEL_FREE = 1, SIM_MODEL_GIMBAL = 2 };

/* One resolved schedule entry: every reference is filled (absent = previous). */
typedef struct sim_ref_point {
  double t_s;                 /* time the references take effect, s */
  double ref[SIM_AXIS_COUNT]; /* roll, pitch, yaw (deg), height, x, y (m) */
  unsigned set_mask;          /* SIM_REF_* keys present in the file */
} sim_ref_point;

/* A landing waypoint descends at most this fast (the touchdown limit is 1 m/s, sim.h). */
#define SIM_LAND_SPEED_MAX_M_S 0.9

/* One waypoint (sim_waypoints.h flies them). */
typedef struct sim_waypoint {
  double pos_m[3];   /* world x, y, height of the vehicle origin, m */
  double yaw_deg;    /* yaw reference there (has_yaw) */
  int has_yaw;
  double speed_m_s;  /* speed of the reference towards it; 0: the parameter v_xy_max */
  double radius_m;   /* reached when the vehicle is this close to it */
  double hold_s;     /* held this long once reached */
  int land;          /* 1: descend to the ground at speed_m_s and stay there */
} sim_waypoint;

struct sim_scenario;

/* A block of a scenario file. */
typedef struct sim_block {
  const char* key;                      /* its YAML key */
  const cyaml_schema_field_t* fields;   /* its mapping's fields (scalars loaded as text) */
  size_t raw_size;                      /* the struct those fields fill */
  size_t cfg_size;                      /* its typed configuration (<= SIM_BLOCK_CFG_MAX) */
  /* Fill cfg with the defaults (may read sc's core fields: controller, seed, ...). */
  void (*defaults)(void* cfg, const struct sim_scenario* sc);
  /* Convert and check raw into cfg (which holds the defaults); 0, or -1 with err "FILE:LINE: ...". */
  int (*convert)(const mmc_yaml_doc* d, const void* raw, void* cfg, const struct sim_scenario* sc, char* err,
                 size_t errsz);
  const char* help;                     /* its format, for --help (lines "  key: {...}  what") */
} sim_block;

/* The initialiser of a block: its key, its fields filling the raw struct raw_type, its configuration
 * cfg_type, its defaults and converter, its help text. */
#define SIM_BLOCK(key_, fields_, raw_type, cfg_type, defaults_, convert_, help_)                             \
  {.key = (key_), .fields = (fields_), .raw_size = sizeof(raw_type), .cfg_size = sizeof(cfg_type),          \
   .defaults = (defaults_), .convert = (convert_), .help = (help_)}

/* A kind a loader accepts: its name, the models it runs on, its block (NULL: none). */
typedef struct sim_kind_decl {
  const char* name;
  unsigned models;         /* SIM_MODEL_* */
  const sim_block* block;  /* the block of that name, or another kind's shared one, or NULL */
} sim_kind_decl;

/* What a scenario file may hold beyond the core fields. */
typedef struct sim_scenario_schema {
  const sim_kind_decl* kinds; /* kind: must be one of these */
  int n_kinds;
  const sim_block* const* blocks; /* besides the simulation's own (sensors); duplicates are ignored */
  int n_blocks;
} sim_scenario_schema;

typedef struct sim_block_slot {
  const sim_block* def;
  int present;                                     /* 1: the file has the block */
  _Alignas(double) unsigned char cfg[SIM_BLOCK_CFG_MAX]; /* its typed configuration */
} sim_block_slot;

/* The physics integrator of a scenario (MuJoCo 2.2.2's mjtIntegrator values where they have one). */
enum {
  SIM_INTEGRATOR_MODEL = -1, /* the model file's <option integrator> */
  SIM_INTEGRATOR_EULER = 0,  /* mjINT_EULER: semi-implicit Euler, joint damping implicit */
  SIM_INTEGRATOR_RK4 = 1,    /* mjINT_RK4: 4th-order Runge-Kutta */
};

/* "euler", "rk4" ("model" for SIM_INTEGRATOR_MODEL). */
const char* sim_integrator_name(int integrator);

typedef struct sim_scenario {
  char path[SIM_PATH_MAX];       /* the scenario file as given */
  char name[SIM_NAME_MAX];       /* scenario name (default out dir out/<name>) */
  char model_path[SIM_PATH_MAX]; /* resolved model path */
  int kind;                      /* index into the schema's kinds */
  char kind_name[SIM_KIND_NAME_MAX];
  unsigned models;               /* the kind's SIM_MODEL_* */
  const ctl_law* controller;     /* the control law */
  ctl_plugin_cfg controller_cfg; /* its configuration when it is a user's (ctl_law_plugin) */
  double duration_s;             /* simulated time, s */
  double timestep_s;             /* physics step, s */
  int timestep_line;             /* its line in the file (for later timing errors), 0 if unknown */
  int integrator;                /* SIM_INTEGRATOR_*: the file's integrator, or the model's */
  unsigned long long seed;       /* noise seed */
  int param_set[64];             /* 1 where params[] overrides parameter i (mmc_param_table order) */
  double param_value[64];        /* the override values */
  double init_height_m;          /* initial height of the vehicle origin, m */
  double init_euler_deg[3];      /* initial roll, pitch, yaw, deg */
  double init_xy_m[2];           /* initial world x, y of the vehicle origin, m */
  int position;                  /* 1: x_m / y_m given: the horizontal position loop flies it */
  int n_schedule;                /* entries in schedule[] */
  sim_ref_point schedule[SIM_SCHEDULE_MAX];
  int n_waypoints;               /* entries in waypoints[] (0: none) */
  sim_waypoint waypoints[SIM_WAYPOINTS_MAX];
  int n_blocks;
  sim_block_slot block[SIM_BLOCKS_MAX];
} sim_scenario;

/* The schedule's key of a reference axis (SIM_AXIS_*: "roll_deg", ..., "height_m"), NULL out of range. */
const char* sim_axis_key(int axis);

/* Load and validate a scenario file against schema.  0, or -1 with e (MMC_ERR_INPUT, "FILE:LINE:
 * field: problem (allowed ...)"; MMC_ERR_IO when the file cannot be read). */
int sim_scenario_load(const char* path, const sim_scenario_schema* schema, sim_scenario* sc, mmc_err* e);

/* A field of a scenario set from outside its file (a sweep's case): a dotted path through the
 * loader's own schema, the core fields, their mappings and lists and the blocks' fields
 * (timestep_s, controller, duration_s, initial.height_m, schedule.1.pitch_deg, params.Kp_in,
 * BLOCK.FIELD), and the text the file would hold there.  The value replaces the file's (a missing
 * mapping or field is added; a list entry must exist) before the scenario is converted, so it is
 * checked like the file's own: the error names the field and its allowed range. */
typedef struct sim_field_set {
  const char* path;
  const char* value;
} sim_field_set;

/* sim_scenario_load with fields set (n_sets of sets; 0: the file as it is).  A path that is not a
 * field of the schema: MMC_ERR_INPUT naming it and what is allowed at that level. */
int sim_scenario_load_set(const char* path, const sim_scenario_schema* schema, const sim_field_set* sets, int n_sets,
                          sim_scenario* sc, mmc_err* e);

/* Check that path names a value field of schema's scenarios (as sim_scenario_load_set would walk it,
 * list indices unchecked).  0, or -1 with err naming the segment and the fields allowed there. */
int sim_scenario_field_check(const sim_scenario_schema* schema, const char* path, char* err, size_t errsz);

/* The configuration of block def: the file's, or its defaults; NULL when def is not in the schema
 * the scenario was loaded with.  *present (when not NULL): 1 if the file has the block. */
const void* sim_scenario_block(const sim_scenario* sc, const sim_block* def, int* present);

/* Apply the scenario's params: overrides to p (values already range-checked). */
void sim_scenario_apply_params(const sim_scenario* sc, mmc_params* p);

/* Check the physics step against the controller period T_s once the parameters are final:
 * 0 < timestep_s <= T_s, T_s an integer multiple of timestep_s (to 1e-9 relative), and
 * duration_s >= T_s.  0, or -1 with e (MMC_ERR_INPUT) naming the file and field. */
int sim_scenario_check_timing(const sim_scenario* sc, double T_s, mmc_err* e);

/* Line (1-based) of "key:" in the scenario file, searched from the line of "under:" when under is
 * not NULL (e.g. key "dl" under "params"); 0 when not found or the file cannot be read again.  For
 * errors found after loading (parameters checked together with the model's and --set's). */
int sim_scenario_key_line(const sim_scenario* sc, const char* under, const char* key);

/* References in force at time t_s (initial state before the first entry). */
void sim_scenario_refs_at(const sim_scenario* sc, double t_s, double ref[SIM_AXIS_COUNT]);

/* The help text of the core format (the lines of `mmcsim run --help`). */
extern const char sim_scenario_help[];

#endif
