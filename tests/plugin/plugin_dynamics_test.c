/* The plugin inside MuJoCo: rotor speed dynamics, thrust and drag moment as applied wrenches, hover
 * equilibrium, and the mass servo on a welded vehicle against the closed-form PT2S. */
#include <math.h>
#include <string.h>

#include "mmc_units.h"
#include "mmc_plugin.h"
#include "plugin_test_util.h"
#include "test_pt2s.h"
#include "test_util.h"

/* Rotor speed step: T_r dOmega/dt + Omega = Omega_ref (17) reaches 1 - 1/e = 63.2% of the step at
 * t = T_r.  Checked for the model's T_r = 0.2 and, after mmc_model_apply, for T_r = 0.5. */
static void rotor_step(double T_r) {
  pt_rig r;
  pt_rig_load(&r, "tests/plugin/welded.xml");
  r.p.T_r = T_r;
  pt_rig_attach(&r);
  const double w0 = 300.0, w1 = 450.0;
  mmc_state_set_rotors(r.d, &r.v, w0);
  double ref[4] = {w1, w1, w1, w1};
  mmc_command_write(r.d, &r.v, NULL, ref);
  int n = (int)lround(T_r / r.m->opt.timestep);
  for (int i = 0; i < n; i++) mj_step(r.m, r.d);
  for (int j = 0; j < 4; j++) {
    double frac = (r.d->act[r.v.actadr_rotor[j]] - w0) / (w1 - w0);
    /* the brief's 1%; Euler's 1 - (1 - h/T)^(T/h) = 0.6330 at h = 1 ms, T = 0.2 s is 0.16% off */
    CHECK_REL(frac, 1.0 - exp(-1.0), 0.01);
    if (j == 0) printf("rotor step, T_r = %.2f s: %.4f of the step at t = T_r (1 - 1/e = %.4f)\n", T_r, frac, 1.0 - exp(-1.0));
  }
  /* a reference beyond omega_max: the speed settles at omega_max, never beyond (ctrlrange) */
  double big[4] = {5000.0, 5000.0, 5000.0, 5000.0};
  mmc_command_write(r.d, &r.v, NULL, big);
  double top = 0.0;
  for (int i = 0; i < (int)(20.0 * T_r / r.m->opt.timestep); i++) {
    mj_step(r.m, r.d);
    if (r.d->act[r.v.actadr_rotor[0]] > top) top = r.d->act[r.v.actadr_rotor[0]];
  }
  CHECK(top <= r.p.omega_max);
  CHECK_REL(top, r.p.omega_max, 1e-6); /* e^-20 of the remaining gap */
  /* a negative reference stops the rotor at 0, not below */
  double neg[4] = {-100.0, -100.0, -100.0, -100.0};
  mmc_command_write(r.d, &r.v, NULL, neg);
  for (int i = 0; i < (int)(20.0 * T_r / r.m->opt.timestep); i++) mj_step(r.m, r.d);
  CHECK(r.d->act[r.v.actadr_rotor[0]] >= 0.0 && r.d->act[r.v.actadr_rotor[0]] < 1e-6 * r.p.omega_max);
  pt_rig_close(&r);
}

/* Applied wrench of each rotor alone (free vehicle, level, at rest, in the air): the actuator force is
 * b_f Omega^2 (16); the generalized force on the free joint is the thrust along body z at (L,0,z_r)
 * etc. and the drag moment zeta_j b_m F about z (27): r x F = (y F, -x F, 0) about the body origin. */
