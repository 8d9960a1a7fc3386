/* The mouse through the window: mmcsim view on tests/data/hover_position.yaml (hover holding (0, 0,
 * 5 m) with the position loop, 14 s) under a virtual X server, the pointer driven with real X events
 * (xdotool, XTest; skipped, exit 77, when xvfb-run or xdotool is missing: scripts/deps.sh installs
 * both): ctrl held, the right button pressed at the window's centre (the vehicle: the free camera
 * looks at its centre of mass), dragged 30 px to the right, held, released.  What the GLFW callbacks
 * (mjv_select, mjv_initPerturb, mjv_movePerturb) and the pull hook (mjv_applyPerturbForce) make of
 * it, checked from the run's outputs:
 *  - the status (stderr and summary.json) says the mouse pulled body vehicle, and when;
 *  - while pulled, the vehicle stands where the drag put the perturbation's reference:
 *    mjv_movePerturb moves it by (30 / 480 window heights) x scale, scale = mjv_frustumHeight
 *    (2 tan(fovy / 2), fovy 45 deg) x the depth of the body from the camera (its distance, 4 m:
 *    the camera looks at the system's centre of mass, the hub's is 6 mm from it): 0.2071 m,
 *    horizontally along the camera's right (azimuth 30 deg: the world direction -60 deg).  MuJoCo
 *    2.2.2 pulls with a spring of 100 (vis.map.stiffness) x 32.6 kg = 3264 N/m, damping ratio 0.49
 *    on the 34 kg vehicle (measured with mjv_applyPerturbForce on the model): after 1 s the
 *    transient is below 1 %, and the push-back of the position loop (the thrust tilted ~1 deg, 6 N)
 *    deflects it by 2 mm, 1 %: 5 % accepted, 3 deg on the direction;
 *  - nothing moves before the press (1 mm), the height stays (the drag is horizontal: 1 cm);
 *  - after the release the cascade brings it back: within the hold's band SIM_SETTLE_BAND_M
 *    (0.1 m, the mission's settling band) from settle_01_s on, that time after the release, and
 *    the run ends within it; roll and pitch stay within 5 deg (2.6 deg for a 0.7 m drag).
 * Timing on a loaded machine: the window is awaited with xdotool search --sync (60 s at most); the
 * drag waits on the simulated time, read from the log as it is written (util/mmc_fs's temporary
 * DIR/.log.csv.incomplete-PID until the run ends; its rows reach the file a 64 KiB buffer at a
 * time, ~1.4 s of simulated time: the log's last time is a lower bound of the run's), so
 * the pull lasts at least 1 s of simulated time however slow the machine; the run's own times then
 * say how long it lasted.  Under ASan the window's process runs without the leak check (Mesa's GLX
 * driver, as in view_window).
 * usage: view_mouse_test MMCSIM   (it runs itself again under xvfb-run: view_mouse_test --drive
 * MMCSIM DIR, which flies the viewer and moves the pointer) */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "mmc_fs.h"
#include "test_util.h"

#define SCEN MMC_SOURCE_DIR "/tests/data/hover_position.yaml"
#define WIN_W_PX 640
#define WIN_H_PX 480
#define DRAG_PX 30
#define FOVY_DEG 45.0       /* the model's visual/global fovy (MuJoCo's default) */
#define CAM_DISTANCE_M 4.0  /* the viewer's free camera at the start (view.c) */
#define CAM_AZIMUTH_DEG 30.0
#define PRESS_AT_S 1.0      /* simulated time, at least, of the press */
#define HOLD_S 2.5          /* the log's time advanced by this much, at least, before the release */
#define WAIT_WALL_S 120.0   /* the longest the driver waits for anything */

static const double k_pi = 3.14159265358979323846;

