/* mmcsim view SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--size WxH] [--no-hud]
 *                           [--screenshot FILE.png --quit-after SECONDS]
 *
 * The scenario opened as `mmcsim run` opens it (exp_open), flown in a window (view/view.h); this
 * file only reads argv, prints and chooses the exit code. */
#include <cjson/cJSON.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "exp.h"
#include "exp_flight.h"
#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_parse.h"
#include "mmc_render.h"
#include "view.h"

enum { k_max_sets = SIM_OVERRIDES_MAX };

static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim view SCENARIO.yaml [--set NAME=VALUE]... [--out DIR] [--size WxH] [--no-hud]\n"
          "                   [--screenshot FILE.png] [--quit-after SECONDS]\n"
          "\n"
          "Flies a scenario in a window (GLFW, MuJoCo's renderer) with the plugin and the controller\n"
          "live, set up as `mmcsim run` sets it up, paced to real time.  With nobody touching the keys or\n"
          "the mouse it is the same simulation as `mmcsim run` (the same log.csv).\n"
          "\n"
          "keys:\n"
          "  space            pause / resume\n"
          "  right arrow      one controller tick (pauses)\n"
          "  - / =            slow motion / faster (the speed halved / doubled, x%g .. x%g)\n"
          "  W / S            pitch reference +%g / -%g deg (position loop on: x reference +%g / -%g m)\n"
          "  D / A            roll reference +%g / -%g deg (position loop on: y reference -%g / +%g m)\n"
          "  E / Q            yaw reference +%g / -%g deg\n"
          "  page up / down   height reference +%g / -%g m (free flight)\n"
          "  C                the next camera: the free one (tracks the vehicle), then the model's\n"
          "  H                the head-up display (time, angles and references, height, masses and\n"
          "                   their stops, rotor speeds, the run's status) on / off\n"
          "  escape           quit\n"
          "mouse (as MuJoCo's simulate): left drag turns the camera, right drag moves it, the wheel\n"
          "  zooms; ctrl+right drag pulls the body under the cursor (the vehicle when none) towards\n"
          "  the cursor, ctrl+left drag turns it (mjv_applyPerturbForce); the controller rejects it\n"
          "\n"
          "options:\n"
          "  --set NAME=VALUE    a canonical parameter for this run, as for mmcsim run (repeatable)\n"
          "  --out DIR           write what mmcsim run writes for the flight when the window closes:\n"
          "                      DIR/log.csv, DIR/summary.json, the tables; a compare: run flown\n"
          "                      headless then (DIR/compare/log.csv) (default: no files)\n"
          "  --size WxH          the window's size (default 1280x800)\n"
          "  --no-hud            start without the head-up display\n"
          "  --screenshot FILE   write the last frame as a PNG when the viewer quits\n"
          "  --quit-after S      quit when the simulation reaches S seconds (simulated time: the same\n"
          "                      picture whatever the machine's speed), or at its end if sooner\n"
          "  -h, --help          this text\n"
          "\n"
          "Needs a display; headless, under a virtual X server (Debian: xvfb):\n"
          "  xvfb-run -a -s \"-screen 0 1280x1024x24\" mmcsim view SCENARIO.yaml --screenshot v.png --quit-after 3\n"
          "exit codes: 0 ok, 1 the run diverged, no window could be opened, I/O; 2 bad scenario or options.\n",
          VIEW_SPEED_MIN, VIEW_SPEED_MAX, VIEW_ANGLE_STEP_DEG, VIEW_ANGLE_STEP_DEG, VIEW_POS_STEP_M, VIEW_POS_STEP_M,
          VIEW_ANGLE_STEP_DEG, VIEW_ANGLE_STEP_DEG, VIEW_POS_STEP_M, VIEW_POS_STEP_M, VIEW_YAW_STEP_DEG,
          VIEW_YAW_STEP_DEG, VIEW_HEIGHT_STEP_M, VIEW_HEIGHT_STEP_M);
}

typedef struct view_args {
  const char* scenario;
  const char* out_dir;
  const char* sets[k_max_sets];
  int n_sets, help, no_hud;
  const char *size, *screenshot, *quit_after;
} view_args;

