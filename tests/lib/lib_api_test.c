/* include/mmcsim/mmcsim.h: a simulation stepped through the library is `mmcsim run`'s, to the last printed
 * digit; references, reset, errors. */
#include <cjson/cJSON.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmcsim/mmcsim.h"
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

/* The bulk calls: a row is every column mmcsim_get gives; step_rows is step + get_row per tick; the
 * summary of the ended run is summary.json's object. */
static void bulk_and_summary(void) {
  char err[512];
  mmcsim_sim* s = mmcsim_open(k_scen, NULL, 0, err, sizeof err);
  CHECK(s != NULL);
  if (!s) return;
  int nc = mmcsim_column_count(s);
  CHECK(nc == sim_log_column_count());
  CHECK(!strcmp(mmcsim_column_name(s, 0), "t_s") && !strcmp(mmcsim_column_unit(s, 0), "s"));
  CHECK(mmcsim_column_name(s, nc) == NULL && mmcsim_column_name(s, -1) == NULL);
  double row[256], v;
  CHECK(mmcsim_get_row(s, row, nc - 1) == -1);
  CHECK(mmcsim_summary_json(s) == NULL); /* not before the end */
  double* rows = malloc(sizeof(double) * 7000 * (size_t)nc);
  int n = 0;
  CHECK(mmcsim_step_rows(s, 500, rows, nc, &n) == 0 && n == 500);
  CHECK(mmcsim_get_row(s, row, nc) == 0);
  int same = 1;
  for (int c = 0; c < nc; c++) {
    CHECK(mmcsim_get(s, mmcsim_column_name(s, c), &v) == 0);
    same &= memcmp(&v, &row[c], sizeof v) == 0 && memcmp(&v, &rows[499 * nc + c], sizeof v) == 0;
  }
  CHECK(same);
  CHECK_NEAR(rows[0], 0.01, 1e-12); /* the first row is the tick after t = 0 */
  CHECK(mmcsim_step_rows(s, 7000, rows, nc, &n) == 1 && n == 6300); /* ends with the row of 68 s: tick 6800 */
  CHECK_NEAR(rows[(size_t)(n - 1) * (size_t)nc], 68.0, 1e-9);
  const char* js = mmcsim_summary_json(s);
  CHECK(js != NULL);
  cJSON* o = js ? cJSON_Parse(js) : NULL;
  CHECK(o != NULL);
  cJSON* st = cJSON_GetObjectItemCaseSensitive(o, "status");
  CHECK(cJSON_IsString(st) && !strcmp(st->valuestring, "ok"));
  cJSON* steps = cJSON_GetObjectItemCaseSensitive(o, "steps");
  CHECK(cJSON_IsArray(steps) && cJSON_GetArraySize(steps) > 0);
  cJSON_Delete(o);
  free(rows);
  mmcsim_close(s);
}

/* A force on the vehicle: 50 N along world y from hover, before the schedule's first step at 2 s,
 * moves it by (F / M) t^2 / 2 more than the same run without it (set after the tick at t = 0, it
 * acts from the physics steps after t = 0.01 s on: t = 0.99 s at the tick of t = 1 s). */
static void force(void) {
  const char* sets[] = {"M=34"};
  char err[512];
  mmcsim_sim* a = mmcsim_open(k_scen, sets, 1, err, sizeof err);
  mmcsim_sim* b = mmcsim_open(k_scen, sets, 1, err, sizeof err);
  CHECK(a && b);
  if (!a || !b) return;
  double bad[3] = {0, NAN, 0}, f[3] = {0, 50, 0};
  CHECK(mmcsim_set_force(b, bad, NULL) == -1 && strstr(mmcsim_status(b), "finite"));
  CHECK(mmcsim_set_force(b, f, NULL) == 0);
  CHECK(mmcsim_step(a, 100) == 0 && mmcsim_step(b, 100) == 0);
  double ya, yb;
  mmcsim_get(a, "pos_y_m", &ya);
  mmcsim_get(b, "pos_y_m", &yb);
  /* 0.5 (50 / 34) 0.99^2 = 0.7207 m; the force acts at the rigid body's centre of mass, not at the
   * vehicle's CoG: its moment rolls the vehicle (0.85 deg at 1 s, the P-P cascade keeps an error
   * against a constant moment), and the tilted thrust takes g sin(phi), up to 10 % of F / M at the
   * end, about 2 % of the displacement: 3 % */
  CHECK_REL(yb - ya, 0.5 * 50.0 / 34.0 * 0.99 * 0.99, 0.03);
  /* reset clears the force: the same run as the one without it */
  CHECK(mmcsim_reset(b) == 0 && mmcsim_reset(a) == 0);
  CHECK(mmcsim_step(a, 100) == 0 && mmcsim_step(b, 100) == 0);
  mmcsim_get(a, "pos_y_m", &ya);
  mmcsim_get(b, "pos_y_m", &yb);
  CHECK(ya == yb);
  mmcsim_close(a);
  mmcsim_close(b);
}

