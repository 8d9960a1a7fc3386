/* sim_check_model: `mmcsim check-model MODEL.xml` (sim/sim_check_model.c).
 *
 * 1. What the plugin needs: body 'vehicle', the four mass bodies and slide joints, rotor sites, the eight
 *    actuators (mmc_vehicle_find: each missing part named), every canonical numeric
 *    (mmc_params_from_model: each missing one named), a valid parameter set that mmc_model_apply takes.
 * 2. Mass properties of the compiled, applied model (masses at mid-arm) against the parameters it
 *    declares (its numerics M, I_xx, I_yy, I_zz, with the overrides applied).
 * 3. Mechanical clearance with libccd (GJK for the yes/no, MPR for the depth): every convex geom of each
 *    mass (box, sphere, capsule, cylinder, ellipsoid) swept over its travel [-dl, +dl] in 1 mm steps
 *    (then bisected to 0.05 mm) against every other convex geom of the model: the hub, the end stops,
 *    engines, rotor discs, landing gear, the other masses at rest, the gimbal frame.  The mass's own arm
 *    and rail are its guides (it rides on them) and are not obstacles.  Reported per mass: the usable
 *    travel in each direction and the part that limits it. */
#ifndef SIM_CHECK_MODEL_H
#define SIM_CHECK_MODEL_H

#include <stddef.h>

#include "mmc_err.h"
#include "mmc_params.h"
#include "sim_setup.h"

typedef struct sim_check_travel {
  double lo_m, hi_m;       /* usable displacement range (lo <= 0 <= hi), m */
  char lo_by[64], hi_by[64]; /* the geom that stops it ("" if the full travel is clear) */
  double lo_depth_m, hi_depth_m; /* MPR penetration at the full travel (0 if clear) */
  int blocked_at_rest;     /* 1 if the mass already touches something at mid-arm */
  char rest_by[64];
} sim_check_travel;

typedef struct sim_check_model_result {
  char problems[2048];     /* missing parts etc., one per line ("" if none) */
  int n_problems;
  int parts_ok;            /* 1 if the plugin's needs are met and the parameters apply */
  mmc_params p;            /* the model's parameters (valid when parts_ok) */
  double mass_kg;          /* total vehicle mass */
  double inertia_kgm2[3];  /* overall I_xx, I_yy, I_zz about the system CoG, masses at mid-arm */
  double cog_b_m[3];       /* system CoG in the body frame (origin: rigid body's CoG) */
  int is_gimbal;
  int n_convex;            /* convex geoms considered */
  sim_check_travel travel[4];
  double dl_m;
  int travel_reduced;      /* 1 if any mass loses travel */
} sim_check_model_result;

/* ov: overrides applied after the model's numerics and validated (sim_params_resolve, as every run).
 * Returns 0 when the checks could run (see r->parts_ok and r->travel_reduced), -1 with e when the
 * model cannot be loaded at all or an override breaks a rule (MMC_ERR_INPUT). */
int sim_check_model(const char* path, const sim_overrides* ov, sim_check_model_result* r, mmc_err* e);

#endif
