/* The gimbal testbed model (models/mmc_gimbal.xml) and the vehicle it shares with free flight.
 *
 *  1. Both top-level models include ONE vehicle: a copy of models/ with one vehicle parameter (m) and
 *     one vehicle geometry literal (the hub radius) changed shows the change in both compiled models.
 *  2. Same vehicle numerics in both models; testbed-only numerics differ as documented.
 *  3. The joints: two hinges, no free joint; the hinge angles are the ZYX Euler pitch and roll.
 *  4. Rotors produce no thrust on the testbed (thrust_scale 0): a rotor speed differential that pitches
 *     the vehicle with thrust_scale 1 leaves it still with 0.
 *  5. Physics about the rotation point: masses 1, 3 held at +dl, released from level: the angular
 *     acceleration is the gravity moment 2 m g dl over the inertia about the axis (mj_fullM's diagonal,
 *     which we also derive by hand); an offset x_b adds m_b g x_b; z_b adds m_b g z_b theta.
 *  6. Friction and damping reach the hinges; dry friction larger than the moment holds the vehicle.
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "plugin_test_util.h"
#include "test_util.h"

static int copy_file(const char* from, const char* to, const char* find, const char* repl) {
  FILE* f = fopen(from, "rb");
  if (!f) return -1;
  static char buf[1 << 16];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  FILE* g = fopen(to, "wb");
  if (!g) return -1;
  char* at = find ? strstr(buf, find) : NULL;
  if (find && !at) {
    fclose(g);
    return -1;
  }
  if (at) {
    fwrite(buf, 1, (size_t)(at - buf), g);
    fputs(repl, g);
    fputs(at + strlen(find), g);
  } else {
    fputs(buf, g);
  }
  fclose(g);
  return 0;
}

static mjModel* load_abs(const char* path) {
  char err[1024] = "";
  mjModel* m = mj_loadXML(path, NULL, err, sizeof err);
  if (!m || err[0]) {
    fprintf(stderr, "load %s: %s\n", path, err);
    exit(2);
  }
  return m;
}

static void test_shared_vehicle(void) {
  char dir[] = "/tmp/mmc_gimbal_test_XXXXXX";
  if (!mkdtemp(dir)) exit(2);
  const char* files[5] = {"mmc_quad.xml", "mmc_gimbal.xml", "vehicle_params.xml", "vehicle_body.xml", "vehicle_defs.xml"};
  char from[1200], to[1200];
  for (int i = 0; i < 5; i++) {
    snprintf(from, sizeof from, "%s/models/%s", MMC_SOURCE_DIR, files[i]);
    snprintf(to, sizeof to, "%s/%s", dir, files[i]);
    const char* find = NULL;
    const char* repl = NULL;
    if (i == 2) find = "<numeric name=\"m\" data=\"1.0\"/>", repl = "<numeric name=\"m\" data=\"1.5\"/>";
    if (i == 3) find = "name=\"hub\" class=\"mmc_visual\" type=\"cylinder\" size=\"0.125 0.05\"",
                repl = "name=\"hub\" class=\"mmc_visual\" type=\"cylinder\" size=\"0.19 0.05\"";
    CHECK(copy_file(from, to, find, repl) == 0);
  }
  for (int i = 0; i < 2; i++) {
    snprintf(to, sizeof to, "%s/%s", dir, files[i]);
    mjModel* m = load_abs(to);
    mmc_params p;
    mmc_vehicle v;
    mmc_plugin* pl = pt_setup(m, &p, &v);
    CHECK(p.m == 1.5); /* the edited numeric of the shared vehicle_params.xml */
    CHECK(m->body_mass[v.body_mass[0]] == 1.5);
    CHECK(m->body_mass[v.body] == p.M - 4 * 1.5);
    int hub = mj_name2id(m, mjOBJ_GEOM, "hub");
    CHECK(hub >= 0 && m->geom_size[3 * hub] == 0.19); /* the edited literal of the shared vehicle_body.xml */
    mmc_plugin_detach(pl);
    mj_deleteModel(m);
    unlink(to);
  }
  for (int i = 2; i < 5; i++) {
    snprintf(to, sizeof to, "%s/%s", dir, files[i]);
    unlink(to);
  }
  rmdir(dir);
}

