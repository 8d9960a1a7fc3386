/* The vehicle's mass properties from the model: the plant a run simulates (sim_plant_from_model, at
 * qpos0 in body vehicle's frame) and the inertia of the current state (sim_vehicle_inertia, world
 * poses of mjData rotated into the body's frame).  Both sum the bodies of one subtree about its CoG. */
#include <stdlib.h>
#include <string.h>

#include "sim.h"

int sim_body_in_subtree(const mjModel* m, int b, int b0) {
  while (b > 0 && b != b0) b = m->body_parentid[b];
  return b == b0;
}

/* Mass, CoG and inertia about it (row-major, the frame of c and R) of the subtree of b0, each body's
 * CoG at c + 3 b and its principal frame's rotation (to that frame) at R + 9 b. */
static void subtree_inertia(const mjModel* m, int b0, const double* c, const double* R, double* mass_kg,
                            double com[3], double I[9]) {
  double mt = 0.0;
  memset(com, 0, 3 * sizeof *com);
  memset(I, 0, 9 * sizeof *I);
  for (int b = 1; b < m->nbody; b++) {
    if (!sim_body_in_subtree(m, b, b0)) continue;
    mt += m->body_mass[b];
    for (int k = 0; k < 3; k++) com[k] += m->body_mass[b] * c[3 * b + k];
  }
  for (int k = 0; k < 3; k++) com[k] /= mt;
  for (int b = 1; b < m->nbody; b++) {
    if (!sim_body_in_subtree(m, b, b0)) continue;
    const double* Rb = R + 9 * b;
    const double* dI = m->body_inertia + 3 * b;
    double rr[3] = {c[3 * b] - com[0], c[3 * b + 1] - com[1], c[3 * b + 2] - com[2]};
    double r2 = rr[0] * rr[0] + rr[1] * rr[1] + rr[2] * rr[2];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double rot = 0.0;
        for (int k = 0; k < 3; k++) rot += Rb[3 * i + k] * dI[k] * Rb[3 * j + k];
        I[3 * i + j] += rot + m->body_mass[b] * ((i == j ? r2 : 0.0) - rr[i] * rr[j]);
      }
  }
  *mass_kg = mt;
}

/* Frame of body b relative to body b0 (an ancestor), its joints at qpos0: position p, rotation R
 * (row-major, b's frame to b0's). */
static void frame_in(const mjModel* m, int b, int b0, double p[3], double R[9]) {
  double pp[3] = {0, 0, 0}, RR[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int x = b; x != b0 && x > 0; x = m->body_parentid[x]) {
    double Rq[9], np[3], nR[9];
    mju_quat2Mat(Rq, m->body_quat + 4 * x);
    mju_mulMatVec(np, Rq, pp, 3, 3);
    for (int k = 0; k < 3; k++) pp[k] = np[k] + m->body_pos[3 * x + k];
    mju_mulMatMat(nR, Rq, RR, 3, 3, 3);
    memcpy(RR, nR, sizeof RR);
  }
  memcpy(p, pp, sizeof pp);
  memcpy(R, RR, sizeof RR);
}

int sim_plant_from_model(const mjModel* m, const mmc_vehicle* v, sim_plant* out) {
  int b0 = v->body;
  double* c = calloc((size_t)m->nbody, 12 * sizeof *c); /* CoGs (3 per body), then rotations (9) */
  if (!c) return -1;
  double* R = c + 3 * (size_t)m->nbody;
  double mr = 0.0, comr = 0.0, zmass = 0.0;
  for (int b = 1; b < m->nbody; b++) {
    if (!sim_body_in_subtree(m, b, b0)) continue;
    double pos[3], Rf[9], Ri[9];
    frame_in(m, b, b0, pos, Rf);
    mju_mulMatVec(c + 3 * b, Rf, m->body_ipos + 3 * b, 3, 3);
    for (int k = 0; k < 3; k++) c[3 * b + k] += pos[k];
    mju_quat2Mat(Ri, m->body_iquat + 4 * b);
    mju_mulMatMat(R + 9 * b, Rf, Ri, 3, 3, 3); /* principal frame to b0's */
    int is_mass = 0;
    for (int j = 0; j < 4; j++) is_mass |= b == v->body_mass[j];
    if (is_mass) {
      zmass += 0.25 * c[3 * b + 2];
    } else {
      mr += m->body_mass[b];
      comr += m->body_mass[b] * c[3 * b + 2];
    }
  }
  double I[9];
  subtree_inertia(m, b0, c, R, &out->mass_kg, out->cog_b_m, I);
  for (int k = 0; k < 3; k++) out->inertia_kgm2[k] = I[4 * k];
  out->z_m_m = zmass - (mr > 0.0 ? comr / mr : 0.0);
  free(c);
  return 0;
}

void sim_vehicle_inertia(const mjModel* m, const mjData* d, const mmc_vehicle* v, double* mass_kg,
                         double inertia_b[9]) {
  double com[3], I[9];
  subtree_inertia(m, v->body, d->xipos, d->ximat, mass_kg, com, I);
  /* world to the rigid body's frame: Rv^T I Rv */
  const double* Rv = d->xmat + 9 * v->body;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double acc = 0.0;
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) acc += Rv[3 * k + i] * I[3 * k + l] * Rv[3 * l + j];
      inertia_b[3 * i + j] = acc;
    }
}
