/* The sweep's summary: counts, per-metric statistics, comparisons, cost; JSON and printed. */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "mmc_json.h"
#include "sweep_internal.h"

/* ------------------------------------------------------------ output */

void sweep_header_line(const sweep_spec* sw, FILE* f) {
  fprintf(f, "case");
  for (int j = 0; j < sw->n_vary; j++) fprintf(f, ",%s", sweep_vary_name(sw, j));
  fprintf(f, ",status");
  for (int i = 0; i < sw->n_metrics; i++) fprintf(f, ",%s", sw->metrics[i].column);
  fprintf(f, ",message\n");
}

char* sweep_header_text(const sweep_spec* sw) {
  char* text = NULL;
  size_t n = 0;
  FILE* f = open_memstream(&text, &n);
  if (!f) return NULL;
  sweep_header_line(sw, f);
  if (fclose(f) != 0 || !text) {
    free(text);
    return NULL;
  }
  text[strcspn(text, "\n")] = '\0';
  return text;
}

cJSON* sweep_summary_build(const sweep_spec* sw, const sweep_table* t, const sweep_stats* st, int jobs,
                            const char* csv, FILE* out) {
  cJSON* o = cJSON_CreateObject();
  if (!o) return NULL;
  mmc_json_stamp(o, "mmcsim.sweep");
  if (sw) {
    cJSON_AddStringToObject(o, "sweep", sw->name);
    cJSON_AddStringToObject(o, "file", sw->path);
    cJSON_AddStringToObject(o, "base", sw->base.path);
    cJSON_AddNumberToObject(o, "n_cases", (double)sw->n_cases);
    cJSON_AddNumberToObject(o, "seed", (double)sw->seed);
    char hash[17];
    snprintf(hash, sizeof hash, "%016llx", sw->inputs_hash);
    cJSON_AddStringToObject(o, "inputs_hash", hash); /* what a resume checks (sweep.h) */
  }
  cJSON_AddNumberToObject(o, "rows", (double)t->n_rows);
  cJSON_AddNumberToObject(o, "ok", (double)t->n_status[CASE_OK]);
  cJSON_AddNumberToObject(o, "diverged", (double)t->n_status[CASE_DIVERGED]);
  cJSON_AddNumberToObject(o, "failed", (double)t->n_status[CASE_FAILED]);
  cJSON_AddStringToObject(o, "csv", csv);
  if (out)
    fprintf(out, "sweep %s: %ld rows: %ld ok, %ld diverged, %ld failed\n", sw ? sw->name : "(merged)", t->n_rows,
            t->n_status[CASE_OK], t->n_status[CASE_DIVERGED], t->n_status[CASE_FAILED]);
  if (st && st->n_resumed > 0) {
    cJSON_AddNumberToObject(o, "resumed", (double)st->n_resumed);
    cJSON_AddStringToObject(o, "resumed_from", st->resumed_from);
    if (out)
      fprintf(out, "  resumed: %ld rows kept from %s, %ld cases simulated now\n", st->n_resumed, st->resumed_from,
              st->n_run - st->n_resumed);
  }
  if (st && st->n_run - st->n_resumed > 0) { /* the cases simulated by this run */
    cJSON* perf = cJSON_AddObjectToObject(o, "performance");
    double n = (double)(st->n_run - st->n_resumed);
    cJSON_AddNumberToObject(perf, "jobs", jobs);
    cJSON_AddNumberToObject(perf, "wall_s", st->wall_s);
    cJSON_AddNumberToObject(perf, "cases_per_s", n / st->wall_s);
    cJSON_AddNumberToObject(perf, "setup_s_per_case", st->setup_s / n);
    cJSON_AddNumberToObject(perf, "sim_s_per_case", st->sim_s / n);
    cJSON_AddNumberToObject(perf, "post_s_per_case", st->post_s / n);
    cJSON_AddItemToObject(perf, "case_s_per_case", mmc_json_num(st->case_s / n));
    cJSON_AddItemToObject(perf, "overhead_setup", mmc_json_num(st->sim_s > 0 ? st->setup_s / st->sim_s : NAN));
    cJSON_AddItemToObject(perf, "overhead_total", mmc_json_num(st->sim_s > 0 ? (st->case_s - st->sim_s) / st->sim_s : NAN));
    cJSON_AddItemToObject(perf, "physics_steps_per_s", mmc_json_num(st->physics_steps / st->wall_s));
    if (out && !(st->physics_steps > 0))
      fprintf(out, "  wall %.2f s, %d jobs: %.2f cases/s; per case: %.1f ms (the experiment's own runs)\n", st->wall_s,
              jobs, n / st->wall_s, 1e3 * st->sim_s / n);
    else if (out)
      fprintf(out,
              "  wall %.2f s, %d jobs: %.2f cases/s, %.0f physics steps/s; per case: model copy + edit + "
              "attach %.2f ms, simulation loop %.1f ms, metrics and row %.2f ms, whole case %.1f ms: "
              "overhead (all but the loop: reset, log rows, setup, metrics) %.2f %% of the loop (setup alone "
              "%.2f %%)\n",
              st->wall_s, jobs, n / st->wall_s, st->physics_steps / st->wall_s, 1e3 * st->setup_s / n,
              1e3 * st->sim_s / n, 1e3 * st->post_s / n, 1e3 * st->case_s / n,
              st->sim_s > 0 ? 100.0 * (st->case_s - st->sim_s) / st->sim_s : NAN,
              st->sim_s > 0 ? 100.0 * st->setup_s / st->sim_s : NAN);
  }
  cJSON* ms = cJSON_AddArrayToObject(o, "metrics");
  if (out) fprintf(out, "  %-28s %6s %12s %12s %12s\n", "metric", "n", "min", "mean", "max");
  for (int i = 0; i < t->n_metrics; i++) {
    long n = 0;
    double lo = INFINITY, hi = -INFINITY, sum = 0.0;
    for (long r = 0; r < t->n_rows; r++) {
      double v = t->metric[r][i];
      if (!isfinite(v)) continue;
      n++;
      sum += v;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    double mean = n ? sum / (double)n : NAN;
    if (!n) lo = hi = NAN;
    cJSON* e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "column", t->columns[i]);
    cJSON_AddNumberToObject(e, "n", (double)n);
    cJSON_AddItemToObject(e, "min", mmc_json_num(lo));
    cJSON_AddItemToObject(e, "mean", mmc_json_num(mean));
    cJSON_AddItemToObject(e, "max", mmc_json_num(hi));
    cJSON_AddItemToArray(ms, e);
    if (out) {
      if (n)
        fprintf(out, "  %-28s %6ld %12.6g %12.6g %12.6g\n", t->columns[i], n, lo, mean, hi);
      else
        fprintf(out, "  %-28s %6ld %12s %12s %12s   (no row has a number here: check the path)\n", t->columns[i],
                n, "-", "-", "-");
    }
  }
  if (sw && sw->n_compare) {
    cJSON* cs = cJSON_AddArrayToObject(o, "compare");
    for (int c = 0; c < sw->n_compare; c++) {
      int a = sw->compare[c].a, b = sw->compare[c].b;
      long both = 0, agree = 0;
      cJSON* e = cJSON_CreateObject();
      cJSON* dis = cJSON_CreateArray();
      for (long r = 0; r < t->n_rows; r++) {
        double va = t->metric[r][a], vb = t->metric[r][b];
        if (isnan(va) || isnan(vb)) continue;
        both++;
        if ((va != 0) == (vb != 0))
          agree++;
        else
          cJSON_AddItemToArray(dis, cJSON_CreateNumber((double)t->case_idx[r]));
      }
      cJSON_AddStringToObject(e, "a", sw->metrics[a].column);
      cJSON_AddStringToObject(e, "b", sw->metrics[b].column);
      cJSON_AddNumberToObject(e, "rows", (double)both);
      cJSON_AddNumberToObject(e, "agree", (double)agree);
      cJSON_AddItemToObject(e, "disagree_cases", dis);
      cJSON_AddItemToArray(cs, e);
      if (out) {
        fprintf(out, "  compare %s vs %s: %ld of %ld rows agree", sw->metrics[a].column, sw->metrics[b].column,
                agree, both);
        int k = 0;
        const cJSON* it;
        cJSON_ArrayForEach(it, dis) {
          fprintf(out, "%s%d", k ? ", " : "; disagree: cases ", (int)it->valuedouble);
          if (++k == 20) {
            fprintf(out, ", ...");
            break;
          }
        }
        fprintf(out, "\n");
      }
    }
  }
  if (out) fprintf(out, "  csv: %s\n", csv);
  return o;
}

int sweep_write_json(const char* path, const cJSON* o, mmc_err* e) {
  char* text = cJSON_Print(o);
  if (!text) return mmc_err_set(e, MMC_ERR_NOMEM, "cannot write '%s': out of memory", path);
  size_t n = strlen(text);
  text[n] = '\n'; /* cJSON's buffer ends in the NUL replaced here: text + "\n", written whole or not at all */
  char err[1200];
  int rc = mmc_fs_write_file(path, text, n + 1, err, sizeof err);
  free(text);
  return rc == 0 ? 0 : mmc_err_set(e, MMC_ERR_IO, "%s", err);
}
