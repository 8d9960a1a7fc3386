/* The run-time setters of ctl_flight (ctl_flight.h, GAINS AT RUN TIME): gains set by
 * the setters give the numbers of a controller initialised with those gains, bit for
 * bit; no copy of a gain is left stale; invalid calls change nothing; the open angle
 * loop gives the numbers of the old "Kp_out = 0" way when Ki_out = 0; the height and
 * yaw switches behave as the cfg switches.
 *
 * Every comparison here is == (bit-identity): the same operations on the same
 * numbers in the same order give the same doubles, so no tolerance applies.  The
 * "legacy" controllers below write the struct fields directly, the way the
 * experiments did before the setters existed, to show the setters reproduce them. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "ctl_flight.h"
#include "ctl_test_params.h"
#include "test_util.h"

/* A fixed pseudo-random input sequence (xorshift64), wide enough to saturate the
 * mass references, the collective correction and the yaw differential at times. */
typedef struct seq {
  uint64_t s;
} seq;

static double urand(seq* q) { /* [-1, 1) */
  q->s ^= q->s << 13;
  q->s ^= q->s >> 7;
  q->s ^= q->s << 17;
  return (double)(q->s >> 11) / 4503599627370496.0 - 1.0;
}

static void next_input(seq* q, ctl_flight_input* in) {
  double scale = (q->s & 7) == 0 ? 8.0 : 0.5; /* now and then a large excursion */
  for (int j = 0; j < 3; j++) {
    in->euler_rad[j] = 0.4 * scale * urand(q);
    in->rate_b_rad_s[j] = scale * urand(q);
    in->ref_euler_rad[j] = 0.4 * scale * urand(q);
  }
  in->height_m = 2.0 * scale * urand(q);
  in->vz_m_s = scale * urand(q);
  in->ref_height_m = 2.0 * scale * urand(q);
  in->u_att_add[0] = 0.01 * urand(q);
  in->u_att_add[1] = 0.01 * urand(q);
}

/* Outputs of one axis (MMC mode: the axis' own mass references; both modes: u and
 * the rate reference) equal. */
static int same_axis(const ctl_flight_output* a, const ctl_flight_output* b, int axis) {
  int m0 = axis == CTL_AXIS_ROLL ? 1 : 0; /* roll: y2, y4; pitch: x1, x3 */
  return a->u_att[axis] == b->u_att[axis] && a->rate_ref_rad_s[axis] == b->rate_ref_rad_s[axis] &&
         a->mass_ref_m[m0] == b->mass_ref_m[m0] && a->mass_ref_m[m0 + 2] == b->mass_ref_m[m0 + 2];
}

/* The height and yaw outputs equal. */
static int same_hy(const ctl_flight_output* a, const ctl_flight_output* b) {
  return a->collective_rad_s == b->collective_rad_s && a->vz_ref_m_s == b->vz_ref_m_s &&
         a->domega_yaw_rad_s == b->domega_yaw_rad_s && a->yaw_rate_ref_rad_s == b->yaw_rate_ref_rad_s;
}

static int same_all(const ctl_flight_output* a, const ctl_flight_output* b) {
  int ok = same_axis(a, b, 0) && same_axis(a, b, 1) && same_hy(a, b) && a->n_rotor_clamped == b->n_rotor_clamped;
  for (int i = 0; i < 4; i++) ok = ok && a->mass_ref_m[i] == b->mass_ref_m[i] && a->omega_ref_rad_s[i] == b->omega_ref_rad_s[i];
  return ok;
}

