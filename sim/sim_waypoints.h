/* sim_waypoints: the reference of a waypoint mission, tick by tick.
 *
 * The reference (a "carrot") moves on the straight line from where it is to the current waypoint,
 * speeding up and slowing down at SIM_WP_ACC_M_S2 to stop on it, at most at the waypoint's speed (speed_m_s, or the default v_xy_max), its vertical part at most vz_max (the
 * height loop's climb-rate bound) and, on a landing waypoint, at the landing speed.  Its velocity is
 * the position loop's feed-forward.  A waypoint is reached when the carrot is on it and the vehicle
 * within radius_m of it; after hold_s there the next one is flown; after the last the reference stays.
 *
 * A landing waypoint (land: true): the carrot descends at speed_m_s (<= 0.9 m/s) towards height_m
 * (where the vehicle stands on the ground) and on below it until the gear touches the ground; from
 * then on the mission is landed: the logged reference is the waypoint, the controller's position
 * reference is the point of touchdown (no tilting against the ground's friction), and the height loop is given a reference SIM_WP_PRESS_M below the ground, so the
 * collective falls to its lower bound and the vehicle stays on its gear (rotors drawn down).
 * Pure C, no allocation. */
#ifndef SIM_WAYPOINTS_H
#define SIM_WAYPOINTS_H

#include "sim_scenario.h"

/* The vertical speed of a mission's reference, m/s: the height loop's climb-rate bound (vz_max of
 * controllers/ctl_flight.c), so the reference never runs away from the vehicle. */
#define SIM_WP_VZ_MAX_M_S 1.0

/* The acceleration of a mission's reference along its line, m/s^2: a tilt of atan(0.5 / g) = 2.9
 * deg, well inside what the position loop follows (its velocity loop crosses over at 0.5 rad/s). */
#define SIM_WP_ACC_M_S2 0.25

/* How far below the ground the height loop is asked to go once landed, m. */
#define SIM_WP_PRESS_M 1.0

typedef struct sim_wp_cfg {
  const sim_waypoint* wp; /* the scenario's */
  int n;
  double T_s;             /* controller tick, s */
  double v_default_m_s;   /* speed where a waypoint gives none (v_xy_max) */
  double vz_max_m_s;      /* the height loop's climb-rate bound */
} sim_wp_cfg;

typedef struct sim_wp {
  sim_wp_cfg cfg;
  int idx;                /* the waypoint flown to (n: done) */
  double carrot_m[3];     /* the reference position, world x, y, height */
  double vel_m_s[3];      /* its velocity this tick */
  double speed_m_s;       /* its speed along the line */
  double acc_m_s2[3];     /* its acceleration this tick (the change of vel_m_s) */
  double yaw_deg;         /* the yaw reference */
  double t_reached_s;     /* when the current waypoint was reached (NaN: not yet) */
  int landed;             /* 1 after a landing waypoint's touchdown */
  int land_idx;           /* that waypoint */
  double t_landed_s;
} sim_wp;

/* Start at the vehicle's initial position and yaw. */
void sim_wp_init(sim_wp* w, const sim_wp_cfg* cfg, const double start_m[3], double yaw_deg);

/* One tick at time t_s: pos_m the vehicle's position, contact 1 when the gear touches the ground.
 * Writes the references to log (ref_m: x, y, height; yaw), those the controller is given (ctl_m:
 * the same until landed) and the horizontal feed-forwards, velocity and acceleration (ff: vx, vy,
 * ax, ay). */
void sim_wp_step(sim_wp* w, double t_s, const double pos_m[3], int contact, double ref_m[3], double* yaw_deg,
                 double ctl_m[3], double ff[4]);

#endif
