/* exp: the kinds of simulation `mmcsim run` knows, as one table (exp_kinds.c).
 *
 * A kind is a row (exp_kind): its name (the scenario's kind:), the models it runs on, its YAML
 * block, and what it does: run (fills a result), print (its table), write (its CSV beyond the
 * log), json (the document `mmcsim run --json` prints and DIR/summary.json holds), sweep_doc (the
 * case document a sweep's metric paths address; NULL: the json), free, and the scenarios the report
 * runs of it.  The scenario loader (exp_scenario_load), `mmcsim run`, the sweep, the report and
 * the library iterate the table; none of them names a kind.
 *
 * Every kind opens its simulations through exp_open (the one setup path, sim_setup.h: the model
 * loaded once by the caller, the model's numerics, the scenario's params:, the overrides) on the
 * caller's working model and data when it gives them (a sweep worker's: no model is loaded or
 * allocated per case), and drives them through the hook table (sim.h).
 *
 * A new kind: one file exp/exp_NAME.c that defines `const exp_kind exp_kind_NAME` (and its block
 * when it has one), one row in k_kinds of exp/exp_kinds.c, and the file in exp/CMakeLists.txt
 * (docs/ARCHITECTURE.md shows one). */
#ifndef EXP_H
#define EXP_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "mmc_err.h"
#include "mmc_json.h"
#include "sim.h"

enum { EXP_LIST_MAX = 32, EXP_POINTS_MAX = EXP_LIST_MAX + 24 };

/* What one run of a kind works with. */
typedef struct exp_ctx {
  const sim_scenario* sc;
  const sim_model* model;       /* the scenario's model, loaded once by the caller */
  const sim_overrides* ov;      /* --set, or a sweep case's values (NULL: none) */
  const char* out_dir;          /* where its files go (NULL: none) */
  mjModel* m_work;              /* NULL, or a working model (a copy of model->m's sizes) to reuse */
  mjData* d_work;               /* NULL, or data made from such a model */
  const sim_hooks* hooks;       /* added to the kind's simulations when it takes them (frames) */
  int n_hooks;
  int jobs;                     /* a kind with parts: parts run at once, in threads (< 2: one after the other) */
} exp_ctx;

/* A scenario the report runs for a kind: scenarios/<name>.yaml. */
typedef struct exp_report_run {
  const char* scenario;    /* the file's stem, also the data folder's name */
  const char* camera;      /* frames from this camera (NULL: none) */
  const char* strip_title; /* the title of its frame strip */
  int in_quick;            /* also run by `report --quick` */
  double cost_s;           /* its CPU time in the full report, s (measured 2026-12-20, the report's log
                            * lines "done NAME: ... s CPU"; only the order the report starts its children
                            * in depends on it: the costliest first, so that no long one is left for
                            * the end; 0: unknown) */
} exp_report_run;

enum { EXP_REPORT_RUNS_MAX = 8 };

/* A kind whose run is independent parts (kind convergence: one study per integrator, step and
 * quantity) runs them one after the other, at once in threads (exp_ctx.jobs, exp_parts_run) or in
 * processes of their own (`mmcsim run --part K`, the report's queue), and makes its result from them
 * in their order: the same result whichever way (exp_parts.c). */
enum { EXP_PART_VALUES = 6, EXP_PARTS_MAX = 128 };

typedef struct exp_part {
  double v[EXP_PART_VALUES]; /* what the part measured (its kind's meaning; NAN: not measured) */
  double wall_s;             /* its wall time (not a result) */
} exp_part;

typedef struct exp_parts {
  /* How many parts c's scenario makes (1 .. EXP_PARTS_MAX), its input checked before any runs;
   * -1 with e (MMC_ERR_INPUT naming the file and field). */
  int (*count)(const exp_ctx* c, mmc_err* e);
  /* Part k's expected CPU time, s (an estimate: the costliest are started first). */
  double (*cost_s)(const exp_ctx* c, int k);
  /* Part k (0 .. count - 1) into *out (its values; wall_s is the caller's).  0, or -1 with e. */
  int (*run)(const exp_ctx* c, int k, exp_part* out, mmc_err* e);
  /* The kind's result (zeroed, result_size) from parts[0 .. n), in order.  0, or -1 with e. */
  int (*merge)(const exp_ctx* c, const exp_part* parts, int n, void* result, mmc_err* e);
} exp_parts;

typedef struct exp_kind {
  sim_kind_decl decl;     /* name, models (SIM_MODEL_*), block */
  const char* summary;    /* one line for --help */
  size_t result_size;     /* bytes of its result (allocated zeroed by the caller) */
  int takes_hooks;        /* 1: ctx->hooks go to its simulation (frames of a flight) */
  int (*run)(const exp_ctx* c, void* result, mmc_err* e);
  void (*print)(FILE* f, const void* result);
  int (*write)(const void* result, const char* out_dir, mmc_err* e); /* NULL: nothing beyond run */
  cJSON* (*json)(const void* result);
  /* The sweep's case document (metric paths address it); NULL: json.  with_analysis: a metric asks for
   * the analysis.* object. */
  cJSON* (*sweep_doc)(const void* result, int with_analysis);
  /* How the run ended (MMC_OK, MMC_ERR_DIVERGED, MMC_ERR_INTERRUPTED with *signal); NULL: MMC_OK. */
  mmc_status (*ended)(const void* result, int* signal, const char** status);
  void (*free)(void* result); /* NULL: the result owns nothing */
  /* The simulation loop's own wall time and physics steps (a sweep's per-case cost); NULL: the whole
   * run counts as loop and the steps are not known. */
  void (*cost)(const void* result, double* loop_s, double* physics_steps);
  exp_report_run report[EXP_REPORT_RUNS_MAX]; /* ends at the first .scenario == NULL */
  const exp_parts* parts; /* NULL: a run is one piece; else run is exp_parts_run's count, parts, merge */
} exp_kind;

