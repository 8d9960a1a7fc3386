/* mmcsim run SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--json] [--frames DIR ...] [--jobs N]
 *            [--part K | --parts-from DIR]
 *
 * The scenario's kind (exp/exp_kinds.c) runs it; this file only reads argv, prints and chooses the
 * exit code from the kind of error. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "exp.h"
#include "mmc_fs.h"
#include "mmc_json.h"
#include "mmc_outdir.h"
#include "mmc_parse.h"
#include "sim_frames.h"
#include "sim_log.h"
#include "sim_stop.h"

enum { k_max_sets = SIM_OVERRIDES_MAX };

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim run SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--json]\n"
          "                  [--frames DIR] [--video FILE.mp4] [--fps N] [--size WxH] [--camera NAME] [--hud]\n"
          "                  [--jobs N] [--part K | --parts-from DIR]\n"
          "\n"
          "Simulates a scenario headless (MuJoCo physics, the plugin's rotors and mass servos, the\n"
          "flight controllers every T_s with zero-order hold) as its kind says: writes DIR/log.csv (the\n"
          "flights), the kind's CSV, DIR/summary.json, and prints its table.\n"
          "\n"
          "options:\n"
          "  --set NAME=VALUE  override a canonical parameter for this run, in the model too (the\n"
          "                    compiled model is edited, then mj_setConst); repeatable; applied after\n"
          "                    the scenario's params:.  Names, units, ranges: 'mmcsim params'.\n"
          "                    e.g. --set z_m=-0.1 --set I_yy=4\n"
          "  --out DIR         output directory (default out/<scenario name>); created if missing\n"
          "  --json            print the result as JSON on stdout (the table goes to stderr); the same\n"
          "                    object is always written whole to DIR/summary.json (temp file + rename)\n"
          "  --frames DIR      render frames headless (OSMesa) to DIR/frame_%%05d.png, index DIR/frames.csv;\n"
          "                    rendering does not change the simulation (same log with and without)\n"
          "  --fps N           frames per simulated second (default %g)\n"
          "  --size WxH        frame size in pixels (default %dx%d)\n"
          "  --camera NAME     chase (tracks the vehicle, default), side (fixed), or a camera of the MJCF\n"
          "  --video FILE.mp4  a video of the same frames (rate, size, camera), piped to ffmpeg as they\n"
          "                    are rendered (with or without --frames; needs ffmpeg, Debian: ffmpeg)\n"
          "  --hud             draw the head-up display on the frames: time, angles and their\n"
          "                    references, height, mass positions and stops, rotor speeds\n"
          "  --jobs N          a kind whose run is independent parts (kind convergence: one per\n"
          "                    integrator, step and quantity) runs N of them at once in threads, the\n"
          "                    costliest first (default, and at most: the online CPUs); the same\n"
          "                    results as one at a time; the other kinds are one simulation\n"
          "  --part K          only part K (0 ..) of such a kind: its values as JSON on stdout, no\n"
          "                    files (what the report runs as separate processes)\n"
          "  --parts-from DIR  such a kind's result from the parts DIR/part_<K>.json (--part's\n"
          "                    outputs, every K) instead of running them: table, CSV, summary.json\n"
          "                    as a run makes them\n"
          "  -h, --help        this text\n"
          "\n"
          "scenario file (YAML):\n%s",
          SIM_FRAMES_DEFAULT_FPS, SIM_FRAMES_DEFAULT_W, SIM_FRAMES_DEFAULT_H, sim_scenario_help);
  fprintf(f, "\ncontrollers (controllers/ctl_law.c):\n");
  for (int i = 0; i < ctl_law_count(); i++) fprintf(f, "  controller: %-17s %s\n", ctl_law_at(i)->name, ctl_law_at(i)->desc);
  fprintf(f, "\nkinds (exp/exp_kinds.c; a table on stdout, the kind's CSV in DIR, --json):\n");
  for (int i = 0; i < exp_kind_count(); i++) {
    const exp_kind* k = exp_kind_at(i);
    fprintf(f, "  kind: %-23s %s%s\n", k->decl.name, k->summary,
            k->decl.models == SIM_MODEL_GIMBAL ? " (models/mmc_gimbal.xml)" : "");
    const sim_block* b = k->decl.block;
    int first = 1; /* a block shared by several kinds is shown under the first */
    for (int j = 0; j < i; j++)
      if (exp_kind_at(j)->decl.block == b) first = 0;
    if (b && b->help && first) fputs(b->help, f);
  }
  fprintf(f, "%s", sim_sensors_block.help);
  fprintf(f, "\nlog columns (plain CSV: the header, then one row of numbers per controller tick; how the run\n"
          "ended is in summary.json and the exit code):\n");
  for (int i = 0; i < sim_log_column_count(); i++) {
    const sim_log_column* c = &sim_log_columns()[i];
    fprintf(f, "  %-18s %-6s %s\n", c->name, c->unit, c->desc);
  }
  fprintf(f,
          "\n"
          "summary, per reference step (the window runs to the next schedule entry):\n"
          "  rise time 10-90 %%, overshoot (%% of the step), settling time (2 %% band), steady-state\n"
          "  error (ref - final value), wrong-way undershoot (largest excursion opposite to the step,\n"
          "  in the axis' unit and %% of the step), peak cross-axis deviation (the other attitude\n"
          "  axis), peak altitude deviation, and whether a mass reached its stop (within 1 mm of dl).\n"
          "  A run stops early (exit code 1) on NaN/Inf in the state, a MuJoCo warning,\n"
          "  |roll|, |pitch| > %g deg or a body rate beyond %g deg/s, and on a termination signal\n"
          "  (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXCPU, SIGALRM, SIGUSR1/2; sent once or\n"
          "  many times) at the next tick (exit code 128 + signal: 130, 143, ...); either way the log\n"
          "  keeps every row to there and is renamed into place; summary.json says why and when\n"
          "  (\"status\", \"t_end_s\"; a signal: \"stopped\": {signal, t_s}).  A run that fails on bad input leaves no\n"
          "  output behind.  Files are written through DIR/.NAME.incomplete-PID and renamed: a run\n"
          "  killed outright (SIGKILL) leaves the previous files or such a temporary.\n"
          "\n"
          "outputs: DIR (and the --frames DIR) belong to one process at a time (DIR/.mmcsim.lock):\n"
          "  a second run into it is refused, naming the first.  A run removes what the previous\n"
          "  run into DIR wrote and it did not (DIR/.mmcsim.manifest lists it): no stale frames or\n"
          "  CSVs.  An output directory longer than %d bytes is refused (exit 2).  A run that takes\n"
          "  more than %g s shows its progress on stderr (a bar on a terminal).\n"
          "\n"
          "exit codes: 0 ok, 1 diverged, I/O failure (disk full: the file and the reason) or DIR\n"
          "  in use, 2 bad scenario or options, 128 + signal stopped by a signal.\n",
          SIM_DIVERGE_ANGLE_DEG, SIM_DIVERGE_RATE_DEG_S, MMC_FS_DIR_MAX - 1, CLI_PROGRESS_LINE_S);
}

