/* lib/mmcsim.h: a simulation stepped through the library is `mmcsim run`'s, to the last printed
 * digit; references, reset, errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmcsim.h"
#include "sim_log.h"
#include "test_cli.h"
#include "test_util.h"

static const char* k_scen = MMC_SOURCE_DIR "/scenarios/flight_steps.yaml";

/* The row the library shows now, formatted as the log writes it. */
static void lib_row(const mmcsim_sim* s, char* out, size_t n) {
  size_t used = 0;
  for (int c = 0; c < sim_log_column_count(); c++) {
    double v = NAN;
    mmcsim_get(s, sim_log_columns()[c].name, &v);
    char buf[40];
    sim_log_format_g9(buf, v);
    used += (size_t)snprintf(out + used, n - used, "%s%s", c ? "," : "", buf);
  }
}

/* Step flight_steps through the library, tick by tick, against the log of `mmcsim run` on it. */
static void same_as_run(const char* exe) {
  char dir[] = "/tmp/mmc_lib_XXXXXX", args[2048], out[4096], path[1100];
  CHECK(mkdtemp(dir) != NULL);
  snprintf(args, sizeof args, "run '%s' --out '%s'", k_scen, dir);
  CHECK(test_cli_run(exe, NULL, args, out, sizeof out, 0) == 0);
  snprintf(path, sizeof path, "%s/log.csv", dir);
  char* log = test_slurp(path);
  CHECK(log != NULL);
  char err[512];
  mmcsim_sim* s = mmcsim_open(k_scen, NULL, 0, err, sizeof err);
  CHECK(s != NULL);
  if (!log || !s) return;
  char* line = strchr(log, '\n') + 1; /* past the header */
  long rows = 0, same = 0;
  int st = 0;
  char row[4096];
  while (line && *line) { /* plain CSV: rows to the end */
    char* eol = strchr(line, '\n');
    *eol = '\0';
    lib_row(s, row, sizeof row);
    same += strcmp(row, line) == 0;
    if (strcmp(row, line) && rows - same < 3) fprintf(stderr, "t %ld: lib %s\n        run %s\n", rows, row, line);
    rows++;
    line = eol + 1;
    if (*line) st = mmcsim_step(s, 1);
  }
  CHECK(rows == 6801);   /* duration 68 s / T_s 0.01 s + the row at t = 0 */
  CHECK(same == rows);   /* every row: the same code path, so the same digits */
  CHECK(st == 1);        /* the last step ends the run */
  CHECK(!strcmp(mmcsim_status(s), "ok"));
  CHECK(mmcsim_step(s, 1) == 1); /* after the end nothing moves */
  CHECK_NEAR(mmcsim_time(s), 68.0, 1e-9); /* the last tick's time, to rounding of k T_s */
  mmcsim_close(s);
  free(log);
  remove(path);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  remove(path);
  rmdir(dir);
}

static void refs_and_reset(void) {
  char err[512];
  mmcsim_sim* s = mmcsim_open(k_scen, NULL, 0, err, sizeof err);
  CHECK(s != NULL);
  if (!s) return;
  double v = -1;
  CHECK(mmcsim_get(s, "t_s", &v) == 0 && v == 0.0);
  CHECK(mmcsim_get(s, "no_such_column", &v) == -1);
  CHECK(mmcsim_set_ref(s, "pitch", 5) == -1 && strstr(mmcsim_status(s), "unknown reference 'pitch'"));
  CHECK(mmcsim_set_ref(s, "pitch_deg", 85) == -1 && strstr(mmcsim_status(s), "out of range"));
  /* a held pitch reference of 5 deg from t = 0 (the schedule's first step is roll at 2 s): the
   * cascade's angle loop sees an integrating plant (38), a type-1 loop without steady-state error;
   * its 2 % settling time is 3.1 s (README: pitch steps 3.11-3.17 s), so after 10 s the pitch is
   * within 2 % of 5 deg */
  CHECK(mmcsim_set_ref(s, "pitch_deg", 5) == 0);
  CHECK(mmcsim_step(s, 1000) == 0);
  CHECK_NEAR(mmcsim_time(s), 10.0, 1e-9);
  CHECK(mmcsim_get(s, "pitch_deg", &v) == 0);
  CHECK_NEAR(v, 5.0, 0.02 * 5.0);
  CHECK(mmcsim_get(s, "pitch_ref_deg", &v) == 0 && v == 5.0); /* the log shows the held reference */
  /* reset: back to t = 0 and the initial state (level, 5 m), the schedule's references again */
  CHECK(mmcsim_reset(s) == 0);
  CHECK(mmcsim_get(s, "t_s", &v) == 0 && v == 0.0);
  CHECK(mmcsim_get(s, "pitch_deg", &v) == 0 && v == 0.0);
  CHECK(mmcsim_get(s, "pos_z_m", &v) == 0 && v == 5.0);
  CHECK(mmcsim_step(s, 300) == 0);
  CHECK(mmcsim_get(s, "pitch_ref_deg", &v) == 0 && v == 0.0); /* no hold after the reset */
  CHECK(mmcsim_get(s, "roll_ref_deg", &v) == 0 && v == 5.0);  /* the schedule: roll 5 deg from t = 2 s */
  mmcsim_close(s);
}

static void errors(void) {
  char err[512] = "";
  CHECK(mmcsim_open("/no/such.yaml", NULL, 0, err, sizeof err) == NULL);
  CHECK(strstr(err, "/no/such.yaml") != NULL);
  const char* bad[] = {"I_yy=0.01"}; /* the same refusal as `mmcsim run --set I_yy=0.01` */
  CHECK(mmcsim_open(k_scen, bad, 1, err, sizeof err) == NULL);
  CHECK(strstr(err, "I_yy") != NULL);
  const char* typo[] = {"z_mm=1"};
  CHECK(mmcsim_open(k_scen, typo, 1, err, sizeof err) == NULL);
  CHECK(strstr(err, "did you mean 'z_m'") != NULL);
  CHECK(mmcsim_open(MMC_SOURCE_DIR "/scenarios/crossover_mmc.yaml", NULL, 0, err, sizeof err) == NULL);
  CHECK(strstr(err, "kind frequency_response cannot be stepped") != NULL);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: lib_api_test MMCSIM\n");
    return 2;
  }
  same_as_run(argv[1]);
  refs_and_reset();
  errors();
  return TEST_SUMMARY();
}
