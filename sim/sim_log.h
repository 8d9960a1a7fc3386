/* sim_log: the simulation log, one row per controller tick.
 *
 * One list (SIM_LOG_FIELDS) generates the row struct, the CSV header, the row
 * writer and the column help text, so they cannot drift.  The log is written to
 * DIR/.log.csv.incomplete-PID (util/mmc_fs.h: created exclusively, never through a link) and
 * renamed to DIR/log.csv when closed.  The file is plain CSV: one header line, then one line of
 * numbers per tick, nothing else (no comment lines: pandas.read_csv, numpy.loadtxt(skiprows=1) and
 * gnuplot read it as it is).  How and when a run ended (ok, diverged, crashed, interrupted by a
 * signal) is in summary.json ("status", "t_end_s", "stopped") and the exit code, not in the log; an
 * early stop keeps every row written so far.  A row that cannot be written (disk full) ends the
 * run: the log is removed and sim_log_error says why, which file, and how many bytes had been
 * written.
 *
 * THE TABLE OF COLUMNS: SIM_LOG_FIELDS, one line a column, X(name, unit, meaning, value), in the
 * order of the CSV.  The name carries the unit (SI, or degrees for reading: the simulation's own
 * state is in radians).  value is the expression that fills the column at each tick, evaluated in
 * sim.c (fill_row) with, in scope:
 *   t     the tick's time, s
 *   st    const mmc_state*: the true state read at the tick (plugin/mmc_plugin.h)
 *   ref   const double*: the references in force, SIM_AXIS_* (deg, m; sim_scenario.h)
 *   out   const ctl_flight_output*: what the control law computed (controllers/ctl_flight.h)
 *   s     const sim*: the simulation (its model m, data d, parameters p)
 * A new column is one line here (say X(wind_x_m_s, "m/s", "wind, world x", s->m->opt.wind[0])):
 * the row struct, the header, the writer, the library's getter, --help and the docs' list follow.
 * Frames (docs/MODEL.md sections 1, 8): world z up; body x along arm 1, y along arm 2, z up; masses x1, y2, x3, y4 are the slide displacements of masses 1..4 from mid-arm (body frame), rotors
 * 1..4 as in MODEL.md section 1. */
#ifndef SIM_LOG_H
#define SIM_LOG_H

#include <stddef.h>
#include <stdio.h>

#include "mmc_fs.h"