/* Distinct sims in distinct threads: each gives the rows it gives alone. */
typedef struct thread_run {
  const char* set;
  double* rows;
  int n;
} thread_run;

static void* fly_rows(void* arg) {
  thread_run* t = arg;
  char err[512];
  const char* sets[] = {t->set};
  mmcsim_sim* s = mmcsim_open(k_scen, sets, 1, err, sizeof err);
  if (!s) return NULL;
  mmcsim_step_rows(s, 2000, t->rows, sim_log_column_count(), &t->n);
  mmcsim_close(s);
  return NULL;
}

static void threads(void) {
  int nc = sim_log_column_count();
  thread_run alone[2], par[2];
  const char* set[2] = {"Kp_out=1.4", "Kp_out=1.0"};
  for (int i = 0; i < 2; i++) {
    alone[i] = (thread_run){set[i], calloc((size_t)2000 * nc, sizeof(double)), 0};
    par[i] = (thread_run){set[i], calloc((size_t)2000 * nc, sizeof(double)), 0};
    fly_rows(&alone[i]);
  }
  pthread_t th[2];
  for (int i = 0; i < 2; i++) CHECK(pthread_create(&th[i], NULL, fly_rows, &par[i]) == 0);
  for (int i = 0; i < 2; i++) pthread_join(th[i], NULL);
  for (int i = 0; i < 2; i++) {
    CHECK(alone[i].n == 2000 && par[i].n == 2000);
    CHECK(memcmp(alone[i].rows, par[i].rows, sizeof(double) * 2000 * (size_t)nc) == 0);
  }
  CHECK(memcmp(alone[0].rows, alone[1].rows, sizeof(double) * 2000 * (size_t)nc) != 0); /* the gains differ */
  for (int i = 0; i < 2; i++) {
    free(alone[i].rows);
    free(par[i].rows);
  }
}

/* mmcsim_open_controller: a table of another ABI version, or none, is refused at open. */
static void* no_init(const mmcsim_ctl_config* c, void* user, char* err, size_t errsz) {
  (void)c, (void)user, (void)err, (void)errsz;
  return NULL;
}
static void no_reset(void* s) { (void)s; }
static void no_update(void* s, const mmcsim_ctl_input* in, mmcsim_ctl_output* out) { (void)s, (void)in, (void)out; }

static void open_controller(void) {
  char err[512] = "";
  mmcsim_controller t = {.abi_version = MMCSIM_CONTROLLER_ABI_VERSION + 1, .name = "t", .outputs = MMCSIM_CTL_MASSES,
                         .init = no_init, .reset = no_reset, .update = no_update};
  CHECK(mmcsim_open_controller(k_scen, NULL, 0, NULL, NULL, err, sizeof err) == NULL && strstr(err, "no controller"));
  CHECK(mmcsim_open_controller(k_scen, NULL, 0, &t, NULL, err, sizeof err) == NULL && strstr(err, "ABI version 2"));
  t.abi_version = MMCSIM_CONTROLLER_ABI_VERSION;
  CHECK(mmcsim_open_controller(k_scen, NULL, 0, &t, NULL, err, sizeof err) == NULL &&
        strstr(err, "controller t (in process): init failed"));
  double v;
  mmcsim_sim* s = mmcsim_open(k_scen, NULL, 0, err, sizeof err);
  CHECK(s && mmcsim_get_param(s, "Kp_out", &v) == 0 && v == 1.4); /* flight_steps' params: */
  CHECK(s && mmcsim_get_param(s, "Kp_outt", &v) == -1);
  mmcsim_close(s);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: lib_api_test MMCSIM\n");
    return 2;
  }
  same_as_run(argv[1]);
  refs_and_reset();
  errors();
  bulk_and_summary();
  force();
  threads();
  open_controller();
  return TEST_SUMMARY();
}
