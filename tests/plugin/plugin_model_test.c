/* Tests of plugin/mmc_model.c: parameters from the model, model editing (inertia by the parallel-axis
 * sum, geometry), element lookup and the errors that name what is missing, state reading. */
#include <math.h>
#include <string.h>

#include "mmc_plugin.h"
#include "plugin_test_util.h"
#include "test_util.h"

/* Overall mass, CoG and inertia about the CoG (world axes) of body "vehicle" and its children, from
 * the compiled model after mj_forward: parallel-axis sum over body_mass, xipos, ximat, body_inertia. */
static void overall_inertia(const mjModel* m, const mjData* d, int vehicle, double* mass, double com[3],
                            double I[9]) {
  *mass = 0.0;
  com[0] = com[1] = com[2] = 0.0;
  for (int b = 1; b < m->nbody; b++) {
    if (b != vehicle && m->body_parentid[b] != vehicle) continue;
    *mass += m->body_mass[b];
    for (int k = 0; k < 3; k++) com[k] += m->body_mass[b] * d->xipos[3 * b + k];
  }
  for (int k = 0; k < 3; k++) com[k] /= *mass;
  memset(I, 0, 9 * sizeof(double));
  for (int b = 1; b < m->nbody; b++) {
    if (b != vehicle && m->body_parentid[b] != vehicle) continue;
    const double* R = d->ximat + 9 * b;
    const double* Id = m->body_inertia + 3 * b;
    double r[3] = {d->xipos[3 * b] - com[0], d->xipos[3 * b + 1] - com[1], d->xipos[3 * b + 2] - com[2]};
    double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double rot = 0.0; /* R diag(Id) R^T */
        for (int k = 0; k < 3; k++) rot += R[3 * i + k] * Id[k] * R[3 * j + k];
        I[3 * i + j] += rot + m->body_mass[b] * ((i == j ? rr : 0.0) - r[i] * r[j]);
      }
  }
}

/* A different vehicle: I_yy = 4 (and I_zz 9 so the rigid body stays physical), z_m below the CoG,
 * longer arms, heavier masses and vehicle. */
static mmc_params other_vehicle(const mmc_params* p) {
  mmc_params q = *p;
  q.I_yy = 4.0;
  q.I_zz = 9.0;
  q.z_m = -0.1;
  q.L = 1.0;
  q.m = 1.5;
  q.M = 40.0;
  q.z_r = 0.2;
  q.dl = 0.3;
  return q;
}