static void test_numerics(void) {
  mjModel* q = pt_load_or_die("models/mmc_quad.xml");
  mjModel* g = pt_load_or_die("models/mmc_gimbal.xml");
  mmc_params pq, pg;
  pt_read_params_or_die(q, &pq);
  pt_read_params_or_die(g, &pg);
  const char* own[] = {"Ki_out", "T_f", "thrust_scale"};
  for (int i = 0; i < mmc_param_count(); i++) {
    const char* n = mmc_param_table()[i].name;
    int testbed = 0;
    for (int k = 0; k < 3; k++) testbed |= !strcmp(n, own[k]);
    if (!testbed && mmc_param_get(&pq, i) != mmc_param_get(&pg, i)) {
      fprintf(stderr, "parameter %s differs: %g vs %g\n", n, mmc_param_get(&pq, i), mmc_param_get(&pg, i));
      CHECK(0);
    }
  }
  /* Table 1 / MODEL.md section 5: the testbed runs PI (Ki_out = 1) with the rate low-pass T_f = 0.02 s */
  CHECK(pg.Ki_out == 1.0 && pg.T_f == 0.02 && pg.thrust_scale == 0.0);
  CHECK(pq.Ki_out == 0.0 && pq.T_f == 0.0 && pq.thrust_scale == 1.0);
  mmc_gimbal gb;
  CHECK(mmc_gimbal_find(g, &gb) == 0);
  CHECK(mmc_gimbal_find(q, &gb) == -1);
  mj_deleteModel(q);
  mj_deleteModel(g);
}

/* Hinge angles are the Euler angles; the vehicle origin stays at the rotation point (x_b = ... = 0). */
static void test_joints(void) {
  pt_rig r;
  mmc_gimbal gb;
  pt_rig_open(&r, "models/mmc_gimbal.xml");
  CHECK(r.v.jnt_free == -1);
  CHECK(mmc_gimbal_find(r.m, &gb) == 0);
  CHECK(r.m->nv == 6); /* two hinges + four slides: yaw and translation locked */
  r.d->qpos[gb.qpos_pitch] = 0.3;
  r.d->qpos[gb.qpos_roll] = -0.2;
  mj_forward(r.m, r.d);
  mmc_state s;
  mmc_state_read(r.m, r.d, &r.v, &r.p, &s);
  CHECK_NEAR(s.euler_rad[0], -0.2, 1e-12); /* exact by construction: R = R_y(theta) R_x(phi) */
  CHECK_NEAR(s.euler_rad[1], 0.3, 1e-12);
  CHECK_NEAR(s.euler_rad[2], 0.0, 1e-12);
  const double* pivot = r.d->xpos + 3 * gb.body_ring;
  for (int k = 0; k < 3; k++) CHECK_NEAR(r.d->xpos[3 * r.v.body + k], pivot[k], 1e-12);
  pt_rig_close(&r);
}

/* Pitch after 0.5 s with rotor 3 faster than rotor 1 by 100 rad/s, masses centred. */
static double pitch_from_rotors(double thrust_scale) {
  pt_rig r;
  pt_rig_load(&r, "models/mmc_gimbal.xml");
  r.p.thrust_scale = thrust_scale;
  pt_rig_attach(&r);
  double w = mmc_params_hover_omega(&r.p);
  mmc_state_set_rotors(r.d, &r.v, w);
  double om[4] = {w - 50, w, w + 50, w};
  for (int j = 0; j < 4; j++) r.d->act[r.v.actadr_rotor[j]] = om[j];
  mmc_command_write(r.d, &r.v, NULL, om);
  for (int i = 0; i < 500; i++) mj_step(r.m, r.d);
  mj_forward(r.m, r.d);
  mmc_state s;
  mmc_state_read(r.m, r.d, &r.v, &r.p, &s);
  if (thrust_scale == 0.0) CHECK(s.thrust_n[0] == 0.0);
  pt_rig_close(&r);
  return s.euler_rad[1];
}

