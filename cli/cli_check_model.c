/* mmcsim check-model MODEL.xml [--set NAME=VALUE]... [--json]: the checks are sim/sim_check_model.h's. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sim_check_model.h"
#include "mmc_json.h"

/* ---- the command ---- */
static void usage(FILE* f) {
  fprintf(f,
          "usage: mmcsim check-model MODEL.xml [--set NAME=VALUE]... [--json]\n"
          "\n"
          "Checks that an MJCF model has what the MMC plugin needs (body 'vehicle', mass bodies and slide\n"
          "joints mass1..4, rotor sites, actuators rotor1..4 and servo1..4, every canonical numeric), prints\n"
          "the compiled model's mass properties against the parameter set it declares (its <custom><numeric>\n"
          "values M, I_xx, I_yy, I_zz, with --set applied), and sweeps each mass over its travel +-dl with\n"
          "libccd (GJK, MPR) against every other convex geom (hub, end stops, engines, rotor discs, landing\n"
          "gear, the other masses, the gimbal frame; the mass's own arm and rail are its guides): the usable\n"
          "travel per mass and what limits it.\n"
          "\n"
          "exit codes: 0 all clear, 1 a missing part or lost travel, 2 bad usage or a model that does not load.\n");
}

static void jnum(cJSON* o, const char* k, double v) {
  if (isfinite(v)) cJSON_AddNumberToObject(o, k, v);
  else cJSON_AddNullToObject(o, k);
}

typedef struct check_args {
  const char* path;
  const char* sets[64];
  int n_sets, json;
} check_args;

/* argv into a; 1 to go on, else 0 with *code the exit code (--help, bad usage). */
static int check_parse(int argc, char** argv, check_args* a, int* code) {
  memset(a, 0, sizeof *a);
  *code = CLI_EXIT_USAGE;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      *code = CLI_EXIT_OK;
      return 0;
    } else if (!strcmp(argv[i], "--json")) {
      a->json = 1;
    } else if (!strcmp(argv[i], "--set")) {
      if (i + 1 >= argc || a->n_sets == 64) {
        fprintf(stderr, "mmcsim check-model: --set needs NAME=VALUE (at most 64)\n");
        return 0;
      }
      a->sets[a->n_sets++] = argv[++i];
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "mmcsim check-model: unknown option '%s' (see mmcsim check-model --help)\n", argv[i]);
      return 0;
    } else if (!a->path) {
      a->path = argv[i];
    } else {
      fprintf(stderr, "mmcsim check-model: one model at a time\n");
      return 0;
    }
  }
  if (!a->path) {
    usage(stderr);
    return 0;
  }
  return 1;
}

/* The compiled, applied model's mass properties against the parameter set the model declares (its
 * numerics, with --set): what mmc_model_apply was asked to build.  For mmcsim's models those numerics
 * are Table 1's; the paper's identified inertias (A12, params/mmc_paper.h) belong beside an
 * identification (the report's A12 rows), not beside a model's construction. */
static void mass_properties(FILE* t, const sim_check_model_result* r, cJSON* o) {
  fprintf(t, "%-28s %10s %10s %9s\n", "mass properties", "numerics", "model", "diff %");
  const char* nm[4] = {"vehicle mass M [kg]", "I_xx about the CoG [kg m^2]", "I_yy about the CoG [kg m^2]",
                       "I_zz about the CoG [kg m^2]"};
  double declared[4] = {r->p.M, r->p.I_xx, r->p.I_yy, r->p.I_zz};
  double mine[4] = {r->mass_kg, r->inertia_kgm2[0], r->inertia_kgm2[1], r->inertia_kgm2[2]};
  for (int k = 0; k < 4; k++)
    fprintf(t, "%-28s %10.4f %10.4f %+9.3f\n", nm[k], declared[k], mine[k], 100 * (mine[k] / declared[k] - 1));
  fprintf(t, "CoG in the body frame: (%.4g, %.4g, %.4g) m (4 m z_m / M = %.4g above the body origin)\n",
          r->cog_b_m[0], r->cog_b_m[1], r->cog_b_m[2], 4 * r->p.m * r->p.z_m / r->p.M);
  cJSON* mp = cJSON_AddObjectToObject(o, "mass_properties");
  jnum(mp, "M_kg", r->mass_kg);
  jnum(mp, "I_xx_kgm2", r->inertia_kgm2[0]);
  jnum(mp, "I_yy_kgm2", r->inertia_kgm2[1]);
  jnum(mp, "I_zz_kgm2", r->inertia_kgm2[2]);
}