/* No stale copy: the mirrors agree with the owners, and the getters read them. */
static int consistent(const ctl_flight* c) {
  int ok = 1;
  for (int ax = 0; ax < 2; ax++) {
    const ctl_attitude* a = &c->att[ax];
    ok = ok && a->cfg.Kp_out == a->outer.cfg.Kp && a->cfg.Ki_out == a->outer.cfg.Ki;
    ok = ok && ctl_flight_Kp_out(c, ax) == a->outer.cfg.Kp && ctl_flight_Ki_out(c, ax) == a->outer.cfg.Ki &&
         ctl_flight_Kp_in(c, ax) == a->cfg.Kp_in;
  }
  const ctl_height* h = &c->height;
  ok = ok && h->cfg.Kp_vz == h->vz_pid.cfg.Kp && h->cfg.Ki_vz == h->vz_pid.cfg.Ki && h->cfg.Kd_vz == h->vz_pid.cfg.Kd;
  return ok;
}

int main(void) {
  mmc_params p;
  ctl_test_params(&p);
  static ctl_flight A, B, C, L, N, snap;
  ctl_flight_input in;
  ctl_flight_output oa, ob, oc;
  memset(&in, 0, sizeof in);

  for (int mode = 0; mode < 2; mode++) {
    ctl_flight_cfg def;
    ctl_flight_cfg_from_params(&p, mode ? CTL_ATT_ROTOR : CTL_ATT_MMC, &def);

    /* ---- (1) the same gains on both axes: set after init vs given in cfg; every
     * output, 4000 ticks, with a reset in the middle ---- */
    {
      ctl_flight_cfg g = def;
      g.Kp_out = mode ? 1.1 : 2.3;
      g.Ki_out = mode ? 0.4 : 0.7;
      g.Kp_in = mode ? 25.0 : 0.55;
      ctl_flight_init(&A, &g);
      ctl_flight_init(&B, &def);
      for (int ax = 0; ax < 2; ax++) {
        CHECK(ctl_flight_set_Kp_out(&B, ax, g.Kp_out) == 0);
        CHECK(ctl_flight_set_Ki_out(&B, ax, g.Ki_out) == 0);
        CHECK(ctl_flight_set_Kp_in(&B, ax, g.Kp_in) == 0);
      }
      CHECK(consistent(&B));
      for (int ax = 0; ax < 2; ax++) /* field by field: ctl_pid_cfg has padding */
        CHECK(memcmp(&A.att[ax].cfg, &B.att[ax].cfg, sizeof A.att[ax].cfg) == 0 &&
              A.att[ax].outer.cfg.Kp == B.att[ax].outer.cfg.Kp && A.att[ax].outer.cfg.Ki == B.att[ax].outer.cfg.Ki);
      seq q = {88172645463325252ull};
      int same = 1;
      for (int k = 0; k < 4000; k++) {
        next_input(&q, &in);
        if (k == 2000) {
          ctl_flight_reset(&A);
          ctl_flight_reset(&B);
        }
        ctl_flight_step(&A, &in, &oa);
        ctl_flight_step(&B, &in, &ob);
        same = same && same_all(&oa, &ob);
      }
      CHECK(same);
    }

    /* ---- (2) different gains per axis: B's roll equals a controller initialised with
     * the roll gains (A), its pitch one initialised with the pitch gains (C) ---- */
    {
      ctl_flight_cfg g0 = def, g1 = def;
      g0.Kp_out = 0.9, g0.Ki_out = 0.0, g0.Kp_in = mode ? 15.0 : 0.8;
      g1.Kp_out = 3.1, g1.Ki_out = 1.7, g1.Kp_in = mode ? 30.0 : 0.45;
      ctl_flight_init(&A, &g0);
      ctl_flight_init(&C, &g1);
      ctl_flight_init(&B, &def);
      const ctl_flight_cfg* g[2] = {&g0, &g1};
      for (int ax = 0; ax < 2; ax++) {
        CHECK(ctl_flight_set_Kp_out(&B, ax, g[ax]->Kp_out) == 0);
        CHECK(consistent(&B));
        CHECK(ctl_flight_set_Ki_out(&B, ax, g[ax]->Ki_out) == 0);
        CHECK(consistent(&B));
        CHECK(ctl_flight_set_Kp_in(&B, ax, g[ax]->Kp_in) == 0);
        CHECK(consistent(&B));
      }
      for (int ax = 0; ax < 2; ax++) /* read back */
        CHECK(ctl_flight_Kp_out(&B, ax) == g[ax]->Kp_out && ctl_flight_Ki_out(&B, ax) == g[ax]->Ki_out &&
              ctl_flight_Kp_in(&B, ax) == g[ax]->Kp_in);
      seq q = {0x9E3779B97F4A7C15ull};
      int same = 1;
      for (int k = 0; k < 4000; k++) {
        next_input(&q, &in);
        ctl_flight_step(&A, &in, &oa);
        ctl_flight_step(&B, &in, &ob);
        ctl_flight_step(&C, &in, &oc);
        same = same && same_axis(&ob, &oa, CTL_AXIS_ROLL) && same_axis(&ob, &oc, CTL_AXIS_PITCH) && same_hy(&ob, &oa);
      }
      CHECK(same);
    }

    /* ---- (3) a gain schedule (the critical-gain experiment): Kp_out of one axis
     * changed every tick by the setter vs by the legacy direct write of the owner.
     * The legacy way leaves the mirror stale; the setter does not. ---- */
    {
      ctl_flight_init(&L, &def);
      ctl_flight_init(&N, &def);
      seq q = {12345};
      int same = 1;
      double K = 0.0;
      for (int k = 0; k < 3000; k++) {
        next_input(&q, &in);
        K = 0.5 + 0.003 * (k / 100);
        L.att[CTL_AXIS_PITCH].outer.cfg.Kp = K; /* legacy */
        CHECK(ctl_flight_set_Kp_out(&N, CTL_AXIS_PITCH, K) == 0);
        ctl_flight_step(&L, &in, &oa);
        ctl_flight_step(&N, &in, &ob);
        same = same && same_all(&oa, &ob);
      }
      CHECK(same);
      CHECK(ctl_flight_Kp_out(&N, CTL_AXIS_PITCH) == K && N.att[CTL_AXIS_PITCH].cfg.Kp_out == K);
      CHECK(consistent(&N));
      CHECK(!consistent(&L)); /* the stale mirror the setters exist to avoid */
    }

    /* ---- (4) the open angle loop against the legacy opening (Kp_out = 0 on the
     * owner, the rate loop gain Kp_in written, the rate step injected as
     * u_add = Kp_in r), with Ki_out = 0 as in free flight: bit-identical ---- */
    {
      ctl_flight_cfg g = def;
      g.Ki_out = 0.0;
      ctl_flight_init(&L, &g);
      ctl_flight_init(&N, &g);
      const int ax = CTL_AXIS_ROLL;
      const double Kp_rate = mode ? 18.0 : 1.5;
      CHECK(ctl_flight_set_angle_loop_open(&N, ax, 1) == 0);
      CHECK(ctl_flight_set_Kp_in(&N, ax, Kp_rate) == 0);
      CHECK(ctl_flight_angle_loop_open(&N, ax) == 1 && ctl_flight_angle_loop_open(&N, 1 - ax) == 0);
      CHECK(ctl_flight_Kp_out(&N, ax) == g.Kp_out); /* kept while open */
      seq q = {777};
      int same = 1, zero_ref = 1, law = 1;
      for (int k = 0; k < 3000; k++) {
        next_input(&q, &in);
        double r = 0.02 * urand(&q); /* rate step, rad/s */
        ctl_flight_input inL = in, inN = in;
        L.att[ax].outer.cfg.Kp = 0.0; /* legacy, as the rate-step experiment did */
        L.att[ax].cfg.Kp_in = Kp_rate;
        inL.u_att_add[ax] = Kp_rate * r;
        inN.u_att_add[ax] = ctl_flight_u_add_for_rate(&N, ax, r);
        ctl_flight_step(&L, &inL, &oa);
        ctl_flight_step(&N, &inN, &ob);
        same = same && same_all(&oa, &ob);
        zero_ref = zero_ref && ob.rate_ref_rad_s[ax] == 0.0;
        /* the law of the open loop, unsaturated ticks: u = Kp_in (r - PT1(rate)) + the
         * other u_add, to rounding: the two sides differ only in the order of a few
         * operations on terms of size Kp_in |r|, Kp_in |PT1(rate)| and |u_add|, each
         * rounded to half an ulp: 4 eps times their sum bounds it */
        double u_max = mode ? def.domega_att_max_rad_s : def.u_max_m, f = N.att[ax].rate_f_rad_s;
        if (fabs(ob.u_att[ax]) < u_max)
          law = law && fabs(ob.u_att[ax] - Kp_rate * (r - f)) <=
                           4.0 * 2.2204460492503131e-16 * (Kp_rate * (fabs(r) + fabs(f)));
      }
      CHECK(same);
      CHECK(zero_ref);
      CHECK(law);
      CHECK(ctl_flight_Kp_out(&N, ax) == g.Kp_out && consistent(&N));
      /* closing gives the closed law again, with the gain that was kept */
      CHECK(ctl_flight_set_angle_loop_open(&N, ax, 0) == 0);
      in.u_att_add[ax] = 0.0;
      in.ref_euler_rad[ax] = 0.01;
      in.euler_rad[ax] = 0.0;
      ctl_flight_step(&N, &in, &ob);
      CHECK(ob.rate_ref_rad_s[ax] == g.Kp_out * 0.01 + N.att[ax].outer.integ);
    }

    /* ---- (5) Ki_out > 0: the legacy opening kept integrating the angle error; the
     * open mode does not: its integrator is frozen and resumes on closing ---- */
    {
      ctl_flight_cfg g = def;
      g.Ki_out = 1.0;
      ctl_flight_init(&N, &g);
      ctl_flight_init(&L, &g);
      const int ax = CTL_AXIS_PITCH;
      memset(&in, 0, sizeof in);
      in.ref_euler_rad[ax] = 0.02; /* small: u = Kp_in Kp_out 0.02 does not saturate */
      for (int k = 0; k < 100; k++) {
        ctl_flight_step(&N, &in, &ob);
        ctl_flight_step(&L, &in, &oa);
      }
      double I0 = N.att[ax].outer.integ;
      CHECK(I0 > 0.0 && I0 == L.att[ax].outer.integ);
      CHECK(ctl_flight_set_angle_loop_open(&N, ax, 1) == 0);
      for (int k = 0; k < 100; k++) {
        L.att[ax].outer.cfg.Kp = 0.0;
        ctl_flight_step(&N, &in, &ob);
        ctl_flight_step(&L, &in, &oa);
      }
      CHECK(N.att[ax].outer.integ == I0); /* frozen */
      CHECK(ob.rate_ref_rad_s[ax] == 0.0);
      CHECK(L.att[ax].outer.integ > I0 && oa.rate_ref_rad_s[ax] > I0); /* legacy: the I part still acts */
      /* reset clears the frozen integrator and keeps the mode */
      snap = N;
      ctl_flight_reset(&N);
      CHECK(N.att[ax].outer.integ == 0.0 && ctl_flight_angle_loop_open(&N, ax) == 1);
      N = snap;
      CHECK(ctl_flight_set_angle_loop_open(&N, ax, 0) == 0);
      ctl_flight_step(&N, &in, &ob);
      /* the PI output P + I + D with D = 0 (Kd = 0), in the controller's order */
      CHECK(ob.rate_ref_rad_s[ax] == g.Kp_out * 0.02 + I0 + 0.0);
    }

    /* ---- (6) a new Ki_out keeps the integrator: the tick after the change gives the
     * same rate reference as without the change ---- */
    {
      ctl_flight_init(&A, &def);
      ctl_flight_init(&B, &def);
      memset(&in, 0, sizeof in);
      in.ref_euler_rad[0] = in.ref_euler_rad[1] = 0.02;
      for (int k = 0; k < 50; k++) {
        ctl_flight_step(&A, &in, &oa);
        ctl_flight_step(&B, &in, &ob);
      }
      CHECK(ctl_flight_set_Ki_out(&B, 0, 5.0) == 0);
      ctl_flight_step(&A, &in, &oa);
      ctl_flight_step(&B, &in, &ob);
      CHECK(oa.rate_ref_rad_s[0] == ob.rate_ref_rad_s[0] && same_all(&oa, &ob));
      ctl_flight_step(&A, &in, &oa);
      ctl_flight_step(&B, &in, &ob);
      CHECK(oa.rate_ref_rad_s[0] != ob.rate_ref_rad_s[0] && oa.rate_ref_rad_s[1] == ob.rate_ref_rad_s[1]);
    }

    /* ---- (7) invalid calls are refused and change nothing ---- */
    {
      ctl_flight_init(&B, &def);
      memcpy(&snap, &B, sizeof B);
      const int bad_axis[] = {-1, 2, 100};
      for (int i = 0; i < 3; i++) {
        int ax = bad_axis[i];
        CHECK(ctl_flight_set_Kp_out(&B, ax, 1.0) == -1);
        CHECK(ctl_flight_set_Ki_out(&B, ax, 1.0) == -1);
        CHECK(ctl_flight_set_Kp_in(&B, ax, 1.0) == -1);
        CHECK(ctl_flight_set_angle_loop_open(&B, ax, 1) == -1);
        CHECK(isnan(ctl_flight_Kp_out(&B, ax)) && isnan(ctl_flight_Ki_out(&B, ax)) && isnan(ctl_flight_Kp_in(&B, ax)));
        CHECK(ctl_flight_angle_loop_open(&B, ax) == -1);
        CHECK(isnan(ctl_flight_u_add_for_rate(&B, ax, 0.1)));
      }
      const double bad_gain[] = {-1.0, -1e-300, NAN, INFINITY, -INFINITY};
      for (int i = 0; i < 5; i++) {
        for (int ax = 0; ax < 2; ax++) {
          CHECK(ctl_flight_set_Kp_out(&B, ax, bad_gain[i]) == -1);
          CHECK(ctl_flight_set_Ki_out(&B, ax, bad_gain[i]) == -1);
          CHECK(ctl_flight_set_Kp_in(&B, ax, bad_gain[i]) == -1);
        }
      }
      CHECK(memcmp(&snap, &B, sizeof B) == 0);
      /* zero is a valid gain (an axis with Kp_in = 0 commands only u_add) */
      CHECK(ctl_flight_set_Kp_in(&B, 0, 0.0) == 0 && ctl_flight_Kp_in(&B, 0) == 0.0);
    }

    /* ---- (8) height and yaw switches: the setters before the first tick give the
     * numbers of the cfg switches; off holds the collective at hover; switching an
     * off loop on starts it as after init; the current setting changes nothing ---- */
    {
      ctl_flight_cfg off = def;
      off.height_enabled = 0;
      off.yaw_enabled = 0;
      ctl_flight_init(&A, &off);
      ctl_flight_init(&B, &def);
      CHECK(ctl_flight_height_enabled(&A) == 0 && ctl_flight_yaw_enabled(&A) == 0);
      CHECK(ctl_flight_height_enabled(&B) == 1 && ctl_flight_yaw_enabled(&B) == 1);
      ctl_flight_set_height_enabled(&B, 0);
      ctl_flight_set_yaw_enabled(&B, 0);
      CHECK(ctl_flight_height_enabled(&B) == 0 && ctl_flight_yaw_enabled(&B) == 0);
      seq q = {4242};
      int same = 1, held = 1;
      for (int k = 0; k < 2000; k++) {
        next_input(&q, &in);
        ctl_flight_step(&A, &in, &oa);
        ctl_flight_step(&B, &in, &ob);
        same = same && same_all(&oa, &ob);
        held = held && ob.collective_rad_s == def.omega_hover_rad_s && ob.vz_ref_m_s == 0.0 &&
               ob.domega_yaw_rad_s == 0.0 && ob.yaw_rate_ref_rad_s == 0.0;
      }
      CHECK(same);
      CHECK(held);
      /* state while off is kept: run on, then off (the integrator stays), then on
       * again: cleared, and from then on the loop gives the numbers of a fresh one.
       * Kd_vz = 2 so that a stale previous climb rate would show as a kick. */
      ctl_flight_cfg g = def;
      g.Kd_vz = 2.0;
      ctl_flight_init(&B, &g);
      memset(&in, 0, sizeof in);
      in.ref_height_m = 0.3;
      in.vz_m_s = 0.1;
      for (int k = 0; k < 100; k++) ctl_flight_step(&B, &in, &ob);
      double I = B.height.vz_pid.integ;
      CHECK(I != 0.0);
      memcpy(&snap, &B, sizeof B);
      ctl_flight_set_height_enabled(&B, 1); /* already on: nothing changes */
      ctl_flight_set_yaw_enabled(&B, 7);    /* any nonzero is on */
      CHECK(memcmp(&snap, &B, sizeof B) == 0);
      ctl_flight_set_height_enabled(&B, 0);
      for (int k = 0; k < 50; k++) ctl_flight_step(&B, &in, &ob);
      CHECK(B.height.vz_pid.integ == I);
      ctl_flight_set_height_enabled(&B, 1);
      CHECK(B.height.vz_pid.integ == 0.0 && B.height.vz_pid.started == 0);
      ctl_flight_init(&C, &g); /* the fresh one */
      seq r = {99};
      same = 1;
      for (int k = 0; k < 2000; k++) {
        next_input(&r, &in);
        ctl_flight_step(&B, &in, &ob);
        ctl_flight_step(&C, &in, &oc);
        same = same && same_hy(&ob, &oc);
      }
      CHECK(same);
      /* reset keeps the switches */
      ctl_flight_set_yaw_enabled(&B, 0);
      ctl_flight_reset(&B);
      CHECK(ctl_flight_height_enabled(&B) == 1 && ctl_flight_yaw_enabled(&B) == 0);
    }

    /* ---- (9) the height and yaw gains through their modules' setters on the flight
     * controller: the numbers of a controller initialised with them ---- */
    {
      ctl_flight_cfg g = def;
      g.Kp_z = 0.5, g.Kp_vz = 80.0, g.Ki_vz = 5.0, g.Kd_vz = 1.0, g.Kp_yaw = 0.5, g.Kp_yaw_rate = 1000.0;
      ctl_flight_init(&A, &g);
      ctl_flight_init(&B, &def);
      CHECK(ctl_height_set_Kp_z(&B.height, g.Kp_z) == 0 && ctl_height_set_Kp_vz(&B.height, g.Kp_vz) == 0 &&
            ctl_height_set_Ki_vz(&B.height, g.Ki_vz) == 0 && ctl_height_set_Kd_vz(&B.height, g.Kd_vz) == 0);
      CHECK(ctl_yaw_set_Kp_yaw(&B.yaw, g.Kp_yaw) == 0 && ctl_yaw_set_Kp_yaw_rate(&B.yaw, g.Kp_yaw_rate) == 0);
      CHECK(consistent(&B));
      seq q = {31337};
      int same = 1;
      for (int k = 0; k < 3000; k++) {
        next_input(&q, &in);
        ctl_flight_step(&A, &in, &oa);
        ctl_flight_step(&B, &in, &ob);
        same = same && same_all(&oa, &ob);
      }
      CHECK(same);
    }
  }
  return TEST_SUMMARY();
}
