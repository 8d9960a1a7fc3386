/* The paper's Table 1 (MODEL.md section 1) as test input, for the tests that are pure C (analysis,
 * controllers) and so carry their own copy; the model's MJCF is the home of these values, and tests of
 * the command read them from models/mmc_quad.xml (header-only, like test_util.h). */
#ifndef MMC_TEST_TABLE1_H
#define MMC_TEST_TABLE1_H

#include <string.h>

#include "mmc_params.h"

/* p = Table 1, everything else 0 (I_zz = 12, not in Table 1: our estimate). */
static inline void test_table1(mmc_params* p) {
  memset(p, 0, sizeof(*p));
  p->I_xx = 6.8;
  p->I_yy = 6.5;
  p->I_zz = 12.0;
  p->m = 1.0;
  p->M = 34.0;
  p->b_f = 4.56e-4;
  p->b_m = 0.01;
  p->omega_0 = 427.4311;
  p->omega_max = 656.0;
  p->L = 0.84;
  p->nu = 0.92;
  p->omega_mm = 17.0;
  p->zeta_mm = 0.85;
  p->T_r = 0.2;
  p->dl = 0.25;
  p->z_m = 0.05;
  p->T_s = 0.01;
  p->r = 0.045;
  p->g = 9.81;
  p->Kp_in = 0.7;
  p->Kp_out = 1.4;
  p->Ki_out = 1.0;
  p->T_f = 0.02;
}

#endif
