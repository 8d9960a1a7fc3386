#include "report_html.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"

void report_html_escape(FILE* f, const char* s) {
  for (; s && *s; s++) {
    switch (*s) {
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '&': fputs("&amp;", f); break;
      case '"': fputs("&quot;", f); break;
      default: fputc(*s, f);
    }
  }
}

/* Value at a dotted path ("continuous.crossover_rad_s.mmc") of a JSON object:
 * a number, or NAN (absent, null, not a number). */
static double json_num(const cJSON* o, const char* path) {
  char key[128];
  const char* p = path;
  while (o && *p) {
    const char* dot = strchr(p, '.');
    size_t n = dot ? (size_t)(dot - p) : strlen(p);
    if (n >= sizeof key) return NAN;
    memcpy(key, p, n);
    key[n] = '\0';
    o = cJSON_GetObjectItemCaseSensitive(o, key);
    p = dot ? dot + 1 : p + n;
  }
  return cJSON_IsNumber(o) ? o->valuedouble : NAN;
}

/* Simulated step metrics of the flight: mean and range over the roll and pitch
 * steps whose metric is defined. */
typedef struct sim_stat {
  double mean, lo, hi;
  int n;
} sim_stat;

static sim_stat flight_stat(const cJSON* flight, const char* key, double scale) {
  sim_stat s = {NAN, INFINITY, -INFINITY, 0};
  const cJSON* steps = flight ? cJSON_GetObjectItemCaseSensitive(flight, "steps") : NULL;
  const cJSON* st;
  double sum = 0.0;
  cJSON_ArrayForEach(st, steps) {
    const cJSON* ax = cJSON_GetObjectItemCaseSensitive(st, "axis");
    if (!cJSON_IsString(ax) || (strcmp(ax->valuestring, "roll") && strcmp(ax->valuestring, "pitch"))) continue;
    double v = json_num(st, key);
    if (!isfinite(v)) continue;
    v *= scale;
    sum += v;
    s.n++;
    if (v < s.lo) s.lo = v;
    if (v > s.hi) s.hi = v;
  }
  if (s.n) s.mean = sum / s.n;
  return s;
}

static const cJSON* exp_doc(const report_doc* doc, const char* name) {
  for (int i = 0; name && i < doc->n_exps; i++)
    if (!strcmp(doc->exp_name[i], name)) return doc->exp_json[i];
  return NULL;
}

/* How a simulated value is found: the mean over the steps of a run's summary,
 * or one number of an experiment's JSON. */
enum { SIM_NONE, SIM_STEPS, SIM_KEY };

typedef struct qrow {
  const char* what;
  const char* unit;
  double paper;          /* the paper's printed value (MODEL.md section 6), NAN: none */
  const char* ana;       /* path in the analyze JSON, NULL: none */
  double ana_scale;
  int ana_is_model;      /* the "analytical" value is the model's parameter (no difference shown) */
  int sim;               /* SIM_* */
  const char* sim_doc;   /* experiment (scenario name) */
  const char* sim_key;   /* key of a step (SIM_STEPS) or path in its JSON (SIM_KEY) */
  const char* sim_needs; /* shown when the experiment is absent */
  const char* lin_doc;   /* experiment whose JSON has the linearised value, NULL: none */
  const char* lin_key;
  const char* lin_needs;
} qrow;

#define NEED_FR "needs a frequency-response experiment (issue 4)"
#define NEED_LIN "needs mjd_transitionFD linearisation (issue 4)"
#define NEED_RAMP "needs a gain-ramp experiment (issue 4)"
#define NEED_ID "needs an identification experiment (issue 5)"
#define NEED_GB "needs the gimbal_steps scenario (issue 5)"
#define FLIGHT_NEED "needs the flight_steps run"

