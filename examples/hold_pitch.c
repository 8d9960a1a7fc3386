/* hold_pitch: a program built against the installed libmmcsim (pkg-config mmcsim).  It opens a
 * scenario with one parameter changed, holds a pitch of 5 deg for 10 s (the nominal cascade settles
 * in about 3 s), flies the rest of the scenario and prints the attitude and the summary.
 *   cc hold_pitch.c $(pkg-config --cflags --libs mmcsim) -o hold_pitch
 *   ./hold_pitch SCENARIO.yaml */
#include <math.h>
#include <stdio.h>

#include <mmcsim/mmcsim.h>

int main(int argc, char** argv) {
  const char* sets[] = {"Kp_out=1.4"};
  char err[1024];
  mmcsim_sim* s = mmcsim_open(argc > 1 ? argv[1] : "flight_steps.yaml", sets, 1, err, sizeof err);
  if (!s) return fprintf(stderr, "hold_pitch: %s\n", err), 2;
  mmcsim_set_ref(s, "pitch_deg", 5.0);
  int rc = mmcsim_step(s, 1000); /* 10 s at T_s = 0.01 s */
  double pitch = NAN;
  mmcsim_get(s, "pitch_deg", &pitch);
  printf("t = %.2f s: pitch %.4f deg (reference 5)\n", mmcsim_time(s), pitch);
  int settled = rc == 0 && fabs(pitch - 5.0) < 0.1; /* within 2 % of the step */
  while (rc == 0) rc = mmcsim_step(s, 100);        /* to the end of the scenario: 1 */
  printf("t = %.2f s: %s\n%.300s...\n", mmcsim_time(s), mmcsim_status(s), mmcsim_summary_json(s));
  mmcsim_close(s);
  return settled && rc == 1 ? 0 : 1;
}