static void rotor_wrench(void) {
  pt_rig r;
  pt_rig_open(&r, "models/mmc_quad.xml");
  const double w = 500.0, F = r.p.b_f * w * w;
  const double pos[4][2] = {{r.p.L, 0}, {0, r.p.L}, {-r.p.L, 0}, {0, -r.p.L}};
  const double zeta[4] = {1, -1, 1, -1};
  int dv = r.m->jnt_dofadr[r.v.jnt_free];
  for (int j = 0; j < 4; j++) {
    mj_resetData(r.m, r.d);
    r.d->act[r.v.actadr_rotor[j]] = w;
    r.d->ctrl[r.v.act_rotor[j]] = w;
    mj_forward(r.m, r.d);
    CHECK_REL(r.d->actuator_force[r.v.act_rotor[j]], F, 1e-12); /* rounding only */
    const double* f = r.d->qfrc_actuator + dv;
    double tol = 1e-9 * F; /* rounding of the site Jacobian */
    CHECK_NEAR(f[0], 0.0, tol);
    CHECK_NEAR(f[1], 0.0, tol);
    CHECK_NEAR(f[2], F, tol);
    CHECK_NEAR(f[3], pos[j][1] * F, tol);
    CHECK_NEAR(f[4], -pos[j][0] * F, tol);
    CHECK_NEAR(f[5], zeta[j] * r.p.b_m * F, tol); /* yaw sign per rotor: +1 rotors 1, 3; -1 rotors 2, 4 */
    for (int k = 0; k < 4; k++) CHECK_NEAR(r.d->qfrc_actuator[r.v.dof_mass[k]], 0.0, tol);
  }
  /* the body's resulting acceleration for a pure yaw pair: rotors 1 and 3 (or 2 and 4) at w.  The
   * CoG lies on the body z axis, so yaw about it decouples: yaw acceleration 2 zeta b_m F / I_zz,
   * vertical acceleration 2 F / M - g, no roll or pitch. */
  for (int pair = 0; pair < 2; pair++) {
    mj_resetData(r.m, r.d);
    r.d->act[r.v.actadr_rotor[pair]] = w;
    r.d->act[r.v.actadr_rotor[pair + 2]] = w;
    mj_forward(r.m, r.d);
    const double* a = r.d->qacc + dv;
    CHECK_REL(a[5], 2.0 * zeta[pair] * r.p.b_m * F / r.p.I_zz, 1e-6); /* rounding of the 8-digit XML inertia */
    CHECK_REL(a[2], 2.0 * F / r.p.M - r.p.g, 1e-9);
    CHECK_NEAR(a[3], 0.0, 1e-9);
    CHECK_NEAR(a[4], 0.0, 1e-9);
  }
  mmc_plugin_detach(r.pl);
  r.pl = NULL;
  /* detached: the callbacks no longer know this model and give it no force */
  mj_resetData(r.m, r.d);
  r.d->act[r.v.actadr_rotor[0]] = w;
  mj_forward(r.m, r.d);
  CHECK(r.d->actuator_force[r.v.act_rotor[0]] == 0.0);
  pt_rig_close(&r);
}

/* Hover: at Omega = sqrt(M g / (4 b_f)), masses at rest, the vertical acceleration is < 1e-3 g, and
 * stays so over 2 s of simulation (no drift of the equilibrium). */
static void hover(void) {
  pt_rig r;
  pt_rig_open(&r, "models/mmc_quad.xml");
  double wh = mmc_params_hover_omega(&r.p);
  mmc_state_set_rotors(r.d, &r.v, wh);
  int dv = r.m->jnt_dofadr[r.v.jnt_free];
  double worst = 0.0, worst_rot = 0.0;
  for (int i = 0; i < 2000; i++) {
    mj_step(r.m, r.d);
    if (fabs(r.d->qacc[dv + 2]) > worst) worst = fabs(r.d->qacc[dv + 2]);
    for (int k = 3; k < 6; k++)
      if (fabs(r.d->qacc[dv + k]) > worst_rot) worst_rot = fabs(r.d->qacc[dv + k]);
  }
  printf("hover at %.4f rad/s: max |vertical acceleration| %.3g m/s^2 (%.3g g) over 2 s\n", wh, worst, worst / r.p.g);
  CHECK(worst < 1e-3 * r.p.g);
  CHECK(worst_rot < 1e-9); /* symmetric thrust: no moment at all, up to rounding */
  mmc_state s;
  mj_forward(r.m, r.d);
  mmc_state_read(r.m, r.d, &r.v, &r.p, &s);
  CHECK_NEAR(s.vel_w_m_s[2], 0.0, 2.0 * 1e-3 * r.p.g); /* |v| <= t max|a| */
  CHECK_NEAR(s.pos_w_m[2], 2.0, 0.5 * 2.0 * 2.0 * 1e-3 * r.p.g); /* |dz| <= t^2 max|a| / 2 */
  pt_rig_close(&r);
}


