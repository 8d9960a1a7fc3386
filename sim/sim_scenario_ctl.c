#include "sim_scenario_ctl.h"

#include <float.h>
#include <stdio.h>
#include <string.h>
#include <yaml.h>

#include "mmc_parse.h"
#include "mmc_suggest.h"

/* What the controller's reading needs of the file: its name and text (messages with lines), and a value
 * set from outside it. */
typedef struct ctl_ctx {
  mmc_yaml_doc doc;
  const char* text;
  const char* controller_set;
} ctl_ctx;

#define fail(c, line, err, errsz, ...) mmc_yaml_fail(&(c)->doc, line, err, errsz, __VA_ARGS__)

/* ---- controller: a name, or {plugin: PATH, params: {...}}: libcyaml has no "either", so this one
 * field is read from the text with libyaml (libcyaml has checked the file's syntax and keys) ---- */

typedef struct yaml_walk {
  yaml_parser_t p;
  yaml_event_t ev;
  int has_ev;
  int no_lines; /* a text that is not the file's (a value set from outside): no line in messages */
} yaml_walk;

static int walk_next(yaml_walk* w) {
  if (w->has_ev) yaml_event_delete(&w->ev);
  w->has_ev = yaml_parser_parse(&w->p, &w->ev) != 0;
  return w->has_ev ? 0 : -1;
}

static int walk_line(const yaml_walk* w) { return w->no_lines ? 0 : (int)w->ev.start_mark.line + 1; }

/* Past the node that starts with the current event. */
static int walk_skip(yaml_walk* w) {
  int depth = 0;
  do {
    yaml_event_type_t t = w->ev.type;
    if (t == YAML_MAPPING_START_EVENT || t == YAML_SEQUENCE_START_EVENT) depth++;
    if (t == YAML_MAPPING_END_EVENT || t == YAML_SEQUENCE_END_EVENT) depth--;
    if (depth > 0 && walk_next(w) != 0) return -1;
  } while (depth > 0);
  return 0;
}

static int walk_scalar(const yaml_walk* w, const char* text) {
  return w->ev.type == YAML_SCALAR_EVENT && !strcmp((const char*)w->ev.data.scalar.value, text);
}

static int controller_params(ctl_ctx* c, yaml_walk* w, ctl_plugin_cfg* pc, char* err, size_t errsz) {
  if (w->ev.type != YAML_MAPPING_START_EVENT)
    return fail(c, walk_line(w), err, errsz, "controller.params: expected a mapping {NAME: VALUE, ...}");
  static const mmc_num_rule any = {-DBL_MAX, DBL_MAX, 0, 0, ""};
  while (walk_next(w) == 0 && w->ev.type == YAML_SCALAR_EVENT) {
    const char* key = (const char*)w->ev.data.scalar.value;
    int line = walk_line(w);
    if (!key[0] || strlen(key) >= CTL_PLUGIN_NAME_MAX)
      return fail(c, line, err, errsz, "controller.params: a name of 1 to %d characters expected", CTL_PLUGIN_NAME_MAX - 1);
    for (int i = 0; i < pc->n_params; i++)
      if (!strcmp(pc->param_name[i], key)) return fail(c, line, err, errsz, "controller.params.%s: given twice", key);
    if (pc->n_params == CTL_PLUGIN_PARAMS_MAX)
      return fail(c, line, err, errsz, "controller.params: more than %d entries", CTL_PLUGIN_PARAMS_MAX);
    snprintf(pc->param_name[pc->n_params], CTL_PLUGIN_NAME_MAX, "%s", key);
    char field[96];
    snprintf(field, sizeof field, "controller.params.%s", key);
    if (walk_next(w) != 0) break;
    if (w->ev.type != YAML_SCALAR_EVENT) return fail(c, walk_line(w), err, errsz, "%s: expected a number", field);
    if (mmc_yaml_number(&c->doc, walk_line(w), field, (const char*)w->ev.data.scalar.value, &any,
                        &pc->param_value[pc->n_params], err, errsz) != 0)
      return -1;
    pc->n_params++;
  }
  return 0;
}