/* The fields of a row every kind fills: its decl (name, SIM_MODEL_* models, block), its result's type, run,
 * print, json and its --help line; the row adds the others after it:
 *   const exp_kind exp_kind_x = {EXP_KIND("x", SIM_MODEL_FREE, NULL, x_result, ..., "what it does"), .write = ...}; */
#define EXP_KIND(name_, models_, block_, result_type, run_, print_, json_, summary_)                    \
  .decl = {.name = (name_), .models = (models_), .block = (block_)}, .summary = (summary_),             \
  .result_size = sizeof(result_type), .run = (run_), .print = (print_), .json = (json_)

/* A kind's print and json from its typed NAME_print(FILE*, const R*) and NAME_json(const R*): the
 * functions its row points at, NAME_print_any and NAME_json_any; EXP_KIND_ADAPT adds NAME_run_any from
 * NAME(const exp_ctx*, R*, mmc_err*). */
#define EXP_KIND_OUTPUT(name)                                                    \
  static void name##_print_any(FILE* f, const void* r) { name##_print(f, r); } \
  static cJSON* name##_json_any(const void* r) { return name##_json(r); }
#define EXP_KIND_ADAPT(name)                                                                     \
  static int name##_run_any(const exp_ctx* c, void* r, mmc_err* e) { return name(c, r, e); } \
  EXP_KIND_OUTPUT(name)

int exp_kind_count(void);
const exp_kind* exp_kind_at(int i);
const exp_kind* exp_kind_find(const char* name);
/* The kind of a scenario loaded by exp_scenario_load. */
const exp_kind* exp_kind_of(const sim_scenario* sc);

/* Load a scenario file with every kind's name and block. */
int exp_scenario_load(const char* path, sim_scenario* sc, mmc_err* e);
/* The same with fields set (sim_scenario_load_set: a sweep's case), and the check of a field's path. */
int exp_scenario_load_set(const char* path, const sim_field_set* sets, int n_sets, sim_scenario* sc, mmc_err* e);
int exp_scenario_field_check(const char* path, char* err, size_t errsz);

/* The parameters of one simulation of c: the model's numerics, the scenario's params:, c->ov, then
 * extra (may be NULL: a trial's own, e.g. z_m of a rate step), validated (sim_params_resolve). */
int exp_params(const exp_ctx* c, const sim_overrides* extra, mmc_params* p, mmc_err* e);
/* exp_params, then sim_open on c's working model and data (when given), then c's hooks when take_hooks. */
int exp_open(sim* s, const exp_ctx* c, const sim_overrides* extra, int take_hooks, mmc_err* e);

/* Run kind k: a zeroed result of k->result_size (free with exp_result_free); NULL with e on failure. */
void* exp_result_run(const exp_kind* k, const exp_ctx* c, mmc_err* e);
void exp_result_free(const exp_kind* k, void* result);

/* The parts of kind k's run on c (k->parts): counted and checked, run c->jobs at once (threads, the
 * costliest first; one after the other in their order with jobs < 2), merged into result.  0, or -1
 * with e: the error of the first part in their order that failed (no part starts after a failure). */
int exp_parts_run(const exp_parts* ps, const exp_ctx* c, void* result, mmc_err* e);
/* Part k of c as its own run (`mmcsim run --part K`): *n_parts, and its values with its wall time.  0,
 * or -1 with e (k out of range: MMC_ERR_INPUT). */
int exp_part_run(const exp_parts* ps, const exp_ctx* c, int k, int* n_parts, exp_part* out, mmc_err* e);
/* A part as a JSON document {"kind", "part", "parts", "values", "wall_s"} (values as text of 17
 * significant digits, "nan" when not measured, so that they read back exactly: cJSON's own numbers do
 * not always), and read back from one (what exp_part_json wrote: kind, part and parts must match;
 * -1 with e naming what, MMC_ERR_INPUT). */
cJSON* exp_part_json(const char* kind, int k, int n_parts, const exp_part* pt);
int exp_part_from_json(const cJSON* o, const char* kind, int k, int n_parts, exp_part* pt, const char* file, mmc_err* e);
/* Kind k's result on c from the parts dir/part_<K>.json (exp_part_json's documents, K = 0 .. count - 1)
 * instead of running them (free with exp_result_free); NULL with e (a part missing, unreadable or not
 * the expected one: MMC_ERR_INPUT naming the file). */
#define EXP_PART_FILE "part_%d.json"
void* exp_parts_merge_dir(const exp_kind* k, const exp_ctx* c, const char* dir, mmc_err* e);

/* The scenario's configuration of a block, filled with its defaults when the file has none. */
const void* exp_block(const exp_ctx* c, const sim_block* b);

/* For the kinds' blocks: "BLOCK.axis: roll | pitch" into *axis (absent text keeps it). */
int exp_block_axis(const mmc_yaml_doc* d, const char* block, const char* text, int* axis, char* err, size_t errsz);
/* A key of a block loaded as text (libcyaml schema field), optional; a list of texts. */
#define EXP_FIELD_STR MMC_YAML_STR_OPT
#define EXP_FIELD_LIST(key, type, member) MMC_YAML_STR_LIST(key, 0, type, member, 1, EXP_LIST_MAX)
/* A kind's JSON document, {"kind": kind} so far; NULL without memory. */
cJSON* exp_json_doc(const char* kind);
/* Ranges the blocks share. */
extern const mmc_num_rule exp_rule_pos;   /* (0, 1e6] */

#endif