/* Servo step on the welded vehicle: 10-90% rise time within 3% and overshoot within 0.3 percentage
 * points of the PT2S(omega_mm, zeta_mm) values (0.63% overshoot for zeta 0.85), for all four masses;
 * steps of +0.1 m on masses 1, 2 and -0.1 m on 3, 4. */
static void servo_step(void) {
  pt_rig r;
  pt_rig_open(&r, "tests/plugin/welded.xml");
  const double w = r.p.omega_mm, z = r.p.zeta_mm, step = 0.1;
  double tr_exact = test_pt2s_time_to(0.9, w, z) - test_pt2s_time_to(0.1, w, z);
  double os_exact = exp(-MMC_PI * z / sqrt(1.0 - z * z)); /* 0.00629 */
  CHECK_NEAR(os_exact, 0.0063, 0.00005); /* the brief's 0.63% for zeta 0.85 */
  mmc_state_set_rotors(r.d, &r.v, 0.0);
  double ref[4] = {step, step, -step, -step};
  mmc_command_write(r.d, &r.v, ref, NULL);
  double t10[4] = {-1, -1, -1, -1}, t90[4] = {-1, -1, -1, -1}, peak[4] = {0, 0, 0, 0};
  double prev[4] = {0, 0, 0, 0};
  const double h = r.m->opt.timestep;
  for (int i = 1; i <= 2000; i++) {
    mj_step(r.m, r.d);
    for (int j = 0; j < 4; j++) {
      double y = r.d->qpos[r.v.qpos_mass[j]] / ref[j]; /* normalised response */
      /* crossing times by linear interpolation between samples */
      if (t10[j] < 0 && y >= 0.1) t10[j] = h * (i - 1 + (0.1 - prev[j]) / (y - prev[j]));
      if (t90[j] < 0 && y >= 0.9) t90[j] = h * (i - 1 + (0.9 - prev[j]) / (y - prev[j]));
      if (y > peak[j]) peak[j] = y;
      prev[j] = y;
    }
  }
  for (int j = 0; j < 4; j++) {
    CHECK(t10[j] > 0 && t90[j] > 0);
    printf("servo %d: rise time %.5f s (PT2S %.5f s), overshoot %.4f%% (PT2S %.4f%%)\n", j + 1, t90[j] - t10[j],
           tr_exact, 100.0 * (peak[j] - 1.0), 100.0 * os_exact);
    CHECK_REL(t90[j] - t10[j], tr_exact, 0.03);       /* the brief's 3% */
    CHECK_NEAR(peak[j] - 1.0, os_exact, 0.003);         /* the brief's 0.3 percentage points */
    CHECK_NEAR(prev[j], 1.0, 1e-4);                     /* settled: e^(-z w 2 s) ~ 1e-12 */
  }
  /* the reference is clamped to +-dl and the stop holds: the mass settles at dl, not at 0.4 m */
  double far[4] = {0.4, 0.4, -0.4, -0.4};
  mmc_command_write(r.d, &r.v, far, NULL);
  for (int i = 0; i < 2000; i++) mj_step(r.m, r.d);
  for (int j = 0; j < 4; j++) CHECK_NEAR(fabs(r.d->qpos[r.v.qpos_mass[j]]), r.p.dl, 1e-3); /* soft limit */
  pt_rig_close(&r);
}

/* Hard stop: a mass thrown at 8 m/s towards the stop (the servo, force-limited at that speed, cannot
 * brake it in time) stops at +dl with a small penetration of the soft limit.  For a critically damped
 * limit of time constant tc the peak penetration is about v_impact tc / e; 1.5 times that allows for
 * MuJoCo's impedance (0.9-0.95). */