static void test_no_thrust(void) {
  double on = pitch_from_rotors(1.0), off = pitch_from_rotors(0.0);
  /* thrust 1: moment L b_f ((w+50)^2 - (w-50)^2) = 0.84 * 4.56e-4 * 200 w = 32.8 N m, 0.5 s: ~0.6 rad
   * (the speeds start there); we only need it clearly nonzero and pitching positive (rotor 3 at -x
   * lifting its side tips the nose down... positive about y) */
  CHECK(on > 0.2);
  CHECK(off == 0.0); /* no thrust, masses centred, symmetric: not a bit of motion */
}

/* Inertia about the pitch axis with masses 1, 3 at +dl, by hand: the overall I_yy about the system CoG
 * (masses at mid-arm), moved to the rotation point (M zc^2, zc = 4 m z_m / M above it), the displaced
 * masses' extra m ((L/2+dl)^2 + (L/2-dl)^2 - 2 (L/2)^2) = 2 m dl^2, and the ring's 0.002. */
static double i_pitch_by_hand(const mmc_params* p) {
  double zc = 4 * p->m * p->z_m / p->M;
  return p->I_yy + p->M * zc * zc + 2 * p->m * p->dl * p->dl + 0.002;
}

/* Gravity moment about the pitch hinge at rest, level, masses 1, 3 at +dl (servo references too). */
static double pitch_acc(const mmc_params* p, double* i_axis) {
  pt_rig r;
  mmc_gimbal gb;
  pt_rig_load(&r, "models/mmc_gimbal.xml");
  r.p = *p;
  pt_rig_attach(&r);
  CHECK(mmc_gimbal_find(r.m, &gb) == 0);
  mmc_state_set_rotors(r.d, &r.v, 0.0);
  double ref[4] = {p->dl, 0, p->dl, 0};
  for (int j = 0; j < 4; j++) r.d->qpos[r.v.qpos_mass[j]] = ref[j];
  mmc_command_write(r.d, &r.v, ref, NULL);
  mj_forward(r.m, r.d);
  double* M = malloc(sizeof(double) * (size_t)(r.m->nv * r.m->nv));
  mj_fullM(r.m, M, r.d->qM);
  *i_axis = M[gb.dof_pitch * r.m->nv + gb.dof_pitch];
  free(M);
  /* gravity's generalised force on the pitch hinge (at rest qfrc_bias is gravity alone): the
   * moment about the axis.  (qacc would mix in the slides' coupling: a mass at height z_m above the
   * axis is pushed along its rail by the angular acceleration, 0.1-0.3 % here.) */
  double a = -r.d->qfrc_bias[gb.dof_pitch];
  pt_rig_close(&r);
  return a;
}