static void test_params_and_inertia(void) {
  mjModel* m = pt_load_or_die("models/mmc_quad.xml");
  mmc_params p;
  char err[512];
  CHECK(mmc_params_from_model(m, &p, err, sizeof err) == 0);
  /* Table 1 of the paper, and the values our brief fixes: the model is their home */
  CHECK(p.I_xx == 6.8 && p.I_yy == 6.5 && p.m == 1.0 && p.M == 34.0 && p.b_f == 4.56e-4);
  CHECK(p.b_m == 0.01 && p.omega_0 == 427.4311 && p.L == 0.84 && p.nu == 0.92);
  CHECK(p.omega_mm == 17.0 && p.zeta_mm == 0.85 && p.T_r == 0.2 && p.dl == 0.25 && p.z_m == 0.05);
  CHECK(p.T_s == 0.01 && p.r == 0.045 && p.g == 9.81 && p.Kp_in == 0.7 && p.Kp_out == 1.4);
  CHECK(p.Ki_out == 0.0 && p.T_f == 0.0); /* free flight is P-P */
  CHECK(mmc_params_validate(&p, err, sizeof err) == 0);

  mjData* d = mj_makeData(m);
  mmc_vehicle v;
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == 0);
  CHECK(v.jnt_free >= 0); /* mmc_quad flies on a free joint */
  double mass, com[3], I[9];

  /* The XML as written, before any editing: 34 kg, 6.8 / 6.5 (Table 1) within 0.5% (the brief's
   * tolerance; the XML carries 8 digits, so the true error is ~1e-7) */
  mj_forward(m, d);
  overall_inertia(m, d, v.body, &mass, com, I);
  CHECK_REL(mass, 34.0, 0.005);
  CHECK_REL(I[0], 6.8, 0.005);
  CHECK_REL(I[4], 6.5, 0.005);
  CHECK_REL(I[8], 12.0, 0.005);
  /* the system CoG is mu 4 z_m = 4 * 0.05 / 34 above the body origin (32) */
  CHECK_NEAR(com[2] - d->xpos[3 * v.body + 2], 4.0 * 0.05 / 34.0, 1e-9); /* exact up to rounding */
  double xml_inertia[3];
  memcpy(xml_inertia, m->body_inertia + 3 * v.body, sizeof xml_inertia);

  /* mmc_model_apply with the model's own values reproduces the XML's numbers (XML: 8 digits) */
  CHECK(mmc_model_apply(m, &p, err, sizeof err) == 0);
  for (int k = 0; k < 3; k++) CHECK_REL(m->body_inertia[3 * v.body + k], xml_inertia[k], 1e-7);
  mj_forward(m, d);
  overall_inertia(m, d, v.body, &mass, com, I);
  CHECK_REL(I[0], 6.8, 1e-12); /* now exact by construction, up to rounding */
  CHECK_REL(I[4], 6.5, 1e-12);
  CHECK_NEAR(I[1], 0.0, 1e-12); /* symmetric vehicle: no products of inertia */

  /* A different vehicle (other_vehicle): the compiled model must follow. */
  mmc_params q = other_vehicle(&p);
  CHECK(mmc_model_apply(m, &q, err, sizeof err) == 0);
  mj_resetData(m, d);
  mj_forward(m, d);
  overall_inertia(m, d, v.body, &mass, com, I);
  CHECK_REL(mass, 40.0, 1e-12);
  CHECK_REL(I[0], 6.8, 1e-12);
  CHECK_REL(I[4], 4.0, 1e-12);
  CHECK_REL(I[8], 9.0, 1e-12);
  CHECK_NEAR(com[2] - d->xpos[3 * v.body + 2], 4.0 * 1.5 * -0.1 / 40.0, 1e-12);
  CHECK_REL(m->body_subtreemass[v.body], 40.0, 1e-12); /* mj_setConst ran */
  /* geometry (33), (30), (31): rotors at L, z_r; masses at L/2, z_m; travel +-dl */
  const double dir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const double* o = d->xpos + 3 * v.body;
  for (int j = 0; j < 4; j++) {
    const double* s = d->site_xpos + 3 * v.site_rotor[j];
    const double* b = d->xpos + 3 * v.body_mass[j];
    CHECK_NEAR(s[0] - o[0], dir[j][0] * 1.0, 1e-12);
    CHECK_NEAR(s[1] - o[1], dir[j][1] * 1.0, 1e-12);
    CHECK_NEAR(s[2] - o[2], 0.2, 1e-12);
    CHECK_NEAR(b[0] - o[0], dir[j][0] * 0.5, 1e-12);
    CHECK_NEAR(b[1] - o[1], dir[j][1] * 0.5, 1e-12);
    CHECK_NEAR(b[2] - o[2], -0.1, 1e-12);
    CHECK(m->jnt_range[2 * v.jnt_mass[j]] == -0.3 && m->jnt_range[2 * v.jnt_mass[j] + 1] == 0.3);
    CHECK(m->actuator_ctrlrange[2 * v.act_servo[j] + 1] == 0.3);
  }
  /* I_yy = 4 alone: the overall moments break the triangle rule (I_zz = 12 > I_xx + I_yy = 10.8),
   * which no real body does: refused with the rule, the model left alone */
  q = p;
  q.I_yy = 4.0;
  CHECK(mmc_model_apply(m, &q, err, sizeof err) == -1);
  CHECK(strstr(err, "I_zz = 12 kg m^2 > I_xx + I_yy = 6.8 + 4 = 10.8 kg m^2") != NULL);
  q = other_vehicle(&p);
  CHECK(mmc_model_apply(m, &q, err, sizeof err) == 0);
  /* the numerics now hold the values in force */
  mmc_params back;
  CHECK(mmc_params_from_model(m, &back, err, sizeof err) == 0);
  CHECK(back.I_yy == 4.0 && back.z_m == -0.1 && back.L == 1.0 && back.M == 40.0);

  /* invalid sets are refused, naming the parameter, and leave the model alone */
  double before = m->body_inertia[3 * v.body + 1];
  q = p;
  q.dl = 0.5; /* beyond L/2 = 0.42 */
  CHECK(mmc_model_apply(m, &q, err, sizeof err) == -1 && strstr(err, "dl"));
  q = p;
  q.I_xx = 0.3; /* less than the masses alone give, 2 m (L/2)^2 = 0.35 */
  CHECK(mmc_model_apply(m, &q, err, sizeof err) == -1 && strstr(err, "I_xx"));
  CHECK(m->body_inertia[3 * v.body + 1] == before);
  mj_deleteData(d);
  mj_deleteModel(m);
}