#define SIM_LOG_FIELDS(X)                                                                                   \
  X(t_s, "s", "time", t)                                                                                    \
  X(roll_deg, "deg", "roll phi (ZYX Euler)", st->euler_rad[0] * MMC_DEG_PER_RAD)                            \
  X(pitch_deg, "deg", "pitch theta", st->euler_rad[1] * MMC_DEG_PER_RAD)                                    \
  X(yaw_deg, "deg", "yaw psi", st->euler_rad[2] * MMC_DEG_PER_RAD)                                          \
  X(quat_w, "1", "attitude quaternion body to world, w", st->quat_w[0])                                     \
  X(quat_x, "1", "attitude quaternion, x", st->quat_w[1])                                                   \
  X(quat_y, "1", "attitude quaternion, y", st->quat_w[2])                                                   \
  X(quat_z, "1", "attitude quaternion, z", st->quat_w[3])                                                   \
  X(p_deg_s, "deg/s", "body roll rate", st->rate_b_rad_s[0] * MMC_DEG_PER_RAD)                              \
  X(q_deg_s, "deg/s", "body pitch rate", st->rate_b_rad_s[1] * MMC_DEG_PER_RAD)                             \
  X(r_deg_s, "deg/s", "body yaw rate", st->rate_b_rad_s[2] * MMC_DEG_PER_RAD)                               \
  X(roll_ref_deg, "deg", "roll reference (the position loop's output when it flies)",                       \
    s->sc->position ? out->euler_ref_rad[0] * MMC_DEG_PER_RAD : ref[SIM_AXIS_ROLL])                         \
  X(pitch_ref_deg, "deg", "pitch reference",                                                                \
    s->sc->position ? out->euler_ref_rad[1] * MMC_DEG_PER_RAD : ref[SIM_AXIS_PITCH])                        \
  X(yaw_ref_deg, "deg", "yaw reference", ref[SIM_AXIS_YAW])                                                 \
  X(height_ref_m, "m", "height reference", ref[SIM_AXIS_HEIGHT])                                            \
  X(x_ref_m, "m", "position reference, world x (x_m)", ref[SIM_AXIS_X])                                     \
  X(y_ref_m, "m", "position reference, world y (y_m)", ref[SIM_AXIS_Y])                                     \
  X(vel_x_ref_m_s, "m/s", "velocity reference of the position loop, world x (0 when off)", out->vel_ref_xy_m_s[0]) \
  X(vel_y_ref_m_s, "m/s", "velocity reference of the position loop, world y", out->vel_ref_xy_m_s[1])       \
  X(p_ref_deg_s, "deg/s", "roll rate reference (angle loop output)", out->rate_ref_rad_s[0] * MMC_DEG_PER_RAD) \
  X(q_ref_deg_s, "deg/s", "pitch rate reference", out->rate_ref_rad_s[1] * MMC_DEG_PER_RAD)                 \
  X(pos_x_m, "m", "vehicle origin position, world x", st->pos_w_m[0])                                       \
  X(pos_y_m, "m", "vehicle origin position, world y", st->pos_w_m[1])                                       \
  X(pos_z_m, "m", "vehicle origin position, world z (height)", st->pos_w_m[2])                              \
  X(vel_x_m_s, "m/s", "vehicle origin velocity, world x", st->vel_w_m_s[0])                                 \
  X(vel_y_m_s, "m/s", "vehicle origin velocity, world y", st->vel_w_m_s[1])                                 \
  X(vel_z_m_s, "m/s", "climb rate, world z", st->vel_w_m_s[2])                                              \
  X(mass1_m, "m", "mass 1 displacement x1 (arm +x)", st->mass_pos_m[0])                                     \
  X(mass2_m, "m", "mass 2 displacement y2 (arm +y)", st->mass_pos_m[1])                                     \
  X(mass3_m, "m", "mass 3 displacement x3 (arm -x)", st->mass_pos_m[2])                                     \
  X(mass4_m, "m", "mass 4 displacement y4 (arm -y)", st->mass_pos_m[3])                                     \
  X(mass1_vel_m_s, "m/s", "mass 1 slide velocity", st->mass_vel_m_s[0])                                     \
  X(mass2_vel_m_s, "m/s", "mass 2 slide velocity", st->mass_vel_m_s[1])                                     \
  X(mass3_vel_m_s, "m/s", "mass 3 slide velocity", st->mass_vel_m_s[2])                                     \
  X(mass4_vel_m_s, "m/s", "mass 4 slide velocity", st->mass_vel_m_s[3])                                     \
  X(mass1_ref_m, "m", "mass 1 position reference", out->mass_ref_m[0])                                      \
  X(mass2_ref_m, "m", "mass 2 position reference", out->mass_ref_m[1])                                      \
  X(mass3_ref_m, "m", "mass 3 position reference", out->mass_ref_m[2])                                      \
  X(mass4_ref_m, "m", "mass 4 position reference", out->mass_ref_m[3])                                      \
  X(omega1_rad_s, "rad/s", "rotor 1 speed", st->omega_rad_s[0])                                             \
  X(omega2_rad_s, "rad/s", "rotor 2 speed", st->omega_rad_s[1])                                             \
  X(omega3_rad_s, "rad/s", "rotor 3 speed", st->omega_rad_s[2])                                             \
  X(omega4_rad_s, "rad/s", "rotor 4 speed", st->omega_rad_s[3])                                             \
  X(omega1_ref_rad_s, "rad/s", "rotor 1 speed reference", out->omega_ref_rad_s[0])                          \
  X(omega2_ref_rad_s, "rad/s", "rotor 2 speed reference", out->omega_ref_rad_s[1])                          \
  X(omega3_ref_rad_s, "rad/s", "rotor 3 speed reference", out->omega_ref_rad_s[2])                          \
  X(omega4_ref_rad_s, "rad/s", "rotor 4 speed reference", out->omega_ref_rad_s[3])                          \
  X(thrust1_n, "N", "rotor 1 thrust b_f Omega^2", st->thrust_n[0])                                          \
  X(thrust2_n, "N", "rotor 2 thrust", st->thrust_n[1])                                                      \
  X(thrust3_n, "N", "rotor 3 thrust", st->thrust_n[2])                                                      \
  X(thrust4_n, "N", "rotor 4 thrust", st->thrust_n[3]) \
  X(wind_x_m_s, "m/s", "air velocity at the vehicle, world x (steady, gusts, turbulence)", s->loads->air_w_m_s[0]) \
  X(wind_y_m_s, "m/s", "air velocity, world y", s->loads->air_w_m_s[1])                                      \
  X(wind_z_m_s, "m/s", "air velocity, world z", s->loads->air_w_m_s[2])                                      \
  X(aero_fx_n, "N", "MuJoCo's fluid (drag) force on the vehicle, world x", sim_fluid_force_w(s, 0))          \
  X(aero_fy_n, "N", "fluid force, world y", sim_fluid_force_w(s, 1))                                         \
  X(aero_fz_n, "N", "fluid force, world z", sim_fluid_force_w(s, 2))                                         \
  X(ext_fx_n, "N", "external force at the rigid body's CoG (rotor drag, pulses), world x", s->loads->force_w_n[0]) \
  X(ext_fy_n, "N", "external force, world y", s->loads->force_w_n[1])                                        \
  X(ext_fz_n, "N", "external force, world z", s->loads->force_w_n[2])                                        \
  X(ext_mx_nm, "N m", "external moment about the rigid body's CoG, world x", s->loads->torque_w_nm[0])       \
  X(ext_my_nm, "N m", "external moment, world y", s->loads->torque_w_nm[1])                                  \
  X(ext_mz_nm, "N m", "external moment, world z", s->loads->torque_w_nm[2])                                  \
  X(payload_kg, "kg", "payload carried", s->loads->payload_kg)

