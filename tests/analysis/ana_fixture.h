/* Test fixture: the paper's Table 1 (tests/test_table1.h) and a servo curve, as test input.
 * Tests of the command read the same values from models/mmc_quad.xml. */
#ifndef ANA_FIXTURE_H
#define ANA_FIXTURE_H

#include <math.h>

#include "test_table1.h"

static void ana_fixture_table1(mmc_params* p) {
  test_table1(p); /* I_zz: unused by the analysis */
  p->servo_torque_max = 3.0;  /* not in Table 1: only the inside-the-curve flag uses them */
  p->servo_speed_max = 300.0;
}

/* Half a unit in the 4th significant digit of a printed value: the tolerance of
 * "agrees to 4 significant digits". */
static double sig4_tol(double printed) {
  return 0.5 * pow(10.0, floor(log10(fabs(printed))) - 3.0);
}

#endif