static void test_gravity_moment(void) {
  mjModel* m0 = pt_load_or_die("models/mmc_gimbal.xml");
  mmc_params p0, p;
  pt_read_params_or_die(m0, &p0);
  mj_deleteModel(m0);
  double ia, a;
  double tau = 2 * p0.m * p0.g * p0.dl; /* (44) at theta = 0, x_b = 0: m g (x1 + x3) */
  p = p0;
  a = pitch_acc(&p, &ia);
  CHECK_REL(ia, i_pitch_by_hand(&p0), 1e-9); /* exact composition of rigid inertias */
  CHECK_REL(a, tau, 1e-9); /* exact statics */
  /* the paper's nominal I_yy (masses at mid-arm, about the CoG) differs from the axis inertia by
   * 2 m dl^2 + M zc^2 + ring = 1.9 %: the identification must report which it recovers */
  CHECK_NEAR(ia - p0.I_yy, 2 * p0.m * p0.dl * p0.dl + p0.M * pow(4 * p0.m * p0.z_m / p0.M, 2) + 0.002, 1e-9);

  /* x_b = 0.01: the whole vehicle (rigid body and masses' rails) sits 0.01 m further along x from the
   * rotation point: the gravity moment gains M g x_b (44, with the masses' share), the axis inertia
   * gains M x_b^2 + 2 x_b sum(m_i x_i) = M x_b^2 + 4 m dl x_b (parallel axis, exact) */
  p = p0;
  p.x_b = 0.01;
  a = pitch_acc(&p, &ia);
  CHECK_REL(ia, i_pitch_by_hand(&p0) + p0.M * 1e-4 + 4 * p0.m * p0.dl * 0.01, 1e-9);
  CHECK_REL(a, tau + p0.M * p0.g * 0.01, 1e-9);
  /* z_b = 0.05 (CoG above the point): no moment at level, inertia + M z_b^2 + 2 z_b sum(m_i z_i)
   * = M z_b^2 + 8 m z_m z_b */
  p = p0;
  p.z_b = 0.05;
  a = pitch_acc(&p, &ia);
  CHECK_REL(ia, i_pitch_by_hand(&p0) + p0.M * 0.0025 + 8 * p0.m * p0.z_m * 0.05, 1e-9);
  CHECK_REL(a, tau, 1e-9);
}

/* Pitch after 1 s released from level with masses 1, 3 at +dl, given friction / damping. */
static double released_pitch(double friction, double damping) {
  pt_rig r;
  mmc_gimbal gb;
  pt_rig_load(&r, "models/mmc_gimbal.xml");
  r.p.gimbal_friction = friction;
  r.p.gimbal_damping = damping;
  pt_rig_attach(&r);
  CHECK(mmc_gimbal_find(r.m, &gb) == 0);
  CHECK(r.m->dof_frictionloss[gb.dof_pitch] == friction && r.m->dof_frictionloss[gb.dof_roll] == friction);
  CHECK(r.m->dof_damping[gb.dof_pitch] == damping && r.m->dof_damping[gb.dof_roll] == damping);
  mmc_state_set_rotors(r.d, &r.v, 0.0);
  double ref[4] = {r.p.dl, 0, r.p.dl, 0};
  for (int j = 0; j < 4; j++) r.d->qpos[r.v.qpos_mass[j]] = ref[j];
  mmc_command_write(r.d, &r.v, ref, NULL);
  for (int i = 0; i < 1000; i++) mj_step(r.m, r.d);
  double th = r.d->qpos[gb.qpos_pitch];
  pt_rig_close(&r);
  return th;
}

static void test_friction(void) {
  double free_th = released_pitch(0, 0);
  /* double integrator (62): tau t^2 / (2 I) = 4.905 / (2 * 6.627) = 0.370 rad at 1 s; the gravity
   * moment of the mass plane (4 m g z_m sin theta, destabilising) adds ~1 %: 3 % band */
  CHECK_REL(free_th, 2 * 1.0 * 9.81 * 0.25 / (2 * 6.6272), 0.03);
  /* dry friction 10 N m > the 4.9 N m moment: held (MuJoCo's frictionloss is a soft constraint, so
   * a slow creep remains; bound it to 1 % of the free motion) */
  CHECK(fabs(released_pitch(10.0, 0)) < 0.01 * free_th);
  /* friction 2 N m: the net moment 2.9 of 4.9 N m, so about 0.59 of the free motion */
  CHECK_REL(released_pitch(2.0, 0) / free_th, (4.905 - 2.0) / 4.905, 0.05);
  /* viscous damping 20 N m s/rad: time constant I / c = 0.33 s, so much less than free */
  CHECK(released_pitch(0, 20.0) < 0.5 * free_th);
}

int main(void) {
  test_shared_vehicle();
  test_numerics();
  test_joints();
  test_no_thrust();
  test_gravity_moment();
  test_friction();
  return TEST_SUMMARY();
}