/* What argv says. */
typedef struct run_args {
  const char* scenario;
  const char* out_dir;
  const char* sets[k_max_sets];
  int n_sets, json, help;
  const char *frames_dir, *fps, *size, *camera, *video;
  int hud;
  long jobs, part;         /* part: -1 when not given */
  const char* parts_from;
} run_args;

static int usage_error(const char* fmt, const char* a, const char* b) {
  fprintf(stderr, "mmcsim run: ");
  fprintf(stderr, fmt, a, b);
  fprintf(stderr, "\n");
  return CLI_EXIT_USAGE;
}

/* 0, or an exit code after a message. */
static int parse_args(int argc, char** argv, run_args* a) {
  memset(a, 0, sizeof *a);
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  a->jobs = cpus >= 1 ? cpus : 1;
  a->part = -1;
  for (int i = 1; i < argc; i++) {
    const char* x = argv[i];
    const char* v = NULL;
    if (!strcmp(x, "-h") || !strcmp(x, "--help")) {
      a->help = 1;
      return 0;
    } else if (!strcmp(x, "--json")) {
      a->json = 1;
      continue;
    } else if (!strcmp(x, "--hud")) {
      a->hud = 1;
      continue;
    } else if (!strncmp(x, "--set=", 6) || !strncmp(x, "--out=", 6)) {
      v = x + 6;
    } else if (!strcmp(x, "--set") || !strcmp(x, "--out") || !strcmp(x, "--frames") || !strcmp(x, "--fps") ||
               !strcmp(x, "--size") || !strcmp(x, "--camera") || !strcmp(x, "--video") || !strcmp(x, "--jobs") ||
               !strcmp(x, "--part") || !strcmp(x, "--parts-from")) {
      if (i + 1 >= argc) return usage_error("%s needs a value (see mmcsim run --help)%s", x, "");
      v = argv[++i];
    } else if (x[0] == '-' && x[1] != '\0') {
      return usage_error("unknown option '%s' (see mmcsim run --help)%s", x, "");
    } else if (!a->scenario) {
      a->scenario = x;
      continue;
    } else {
      return usage_error("one scenario at a time ('%s' and '%s')", a->scenario, x);
    }
    if (!strncmp(x, "--set", 5)) {
      if (a->n_sets == k_max_sets) {
        fprintf(stderr, "mmcsim run: at most %d --set options\n", k_max_sets);
        return CLI_EXIT_USAGE;
      }
      a->sets[a->n_sets++] = v;
    } else if (!strncmp(x, "--out", 5)) {
      if (a->out_dir) return usage_error("--out given twice ('%s' and '%s')", a->out_dir, v);
      a->out_dir = v;
    } else if (!strcmp(x, "--frames")) {
      a->frames_dir = v;
    } else if (!strcmp(x, "--fps")) {
      a->fps = v;
    } else if (!strcmp(x, "--size")) {
      a->size = v;
    } else if (!strcmp(x, "--camera")) {
      a->camera = v;
    } else if (!strcmp(x, "--jobs")) {
      if (mmc_parse_long(v, 1, 1024, &a->jobs) != 0) return usage_error("--jobs expects 1..1024, got '%s'%s", v, "");
      a->jobs = cli_jobs_online("run", a->jobs, "at once");
    } else if (!strcmp(x, "--part")) {
      char top[16];
      snprintf(top, sizeof top, "%d", EXP_PARTS_MAX - 1);
      if (mmc_parse_long(v, 0, EXP_PARTS_MAX - 1, &a->part) != 0)
        return usage_error("--part expects a part's index 0..%s, got '%s'", top, v);
    } else if (!strcmp(x, "--parts-from")) {
      a->parts_from = v;
    } else {
      a->video = v;
    }
  }
  if (a->part >= 0 && (a->parts_from || a->frames_dir || a->video || a->out_dir || a->json))
    return usage_error("--part K prints the part's JSON and writes no files: not with --parts-from, --frames, "
                       "--video, --out or --json%s%s", "", "");
  if (a->parts_from && (a->frames_dir || a->video))
    return usage_error("--parts-from DIR runs no simulation: not with --frames or --video%s%s", "", "");
  if (!a->scenario) {
    fprintf(stderr, "mmcsim run: no scenario given\n\n");
    usage(stderr);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The frame options, checked before any work.  0, or an exit code after a message. */
static int frames_options(const run_args* a, sim_frames_cfg* fcfg) {
  sim_frames_cfg_default(fcfg, a->frames_dir);
  if (!a->frames_dir && !a->video && (a->fps || a->size || a->camera || a->hud)) {
    fprintf(stderr, "mmcsim run: --fps, --size, --camera and --hud need --frames DIR or --video FILE.mp4\n");
    return CLI_EXIT_USAGE;
  }
  if (!a->frames_dir && !a->video) return 0;
  if (a->video && !mmc_video_available()) { /* before any output is made */
    fprintf(stderr, "mmcsim run: --video %s: ffmpeg is not installed (Debian: apt-get install ffmpeg; scripts/deps.sh "
            "installs it)\n", a->video);
    return CLI_EXIT_FAIL;
  }
  char ferr[512];
  if (a->fps && (mmc_parse_double(a->fps, &fcfg->fps_hz) != MMC_PARSE_OK ||
                 !(fcfg->fps_hz >= MMC_FRAMES_MIN_FPS && fcfg->fps_hz <= MMC_FRAMES_MAX_FPS))) {
    fprintf(stderr, "mmcsim run: --fps '%s': expected a number in [%g, %g] (frames per simulated second)\n", a->fps,
            MMC_FRAMES_MIN_FPS, MMC_FRAMES_MAX_FPS);
    return CLI_EXIT_USAGE;
  }
  if (a->size && mmc_render_parse_size(a->size, &fcfg->width_px, &fcfg->height_px, ferr, sizeof ferr) != 0) {
    fprintf(stderr, "mmcsim run: --size: %s\n", ferr);
    return CLI_EXIT_USAGE;
  }
  if (a->camera) fcfg->camera = a->camera;
  fcfg->video = a->video;
  fcfg->hud = a->hud;
  return 0;
}

/* What this run creates (the first missing part of each path), removed again when it fails on bad input. */
typedef struct created {
  char out[SIM_PATH_MAX], frames[SIM_PATH_MAX];
} created;

/* A failed run: what it created removed when it wrote nothing that counts (bad input:
 * nothing_kept), its claims released. */
static int fail_run(const mmc_err* e, const created* c, int nothing_kept) {
  if (nothing_kept) { /* bad input (model, parameter, camera, ...): leave nothing behind */
    if (c->frames[0]) mmc_fs_remove_tree(c->frames);
    if (c->out[0]) mmc_fs_remove_tree(c->out);
  }
  return cli_outputs_end(cli_fail("run", e), 0);
}

/* The output paths checked (none too long), the directories created and claimed (util/mmc_outdir.h)
 * before any work.  0, or -1 with e. */
static int prepare_outputs(const run_args* a, const char* out_dir, created* cr, const char* cmdline, mmc_err* e) {
  char err[600];
  if (mmc_fs_dir_fits(out_dir, 0, "--out", err, sizeof err) != 0 ||
      (a->frames_dir && mmc_fs_dir_fits(a->frames_dir, 0, "--frames", err, sizeof err) != 0) ||
      (a->video && mmc_fs_dir_fits(a->video, 0, "--video", err, sizeof err) != 0))
    return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  mmc_fs_first_missing(out_dir, cr->out, sizeof cr->out);
  mmc_fs_first_missing(a->frames_dir, cr->frames, sizeof cr->frames);
  if (mmc_fs_mkdir_p(out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "cannot create the output directory '%s': %s", out_dir, strerror(errno));
  if (mmc_outdir_claim(out_dir, NULL, cmdline, e) != 0) return -1;
  if (!a->frames_dir) return 0;
  if (mmc_fs_mkdir_p(a->frames_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "frames: cannot create directory %s: %s", a->frames_dir, strerror(errno));
  return mmc_outdir_claim(a->frames_dir, NULL, cmdline, e);
}

/* The kind on the loaded model, with frames when asked for, and its progress when long.  The result,
 * or NULL with e. */
static void* run_kind(const exp_kind* kind, const sim_scenario* sc, const sim_overrides* ov, const char* out_dir,
                      const run_args* a, const sim_frames_cfg* fcfg, mmc_err* e) {
  static sim_frames frames;
  static cli_progress prog;
  sim_model mdl;
  if (sim_model_load(&mdl, sc->model_path, sc->path, e) != 0) return NULL;
  sim_hooks hooks[2];
  int n_hooks = 0;
  int framed = a->frames_dir || a->video;
  if (framed) {
    if (sim_frames_init(&frames, fcfg, e) != 0) {
      sim_frames_free(&frames);
      sim_model_free(&mdl);
      return NULL;
    }
    hooks[n_hooks++] = sim_frames_hooks(&frames);
  }
  cli_progress_hooks(&prog, "run", &hooks[n_hooks++]);
  exp_ctx c = {.sc = sc, .model = &mdl, .ov = ov, .out_dir = out_dir, .hooks = hooks, .n_hooks = n_hooks,
               .jobs = (int)a->jobs};
  void* res = a->parts_from ? exp_parts_merge_dir(kind, &c, a->parts_from, e) : exp_result_run(kind, &c, e);
  if (res && framed) {
    char note[512];
    if (sim_frames_finish(&frames, note, sizeof note, e) != 0) {
      exp_result_free(kind, res);
      res = NULL;
    } else {
      if (note[0]) fprintf(stderr, "mmcsim run: %s\n", note);
      if (a->frames_dir) fprintf(stderr, "mmcsim run: %ld frames in %s\n", frames.n_frames, a->frames_dir);
      if (a->video && frames.video.frames)
        fprintf(stderr, "mmcsim run: %ld frames in the video %s\n", frames.video.frames, a->video);
    }
  }
  if (framed) sim_frames_free(&frames);
  sim_model_free(&mdl);
  return res;
}

/* "stopped" in the summary: the signal, the time the log ends at, whether the run was complete
 * (the signal came after the simulation's end, while the outputs were written). */
static void add_stopped(cJSON* o, int sig, int run_complete) {
  cJSON* s = cJSON_AddObjectToObject(o, "stopped");
  if (!s) return;
  cJSON_AddStringToObject(s, "signal", sim_signal_name(sig));
  cJSON_AddNumberToObject(s, "signal_number", sig);
  const cJSON* t = cJSON_GetObjectItemCaseSensitive(o, "t_end_s");
  mmc_json_add(s, "t_s", cJSON_IsNumber(t) ? t->valuedouble : NAN);
  cJSON_AddBoolToObject(s, "run_complete", run_complete);
  cJSON_AddNumberToObject(s, "exit_code", sim_signal_exit_code(sig));
}

int cli_kind_outputs(const exp_kind* kind, void* res, const char* out_dir, const char* const* sets, int n_sets,
                     int json, int* stop, mmc_err* e) {
  kind->print(json ? stderr : stdout, res);
  int rc = kind->write ? kind->write(res, out_dir, e) : 0;
  int sig = 0;
  const char* status = NULL;
  mmc_status end = kind->ended ? kind->ended(res, &sig, &status) : MMC_OK;
  cJSON* o = rc == 0 ? kind->json(res) : NULL;
  *stop = end == MMC_ERR_INTERRUPTED ? sig : sim_stop_requested();
  if (o && *stop) add_stopped(o, *stop, end != MMC_ERR_INTERRUPTED);
  if (rc == 0) rc = cli_write_summary(o, sets, n_sets, out_dir, json, e);
  cJSON_Delete(o);
  return rc;
}

/* The table, the kind's CSV, summary.json; the claims released; the exit code.  A stop signal
 * received by the time the summary is made decides the exit code (128 + signal) and is in it. */
static int finish_run(const exp_kind* kind, void* res, const char* out_dir, const run_args* a, mmc_err* e) {
  int stop = 0;
  int rc = cli_kind_outputs(kind, res, out_dir, a->sets, a->n_sets, a->json, &stop, e);
  int sig = 0;
  const char* status = NULL;
  mmc_status end = kind->ended ? kind->ended(res, &sig, &status) : MMC_OK;
  if (rc == 0 && end == MMC_ERR_INTERRUPTED)
    fprintf(stderr, "mmcsim run: %s; the log keeps every tick up to there\n", status);
  else if (rc == 0 && end != MMC_OK)
    fprintf(stderr, "mmcsim run: %s\n", status);
  if (rc == 0 && stop && end != MMC_ERR_INTERRUPTED)
    fprintf(stderr, "mmcsim run: %s after the simulation's end: its outputs are complete\n", sim_signal_name(stop));
  exp_result_free(kind, res);
  if (rc != 0) return cli_outputs_end(cli_fail("run", e), 0);
  return cli_outputs_end(stop ? sim_signal_exit_code(stop) : cli_exit_code(end, sig), 1);
}

/* --part K: the part's JSON document on stdout, no files.  The exit code. */
static int run_part(const exp_kind* kind, const sim_scenario* sc, const sim_overrides* ov, const run_args* a) {
  mmc_err e;
  mmc_err_clear(&e);
  sim_model mdl;
  if (sim_model_load(&mdl, sc->model_path, sc->path, &e) != 0) return cli_fail("run", &e);
  exp_ctx c = {.sc = sc, .model = &mdl, .ov = ov, .jobs = 1};
  exp_part pt;
  int n = 0;
  int rc = exp_part_run(kind->parts, &c, (int)a->part, &n, &pt, &e);
  sim_model_free(&mdl);
  if (rc != 0) return cli_fail("run", &e);
  cJSON* o = exp_part_json(kind->decl.name, (int)a->part, n, &pt);
  char* text = o ? cJSON_Print(o) : NULL;
  cJSON_Delete(o);
  if (!text) {
    mmc_err_set(&e, MMC_ERR_NOMEM, "out of memory for the part's JSON");
    return cli_fail("run", &e);
  }
  printf("%s\n", text);
  free(text);
  fprintf(stderr, "mmcsim run: %s part %ld of %d done in %.2f s\n", sc->path, a->part, n, pt.wall_s);
  return sim_stop_requested() ? sim_signal_exit_code(sim_stop_requested()) : CLI_EXIT_OK;
}

/* --part and --parts-from are for a kind with parts: 0, or the usage exit code after a message
 * naming those kinds. */
static int parts_check(const exp_kind* kind, const run_args* a, const sim_scenario* sc) {
  if ((a->part < 0 && !a->parts_from) || kind->parts) return 0;
  char names[256] = "";
  for (int i = 0; i < exp_kind_count(); i++)
    if (exp_kind_at(i)->parts)
      snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", names[0] ? ", " : "",
               exp_kind_at(i)->decl.name);
  fprintf(stderr, "mmcsim run: %s: %s: kind %s is one run, not parts (kinds with parts: %s)\n",
          a->part >= 0 ? "--part" : "--parts-from", sc->path, kind->decl.name, names);
  return CLI_EXIT_USAGE;
}

int cli_cmd_run(int argc, char** argv) {
  sim_stop_on_signals(); /* first: a signal from here on is a stop request, never a half-written file */
  run_args a;
  int ex = parse_args(argc, argv, &a);
  if (ex != 0) return ex;
  if (a.help) {
    usage(stdout);
    return CLI_EXIT_OK;
  }
  sim_frames_cfg fcfg;
  if ((ex = frames_options(&a, &fcfg)) != 0) return ex;
  static sim_scenario sc; /* large; one per process */
  mmc_err e;
  mmc_err_clear(&e);
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (exp_scenario_load(a.scenario, &sc, &e) != 0) return cli_fail("run", &e);
  if (sim_overrides_parse(&ov, a.sets, a.n_sets, &e) != 0) return cli_fail("run", &e); /* before any work */
  char def_out[SIM_NAME_MAX + 8];
  const char* out_dir = a.out_dir;
  if (!out_dir) {
    snprintf(def_out, sizeof def_out, "out/%s", sc.name);
    out_dir = def_out;
  }
  const exp_kind* kind = exp_kind_of(&sc);
  if ((ex = parts_check(kind, &a, &sc)) != 0) return ex;
  if (!kind->ended) sim_stop_default(); /* a kind that cannot stop early ends at once on a signal */
  if (a.part >= 0) return run_part(kind, &sc, &ov, &a);
  char cmdline[2048];
  cli_command_line(cmdline, sizeof cmdline, argc, argv);
  created cr;
  memset(&cr, 0, sizeof cr);
  /* a directory in use (MMC_ERR_IO) is another process's: nothing is removed then */
  if (prepare_outputs(&a, out_dir, &cr, cmdline, &e) != 0) return fail_run(&e, &cr, e.code == MMC_ERR_INPUT);
  void* res = run_kind(kind, &sc, &ov, out_dir, &a, &fcfg, &e);
  if (!res) return fail_run(&e, &cr, e.code == MMC_ERR_INPUT);
  return finish_run(kind, res, out_dir, &a, &e);
}