static void test_missing(void) {
  char err[1024];
  mjModel* m = pt_load_or_die("tests/plugin/broken_numerics.xml");
  mmc_params p;
  CHECK(mmc_params_from_model(m, &p, err, sizeof err) == -1);
  CHECK(strstr(err, "Ki_out") && strstr(err, "T_f") && strstr(err, "x_b") && strstr(err, "y_b") &&
        strstr(err, "z_b"));
  CHECK(!strstr(err, "I_xx")); /* only the missing ones are named */
  mmc_vehicle v;
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == 0); /* the elements are all there */
  mj_deleteModel(m);

  m = pt_load_or_die("tests/plugin/broken_elements.xml");
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == -1);
  CHECK(strstr(err, "body 'mass3'") && strstr(err, "joint 'mass3'") && strstr(err, "site 'rotor2'") &&
        strstr(err, "actuator 'rotor2'") && strstr(err, "actuator 'servo3'"));
  CHECK(!strstr(err, "mass1") && !strstr(err, "rotor4"));
  CHECK(mmc_params_from_model(m, &p, err, sizeof err) == -1 && strstr(err, "I_xx"));
  mj_deleteModel(m);

  m = pt_load_or_die("tests/plugin/broken_kind.xml");
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == -1 && strstr(err, "mass2") && strstr(err, "slide"));
  mj_deleteModel(m);

  m = pt_load_or_die("tests/plugin/broken_axis.xml");
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == -1 && strstr(err, "mass3") && strstr(err, "body x"));
  mj_deleteModel(m);

  m = pt_load_or_die("tests/plugin/welded.xml");
  CHECK(mmc_vehicle_find(m, &v, err, sizeof err) == 0);
  CHECK(v.jnt_free == -1); /* no free joint: the state interface must not need one */
  mj_deleteModel(m);
}

/* Euler angles ZYX and body rates from a known free-joint state. */
static void test_state_read(void) {
  pt_rig r;
  pt_rig_open(&r, "models/mmc_quad.xml");
  const double phi = 0.3, theta = -0.4, psi = 1.2;
  /* q = qz(psi) qy(theta) qx(phi): yaw, then pitch about the new y, then roll about the new x */
  double qz[4] = {cos(psi / 2), 0, 0, sin(psi / 2)}, qy[4] = {cos(theta / 2), 0, sin(theta / 2), 0};
  double qx[4] = {cos(phi / 2), sin(phi / 2), 0, 0}, t[4], q[4];
  mju_mulQuat(t, qz, qy);
  mju_mulQuat(q, t, qx);
  int a = r.m->jnt_qposadr[r.v.jnt_free], dv = r.m->jnt_dofadr[r.v.jnt_free];
  r.d->qpos[a] = 1.0;
  r.d->qpos[a + 1] = -2.0;
  r.d->qpos[a + 2] = 3.0;
  for (int k = 0; k < 4; k++) r.d->qpos[a + 3 + k] = q[k];
  const double vel[3] = {0.5, -0.25, 0.125}, rate[3] = {0.1, -0.2, 0.3};
  for (int k = 0; k < 3; k++) {
    r.d->qvel[dv + k] = vel[k];      /* free joint: linear velocity of the body origin, world frame */
    r.d->qvel[dv + 3 + k] = rate[k]; /* free joint: angular velocity, body frame */
  }
  mmc_state_set_rotors(r.d, &r.v, 400.0);
  r.d->qpos[r.v.qpos_mass[2]] = 0.1;
  r.d->qvel[r.v.dof_mass[3]] = -0.2;
  mj_forward(r.m, r.d);
  mmc_state s;
  mmc_state_read(r.m, r.d, &r.v, &r.p, &s);
  CHECK_NEAR(s.euler_rad[0], phi, 1e-12); /* exact up to rounding */
  CHECK_NEAR(s.euler_rad[1], theta, 1e-12);
  CHECK_NEAR(s.euler_rad[2], psi, 1e-12);
  for (int k = 0; k < 3; k++) {
    CHECK_NEAR(s.rate_b_rad_s[k], rate[k], 1e-12);
    CHECK_NEAR(s.vel_w_m_s[k], vel[k], 1e-12);
  }
  CHECK_NEAR(s.pos_w_m[0], 1.0, 1e-12);
  CHECK_NEAR(s.pos_w_m[2], 3.0, 1e-12);
  CHECK(s.mass_pos_m[2] == 0.1 && s.mass_vel_m_s[3] == -0.2 && s.mass_pos_m[0] == 0.0);
  CHECK(s.omega_rad_s[1] == 400.0);
  CHECK_REL(s.thrust_n[1], r.p.b_f * 400.0 * 400.0, 1e-15);
  double mr[4] = {0.1, -0.2, 0.05, 0.3}, wr[4] = {1, 2, 3, 4};
  mmc_command_write(r.d, &r.v, mr, wr);
  for (int j = 0; j < 4; j++) CHECK(r.d->ctrl[r.v.act_servo[j]] == mr[j] && r.d->ctrl[r.v.act_rotor[j]] == wr[j]);
  /* the model's actuator order: servos 1-4 (stateless), then rotors 1-4 (MuJoCo 2.2.2 keeps the
   * stateful ones last); act holds the four rotor speeds */
  for (int j = 0; j < 4; j++) CHECK(r.v.act_servo[j] == j && r.v.act_rotor[j] == 4 + j && r.v.actadr_rotor[j] == j);
  pt_rig_close(&r);
}