static void hard_stop(void) {
  pt_rig r;
  pt_rig_open(&r, "tests/plugin/welded.xml");
  mmc_state_set_rotors(r.d, &r.v, 0.0);
  int q = r.v.qpos_mass[0], dof = r.v.dof_mass[0];
  r.d->qvel[dof] = 8.0;
  double peak = 0.0, v_impact = 0.0;
  for (int i = 0; i < 1000; i++) {
    mj_step(r.m, r.d);
    if (v_impact == 0.0 && r.d->qpos[q] > r.p.dl) v_impact = r.d->qvel[dof];
    if (r.d->qpos[q] > peak) peak = r.d->qpos[q];
  }
  double tc = r.m->jnt_solref[mjNREF * r.v.jnt_mass[0]];
  printf("hard stop: impact at %.2f m/s, peak penetration %.4f m (v tc / e = %.4f m)\n", v_impact, peak - r.p.dl,
         v_impact * tc / exp(1.0));
  CHECK(v_impact > 1.0); /* it really hit the stop */
  CHECK(peak > r.p.dl);
  CHECK(peak - r.p.dl < 1.5 * v_impact * tc / exp(1.0));
  CHECK(fabs(r.d->qpos[q]) <= r.p.dl); /* pushed back inside; the servo then holds it at the reference 0 */
  pt_rig_close(&r);
}

/* The MMC principle (32), (34), as MuJoCo carries it natively: hovering level with both pitch masses
 * held at +x (x1 = x3 = x), the CoG moves by 2 m x / M along +x and the thrust M g acting about it gives
 * a pitch moment 2 m g x (positive about +y); both roll masses at +y give -2 m g y about x (a positive
 * roll moment needs the CoG at -y).  Expected angular acceleration: that moment over the overall
 * inertia with the masses displaced, I' = I + m sum(x_i^2 - (L/2)^2) - M (2 m x / M)^2.  Tolerance 0.5%:
 * the masses are on free slide joints (servo force 0 at x = x_ref, v = 0), which removes their
 * m (z_m - z_c)^2 share from the rigid inertia, 4 * 1 * 0.044^2 / 6.5 = 0.12%. */
static void mmc_moment(void) {
  pt_rig r;
  pt_rig_open(&r, "models/mmc_quad.xml");
  int dv = r.m->jnt_dofadr[r.v.jnt_free];
  const double x = 0.1, h = 0.5 * r.p.L;
  double shift_m = 2.0 * r.p.m * x / r.p.M;
  double di = r.p.m * ((h + x) * (h + x) + (h - x) * (h - x) - 2.0 * h * h) - r.p.M * shift_m * shift_m;
  for (int axis = 0; axis < 2; axis++) { /* 0: roll masses 2, 4 along +y; 1: pitch masses 1, 3 along +x */
    mj_resetData(r.m, r.d);
    mmc_state_set_rotors(r.d, &r.v, mmc_params_hover_omega(&r.p));
    double ref[4] = {0, 0, 0, 0};
    for (int j = (axis == 0 ? 1 : 0); j < 4; j += 2) {
      ref[j] = x;
      r.d->qpos[r.v.qpos_mass[j]] = x;
    }
    mmc_command_write(r.d, &r.v, ref, NULL);
    mj_forward(r.m, r.d);
    double I = (axis == 0 ? r.p.I_xx : r.p.I_yy) + di;
    double expect = (axis == 0 ? -1.0 : 1.0) * 2.0 * r.p.m * r.p.g * x / I;
    printf("MMC moment, masses at %s0.1 m: angular acceleration %.5f rad/s^2 (2 m g x / I' = %.5f)\n",
           axis == 0 ? "y " : "x ", r.d->qacc[dv + 3 + axis], expect);
    CHECK_REL(r.d->qacc[dv + 3 + axis], expect, 0.005);
    CHECK_NEAR(r.d->qacc[dv + 3 + (1 - axis)], 0.0, 1e-9); /* no cross-coupling */
  }
  pt_rig_close(&r);
}

int main(void) {
  mmc_moment();
  hard_stop();
  rotor_step(0.2);
  rotor_step(0.5);
  rotor_wrench();
  hover();
  servo_step();
  return TEST_SUMMARY();
}
