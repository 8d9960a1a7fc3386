/* Tests of runner/sim_log: header and row come from one list and agree; rows
 * round-trip; the file appears only when closed, plain CSV: the header, then rows, nothing else. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim_log.h"
#include "test_util.h"

static int count_char(const char* s, char c) {
  int n = 0;
  for (; *s; s++) n += *s == c;
  return n;
}

int main(void) {
  int nc = sim_log_column_count();
  /* the columns the log must have are all there */
  const char* required[] = {"t_s", "roll_deg", "pitch_deg", "yaw_deg", "p_deg_s", "q_deg_s", "r_deg_s",
                            "roll_ref_deg", "pitch_ref_deg", "yaw_ref_deg", "height_ref_m", "pos_x_m",
                            "pos_y_m", "pos_z_m", "vel_z_m_s", "mass1_m", "mass4_m", "mass1_ref_m",
                            "mass4_ref_m", "omega1_rad_s", "omega4_ref_rad_s", "thrust1_n", "thrust4_n"};
  for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
    if (sim_log_column_find(required[i]) < 0) fprintf(stderr, "missing column %s\n", required[i]);
    CHECK(sim_log_column_find(required[i]) >= 0);
  }
  CHECK(nc * (int)sizeof(double) == (int)sizeof(sim_log_row)); /* one double per column, no padding */
  /* the new columns researchers plot: world velocity, quaternion, mass velocities */
  const char* added[] = {"vel_x_m_s", "vel_y_m_s", "quat_w", "quat_z", "mass1_vel_m_s", "mass4_vel_m_s"};
  for (size_t i = 0; i < sizeof added / sizeof added[0]; i++) CHECK(sim_log_column_find(added[i]) >= 0);
  /* every column is documented in sim/README.md's table, with its unit */
  char* readme = test_slurp(MMC_SOURCE_DIR "/sim/README.md");
  CHECK(readme != NULL);
  for (int i = 0; readme && i < nc; i++) {
    char want[128];
    snprintf(want, sizeof want, "| `%s` | %s |", sim_log_columns()[i].name, sim_log_columns()[i].unit);
    if (!strstr(readme, want)) fprintf(stderr, "sim/README.md does not list the column: %s\n", want);
    CHECK(strstr(readme, want) != NULL);
  }
  free(readme);

  char dir[] = "/tmp/mmc_run_log_testXXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  char sub[256];
  snprintf(sub, sizeof sub, "%s/a/b", dir); /* nested dirs are created */
  sim_log log;
  char err[256];
  CHECK(sim_log_open(&log, sub, err, sizeof err) == 0);

  sim_log_row row;
  for (int i = 0; i < nc; i++) { /* distinct, awkward values per column */
    double v = (i + 1) * 1.2345678901234 * (i % 2 ? -1.0 : 1.0) * (i % 3 ? 1e-3 : 1e4);
    memcpy((char*)&row + sim_log_columns()[i].offset, &v, sizeof v);
  }
  CHECK(sim_log_append(&log, &row) == 0);
  CHECK(sim_log_append(&log, &row) == 0);
  char final_path[512];
  snprintf(final_path, sizeof final_path, "%s/log.csv", sub);
  CHECK(access(final_path, F_OK) != 0); /* not there until complete */
  CHECK(sim_log_close(&log, err, sizeof err) == 0);
  CHECK(access(log.file.tmp, F_OK) != 0);

  FILE* f = fopen(final_path, "r");
  CHECK(f != NULL);
  if (f) {
    char line[8192];
    CHECK(fgets(line, sizeof line, f) != NULL);
    CHECK(count_char(line, ',') == nc - 1);
    /* header names in column order */
    char* save = NULL;
    line[strcspn(line, "\n")] = '\0';
    char* tok = strtok_r(line, ",", &save);
    for (int i = 0; i < nc; i++, tok = strtok_r(NULL, ",", &save)) CHECK(tok && !strcmp(tok, sim_log_columns()[i].name));
    for (int k = 0; k < 2; k++) {
      CHECK(fgets(line, sizeof line, f) != NULL);
      CHECK(count_char(line, ',') == nc - 1);
      char* p = line;
      for (int i = 0; i < nc; i++) {
        char* end;
        double v = strtod(p, &end);
        /* %.9g keeps 9 significant digits: relative error <= 5e-9 */
        CHECK_REL(v, sim_log_get(&row, i), 5e-9);
        p = end + 1;
      }
    }
    CHECK(fgets(line, sizeof line, f) == NULL); /* no status or comment line after the rows */
    fclose(f);
  }
  /* an unwritable directory is reported with its name */
  CHECK(sim_log_open(&log, "/proc/mmc_no_such_dir", err, sizeof err) == -1);
  CHECK(strstr(err, "/proc/mmc_no_such_dir") != NULL);
  remove(final_path);

  /* The fast formatter against printf's %.9g: the same text for plain values,
   * and for random ones the same value to 9 digits (half a unit in the 9th
   * digit, 5e-9 relative; the formatter's own scaling error is ~1e-16). */
  const double plain[] = {0.0, 5.0, -5.0, 0.1, 1e-5, 1e-4, -2.5e-3, 123456789.0, 1234567891.0, 6.55e-7, 427.4311,
                          -389.015897, 1e21, 3e-22, 1e300, -0.0};
  for (size_t i = 0; i < sizeof plain / sizeof plain[0]; i++) {
    char a[64], b[64];
    sim_log_format_g9(a, plain[i]);
    snprintf(b, sizeof b, "%.9g", plain[i]);
    if (strcmp(a, b) != 0 && !(plain[i] == 0.0 && !strcmp(a, "0"))) fprintf(stderr, "format %s vs %s\n", a, b);
    CHECK(strcmp(a, b) == 0 || (plain[i] == 0.0 && !strcmp(a, "0")));
  }
  unsigned long long st = 88172645463325252ULL; /* xorshift, a fixed sequence */
  int same_text = 0, total = 20000;
  for (int i = 0; i < total; i++) {
    st ^= st << 13, st ^= st >> 7, st ^= st << 17;
    double mant = (double)(st >> 11) / 9007199254740992.0; /* [0, 1) */
    int ex = (int)(st % 40) - 20;
    double v = (st & 1 ? -1.0 : 1.0) * (0.5 + mant) * pow(10.0, ex);
    char a[64], b[64];
    sim_log_format_g9(a, v);
    snprintf(b, sizeof b, "%.9g", v);
    same_text += !strcmp(a, b);
    CHECK_REL(strtod(a, NULL), v, 5e-9);
  }
  /* the texts differ only where v lies within ~1e-16 of a rounding midpoint */
  CHECK(same_text >= total - 2);
  return TEST_SUMMARY();
}