static const qrow k_rows[] = {
    {"crossover, MMC (38), continuous", "rad/s", 2.68, "continuous.crossover_rad_s.mmc", 1, 0, SIM_KEY, "crossover_mmc",
     "crossover_rad_s", NEED_FR, "crossover_mmc", "linearised_crossover_rad_s", NEED_LIN},
    {"crossover, MMC with PT1 servo", "rad/s", NAN, "continuous.crossover_rad_s.mmc_pt1", 1, 0, SIM_NONE, NULL, NULL,
     "-", NULL, NULL, "-"},
    {"crossover, rotor speed (48)", "rad/s", 0.12, "continuous.crossover_rad_s.rotor", 1, 0, SIM_KEY, "crossover_rotor",
     "crossover_rad_s", NEED_FR, "crossover_rotor", "linearised_crossover_rad_s", NEED_LIN},
    {"phase margin, MMC (38), continuous", "deg", NAN, "continuous.phase_margin_deg.mmc", 1, 0, SIM_NONE, NULL, NULL,
     "-", NULL, NULL, "-"},
    {"gain margin, MMC (38), ZOH", "1", NAN, "gain_margin.mmc", 1, 0, SIM_NONE, NULL, NULL, "-", NULL, NULL, "-"},
    {"critical inner gain Kp_in (rate loop, ZOH)", "m s/rad", NAN, "inner_critical_gain", 1, 0, SIM_NONE, NULL, NULL,
     "-", NULL, NULL, "-"},
    {"critical outer gain Kp_out, root locus of (61)", "1/s", 8.2, "outer_critical_gain", 1, 0, SIM_KEY,
     "critical_gain", "critical_gain", "needs a critical-gain experiment (issue 4)", NULL, NULL, "-"},
    {"critical outer gain Kp_out, sampled cascade / gain ramp", "1/s", 7.5, "outer_critical_gain_exact", 1, 0, SIM_KEY,
     "gain_ramp", "onset_gain", NEED_RAMP, NULL, NULL, "-"},
    {"angle step: rise time 10-90 %", "s", 1.0, "cascade_step_exact.rise_s", 1, 0, SIM_STEPS, "flight_steps",
     "rise_time_s", FLIGHT_NEED, NULL, NULL, "-"},
    {"angle step: overshoot", "%", NAN, "cascade_step_exact.overshoot_pct", 1, 0, SIM_STEPS, "flight_steps",
     "overshoot_pct", FLIGHT_NEED, NULL, NULL, "-"},
    {"angle step: settling time (2 %)", "s", NAN, "cascade_step_exact.settling_s", 1, 0, SIM_STEPS, "flight_steps",
     "settling_time_s", FLIGHT_NEED, NULL, NULL, "-"},
    {"angle step: wrong-way start", "% of step", NAN, "cascade_step_exact.undershoot", 100, 0, SIM_STEPS,
     "flight_steps", "undershoot_pct", FLIGHT_NEED, NULL, NULL, "-"},
    {"gimbal testbed: angle step rise time (PI-P, LPF, friction, noise)", "s", NAN, NULL, 1, 0, SIM_STEPS,
     "gimbal_steps", "rise_time_s", NEED_GB, NULL, NULL, "-"},
    {"gimbal testbed: overshoot", "%", NAN, NULL, 1, 0, SIM_STEPS, "gimbal_steps", "overshoot_pct", NEED_GB, NULL,
     NULL, "-"},
    {"max angular acceleration at (m, L)", "rad/s^2", 0.93, "max_ang_acc_rad_s2", 1, 0, SIM_NONE, NULL, NULL, "-",
     NULL, NULL, "-"},
    {"optimal arm length for m", "m", 0.84, "optimal_arm_length_m", 1, 0, SIM_NONE, NULL, NULL, "-", NULL, NULL, "-"},
    {"minimum omega_mm (I = 6, GM 5, PM 60 deg), z_m = 0", "rad/s", 12, "omega_mm_min_zm0_rad_s", 1, 0, SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-"},
    {"servo peak torque, 0.25 m step", "N m", NAN, "servo_peak_torque_nm", 1, 0, SIM_NONE, NULL, NULL, "-", NULL, NULL,
     "-"},
    {"I_xx identified (analytical: the model's value)", "kg m^2", 6.8, "params.I_xx", 1, 1, SIM_KEY,
     "identify_inertia", "I_xx.fit_mean_kgm2", NEED_ID, NULL, NULL, "-"},
    {"I_yy identified (analytical: the model's value)", "kg m^2", 6.5, "params.I_yy", 1, 1, SIM_KEY,
     "identify_inertia", "I_yy.fit_mean_kgm2", NEED_ID, NULL, NULL, "-"},
    {"omega_mm identified (analytical: the model's value)", "rad/s", 17, "params.omega_mm", 1, 1, SIM_KEY,
     "identify_servo", "omega_mean_rad_s", NEED_ID, NULL, NULL, "-"},
    {"zeta_mm identified (analytical: the model's value)", "1", 0.85, "params.zeta_mm", 1, 1, SIM_KEY,
     "identify_servo", "zeta_mean", NEED_ID, NULL, NULL, "-"},
};

static void num_cell(FILE* f, double v) {
  if (isnan(v)) fputs("<td class=n>&ndash;</td>", f);
  else if (isinf(v)) fputs("<td class=n>&infin;</td>", f);
  else fprintf(f, "<td class=n>%.5g</td>", v);
}

static void diff_text(FILE* f, const char* label, double a, double b) {
  if (!isfinite(a) || !isfinite(b) || b == 0.0) return;
  fprintf(f, "%s %+.1f %%<br>", label, 100.0 * (a - b) / fabs(b));
}

static void write_quantities(FILE* f, const report_doc* doc) {
  fputs("<table><tr><th>quantity</th><th>unit</th><th>paper</th><th>analytical</th><th>simulated</th>"
        "<th>linearised</th><th>differences</th></tr>\n", f);
  for (size_t i = 0; i < sizeof k_rows / sizeof k_rows[0]; i++) {
    const qrow* q = &k_rows[i];
    double ana = q->ana ? json_num(doc->analyze, q->ana) * q->ana_scale : NAN;
    /* an absent gain margin is infinite in the analyze JSON (null) */
    fputs("<tr><td>", f);
    report_html_escape(f, q->what);
    fputs("</td><td>", f);
    report_html_escape(f, q->unit);
    fputs("</td>", f);
    num_cell(f, q->paper);
    num_cell(f, ana);
    double sim = NAN, lin = NAN;
    const cJSON* sd = exp_doc(doc, q->sim_doc);
    if (q->sim == SIM_STEPS && sd) {
      sim_stat s = flight_stat(sd, q->sim_key, 1.0);
      if (s.n) {
        sim = s.mean;
        fprintf(f, "<td class=n>%.4g<br><small>%.4g to %.4g, %d steps</small></td>", s.mean, s.lo, s.hi, s.n);
      } else {
        fputs("<td class=na>not measured in the run</td>", f);
      }
    } else if (q->sim == SIM_KEY && sd) {
      sim = json_num(sd, q->sim_key);
      if (isnan(sim)) fputs("<td class=na>not measured in the run</td>", f);
      else num_cell(f, sim);
    } else {
      fputs("<td class=na>", f);
      report_html_escape(f, q->sim_needs ? q->sim_needs : "-");
      fputs("</td>", f);
    }
    const cJSON* ld = exp_doc(doc, q->lin_doc);
    if (ld) lin = json_num(ld, q->lin_key);
    if (ld && !isnan(lin)) {
      num_cell(f, lin);
    } else {
      fputs("<td class=na>", f);
      report_html_escape(f, q->lin_needs ? q->lin_needs : "-");
      fputs("</td>", f);
    }
    fputs("<td><small>", f);
    if (!q->ana_is_model) diff_text(f, "analytical vs paper", ana, q->paper);
    diff_text(f, "simulated vs paper", sim, q->paper);
    diff_text(f, "simulated vs analytical", sim, ana);
    diff_text(f, "linearised vs analytical", lin, ana);
    fputs("</small></td></tr>\n", f);
  }
  fputs("</table>\n", f);
}

static void write_params(FILE* f, const mmc_params* p) {
  const mmc_param_info* t = mmc_param_table();
  fputs("<table><tr><th>name</th><th>value</th><th>unit</th><th>meaning</th></tr>\n", f);
  for (int i = 0; i < mmc_param_count(); i++) {
    fputs("<tr><td><code>", f);
    report_html_escape(f, t[i].name);
    fprintf(f, "</code></td><td class=n>%.9g</td><td>", mmc_param_get(p, i));
    report_html_escape(f, t[i].unit);
    fputs("</td><td>", f);
    report_html_escape(f, t[i].desc);
    fputs("</td></tr>\n", f);
  }
  fputs("</table>\n", f);
}

static void write_pre_file(FILE* f, const char* path) {
  FILE* in = path ? fopen(path, "r") : NULL;
  if (!in) {
    fputs("<p class=na>(the analyze table is missing)</p>\n", f);
    return;
  }
  fputs("<pre>", f);
  char line[1024];
  while (fgets(line, sizeof line, in)) report_html_escape(f, line);
  fputs("</pre>\n", f);
  fclose(in);
}

static const char k_style[] =
    "body{font-family:sans-serif;max-width:1400px;margin:1em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;vertical-align:top}"
    "th{background:#eee}td.n{text-align:right;font-family:monospace}td.na,p.na{color:#a60}"
    "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ccc}"
    ".strip{display:flex;flex-wrap:wrap;gap:6px}.strip figure{margin:0}.strip img{width:220px}"
    "pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:85%}"
    "li.missing{color:#a60}";

int report_html_write(const char* path, const report_doc* doc, char* err, size_t errsz) {
  mmc_fs_file a; /* through PATH.tmp and a rename: the page is whole or absent */
  char ferr[2400];
  FILE* f = mmc_fs_open(&a, path, ferr, sizeof ferr);
  if (!f) {
    snprintf(err, errsz, "report: %s", ferr);
    return -1;
  }
  fprintf(f, "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8>\n"
             "<title>mmcsim report: MORUS moving-mass control</title>\n<style>%s</style></head><body>\n",
          k_style);
  fputs("<h1>mmcsim report: the MORUS moving-mass-controlled quadrotor</h1>\n"
        "<p>Reproduction of Haus, Orsag, Bogdan, <i>Mathematical Modelling and Control of an Unmanned Aerial "
        "Vehicle with Moving Mass Control Concept</i>, J. Intell. Robot. Syst. (2017), with MuJoCo.</p>\n",
        f);

  fputs("<h2 id=made>How this report was made</h2>\n<table>", f);
  fputs("<tr><th>command</th><td><code>", f);
  report_html_escape(f, doc->command);
  fprintf(f, "</code></td></tr>\n<tr><th>mmcsim</th><td>%s</td></tr>\n", doc->version);
  fprintf(f, "<tr><th>MuJoCo</th><td>%d.%d.%d</td></tr>\n", doc->mujoco_version / 100,
          (doc->mujoco_version / 10) % 10, doc->mujoco_version % 10);
  fputs("<tr><th>gnuplot</th><td>", f);
  report_html_escape(f, doc->gnuplot_version ? doc->gnuplot_version : "-");
  fputs("</td></tr>\n", f);
  fprintf(f, "<tr><th>date (UTC)</th><td>%s</td></tr>\n", doc->date_utc);
  fprintf(f, "<tr><th>mode</th><td>%s</td></tr>\n</table>\n",
          doc->quick ? "--quick (fewer, smaller frames)" : "full");

  fputs("<h2 id=contents>Contents</h2><ul><li><a href=\"#params\">parameters</a></li>"
        "<li><a href=\"#quantities\">analysed quantities</a></li><li><a href=\"#figures\">figures</a></li>"
        "<li><a href=\"#frames\">rendered frames</a></li></ul>\n",
        f);

  fputs("<h2 id=params>Parameters</h2>\n<p>The model's values (models/*.xml custom numerics), as used by every "
        "analysis and simulation below.</p>\n",
        f);
  write_params(f, &doc->params);

  fputs("<h2 id=quantities>Analysed quantities</h2>\n"
        "<p>Paper: the value printed in the paper (MODEL.md section 6). Analytical: <code>mmcsim analyze</code>. "
        "Simulated: measured on the nonlinear MuJoCo simulation (the step metrics are means over the roll and pitch "
        "steps of <code>scenarios/flight_steps.yaml</code>). Linearised: the simulation's own linearisation. "
        "Where ours differs from the paper, nothing was tuned: the full table below gives the reasons.</p>\n",
        f);
  write_quantities(f, doc);
  fputs("<details><summary>full <code>mmcsim analyze</code> table (paper vs ours, with notes)</summary>\n", f);
  write_pre_file(f, doc->analyze_txt);
  fputs("</details>\n", f);

  for (int i = 0; i < doc->n_exps; i++) {
    fputs("<details><summary>table of the experiment <code>", f);
    report_html_escape(f, doc->exp_name[i]);
    fprintf(f, "</code> (scenarios/%s.yaml; JSON <a href=\"data/%s.json\">data/%s.json</a>)</summary>\n",
            doc->exp_name[i], doc->exp_name[i], doc->exp_name[i]);
    write_pre_file(f, doc->exp_txt[i]);
    fputs("</details>\n", f);
  }

  fputs("<h2 id=figures>Figures</h2>\n", f);
  int missing = 0;
  for (int i = 0; i < doc->n_figs; i++) {
    const report_item* it = &doc->figs[i];
    if (it->status != REPORT_FIG_DRAWN) {
      missing++;
      continue;
    }
    fprintf(f, "<figure id=\"%s\"><img src=\"fig/%s.png\" alt=\"", it->fig->id, it->fig->id);
    report_html_escape(f, it->fig->label);
    fputs("\"><figcaption><b>", f);
    report_html_escape(f, it->fig->label);
    fputs(".</b> ", f);
    report_html_escape(f, it->fig->caption);
    fprintf(f, ". <small>Data <a href=\"%s\">%s</a>, script <a href=\"gp/%s.gp\">gp/%s.gp</a>.</small>"
               "</figcaption></figure>\n",
            it->fig->data, it->fig->data, it->fig->id, it->fig->id);
  }
  if (missing) {
    fputs("<h3>Figures not in this report</h3>\n<ul>\n", f);
    for (int i = 0; i < doc->n_figs; i++) {
      const report_item* it = &doc->figs[i];
      if (it->status == REPORT_FIG_DRAWN) continue;
      fputs("<li class=missing><b>", f);
      report_html_escape(f, it->fig->label);
      fputs("</b> (", f);
      report_html_escape(f, it->fig->caption);
      fputs("): ", f);
      if (it->status == REPORT_FIG_NO_DATA && it->note[0]) {
        report_html_escape(f, it->note);
      } else if (it->status == REPORT_FIG_NO_DATA) {
        fputs("not yet available: needs ", f);
        report_html_escape(f, it->fig->needs);
      } else {
        fputs("failed to draw: ", f);
        report_html_escape(f, it->note);
      }
      fputs("</li>\n", f);
    }
    fputs("</ul>\n", f);
  }

  fputs("<h2 id=frames>Rendered frames</h2>\n", f);
  for (int s = 0; s < doc->n_strips; s++) {
    const report_strip* st = &doc->strips[s];
    fputs("<h3>", f);
    report_html_escape(f, st->title);
    fputs("</h3>\n", f);
    if (st->n == 0) {
      fputs("<p class=na>not yet available: ", f);
      report_html_escape(f, st->missing);
      fputs("</p>\n", f);
      continue;
    }
    if (st->video_rel[0]) fprintf(f, "<p>Video: <a href=\"%s\">%s</a></p>\n", st->video_rel, st->video_rel);
    fputs("<div class=strip>\n", f);
    for (int k = 0; k < st->n; k++)
      fprintf(f, "<figure><img src=\"%s/%s\" alt=\"t = %.2f s\"><figcaption>t = %.2f s</figcaption></figure>\n",
              st->dir_rel, st->file[k], st->t_s[k], st->t_s[k]);
    fputs("</div>\n", f);
  }
  fputs("</body></html>\n", f);
  if (mmc_fs_commit(&a, ferr, sizeof ferr) != 0) {
    snprintf(err, errsz, "report: error writing '%s': %s", path, ferr);
    return -1;
  }
  return 0;
}