/* Each mass's usable travel and what limits it. */
static void travel(FILE* t, const sim_check_model_result* r, cJSON* o) {
  fprintf(t, "travel (libccd GJK/MPR against %d convex geoms), configured +-%g m:\n", r->n_convex, r->dl_m);
  cJSON* tr = cJSON_AddArrayToObject(o, "travel");
  for (int j = 0; j < 4; j++) {
    const sim_check_travel* x = &r->travel[j];
    cJSON* e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "mass", j + 1);
    if (x->blocked_at_rest) {
      fprintf(t, "  mass %d: touches '%s' already at mid-arm\n", j + 1, x->rest_by);
      cJSON_AddStringToObject(e, "blocked_at_rest_by", x->rest_by);
    } else {
      fprintf(t, "  mass %d: usable %+.4f .. %+.4f m", j + 1, x->lo_m, x->hi_m);
      if (x->lo_by[0])
        fprintf(t, "; toward -dl it meets '%s' (deepest overlap at -dl %.1f mm)", x->lo_by, 1e3 * x->lo_depth_m);
      if (x->hi_by[0])
        fprintf(t, "; toward +dl it meets '%s' (deepest overlap at +dl %.1f mm)", x->hi_by, 1e3 * x->hi_depth_m);
      if (!x->lo_by[0] && !x->hi_by[0]) fprintf(t, " (the whole travel is clear)");
      fprintf(t, "\n");
      jnum(e, "lo_m", x->lo_m);
      jnum(e, "hi_m", x->hi_m);
      cJSON_AddStringToObject(e, "lo_limited_by", x->lo_by);
      cJSON_AddStringToObject(e, "hi_limited_by", x->hi_by);
    }
    cJSON_AddItemToArray(tr, e);
  }
  cJSON_AddBoolToObject(o, "travel_reduced", r->travel_reduced);
}

int cli_cmd_check_model(int argc, char** argv) {
  check_args a;
  int code;
  if (!check_parse(argc, argv, &a, &code)) return code;
  static sim_check_model_result r;
  mmc_err e;
  sim_overrides ov;
  sim_overrides_clear(&ov);
  if (sim_overrides_parse(&ov, a.sets, a.n_sets, &e) != 0 || sim_check_model(a.path, &ov, &r, &e) != 0)
    return cli_fail("check-model", &e);
  FILE* t = a.json ? stderr : stdout;
  fprintf(t, "model %s%s\n", a.path, r.is_gimbal ? " (gimbal testbed)" : "");
  if (r.n_problems) fprintf(t, "problems:\n%s", r.problems);
  else fprintf(t, "plugin needs: all present (vehicle, masses 1-4 on slides, rotor sites, 8 actuators, numerics)\n");
  cJSON* o = cJSON_CreateObject();
  mmc_json_stamp(o, "mmcsim.check-model");
  cJSON_AddStringToObject(o, "model", a.path);
  cJSON_AddBoolToObject(o, "parts_ok", r.parts_ok);
  cJSON_AddStringToObject(o, "problems", r.problems);
  if (r.parts_ok) {
    mass_properties(t, &r, o);
    travel(t, &r, o);
  }
  if (a.json) {
    char* s = cJSON_Print(o);
    if (s) printf("%s\n", s);
    free(s);
  }
  cJSON_Delete(o);
  return (r.n_problems || r.travel_reduced) ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}