/* The controller: value at the current event. */
static int controller_value(ctl_ctx* c, yaml_walk* w, sim_scenario* sc, char* err, size_t errsz) {
  int line = walk_line(w);
  if (w->ev.type == YAML_SCALAR_EVENT) {
    const char* name = (const char*)w->ev.data.scalar.value;
    sc->controller = ctl_law_find(name);
    if (sc->controller) return 0;
    char allowed[256] = "";
    for (int i = 0; i < ctl_law_count(); i++)
      snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s%s", i ? ", " : "", ctl_law_at(i)->name);
    return fail(c, line, err, errsz,
                "controller: '%s' is not a known controller (allowed: %s, or {plugin: PATH.so, params: {...}})", name,
                allowed);
  }
  if (w->ev.type != YAML_MAPPING_START_EVENT)
    return fail(c, line, err, errsz, "controller: expected a name or {plugin: PATH.so, params: {...}}");
  ctl_plugin_cfg* pc = &sc->controller_cfg;
  char plugin[SIM_PATH_MAX] = "";
  while (walk_next(w) == 0 && w->ev.type == YAML_SCALAR_EVENT) {
    int kline = walk_line(w);
    if (walk_scalar(w, "plugin")) {
      if (walk_next(w) != 0) break;
      if (w->ev.type != YAML_SCALAR_EVENT || !w->ev.data.scalar.length)
        return fail(c, walk_line(w), err, errsz, "controller.plugin: expected the path of a shared object");
      snprintf(plugin, sizeof plugin, "%s", (const char*)w->ev.data.scalar.value);
      line = walk_line(w);
    } else if (walk_scalar(w, "params")) {
      if (walk_next(w) != 0 || controller_params(c, w, pc, err, errsz) != 0) return -1;
    } else {
      const char* keys[] = {"plugin", "params"};
      const char* near = mmc_suggest((const char*)w->ev.data.scalar.value, keys, 2, 2, 0);
      char dym[64] = "";
      if (near) snprintf(dym, sizeof dym, " (did you mean '%s'?)", near);
      return fail(c, kline, err, errsz, "controller: unknown key '%s'%s (allowed: plugin params)",
                  (const char*)w->ev.data.scalar.value, dym);
    }
  }
  if (!plugin[0]) return fail(c, line, err, errsz, "controller: plugin: missing (required: the shared object's path)");
  /* relative to the scenario file; "./" makes a bare name a file, not one of dlopen's search paths */
  char path[SIM_PATH_MAX];
  sim_scenario_resolve_path(c->doc.path, plugin, path, sizeof path);
  if (strlen(path) + 2 >= sizeof pc->path) return fail(c, line, err, errsz, "controller.plugin: path too long");
  snprintf(pc->path, sizeof pc->path, "%s%.*s", strchr(path, '/') ? "" : "./", (int)(sizeof pc->path - 3), path);
  char why[1024];
  if (ctl_plugin_check(pc->path, why, sizeof why) != 0)
    return fail(c, line, err, errsz, "controller.plugin '%s': %s", pc->path, why);
  sc->controller = &ctl_law_plugin;
  return 0;
}

int sim_scenario_parse_controller(const mmc_yaml_doc* doc, const char* set, sim_scenario* sc, char* err,
                                  size_t errsz) {
  ctl_ctx cc = {.doc = *doc, .text = doc->text, .controller_set = set}, *c = &cc;
  memset(&sc->controller_cfg, 0, sizeof sc->controller_cfg);
  yaml_walk w = {.has_ev = 0};
  if (!yaml_parser_initialize(&w.p)) return fail(c, 0, err, errsz, "out of memory for the YAML parser");
  int rc = 1; /* 1: not found yet */
  if (c->controller_set) { /* a value set from outside: a name, or the mapping in flow style */
    yaml_parser_set_input_string(&w.p, (const unsigned char*)c->controller_set, strlen(c->controller_set));
    w.no_lines = 1;
    while (walk_next(&w) == 0 && (w.ev.type == YAML_STREAM_START_EVENT || w.ev.type == YAML_DOCUMENT_START_EVENT)) {
    }
    rc = w.has_ev ? controller_value(c, &w, sc, err, errsz)
                  : fail(c, 0, err, errsz, "controller: '%s' is not a name nor {plugin: PATH.so, params: {...}}",
                         c->controller_set);
    if (w.has_ev) yaml_event_delete(&w.ev);
    yaml_parser_delete(&w.p);
    return rc;
  }
  yaml_parser_set_input_string(&w.p, (const unsigned char*)c->text, strlen(c->text));
  while (rc == 1 && walk_next(&w) == 0 && w.ev.type != YAML_MAPPING_START_EVENT && w.ev.type != YAML_STREAM_END_EVENT) {
  }
  while (rc == 1 && w.has_ev && w.ev.type != YAML_STREAM_END_EVENT && walk_next(&w) == 0 &&
         w.ev.type == YAML_SCALAR_EVENT) {
    int is_ctl = walk_scalar(&w, "controller");
    if (walk_next(&w) != 0) break;
    if (is_ctl)
      rc = controller_value(c, &w, sc, err, errsz);
    else if (walk_skip(&w) != 0)
      break;
  }
  if (rc == 1) rc = fail(c, 1, err, errsz, "controller: missing (required)");
  if (w.has_ev) yaml_event_delete(&w.ev);
  yaml_parser_delete(&w.p);
  return rc;
}
