/* Nominal parameters for the controller tests: the paper's Table 1 (MODEL.md
 * section 1) and the controller gains the brief gives (I_zz = 12, Kp_z = 1.0,
 * Kp_vz = 40, Ki_vz = 10, Kd_vz = 0, Kp_yaw = 0.2, Kp_yaw_rate = 400,
 * Kp_in_rotor = 20, Kp_out_rotor = 0.8), tests/test_table1.h's copy. */
#ifndef CTL_TEST_PARAMS_H
#define CTL_TEST_PARAMS_H

#include <math.h>

#include "test_table1.h"

static inline void ctl_test_params(mmc_params* p) {
  test_table1(p);
  /* 20 kg of thrust per rotor (MODEL.md section 2): b_f W^2 = 20 g */
  p->omega_max = sqrt(20.0 * p->g / p->b_f);
  p->Kp_in_rotor = 20.0;
  p->Kp_out_rotor = 0.8;
  p->Kp_z = 1.0;
  p->Kp_vz = 40.0;
  p->Ki_vz = 10.0;
  p->Kd_vz = 0.0;
  p->Kp_yaw = 0.2;
  p->Kp_yaw_rate = 400.0;
  p->vz_max = 1.0; /* models/vehicle_params.xml */
}

#endif