static int usage_error(const char* fmt, const char* a) {
  fprintf(stderr, "mmcsim view: ");
  fprintf(stderr, fmt, a);
  fprintf(stderr, "\n");
  return CLI_EXIT_USAGE;
}

/* 0, or an exit code after a message. */
static int parse_args(int argc, char** argv, view_args* a) {
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    const char* x = argv[i];
    if (!strcmp(x, "-h") || !strcmp(x, "--help")) {
      a->help = 1;
      return 0;
    } else if (!strcmp(x, "--no-hud")) {
      a->no_hud = 1;
    } else if (!strcmp(x, "--set") || !strcmp(x, "--out") || !strcmp(x, "--size") || !strcmp(x, "--screenshot") ||
               !strcmp(x, "--quit-after")) {
      if (i + 1 >= argc || !argv[i + 1][0]) return usage_error("%s needs a value (see mmcsim view --help)", x);
      const char* v = argv[++i];
      if (!strcmp(x, "--set")) {
        if (a->n_sets == k_max_sets) return usage_error("at most %s --set options", "64");
        a->sets[a->n_sets++] = v;
      } else if (!strcmp(x, "--out")) {
        a->out_dir = v;
      } else if (!strcmp(x, "--size")) {
        a->size = v;
      } else if (!strcmp(x, "--screenshot")) {
        a->screenshot = v;
      } else {
        a->quit_after = v;
      }
    } else if (x[0] == '-' && x[1] != '\0') {
      return usage_error("unknown option '%s' (see mmcsim view --help)", x);
    } else if (!a->scenario) {
      a->scenario = x;
    } else {
      return usage_error("one scenario at a time (a second: '%s')", x);
    }
  }
  if (!a->scenario) {
    fprintf(stderr, "mmcsim view: no scenario given\n\n");
    usage(stderr);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The window's options, checked before any work.  0, or an exit code after a message. */
static int view_options(const view_args* a, view_cfg* cfg) {
  memset(cfg, 0, sizeof *cfg);
  cfg->width_px = 1280;
  cfg->height_px = 800;
  cfg->hud = !a->no_hud;
  cfg->quit_after_s = -1.0;
  cfg->screenshot = a->screenshot;
  char err[512];
  if (a->size && mmc_render_parse_size(a->size, &cfg->width_px, &cfg->height_px, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim view: --size: %s\n", err);
    return CLI_EXIT_USAGE;
  }
  if (a->quit_after && (mmc_parse_double(a->quit_after, &cfg->quit_after_s) != MMC_PARSE_OK ||
                        !(cfg->quit_after_s >= 0.0 && cfg->quit_after_s <= 1e6))) {
    fprintf(stderr, "mmcsim view: --quit-after '%s': expected simulated seconds in [0, 1e6]\n", a->quit_after);
    return CLI_EXIT_USAGE;
  }
  if (a->screenshot && mmc_fs_dir_fits(a->screenshot, 0, "--screenshot", err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim view: %s\n", err);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The output folder made and claimed (util/mmc_outdir.h) when asked for.  0, or -1 with e. */
static int prepare_out(const char* out_dir, const char* cmdline, mmc_err* e) {
  if (!out_dir) return 0;
  char err[600];
  if (mmc_fs_dir_fits(out_dir, 0, "--out", err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (mmc_fs_mkdir_p(out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "cannot create the output directory '%s': %s", out_dir, strerror(errno));
  return mmc_outdir_claim(out_dir, NULL, cmdline, e);
}

/* With --out: what `mmcsim run` writes and prints for the flight (exp_flight.h, cli_kind_outputs):
 * the viewer's run r made the kind flight's result, the compare: block's run flown headless
 * (DIR/compare/log.csv), the step table, the adaptive controller's and the comparison's tables, and
 * DIR/summary.json (its status says where the window was closed, and the mouse's pull).  r is taken
 * (freed with the result); s is closed here.  0, or -1 with e. */
static int write_outputs(const exp_ctx* c, sim* s, sim_result* r, const view_args* a, mmc_err* e) {
  const exp_kind* flight = exp_kind_find("flight");
  exp_flight_result* fr = flight ? calloc(1, sizeof *fr) : NULL;
  if (!fr) {
    sim_close(s);
    sim_result_free(r);
    return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for the flight's result");
  }
  fr->res = *r;
  memset(r, 0, sizeof *r);
  exp_flight_take(c, s, fr);
  sim_close(s);
  int stop = 0;
  int rc = exp_flight_compare(c, fr, e);
  if (rc == 0) rc = cli_kind_outputs(flight, fr, a->out_dir, a->sets, a->n_sets, 0, &stop, e);
  *r = fr->res; /* the status and the end for the caller's messages */
  memset(&fr->res, 0, sizeof fr->res);
  exp_result_free(flight, fr);
  return rc;
}

int cli_cmd_view(int argc, char** argv) {
  view_args a;
  int ex = parse_args(argc, argv, &a);
  if (ex != 0) return ex;
  if (a.help) {
    usage(stdout);
    return CLI_EXIT_OK;
  }
  view_cfg cfg;
  if ((ex = view_options(&a, &cfg)) != 0) return ex;
  static sim_scenario sc; /* large; one per process */
  mmc_err e;
  mmc_err_clear(&e);
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (exp_scenario_load(a.scenario, &sc, &e) != 0 || sim_overrides_parse(&ov, a.sets, a.n_sets, &e) != 0)
    return cli_fail("view", &e);
  const exp_kind* kind = exp_kind_of(&sc);
  int framed = 0; /* a kind whose report runs have a camera flies its schedule once: the viewer's flight */
  for (int j = 0; j < EXP_REPORT_RUNS_MAX && kind->report[j].scenario; j++) framed |= kind->report[j].camera != NULL;
  if (!framed)
    fprintf(stderr,
            "mmcsim view: kind %s: the window flies the scenario's schedule with its controller; the kind's own "
            "experiment is mmcsim run's\n",
            kind->decl.name);
  sim_model mdl;
  if (sim_model_load(&mdl, sc.model_path, sc.path, &e) != 0) return cli_fail("view", &e);
  char cmdline[2048], title[SIM_NAME_MAX + 32];
  cli_command_line(cmdline, sizeof cmdline, argc, argv);
  snprintf(title, sizeof title, "mmcsim view: %s", sc.name);
  cfg.title = title;
  exp_ctx c = {.sc = &sc, .model = &mdl, .ov = &ov, .out_dir = a.out_dir};
  sim s;
  view v;
  memset(&v, 0, sizeof v);
  int rc = exp_open(&s, &c, NULL, 0, &e);
  if (rc != 0) {
    sim_model_free(&mdl);
    return cli_fail("view", &e);
  }
  sim_result r;
  memset(&r, 0, sizeof r);
  rc = view_open(&v, &cfg, &s, &e);
  if (rc == 0) rc = prepare_out(a.out_dir, cmdline, &e);
  if (rc == 0) rc = view_run(&v, a.out_dir, &r, &e);
  view_close(&v);
  if (rc == 0 && a.out_dir)
    rc = write_outputs(&c, &s, &r, &a, &e);
  else
    sim_close(&s);
  sim_model_free(&mdl);
  if (rc != 0) {
    sim_result_free(&r);
    return cli_outputs_end(cli_fail("view", &e), 0);
  }
  fprintf(stderr, "mmcsim view: %s%s\n", r.status, a.out_dir ? "" : " (no log: --out DIR writes one)");
  if (a.out_dir) fprintf(stderr, "mmcsim view: log %s/log.csv, summary %s/summary.json\n", a.out_dir, a.out_dir);
  if (a.screenshot) fprintf(stderr, "mmcsim view: screenshot %s\n", a.screenshot);
  mmc_status end = r.end;
  sim_result_free(&r);
  return cli_outputs_end(end == MMC_OK ? CLI_EXIT_OK : cli_exit_code(end, r.signal), 1);
}