/* Without a free joint (the vehicle welded to the world) the state comes from body-level quantities:
 * level, at rest, at the body's position, while the masses move. */
static void test_state_welded(void) {
  pt_rig r;
  pt_rig_open(&r, "tests/plugin/welded.xml");
  mmc_state_set_rotors(r.d, &r.v, 300.0);
  double mr[4] = {0.1, 0.1, 0.1, 0.1};
  mmc_command_write(r.d, &r.v, mr, NULL);
  for (int i = 0; i < 300; i++) mj_step(r.m, r.d);
  mj_forward(r.m, r.d);
  mmc_state s;
  mmc_state_read(r.m, r.d, &r.v, &r.p, &s);
  for (int k = 0; k < 3; k++) {
    CHECK(s.euler_rad[k] == 0.0 && s.rate_b_rad_s[k] == 0.0 && s.vel_w_m_s[k] == 0.0);
  }
  CHECK(s.pos_w_m[0] == 0.0 && s.pos_w_m[1] == 0.0 && s.pos_w_m[2] == 1.0);
  CHECK(s.quat_w[0] == 1.0);
  /* PT2S envelope at 0.3 s: e^(-z w t) / sqrt(1 - z^2) = 2.5% of the step; 10% allowed, this checks
   * the reading of the state, the servo itself is tested in plugin_dynamics */
  CHECK_NEAR(s.mass_pos_m[0], 0.1, 0.01);
  CHECK(s.omega_rad_s[0] == 300.0);       /* reference = speed: the filter holds it exactly */
  /* Only the rotors carry an activation (their speed): the servos are stateless. */
  CHECK(r.m->na == 4);
  for (int j = 0; j < 4; j++) CHECK(r.d->act[r.v.actadr_rotor[j]] == s.omega_rad_s[j]);
  pt_rig_close(&r);
}

/* The literal numbers of the XML are the derivations of mmc_model_apply for the nominal numerics:
 * applying the model's own values changes nothing (up to the XML's printed digits). */
static void test_xml_consistent(void) {
  mjModel* m = pt_load_or_die("models/mmc_quad.xml");
  mjModel* ref = pt_load_or_die("models/mmc_quad.xml");
  mmc_params p;
  char err[512];
  pt_read_params_or_die(m, &p);
  CHECK(mmc_model_apply(m, &p, err, sizeof err) == 0);
  struct { const char* what; const double* a; const double* b; int n; double tol; } f[] = {
      /* tolerances: the XML prints 8 significant digits for the inertias, the rest exactly */
      {"body_mass", m->body_mass, ref->body_mass, m->nbody, 1e-12},
      {"body_inertia", m->body_inertia, ref->body_inertia, 3 * m->nbody, 1e-7},
      {"body_pos", m->body_pos, ref->body_pos, 3 * m->nbody, 1e-12},
      {"site_pos", m->site_pos, ref->site_pos, 3 * m->nsite, 1e-12},
      {"geom_pos", m->geom_pos, ref->geom_pos, 3 * m->ngeom, 1e-12},
      {"geom_size", m->geom_size, ref->geom_size, 3 * m->ngeom, 1e-12},
      {"jnt_range", m->jnt_range, ref->jnt_range, 2 * m->njnt, 1e-12},
      {"dof_damping", m->dof_damping, ref->dof_damping, m->nv, 1e-12},
      {"actuator_gear", m->actuator_gear, ref->actuator_gear, 6 * m->nu, 1e-12},
      {"actuator_dynprm", m->actuator_dynprm, ref->actuator_dynprm, mjNDYN * m->nu, 1e-12},
      {"actuator_ctrlrange", m->actuator_ctrlrange, ref->actuator_ctrlrange, 2 * m->nu, 1e-12},
      {"opt.gravity", m->opt.gravity, ref->opt.gravity, 3, 1e-12},
  };
  for (size_t k = 0; k < sizeof f / sizeof f[0]; k++) {
    double worst = 0.0;
    int at = -1;
    for (int i = 0; i < f[k].n; i++) {
      double e = fabs(f[k].a[i] - f[k].b[i]) / (fabs(f[k].b[i]) > 1.0 ? fabs(f[k].b[i]) : 1.0);
      if (e > worst) worst = e, at = i;
    }
    if (worst > f[k].tol) fprintf(stderr, "%s[%d]: applied %.10g, XML %.10g\n", f[k].what, at, f[k].a[at], f[k].b[at]);
    CHECK(worst <= f[k].tol);
  }
  mj_deleteModel(m);
  mj_deleteModel(ref);
}

int main(void) {
  test_xml_consistent();
  test_state_welded();
  test_params_and_inertia();
  test_missing();
  test_state_read();
  return TEST_SUMMARY();
}