typedef struct sim_log_row {
#define SIM_LOG_X(name, unit, desc, value) double name; /* unit, desc */
  SIM_LOG_FIELDS(SIM_LOG_X)
#undef SIM_LOG_X
} sim_log_row;

/* Column count and per-column name / unit / meaning / offset in sim_log_row. */
typedef struct sim_log_column {
  const char* name;
  const char* unit;
  const char* desc;
  size_t offset;
} sim_log_column;

int sim_log_column_count(void);
const sim_log_column* sim_log_columns(void);

/* Index of a column by name, or -1. */
int sim_log_column_find(const char* name);

/* Value of column i of a row. */
double sim_log_get(const sim_log_row* row, int column);

/* CSV header line (names joined by ',', with '\n'); row as CSV with '\n'
 * (9 significant digits, like %.9g). Return the fprintf result. */
int sim_log_write_header(FILE* f);
int sim_log_write_row(FILE* f, const sim_log_row* row);

/* One value as the row writer prints it: 9 significant digits like "%.9g"
 * (buf >= 32 bytes); returns the length. */
int sim_log_format_g9(char* buf, double v);

/* The log file: opened in dir as a temporary, renamed into place on close. */
typedef struct sim_log {
  mmc_fs_file file; /* file.f open on file.tmp = DIR/.log.csv.incomplete-PID, renamed to file.path = DIR/log.csv */
  long rows;        /* rows written */
  char buf[1 << 16];     /* stdio buffer, so writing a row never allocates */
} sim_log;

/* Create dir and its parents if needed (mmc_fs_mkdir_p), open the
 * temporary file and write the header.  Returns 0 or -1 with err. */
int sim_log_open(sim_log* log, const char* dir, char* err, size_t errsz);
int sim_log_append(sim_log* log, const sim_log_row* row);
/* Flush, close and rename into place.  Returns 0 or -1 with err. */
int sim_log_close(sim_log* log, char* err, size_t errsz);

/* Close and remove the temporary without renaming it into place (a run that failed: no log is left). */
void sim_log_abort(sim_log* log);

/* Why a row could not be written (after sim_log_append failed; also after sim_log_abort): "error
 * writing 'DIR/log.csv': REASON (after N bytes; ...)".  Returns buf. */
const char* sim_log_error(const sim_log* log, char* buf, size_t n);

#endif
