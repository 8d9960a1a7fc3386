/* mmcsim run SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--json] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_parse.h"
#include "mmc_fs.h"
#include "sim_stop.h" /* [issue 7] */
#include "cli.h"
#include "exp.h" /* [issue 4] */
#include "sim_frames.h" /* [issue 6] */
#include "sim_log.h"
#include "sim.h"
#include "exp_gimbal.h" /* [issue 5] */
#include "exp_ident.h" /* [issue 5] */

enum { k_max_sets = 64 };

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim run SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--json]\n"
          "                  [--frames DIR [--fps N] [--size WxH] [--camera NAME] [--video FILE.mp4]]\n"
          "\n"
          "Simulates a scenario headless (MuJoCo physics, the plugin's rotors and mass servos, the\n"
          "flight controllers every T_s with zero-order hold), writes DIR/log.csv and prints a summary\n"
          "per reference step.\n"
          "\n"
          "options:\n"
          "  --set NAME=VALUE  override a canonical parameter for this run, in the model too (the\n"
          "                    compiled model is edited, then mj_setConst); repeatable; applied after\n"
          "                    the scenario's params:.  Names, units, ranges: 'mmcsim params'.\n"
          "                    e.g. --set z_m=-0.1 --set I_yy=4\n"
          "  --out DIR         output directory (default out/<scenario name>); created if missing\n"
          "  --json            print the summary as JSON on stdout (the table goes to stderr); the same\n"
          "                    object is always written whole to DIR/summary.json (temp file + rename)\n"
          "  --frames DIR      render frames headless (OSMesa) to DIR/frame_%%05d.png, index DIR/frames.csv;\n"
          "                    rendering does not change the simulation (same log with and without)\n"
          "  --fps N           frames per simulated second (default %g)\n"
          "  --size WxH        frame size in pixels (default %dx%d)\n"
          "  --camera NAME     chase (tracks the vehicle, default), side (fixed), or a camera of the MJCF\n"
          "  --video FILE.mp4  encode the frames with ffmpeg when it is installed (else a message only)\n"
          "  -h, --help        this text\n"
          "\n"
          "scenario file (YAML):\n"
          "  name: flight_steps            optional; default: the file name without .yaml\n"
          "  kind: flight                  what is simulated (flight: free flight)\n"
          "  model: ../models/mmc_quad.xml MJCF, relative to the scenario file\n"
          "  duration_s: 40                simulated time, s\n"
          "  timestep_s: 0.001             physics step, s: <= T_s, T_s / timestep_s an integer\n"
          "  controller: mmc               mmc (roll/pitch by moving masses) | rotor (rotor speeds)\n"
          "  seed: 1                       optional, for seeded noise\n"
          "  params: {Kp_in: 0.7}          optional overrides, canonical names ('mmcsim params')\n"
          "  initial: {height_m: 5, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}   optional, default 0\n"
          "  schedule:                     reference steps, times strictly increasing, within duration\n"
          "    - {t_s: 2, roll_deg: 5}     keys: t_s, roll_deg, pitch_deg, yaw_deg, height_m;\n"
          "    - {t_s: 8, roll_deg: 0}     absent keys keep the previous reference\n"
          "  Before the first entry the references equal the initial state.  Numbers are checked\n"
          "  strictly (no trailing text, no NaN/Inf, ranges); errors name file, line and field.\n"
          "\n"
          /* [issue 4] */
          "experiment kinds (exp/exp.h; a table on stdout, the figure's CSV in DIR, --json):\n"
          "  kind: frequency_response      sinusoids of u in hover, G = Y/U by DFT, crossover |G| = 1\n"
          "    frequency_response: {axis: pitch, amplitude: 0.005, w_rad_s: [1, 2, 4, 8],\n"
          "                         settle_s: 6, periods: 3, refine: 2}\n"
          "  kind: gain_ramp               Kp_out from k_start, +k_step every period_s (Fig. 17, 18)\n"
          "    gain_ramp: {axis: pitch, k_start: 1.4, k_step: 1, period_s: 10, ref_deg: 1}\n"
          "  kind: critical_gain           fixed-gain runs, stable/unstable, bisected to rel_tol\n"
          "    critical_gain: {axis: pitch, k_lo: 4, k_hi: 16, rel_tol: 0.01, ref_deg: 0.2, window_s: 30}\n"
          "  kind: rate_steps              rate-loop P steps over z_m, angle loop open (Fig. 13)\n"
          "    rate_steps: {axis: pitch, Kp_rate: 1.5, rate_deg_s: 1, z_m: [-0.2, 0, 0.2]}\n"
          "  kind: linearize               mjd_transitionFD about hover: poles, zeros, DC slope vs (38)\n"
          "\n"
          "log columns (one row per controller tick; last line '# status: ok' or the divergence):\n",
          SIM_FRAMES_DEFAULT_FPS, SIM_FRAMES_DEFAULT_W, SIM_FRAMES_DEFAULT_H);
  for (int i = 0; i < sim_log_column_count(); i++) {
    const sim_log_column* c = &sim_log_columns()[i];
    fprintf(f, "  %-18s %-6s %s\n", c->name, c->unit, c->desc);
  }
  fprintf(f, /* [issue 5] */
          "\n"
          "gimbal testbed kinds (models/mmc_gimbal.xml; exp/exp_ident.h):\n"
          "  kind: gimbal_steps            the schedule's steps on the testbed (summary as for flight)\n"
          "  kind: identify_inertia        A12: masses to +-dl, release, fit (62): I_xx, I_yy with spread\n"
          "  kind: identify_servo          A13: a step on each mass reference, fit PT2S (omega, zeta)\n"
          "    identify: {runs: 4, hold_s: 1, window_s: 0.8, step_m: 0.1}\n"
          "  sensors: {att_noise_rad: 0.0005, att_bias_rad: [0, 0, 0], gyro_noise_rad_s: 0.005,\n"
          "            gyro_bias_rad_s: [0, 0, 0], vib_gain: 0.003, vib_freq_hz: 25}\n"
          "    any kind: seeded noise, bias, and a rate vibration driven by the masses' acceleration\n"
          "    in what the controller measures (the log keeps the truth)\n");
  fprintf(f,
          "\n"
          "summary, per reference step (the window runs to the next schedule entry):\n"
          "  rise time 10-90 %%, overshoot (%% of the step), settling time (2 %% band), steady-state\n"
          "  error (ref - final value), wrong-way undershoot (largest excursion opposite to the step,\n"
          "  in the axis' unit and %% of the step), peak cross-axis deviation (the other attitude\n"
          "  axis), peak altitude deviation, and whether a mass reached its stop (within 1 mm of dl).\n"
          "  A run stops early (exit code 1) on NaN/Inf in the state, a MuJoCo warning,\n"
          "  |roll|, |pitch| > %g deg or a body rate beyond %g deg/s, and on SIGINT / SIGTERM\n"
          "  at the next tick (exit code 128 + signal: 130, 143); either way the log keeps every\n"
          "  row to there, is renamed into place, and its last line says why and when.  A run\n"
          "  that fails on bad input leaves no output behind.\n"
          "\n"
          "exit codes: 0 ok, 1 diverged or I/O failure, 2 bad scenario or options,\n"
          "  130 / 143 interrupted by SIGINT / SIGTERM.\n",
          SIM_DIVERGE_ANGLE_DEG, SIM_DIVERGE_RATE_DEG_S);
}

