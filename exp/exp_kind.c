/* `mmcsim run` of an experiment kind: run it, print its table, write its CSV and JSON. */
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "cli.h"
#include "exp.h"

static int ensure_dir(const char* dir, char* err, size_t errsz) {
  if (mmc_fs_mkdir_p(dir) == 0) return 0;
  snprintf(err, errsz, "cannot write '%s': cannot create the directory", dir);
  return -1;
}

static int emit(cJSON* o, int json) {
  if (!json) {
    cJSON_Delete(o);
    return CLI_EXIT_OK;
  }
  char* text = o ? cJSON_Print(o) : NULL;
  cJSON_Delete(o);
  if (!text) {
    fprintf(stderr, "mmcsim run: out of memory for the JSON\n");
    return CLI_EXIT_FAIL;
  }
  printf("%s\n", text);
  free(text);
  return CLI_EXIT_OK;
}

int exp_is_kind(sim_kind k) {
  return k == SIM_KIND_FREQUENCY_RESPONSE || k == SIM_KIND_GAIN_RAMP || k == SIM_KIND_CRITICAL_GAIN ||
         k == SIM_KIND_RATE_STEPS || k == SIM_KIND_LINEARIZE;
}

int exp_command(const sim_scenario* sc, const char* const* sets, int n_sets, const char* out_dir, int json,
                    FILE* table) {
  char err[1024] = "";
  if (out_dir && ensure_dir(out_dir, err, sizeof err) != 0) {
    fprintf(stderr, "mmcsim run: %s\n", err);
    return CLI_EXIT_FAIL;
  }
  int rc = -1, ex = CLI_EXIT_OK;
  switch (sc->kind) {
    case SIM_KIND_FREQUENCY_RESPONSE: {
      exp_freq_result* r = malloc(sizeof *r);
      if (!r) break;
      rc = exp_freq(sc, sets, n_sets, r, err, sizeof err);
      if (rc == 0) {
        exp_freq_print(table, r);
        if (out_dir) rc = exp_freq_csv(r, out_dir, err, sizeof err);
        if (rc == 0) ex = emit(exp_freq_json(r), json);
      }
      free(r);
      break;
    }
    case SIM_KIND_GAIN_RAMP:
    case SIM_KIND_CRITICAL_GAIN: {
      exp_gain_result* r = malloc(sizeof *r);
      if (!r) break;
      rc = exp_gain(sc, sets, n_sets, out_dir, r, err, sizeof err);
      if (rc == 0) {
        exp_gain_print(table, r);
        ex = emit(exp_gain_json(r), json);
      }
      free(r);
      break;
    }
    case SIM_KIND_RATE_STEPS: {
      exp_rate_result* r = malloc(sizeof *r);
      if (!r) break;
      rc = exp_rate(sc, sets, n_sets, out_dir, r, err, sizeof err);
      if (rc == 0) {
        exp_rate_print(table, r);
        ex = emit(exp_rate_json(r), json);
      }
      free(r);
      break;
    }
    case SIM_KIND_LINEARIZE: {
      exp_lin_result* r = malloc(sizeof *r);
      if (!r) break;
      rc = exp_lin(sc, sets, n_sets, r, err, sizeof err);
      if (rc == 0) {
        exp_lin_print(table, r);
        ex = emit(exp_lin_json(r), json);
      }
      free(r);
      break;
    }
    default:
      snprintf(err, sizeof err, "kind %s is not an experiment of run_exp", sim_kind_name(sc->kind));
      break;
  }
  if (rc != 0) {
    fprintf(stderr, "mmcsim run: %s\n", err[0] ? err : "out of memory");
    return CLI_EXIT_FAIL;
  }
  return ex;
}