static int sh(const char* cmd) {
  int rc = system(cmd);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The time of the last complete row of the log being written (-1 when none yet). */
static double log_time(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  char buf[8192];
  long size = (fseek(f, 0, SEEK_END) == 0) ? ftell(f) : -1;
  long from = size > (long)sizeof buf - 1 ? size - (long)sizeof buf + 1 : 0;
  size_t n = (size > 0 && fseek(f, from, SEEK_SET) == 0) ? fread(buf, 1, sizeof buf - 1, f) : 0;
  fclose(f);
  buf[n] = '\0';
  char* end = strrchr(buf, '\n'); /* the last complete row ends here */
  if (!end) return -1;
  *end = '\0';
  char* start = strrchr(buf, '\n');
  if (!start) return -1;
  double t;
  return sscanf(start + 1, "%lf,", &t) == 1 ? t : -1;
}

/* Wait until the log's time reaches t_s (the viewer still running).  0, or -1 after a message. */
static int wait_log(const char* log, double t_s, pid_t viewer, const char* what) {
  double t0 = now_s();
  while (log_time(log) < t_s) {
    if (waitpid(viewer, NULL, WNOHANG) == viewer) {
      fprintf(stderr, "view_mouse_test: the viewer ended before %s\n", what);
      return -1;
    }
    if (now_s() - t0 > WAIT_WALL_S) {
      fprintf(stderr, "view_mouse_test: the log did not reach t = %.2f s in %.0f s of wall time (%s)\n", t_s,
              WAIT_WALL_S, what);
      return -1;
    }
    nanosleep(&(struct timespec){0, 20000000}, NULL);
  }
  return 0;
}

static int xdo(const char* args) {
  char cmd[512];
  snprintf(cmd, sizeof cmd, "xdotool %s", args);
  int rc = sh(cmd);
  if (rc != 0) fprintf(stderr, "view_mouse_test: '%s' failed (exit %d)\n", cmd, rc);
  return rc;
}

/* Under the virtual X server: the viewer started, the pointer driven.  The viewer's exit code (its
 * stderr in DIR/view.err), or 1 after a message. */
static int drive(const char* mmcsim, const char* dir) {
  char log[600], err[600], cmd[1024];
  snprintf(err, sizeof err, "%s/view.err", dir);
  pid_t pid = fork();
  if (pid < 0) return 1;
  /* the log as it is written: util/mmc_fs's temporary beside it until the run ends */
  snprintf(log, sizeof log, "%s/view/.log.csv.incomplete-%ld", dir, (long)pid);
  if (pid == 0) {
    if (!freopen(err, "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(127);
    char out[600], size[32];
    snprintf(out, sizeof out, "%s/view", dir);
    snprintf(size, sizeof size, "%dx%d", WIN_W_PX, WIN_H_PX);
    execl(mmcsim, mmcsim, "view", SCEN, "--size", size, "--out", out, "--quit-after", "100", (char*)NULL);
    _exit(127);
  }
  int ok = 0;
  char wid[64] = "";
  /* the window mapped: its id (the title is "mmcsim view: " and the scenario's name) */
  snprintf(cmd, sizeof cmd, "timeout %.0f xdotool search --sync --onlyvisible --name '^mmcsim view: hover_position$'",
           WAIT_WALL_S);
  FILE* p = popen(cmd, "r");
  if (p && fgets(wid, sizeof wid, p)) wid[strcspn(wid, "\n")] = '\0';
  if (p) pclose(p);
  if (!wid[0]) {
    fprintf(stderr, "view_mouse_test: the viewer's window did not appear within %.0f s\n", WAIT_WALL_S);
  } else if (wait_log(log, PRESS_AT_S, pid, "the press") == 0) {
    char a[256];
    snprintf(a, sizeof a, "mousemove --window %s %d %d", wid, WIN_W_PX / 2, WIN_H_PX / 2);
    ok = xdo(a) == 0 && xdo("keydown ctrl") == 0 && xdo("mousedown 3") == 0;
    double t_press = log_time(log);
    for (int i = 1; ok && i <= 3; i++) { /* the drag in three motions */
      snprintf(a, sizeof a, "mousemove --window %s %d %d", wid, WIN_W_PX / 2 + i * DRAG_PX / 3, WIN_H_PX / 2);
      ok = xdo(a) == 0;
    }
    ok = ok && wait_log(log, t_press + HOLD_S, pid, "the release") == 0;
    ok = xdo("mouseup 3") == 0 && ok;
    ok = xdo("keyup ctrl") == 0 && ok;
  }
  if (!ok) kill(pid, SIGTERM);
  int st;
  if (waitpid(pid, &st, 0) != pid) return 1;
  return ok && WIFEXITED(st) ? WEXITSTATUS(st) : 1;
}

typedef struct row {
  double t, x, y, z, roll, pitch;
} row;

/* The log's rows (malloc'd), *n of them; NULL after a message. */
static row* read_log(const char* path, long* n) {
  char* text = test_slurp(path);
  if (!text) {
    fprintf(stderr, "view_mouse_test: cannot read %s\n", path);
    return NULL;
  }
  const char* want[6] = {"t_s", "pos_x_m", "pos_y_m", "pos_z_m", "roll_deg", "pitch_deg"};
  int col[6] = {-1, -1, -1, -1, -1, -1}, ncol = 0;
  char* line = strtok(text, "\n");
  for (char* c = line; c; ncol++) {
    size_t len = strcspn(c, ",");
    for (int k = 0; k < 6; k++)
      if (strlen(want[k]) == len && !strncmp(c, want[k], len)) col[k] = ncol;
    c = c[len] ? c + len + 1 : NULL;
  }
  for (int k = 0; k < 6; k++)
    if (col[k] < 0) {
      fprintf(stderr, "view_mouse_test: %s has no column %s\n", path, want[k]);
      free(text);
      return NULL;
    }
  long cap = 4096;
  row* r = malloc(cap * sizeof *r);
  *n = 0;
  while (r && (line = strtok(NULL, "\n"))) {
    if (*n == cap) {
      row* g = realloc(r, 2 * cap * sizeof *r);
      if (!g) break;
      r = g, cap *= 2;
    }
    double v[6] = {0};
    char* c = line;
    for (int j = 0; c; j++) {
      for (int k = 0; k < 6; k++)
        if (col[k] == j) v[k] = strtod(c, NULL);
      c = strchr(c, ',');
      if (c) c++;
    }
    r[(*n)++] = (row){v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  free(text);
  return r;
}

int main(int argc, char** argv) {
  if (argc == 4 && !strcmp(argv[1], "--drive")) return drive(argv[2], argv[3]);
  if (argc != 2) {
    fprintf(stderr, "usage: view_mouse_test MMCSIM\n");
    return 2;
  }
  if (sh("command -v xvfb-run > /dev/null && command -v xdotool > /dev/null") != 0) {
    fprintf(stderr, "view_mouse_test: SKIPPED: xvfb-run or xdotool is not installed (Debian: xvfb, xdotool; "
                    "scripts/deps.sh installs them)\n");
    return 77;
  }
  char dir[] = "/tmp/mmc_view_mouse_XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char cmd[2048], path[700];
  snprintf(cmd, sizeof cmd,
           "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" xvfb-run -a -s '-screen 0 1280x1024x24' "
           "'%s' --drive '%s' '%s'",
           argv[0], argv[1], dir);
  int rc = sh(cmd);
  snprintf(path, sizeof path, "%s/view.err", dir);
  char* err = test_slurp(path);
  if (rc != 0) fprintf(stderr, "view_mouse_test: the driven viewer failed (exit %d); its stderr:\n%s\n", rc, err ? err : "(none)");
  CHECK(rc == 0);
  /* the run's status: ok, pulled, by whom and when */
  double t_on = NAN, t_off = NAN;
  const char* said = err ? strstr(err, "mmcsim view: ok; pulled by the mouse (body vehicle) from t = ") : NULL;
  if (!said || sscanf(strstr(said, "from t = "), "from t = %lf s to %lf s", &t_on, &t_off) != 2)
    fprintf(stderr, "view_mouse_test: no status line 'mmcsim view: ok; pulled by the mouse (body vehicle) from t = "
                    "... s to ... s' in the viewer's stderr\n");
  CHECK(said != NULL);
  printf("pulled from t = %.3f s to %.3f s\n", t_on, t_off);
  if (!(t_off - t_on >= 1.0))
    fprintf(stderr, "view_mouse_test: the pull lasted %.3f s of simulated time, 1 s needed for the spring to settle\n",
            t_off - t_on);
  CHECK(t_off - t_on >= 1.0);
  snprintf(path, sizeof path, "%s/view/summary.json", dir);
  char* text = test_slurp(path);
  cJSON* js = text ? cJSON_Parse(text) : NULL;
  free(text);
  const cJSON* st = cJSON_GetObjectItemCaseSensitive(js, "status");
  CHECK(cJSON_IsString(st) && strstr(st->valuestring, "pulled by the mouse (body vehicle)"));
  const cJSON* mission = cJSON_GetObjectItemCaseSensitive(js, "mission");
  const cJSON* settle = cJSON_GetObjectItemCaseSensitive(mission, "settle_01_s");
  const cJSON* final = cJSON_GetObjectItemCaseSensitive(mission, "horiz_err_final_m");
  CHECK(cJSON_IsNumber(settle) && cJSON_IsNumber(final));

  long n = 0;
  snprintf(path, sizeof path, "%s/view/log.csv", dir);
  row* r = read_log(path, &n);
  CHECK(r != NULL && n > 0);
  double before_m = 0, z_dev_m = 0, tilt_deg = 0, at_off_x = NAN, at_off_y = NAN;
  for (long i = 0; r && i < n; i++) {
    double h = hypot(r[i].x, r[i].y);
    if (r[i].t < t_on && h > before_m) before_m = h;
    if (fabs(r[i].z - 5.0) > z_dev_m) z_dev_m = fabs(r[i].z - 5.0);
    if (fabs(r[i].roll) > tilt_deg) tilt_deg = fabs(r[i].roll);
    if (fabs(r[i].pitch) > tilt_deg) tilt_deg = fabs(r[i].pitch);
    if (r[i].t <= t_off + 1e-9) at_off_x = r[i].x, at_off_y = r[i].y; /* the last row of the pull */
  }
  double expect_m = (double)DRAG_PX / WIN_H_PX * 2.0 * tan(0.5 * FOVY_DEG * k_pi / 180.0) * CAM_DISTANCE_M;
  double moved_m = hypot(at_off_x, at_off_y), dir_deg = atan2(at_off_y, at_off_x) * 180.0 / k_pi;
  printf("moved %.4f m towards %.2f deg at the release (expected %.4f m towards %.1f deg); before the press %.5f m; "
         "height within %.4f m, roll and pitch within %.3f deg\n",
         moved_m, dir_deg, expect_m, CAM_AZIMUTH_DEG - 90.0, before_m, z_dev_m, tilt_deg);
  if (cJSON_IsNumber(settle) && cJSON_IsNumber(final))
    printf("back within 0.1 m from t = %.3f s (%.3f s after the release), %.4f m off at the end\n",
           settle->valuedouble, settle->valuedouble - t_off, final->valuedouble);
  CHECK_REL(moved_m, expect_m, 0.05);                 /* spring transient and deflection, 1 % each (above) */
  CHECK_NEAR(dir_deg, CAM_AZIMUTH_DEG - 90.0, 3.0);   /* along the camera's right */
  CHECK(before_m < 0.001);                            /* hover: nothing moves before the press */
  CHECK(z_dev_m < 0.01);                              /* a horizontal drag; the height loop holds */
  CHECK(tilt_deg < 5.0);
  CHECK(cJSON_IsNumber(settle) && settle->valuedouble > t_off); /* outside the band until after the release */
  CHECK(cJSON_IsNumber(final) && final->valuedouble < 0.1);     /* the hold's band, SIM_SETTLE_BAND_M */
  free(r);
  free(err);
  cJSON_Delete(js);
  if (test_failures == 0) {
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (sh(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  } else {
    fprintf(stderr, "view_mouse_test: the run's outputs kept in %s\n", dir);
  }
  return TEST_SUMMARY();
}