int cli_cmd_run(int argc, char** argv) {
  const char* scenario = NULL;
  const char* out_dir = NULL;
  const char* sets[k_max_sets];
  int n_sets = 0, json = 0;
  /* [issue 6] frames */
  const char *frames_dir = NULL, *fps_arg = NULL, *size_arg = NULL, *camera = NULL, *video = NULL;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "--json")) {
      json = 1;
    } else if (!strcmp(a, "--set") || !strcmp(a, "--out")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "mmcsim run: %s needs a value (see mmcsim run --help)\n", a);
        return CLI_EXIT_USAGE;
      }
      if (a[2] == 's') {
        if (n_sets == k_max_sets) {
          fprintf(stderr, "mmcsim run: at most %d --set options\n", k_max_sets);
          return CLI_EXIT_USAGE;
        }
        sets[n_sets++] = argv[++i];
      } else {
        if (out_dir) { /* [issue 7] conflicting options */
          fprintf(stderr, "mmcsim run: --out given twice ('%s' and '%s')\n", out_dir, argv[i + 1]);
          return CLI_EXIT_USAGE;
        }
        out_dir = argv[++i];
      }
    } else if (!strcmp(a, "--frames") || !strcmp(a, "--fps") || !strcmp(a, "--size") || !strcmp(a, "--camera") ||
               !strcmp(a, "--video")) { /* [issue 6] */
      if (i + 1 >= argc) {
        fprintf(stderr, "mmcsim run: %s needs a value (see mmcsim run --help)\n", a);
        return CLI_EXIT_USAGE;
      }
      const char* v = argv[++i];
      if (a[2] == 'f' && a[3] == 'r') frames_dir = v;
      else if (a[2] == 'f') fps_arg = v;
      else if (a[2] == 's') size_arg = v;
      else if (a[2] == 'c') camera = v;
      else video = v;
    } else if (!strncmp(a, "--set=", 6)) {
      if (n_sets == k_max_sets) return CLI_EXIT_USAGE;
      sets[n_sets++] = a + 6;
    } else if (!strncmp(a, "--out=", 6)) {
      if (out_dir) { /* [issue 7] conflicting options */
        fprintf(stderr, "mmcsim run: --out given twice ('%s' and '%s')\n", out_dir, a + 6);
        return CLI_EXIT_USAGE;
      }
      out_dir = a + 6;
    } else if (a[0] == '-' && a[1] != '\0') {
      fprintf(stderr, "mmcsim run: unknown option '%s' (see mmcsim run --help)\n", a);
      return CLI_EXIT_USAGE;
    } else if (!scenario) {
      scenario = a;
    } else {
      fprintf(stderr, "mmcsim run: one scenario at a time ('%s' and '%s')\n", scenario, a);
      return CLI_EXIT_USAGE;
    }
  }
  if (!scenario) {
    fprintf(stderr, "mmcsim run: no scenario given\n\n");
    usage(stderr);
    return CLI_EXIT_USAGE;
  }

  /* [issue 6] frame options: checked before any work */
  sim_frames_cfg fcfg;
  sim_frames_cfg_default(&fcfg, frames_dir);
  if (!frames_dir && (fps_arg || size_arg || camera || video)) {
    fprintf(stderr, "mmcsim run: --fps, --size, --camera and --video need --frames DIR\n");
    return CLI_EXIT_USAGE;
  }
  if (frames_dir) {
    char ferr[512];
    if (fps_arg) {
      if (mmc_parse_double(fps_arg, &fcfg.fps_hz) != MMC_PARSE_OK ||
          !(fcfg.fps_hz >= MMC_FRAMES_MIN_FPS && fcfg.fps_hz <= MMC_FRAMES_MAX_FPS)) {
        fprintf(stderr, "mmcsim run: --fps '%s': expected a number in [%g, %g] (frames per simulated second)\n",
                fps_arg, MMC_FRAMES_MIN_FPS, MMC_FRAMES_MAX_FPS);
        return CLI_EXIT_USAGE;
      }
    }
    if (size_arg && mmc_render_parse_size(size_arg, &fcfg.width_px, &fcfg.height_px, ferr, sizeof ferr) != 0) {
      fprintf(stderr, "mmcsim run: --size: %s\n", ferr);
      return CLI_EXIT_USAGE;
    }
    if (camera) fcfg.camera = camera;
    fcfg.video = video;
  }
  /* [/issue 6] */

  static sim_scenario sc;   /* large; one per process */
  static sim_summary sum;
  char err[1024];
  if (sim_scenario_load(scenario, &sc, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    return CLI_EXIT_USAGE;
  }
  char def_out[SIM_NAME_MAX + 8];
  if (!out_dir) {
    snprintf(def_out, sizeof def_out, "out/%s", sc.name);
    out_dir = def_out;
  }
  /* check every --set before any work, for a usage error rather than a failed run */
  mmc_params scratch;
  memset(&scratch, 0, sizeof scratch);
  for (int i = 0; i < n_sets; i++) {
    if (mmc_params_set_assignment(&scratch, sets[i], err, sizeof err) != 0) {
      fprintf(stderr, "mmcsim run: %s\n", err);
      return CLI_EXIT_USAGE;
    }
  }
  /* [issue 4] experiment kinds: their own runs, tables, CSV and JSON (run_exp.h) */
  if (exp_is_kind(sc.kind)) return exp_command(&sc, sets, n_sets, out_dir, json, json ? stderr : stdout);
  /* [issue 5] identification on the gimbal testbed (run_ident.h) */
  if (sc.kind == SIM_KIND_IDENTIFY_INERTIA || sc.kind == SIM_KIND_IDENTIFY_SERVO)
    return exp_ident_command(&sc, sets, n_sets, out_dir, json, json ? stderr : stdout);
  /* [issue 6] frames: the per-tick hook */
  static sim_frames frames;
  /* [issue 7] what this run creates (the first missing part of each path), removed again when it
   * fails on bad input */
  char out_new[SIM_PATH_MAX], frames_new[SIM_PATH_MAX];
  mmc_fs_first_missing(out_dir, out_new, sizeof out_new);
  mmc_fs_first_missing(frames_dir, frames_new, sizeof frames_new);
  if (frames_dir && sim_frames_init(&frames, &fcfg, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    sim_frames_free(&frames);
    if (frames_new[0]) mmc_fs_remove_tree(frames_new); /* [issue 7] */
    if (out_new[0]) mmc_fs_remove_tree(out_new);
    return CLI_EXIT_USAGE;
  }
  sim_stop_on_signals(); /* [issue 7] SIGINT / SIGTERM: stop at the next tick, keep the log */
  int fly_rc = sim_fly_hooked(&sc, sets, n_sets, out_dir, frames_dir ? sim_frames_hook : NULL,
                              frames_dir ? &frames : NULL, &sum, err, sizeof err);
  if (frames_dir && fly_rc == 0) {
    char note[512];
    if (sim_frames_finish(&frames, note, sizeof note, err, sizeof err) != 0) {
      fprintf(stderr, "mmcsim run: %s\n", err);
      sim_frames_free(&frames);
      return CLI_EXIT_FAIL;
    }
    if (note[0]) fprintf(stderr, "mmcsim run: %s\n", note);
    fprintf(stderr, "mmcsim run: %ld frames in %s\n", frames.n_frames, frames_dir);
  }
  if (frames_dir) sim_frames_free(&frames);
  /* [/issue 6] */
  if (fly_rc != 0) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    int code = strstr(err, "cannot write") || strstr(err, "error writing") || strstr(err, "rename") ||
                       strstr(err, "memory")
                   ? CLI_EXIT_FAIL
                   : CLI_EXIT_USAGE;
    if (code == CLI_EXIT_USAGE) { /* [issue 7] bad input (model, camera, ...): leave nothing behind */
      if (frames_new[0]) mmc_fs_remove_tree(frames_new);
      if (out_new[0]) mmc_fs_remove_tree(out_new);
    }
    return code;
  }
  sim_summary_print(json ? stderr : stdout, &sum);
  cJSON* gimbal_cmp = NULL; /* [issue 5] gimbal_steps: the run again with the integrator the other way */
  if (sc.kind == SIM_KIND_GIMBAL_STEPS && !sum.diverged && !sim_stop_requested())
    gimbal_cmp = exp_gimbal_compare(&sc, sets, n_sets, &sum, json ? stderr : stdout);
  { /* [issue 7] the JSON summary: DIR/summary.json written whole, and stdout with --json */
    cJSON* o = sim_summary_json(&sum);
    if (o && gimbal_cmp) cJSON_AddItemToObject(o, "integrator", gimbal_cmp); /* [issue 5] */
    else cJSON_Delete(gimbal_cmp);
    char* text = o ? cJSON_Print(o) : NULL;
    if (!text) {
      fprintf(stderr, "mmcsim run: out of memory for the JSON summary\n");
      cJSON_Delete(o);
      return CLI_EXIT_FAIL;
    }
    char jpath[SIM_PATH_MAX + 16];
    snprintf(jpath, sizeof jpath, "%s/summary.json", out_dir);
    size_t tl = strlen(text);
    text[tl] = '\n'; /* cJSON's text has no final newline; its buffer ends in the NUL replaced here */
    int wrc = mmc_fs_write_file(jpath, text, tl + 1, err, sizeof err);
    text[tl] = '\0';
    if (json) printf("%s\n", text);
    free(text);
    cJSON_Delete(o);
    if (wrc != 0) {
      fprintf(stderr, "mmcsim run: %s\n", err);
      return CLI_EXIT_FAIL;
    }
  }
  if (sim_stop_requested()) { /* [issue 7] */
    fprintf(stderr, "mmcsim run: %s; the log keeps every tick up to there\n", sum.status);
    return sim_signal_exit_code(sim_stop_requested());
  }
  if (sum.diverged) {
    fprintf(stderr, "mmcsim run: %s\n", sum.status);
    return CLI_EXIT_FAIL;
  }
  return CLI_EXIT_OK;
}
