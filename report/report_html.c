#include "report_html.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_fs.h"
#include "mmc_paper.h"

/* The first n characters of s (up to its end), HTML-escaped. */
static void escape_n(FILE* f, const char* s, size_t n) {
  for (; s && *s && n; s++, n--) {
    switch (*s) {
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '&': fputs("&amp;", f); break;
      case '"': fputs("&quot;", f); break;
      default: fputc(*s, f);
    }
  }
}

void report_html_escape(FILE* f, const char* s) { escape_n(f, s, (size_t)-1); }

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

typedef report_quantity qrow;
#define NO_PAPER REPORT_NO_PAPER
#define LABEL_ARGS_MAX REPORT_LABEL_ARGS_MAX

#define NEED_FR "needs a frequency-response experiment"
#define NEED_LIN "needs mjd_transitionFD linearisation"
#define NEED_RAMP "needs a gain-ramp experiment"
#define NEED_ID "needs an identification experiment"
#define NEED_GB "needs the gimbal_steps scenario"
#define FLIGHT_NEED "needs the flight_steps run"
#define NO_ARGS {NO_PAPER}

static const qrow k_rows[] = {
    {"crossover, MMC (38), continuous", "rad/s", MMC_PAPER_CROSSOVER_MMC_RAD_S, "continuous.crossover_rad_s.mmc", 1, 0,
     REPORT_SIM_KEY, "crossover_mmc", "crossover_rad_s", NEED_FR, "crossover_mmc", "linearised_crossover_rad_s", NEED_LIN,
     NO_ARGS},
    {"crossover, MMC with PT1 servo", "rad/s", NO_PAPER, "continuous.crossover_rad_s.mmc_pt1", 1, 0, REPORT_SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"crossover, rotor speed (48)", "rad/s", MMC_PAPER_CROSSOVER_ROTOR_RAD_S, "continuous.crossover_rad_s.rotor", 1, 0,
     REPORT_SIM_KEY, "crossover_rotor", "crossover_rad_s", NEED_FR, "crossover_rotor", "linearised_crossover_rad_s", NEED_LIN,
     NO_ARGS},
    {"phase margin, MMC (38), continuous", "deg", NO_PAPER, "continuous.phase_margin_deg.mmc", 1, 0, REPORT_SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"gain margin, MMC (38), ZOH", "1", NO_PAPER, "gain_margin.mmc", 1, 0, REPORT_SIM_NONE, NULL, NULL, "-", NULL, NULL, "-",
     NO_ARGS},
    {"critical inner gain Kp_in (rate loop, ZOH)", "m s/rad", NO_PAPER, "inner_critical_gain", 1, 0, REPORT_SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"critical outer gain Kp_out, root locus of (61)", "1/s", MMC_PAPER_OUTER_CRITICAL_GAIN, "outer_critical_gain", 1,
     0, REPORT_SIM_KEY, "critical_gain", "critical_gain", "needs a critical-gain experiment", NULL, NULL, "-",
     NO_ARGS},
    {"critical outer gain Kp_out, sampled cascade / gain ramp", "1/s", MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION,
     "outer_critical_gain_exact", 1, 0, REPORT_SIM_KEY, "gain_ramp", "onset_gain", NEED_RAMP, NULL, NULL, "-", NO_ARGS},
    {"angle step: rise time 10-90 %", "s", MMC_PAPER_CASCADE_RISE_S_SIMULATION, "cascade_step_exact.rise_s", 1, 0,
     REPORT_SIM_STEPS, "flight_steps", "rise_time_s", FLIGHT_NEED, NULL, NULL, "-", NO_ARGS},
    {"angle step: overshoot", "%", NO_PAPER, "cascade_step_exact.overshoot_pct", 1, 0, REPORT_SIM_STEPS, "flight_steps",
     "overshoot_pct", FLIGHT_NEED, NULL, NULL, "-", NO_ARGS},
    {"angle step: settling time (2 %)", "s", NO_PAPER, "cascade_step_exact.settling_s", 1, 0, REPORT_SIM_STEPS,
     "flight_steps", "settling_time_s", FLIGHT_NEED, NULL, NULL, "-", NO_ARGS},
    {"angle step: wrong-way start", "% of step", NO_PAPER, "cascade_step_exact.undershoot", 100, 0, REPORT_SIM_STEPS,
     "flight_steps", "undershoot_pct", FLIGHT_NEED, NULL, NULL, "-", NO_ARGS},
    {"gimbal testbed: angle step rise time (PI-P, LPF, friction, noise)", "s", NO_PAPER, NULL, 1, 0, REPORT_SIM_STEPS,
     "gimbal_steps", "rise_time_s", NEED_GB, NULL, NULL, "-", NO_ARGS},
    {"gimbal testbed: overshoot", "%", NO_PAPER, NULL, 1, 0, REPORT_SIM_STEPS, "gimbal_steps", "overshoot_pct", NEED_GB,
     NULL, NULL, "-", NO_ARGS},
    {"max angular acceleration at (m, L)", "rad/s^2", MMC_PAPER_MAX_ANG_ACC_RAD_S2, "max_ang_acc_rad_s2", 1, 0,
     REPORT_SIM_NONE, NULL, NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"optimal arm length for m", "m", MMC_PAPER_OPTIMAL_ARM_LENGTH_M, "optimal_arm_length_m", 1, 0, REPORT_SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-", NO_ARGS},
    /* z_m = 0 is the analysis' own condition (omega_mm_min_zm0): mmc_paper has no A4 z_m row */
    {"minimum omega_mm (I = %g, GM %g, PM %g deg), z_m = 0", "rad/s", MMC_PAPER_OMEGA_MM_MIN_RAD_S,
     "omega_mm_min_zm0_rad_s", 1, 0, REPORT_SIM_NONE, NULL, NULL, "-", NULL, NULL, "-",
     {MMC_PAPER_A4_I_YY_KGM2, MMC_PAPER_A4_GAIN_MARGIN_MIN, MMC_PAPER_A4_PHASE_MARGIN_MIN_DEG}},
    {"servo peak torque, %g m step", "N m", NO_PAPER, "servo_peak_torque_nm", 1, 0, REPORT_SIM_NONE, NULL, NULL, "-", NULL,
     NULL, "-", {MMC_PAPER_A5_STEP_M}},
    {"I_xx identified (analytical: the model's value)", "kg m^2", MMC_PAPER_IDENTIFIED_I_XX_KGM2, "params.I_xx", 1, 1,
     REPORT_SIM_KEY, "identify_inertia", "I_xx.fit_mean_kgm2", NEED_ID, NULL, NULL, "-", NO_ARGS},
    {"I_yy identified (analytical: the model's value)", "kg m^2", MMC_PAPER_IDENTIFIED_I_YY_KGM2, "params.I_yy", 1, 1,
     REPORT_SIM_KEY, "identify_inertia", "I_yy.fit_mean_kgm2", NEED_ID, NULL, NULL, "-", NO_ARGS},
    {"omega_mm identified (analytical: the model's value)", "rad/s", MMC_PAPER_IDENTIFIED_OMEGA_MM_RAD_S,
     "params.omega_mm", 1, 1, REPORT_SIM_KEY, "identify_servo", "omega_mean_rad_s", NEED_ID, NULL, NULL, "-", NO_ARGS},
    {"zeta_mm identified (analytical: the model's value)", "1", MMC_PAPER_IDENTIFIED_ZETA_MM, "params.zeta_mm", 1, 1,
     REPORT_SIM_KEY, "identify_servo", "zeta_mean", NEED_ID, NULL, NULL, "-", NO_ARGS},
    {"hybrid: handover, the closed cascade's slowest pole", "1/s", NO_PAPER, "hybrid.handover_pole_rad_s", 1, 0,
     REPORT_SIM_NONE, NULL, NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"hybrid: angle loop crossover over the handover", "1", NO_PAPER, "hybrid.separation", 1, 0, REPORT_SIM_NONE, NULL,
     NULL, "-", NULL, NULL, "-", NO_ARGS},
    {"hybrid, offset payload: pitch masses' mean at the end", "m", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "hybrid_offset_payload", "hold.final.pitch.mass_m", "needs the hybrid_offset_payload run", NULL, NULL, "-",
     NO_ARGS},
    {"hybrid, offset payload: rotor differential at the end", "rad/s", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "hybrid_offset_payload", "hold.final.pitch.domega_rad_s", "needs the hybrid_offset_payload run", NULL, NULL, "-",
     NO_ARGS},
    {"hybrid, offset payload: largest mass displacement, masses alone", "m", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "hybrid_offset_payload", "compare.hold.mass_max_m", "needs the hybrid_offset_payload run", NULL, NULL, "-",
     NO_ARGS},
    {"adaptive pickup: pitch rate-loop gain margin, design", "1", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "adaptive_pickup", "adaptive.pitch.gain_margin_design", "needs the adaptive_pickup run", NULL, NULL, "-", NO_ARGS},
    {"adaptive pickup: pitch gain margin on the carrying plant, scheduled Kp_in", "1", NO_PAPER, NULL, 1, 0,
     REPORT_SIM_KEY, "adaptive_pickup", "adaptive.pitch.gain_margin_end", "needs the adaptive_pickup run", NULL, NULL,
     "-", NO_ARGS},
    {"adaptive pickup: pitch rate RMS at the end, adaptive", "deg/s", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "adaptive_pickup", "hold.final.pitch.rate_rms_deg_s", "needs the adaptive_pickup run", NULL, NULL, "-", NO_ARGS},
    {"adaptive pickup: pitch rate RMS at the end, fixed gains", "deg/s", NO_PAPER, NULL, 1, 0, REPORT_SIM_KEY,
     "adaptive_pickup", "compare.hold.final.pitch.rate_rms_deg_s", "needs the adaptive_pickup run", NULL, NULL, "-",
     NO_ARGS},
};

static double paper_value(int id) { return id == NO_PAPER ? NAN : mmc_paper((mmc_paper_id)id); }

const report_quantity* report_quantities(int* n) {
  *n = (int)(sizeof k_rows / sizeof k_rows[0]);
  return k_rows;
}

double report_json_num(const cJSON* o, const char* path) { return json_num(o, path); }

/* q's label, HTML-escaped, with its paper values (%g) in place. */
static void write_label(FILE* f, const qrow* q) {
  const char* s = q->what;
  int k = 0;
  for (const char* p; k < LABEL_ARGS_MAX && (p = strstr(s, "%g")); s = p + 2) {
    escape_n(f, s, (size_t)(p - s));
    fprintf(f, "%g", paper_value(q->what_args[k++]));
  }
  report_html_escape(f, s);
}

static void num_cell(FILE* f, double v) {
  if (isnan(v)) fputs("<td class=n>&ndash;</td>", f);
  else if (isinf(v)) fputs("<td class=n>&infin;</td>", f);
  else fprintf(f, "<td class=n>%.5g</td>", v);
}

static void na_cell(FILE* f, const char* text) {
  fputs("<td class=na>", f);
  report_html_escape(f, text ? text : "-");
  fputs("</td>", f);
}

static void diff_text(FILE* f, const char* label, double a, double b) {
  if (!isfinite(a) || !isfinite(b) || b == 0.0) return;
  fprintf(f, "%s %+.1f %%<br>", label, 100.0 * (a - b) / fabs(b));
}

/* The simulated cell of q; its value (NAN: none). */
static double sim_cell(FILE* f, const report_doc* doc, const qrow* q) {
  const cJSON* sd = exp_doc(doc, q->sim_doc);
  double sim = NAN;
  if (q->sim == REPORT_SIM_STEPS && sd) {
    sim_stat s = flight_stat(sd, q->sim_key, 1.0);
    if (s.n) {
      sim = s.mean;
      fprintf(f, "<td class=n>%.4g<br><small>%.4g to %.4g, %d steps</small></td>", s.mean, s.lo, s.hi, s.n);
    } else {
      fputs("<td class=na>not measured in the run</td>", f);
    }
  } else if (q->sim == REPORT_SIM_KEY && sd) {
    sim = json_num(sd, q->sim_key);
    if (isnan(sim)) fputs("<td class=na>not measured in the run</td>", f);
    else num_cell(f, sim);
  } else {
    na_cell(f, q->sim_needs);
  }
  return sim;
}

/* The linearised cell of q; its value (NAN: none). */
static double lin_cell(FILE* f, const report_doc* doc, const qrow* q) {
  const cJSON* ld = exp_doc(doc, q->lin_doc);
  double lin = ld ? json_num(ld, q->lin_key) : NAN;
  if (ld && !isnan(lin)) num_cell(f, lin);
  else na_cell(f, q->lin_needs);
  return lin;
}

static void write_quantity_row(FILE* f, const report_doc* doc, const qrow* q) {
  /* an absent gain margin is infinite in the analyze JSON (null) */
  double ana = q->ana ? json_num(doc->analyze, q->ana) * q->ana_scale : NAN;
  double paper = paper_value(q->paper);
  fputs("<tr><td>", f);
  write_label(f, q);
  fputs("</td><td>", f);
  report_html_escape(f, q->unit);
  fputs("</td>", f);
  num_cell(f, paper);
  num_cell(f, ana);
  double sim = sim_cell(f, doc, q);
  double lin = lin_cell(f, doc, q);
  fputs("<td><small>", f);
  if (!q->ana_is_model) diff_text(f, "analytical vs paper", ana, paper);
  diff_text(f, "simulated vs paper", sim, paper);
  diff_text(f, "simulated vs analytical", sim, ana);
  diff_text(f, "linearised vs analytical", lin, ana);
  fputs("</small></td></tr>\n", f);
}

static void write_quantities(FILE* f, const report_doc* doc) {
  fputs("<table><tr><th>quantity</th><th>unit</th><th>paper</th><th>analytical</th><th>simulated</th>"
        "<th>linearised</th><th>differences</th></tr>\n", f);
  for (size_t i = 0; i < sizeof k_rows / sizeof k_rows[0]; i++) write_quantity_row(f, doc, &k_rows[i]);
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

/* A progress line of a long child run ("mmcsim run: t = 32.0 of 68.0 s simulated (47 %) in 5 s, ..."):
 * how far it had got after so many seconds of wall time, one more line the slower the machine; the
 * child's stderr file keeps them, the page does not (its tables are the same whatever the load). */
static int progress_line(const char* line) {
  return !strncmp(line, "mmcsim ", 7) && strstr(line, ": t = ") && strstr(line, " s simulated (");
}

static void write_pre_file(FILE* f, const char* path) {
  FILE* in = path ? fopen(path, "r") : NULL;
  if (!in) {
    fputs("<p class=na>(the analyze table is missing)</p>\n", f);
    return;
  }
  fputs("<pre>", f);
  char line[1024];
  while (fgets(line, sizeof line, in))
    if (!progress_line(line)) report_html_escape(f, line);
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

/* The document's head and the page's title and reference. */
static void write_head(FILE* f) {
  fprintf(f, "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8>\n"
             "<title>mmcsim report: MORUS moving-mass control</title>\n<style>%s</style></head><body>\n",
          k_style);
  fputs("<h1>mmcsim report: the MORUS moving-mass-controlled quadrotor</h1>\n"
        "<p>Reproduction of Haus, Orsag, Bogdan, <i>Mathematical Modelling and Control of an Unmanned Aerial "
        "Vehicle with Moving Mass Control Concept</i>, J. Intell. Robot. Syst. (2017), with MuJoCo.</p>\n",
        f);
}

/* How the report was made (command, versions, date, mode), and the contents. */
static void write_made(FILE* f, const report_doc* doc) {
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
        "<li><a href=\"#engine\">engine dynamics</a></li>"
        "<li><a href=\"#frames\">rendered frames</a></li>",
        f);
  if (doc->n_own) fputs("<li><a href=\"#own\">your scenarios</a></li>", f);
  fputs("</ul>\n", f);
}

static void write_params_section(FILE* f, const report_doc* doc) {
  fputs("<h2 id=params>Parameters</h2>\n<p>The model's values (models/*.xml custom numerics), as used by every "
        "analysis and simulation below.</p>\n",
        f);
  write_params(f, &doc->params);
}

/* The quantity table, then the analyze table and each experiment's table, folded. */
static void write_quantities_section(FILE* f, const report_doc* doc) {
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
}

/* G1: Table 1 against the Gazebo set, every number from analyze --gazebo --json's presets.  A row of the
 * number at path (dotted) of each set; "-" where it is null. */
static void gazebo_row(FILE* f, const cJSON* sets, const char* label, const char* path, int digits) {
  fputs("<tr><td>", f);
  report_html_escape(f, label);
  fputs("</td>", f);
  const cJSON* s;
  cJSON_ArrayForEach(s, sets) {
    double v = json_num(s, path);
    if (isfinite(v)) fprintf(f, "<td>%.*f</td>", digits, v);
    else fputs("<td>-</td>", f);
  }
  fputs("</tr>\n", f);
}

/* A row of the boolean obj.key of each set (obj NULL: the set itself). */
static void gazebo_bool_row(FILE* f, const cJSON* sets, const char* label, const char* obj, const char* key) {
  fputs("<tr><td>", f);
  report_html_escape(f, label);
  fputs("</td>", f);
  const cJSON* s;
  cJSON_ArrayForEach(s, sets) {
    const cJSON* b = cJSON_GetObjectItemCaseSensitive(obj ? cJSON_GetObjectItemCaseSensitive(s, obj) : s, key);
    fprintf(f, "<td>%s</td>", cJSON_IsTrue(b) ? "yes" : cJSON_IsFalse(b) ? "no" : "-");
  }
  fputs("</tr>\n", f);
}

static void write_gazebo_section(FILE* f, const report_doc* doc) {
  const cJSON* pr = doc->analyze ? cJSON_GetObjectItemCaseSensitive(doc->analyze, "presets") : NULL;
  const cJSON* sets = pr ? cJSON_GetObjectItemCaseSensitive(pr, "sets") : NULL;
  fputs("<h2 id=gazebo>Table 1 against the authors' released Gazebo simulator's set</h2>\n", f);
  if (!cJSON_IsArray(sets)) {
    fputs("<p>Missing: <code>mmcsim analyze --gazebo --json</code> gave no presets block.</p>\n", f);
    return;
  }
  fputs("<p><code>mmcsim analyze --gazebo</code> (block G1, docs/MODEL.md section 7.1): check-model's mass "
        "properties of each model, each set's loops as it flies (its servo law, its angle PI; sampled exactly at "
        "T_s), and a 1 deg pitch step analysed and flown. The released attitude gains are stable on the released "
        "PID servo, whose D acts on the error as ros_controllers has it; the third column flies the Gazebo vehicle "
        "under Table 1's gains.</p>\n<table><tr><th>quantity</th>",
        f);
  const cJSON* s;
  cJSON_ArrayForEach(s, sets) {
    fputs("<th>", f);
    report_html_escape(f, cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(s, "name")));
    fputs("</th>", f);
  }
  fputs("</tr>\n", f);
  gazebo_row(f, sets, "vehicle mass M [kg] (check-model)", "mass_properties.M_kg", 4);
  gazebo_row(f, sets, "I_xx about the CoG [kg m^2] (check-model)", "mass_properties.I_xx_kgm2", 4);
  gazebo_row(f, sets, "I_yy about the CoG [kg m^2] (check-model)", "mass_properties.I_yy_kgm2", 4);
  gazebo_row(f, sets, "I_zz about the CoG [kg m^2] (check-model)", "mass_properties.I_zz_kgm2", 4);
  gazebo_row(f, sets, "mass servo law (0 PT2S, 1 PID on effort)", "servo_law", 0);
  gazebo_row(f, sets, "plant crossover |G| = 1 [rad/s]", "plant_crossover_rad_s", 4);
  gazebo_row(f, sets, "rate loop crossover [rad/s]", "rate_loop.crossover_rad_s", 4);
  gazebo_row(f, sets, "rate loop phase margin [deg]", "rate_loop.phase_margin_deg", 2);
  gazebo_row(f, sets, "rate loop gain margin", "rate_loop.gain_margin", 3);
  gazebo_row(f, sets, "rate loop critical Kp_in", "rate_loop.critical_Kp_in", 4);
  gazebo_row(f, sets, "angle loop crossover [rad/s]", "angle_loop.crossover_rad_s", 4);
  gazebo_row(f, sets, "angle loop phase margin [deg]", "angle_loop.phase_margin_deg", 2);
  gazebo_row(f, sets, "angle loop gain margin", "angle_loop.gain_margin", 3);
  gazebo_row(f, sets, "angle loop critical Kp_out (Ki_out held)", "angle_loop.critical_Kp_out", 4);
  gazebo_bool_row(f, sets, "cascade stable at its gains", NULL, "stable");
  gazebo_row(f, sets, "step, analysis: rise [s]", "step_analysis.rise_s", 3);
  gazebo_row(f, sets, "step, analysis: overshoot [%]", "step_analysis.overshoot_pct", 2);
  gazebo_row(f, sets, "step, analysis: settling 2 % [s]", "step_analysis.settling_s", 3);
  gazebo_row(f, sets, "step flown: rise [s]", "step_simulation.rise_s", 3);
  gazebo_row(f, sets, "step flown: overshoot [%]", "step_simulation.overshoot_pct", 2);
  gazebo_row(f, sets, "step flown: settling 2 % [s]", "step_simulation.settling_s", 3);
  gazebo_row(f, sets, "step flown: masses' peak [m]", "step_simulation.mass_max_m", 4);
  gazebo_bool_row(f, sets, "step flown: limit cycle (stop to stop, or sustained short of the stops)", "step_simulation", "limit_cycle");
  fputs("</table>\n<p>- : none (an unstable loop has no step metrics). The figure <a href=\"#gazebo_steps\">Table 1 "
        "and the Gazebo set</a> shows the steps.</p>\n",
        f);
}

static void write_figure(FILE* f, const report_fig* fig) {
  fprintf(f, "<figure id=\"%s\"><img src=\"fig/%s.png\" alt=\"", fig->id, fig->id);
  report_html_escape(f, fig->label);
  fputs("\"><figcaption><b>", f);
  report_html_escape(f, fig->label);
  fputs(".</b> ", f);
  report_html_escape(f, fig->caption);
  fprintf(f,
          ". <small>Also as <a href=\"fig/%s.svg\">SVG</a> and <a href=\"fig/%s.pdf\">PDF</a>; data <a "
          "href=\"%s\">%s</a>, script <a href=\"gp/%s.gp\">gp/%s.gp</a>.</small></figcaption></figure>\n",
          fig->id, fig->id, fig->data, fig->data, fig->id, fig->id);
}

/* A figure that is not drawn: why (its note, or what it needs). */
static void write_missing_figure(FILE* f, const report_item* it) {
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

/* The figures of the page's section sec (NULL: the figures' own), drawn ones first, then the list of
 * those not in this report under heading (NULL: none). */
static void write_figure_list(FILE* f, const report_doc* doc, const char* sec, const char* heading) {
  int missing = 0;
  for (int i = 0; i < doc->n_figs; i++) {
    const char* fs = report_fig_section(doc->figs[i].fig);
    if (sec ? !fs || strcmp(fs, sec) : fs != NULL) continue;
    if (doc->figs[i].status == REPORT_FIG_DRAWN) write_figure(f, doc->figs[i].fig);
    else missing++;
  }
  if (!missing) return;
  if (heading) fprintf(f, "<h3>%s</h3>\n", heading);
  fputs("<ul>\n", f);
  for (int i = 0; i < doc->n_figs; i++) {
    const char* fs = report_fig_section(doc->figs[i].fig);
    if (sec ? !fs || strcmp(fs, sec) : fs != NULL) continue;
    if (doc->figs[i].status != REPORT_FIG_DRAWN) write_missing_figure(f, &doc->figs[i]);
  }
  fputs("</ul>\n", f);
}

static void write_figures(FILE* f, const report_doc* doc) {
  fputs("<h2 id=figures>Figures</h2>\n", f);
  write_figure_list(f, doc, NULL, "Figures not in this report");
}

/* ---- the section "Engine dynamics": the E1 analysis against T_r, the simulated critical gains, the
 * steps flown with three engines ---- */

static const report_sweep* sweep_of(const report_doc* doc, const char* name) {
  for (int i = 0; i < doc->n_sweeps; i++)
    if (doc->sweep[i].name && !strcmp(doc->sweep[i].name, name)) return &doc->sweep[i];
  return NULL;
}

/* The E1 numbers the text quotes: the first and the last T_r of the study, the classic critical gain
 * and angle gain margin there, the mass loop's; all from the analyze JSON. */
static void write_engine_intro(FILE* f, const report_doc* doc) {
  const cJSON* e = doc->analyze ? cJSON_GetObjectItemCaseSensitive(doc->analyze, "engine_lag") : NULL;
  const cJSON* pts = e ? cJSON_GetObjectItemCaseSensitive(e, "points") : NULL;
  int n = cJSON_GetArraySize(pts);
  fputs("<p>Beyond the paper: the engines of the MORUS vehicle are slow and not a constant first-order lag. "
        "The loops that act through the rotor speeds (classic roll/pitch by differential speed, height, yaw) lose "
        "margin as the engine lag grows; the mass loop does not contain it. The analysis is <code>mmcsim analyze"
        "</code> block E1 (docs/MODEL.md section 6.4), the engine model docs/MODEL.md section 2.",
        f);
  if (n >= 2) {
    const cJSON* a = cJSON_GetArrayItem(pts, 0);
    const cJSON* b = cJSON_GetArrayItem(pts, n - 1);
    double ta = json_num(a, "T_r_s"), tb = json_num(b, "T_r_s");
    fprintf(f,
            " From T_r = %.3g s to %.3g s the classic cascade's critical outer gain falls from %.4g to %.4g (its "
            "angle-loop gain margin from %.3g to %.3g at the nominal gain), the height loop's gain margin from "
            "%.3g to %.3g, the yaw loop's from %.3g to %.3g; the mass cascade keeps a critical outer gain of %.4g "
            "(angle-loop gain margin %.3g, phase margin %.3g deg) at every T_r.",
            ta, tb, json_num(a, "rotor.critical_outer_gain"), json_num(b, "rotor.critical_outer_gain"),
            json_num(a, "rotor.angle.gain_margin"), json_num(b, "rotor.angle.gain_margin"),
            json_num(a, "height.height.gain_margin"), json_num(b, "height.height.gain_margin"),
            json_num(a, "yaw.angle.gain_margin"), json_num(b, "yaw.angle.gain_margin"),
            json_num(e, "mmc.critical_outer_gain"), json_num(e, "mmc.angle.gain_margin"),
            json_num(e, "mmc.angle.phase_margin_deg"));
  }
  fputs("</p>\n", f);
}

/* The simulated critical gains of the sweep against the analysis. */
static void write_engine_sweep(FILE* f, const report_doc* doc) {
  const report_sweep* w = sweep_of(doc, "sweep_engine_lag_report");
  fputs("<h3>Critical outer gain, simulated against the analysis</h3>\n", f);
  if (!w || !w->ran) {
    fputs("<p class=na>not yet available: ", f);
    report_html_escape(f, w && w->note[0] ? w->note : "needs scenarios/sweep_engine_lag_report.yaml");
    fputs("</p>\n", f);
    return;
  }
  fputs("<p><code>mmcsim sweep scenarios/sweep_engine_lag_report.yaml</code> (rows: <a "
        "href=\"data/sweep_engine_lag_report/cases.csv\">data/sweep_engine_lag_report/cases.csv</a>): each point a "
        "bisection of fixed-gain flights (kind critical_gain) of the outer gain of the controller's cascade; "
        "analytical: the sampled cascade of E1.</p>\n<table><tr><th>controller</th><th>T_r [s]</th><th>status</th>"
        "<th>critical outer gain, simulated [1/s]</th><th>analytical [1/s]</th><th>simulated vs analytical</th>"
        "</tr>\n",
        f);
  for (int i = 0; i < w->n; i++) {
    const report_sweep_row* r = &w->row[i];
    fputs("<tr><td>", f);
    report_html_escape(f, r->controller);
    fputs("</td>", f);
    num_cell(f, r->T_r_s);
    fputs("<td>", f);
    report_html_escape(f, r->status);
    fputs("</td>", f);
    num_cell(f, r->kp_sim);
    num_cell(f, r->kp_ana);
    if (isfinite(r->rel_diff)) fprintf(f, "<td class=n>%+.2f %%</td>", 100.0 * r->rel_diff);
    else na_cell(f, "-");
    fputs("</tr>\n", f);
  }
  fputs("</table>\n", f);
}

/* The steps of the three engine runs, each with the masses and with the rotors (its compare: run). */
static const char* const k_engine_runs[][2] = {{"engine_step", "the paper's engine (lag T_r)"},
                                               {"engine_step_lag", "combustion lags (up/down, speed law, dead time)"},
                                               {"engine_step_combustion", "combustion lags, ripple, quantisation"}};

static void write_engine_steps(FILE* f, const report_doc* doc) {
  fputs("<h3>Step metrics</h3>\n<table><tr><th>engine</th><th>controller</th><th>step [deg]</th><th>rise 10-90 % "
        "[s]</th><th>overshoot [%]</th><th>settling 2 % [s]</th><th>steady error [deg]</th><th>wrong-way start [% of "
        "step]</th></tr>\n",
        f);
  for (size_t k = 0; k < sizeof k_engine_runs / sizeof k_engine_runs[0]; k++) {
    const cJSON* run = exp_doc(doc, k_engine_runs[k][0]);
    if (!run) {
      fprintf(f, "<tr><td>%s</td><td class=na colspan=7>not yet available: needs scenarios/%s.yaml</td></tr>\n",
              k_engine_runs[k][1], k_engine_runs[k][0]);
      continue;
    }
    for (int c = 0; c < 2; c++) {
      const cJSON* x = c ? cJSON_GetObjectItemCaseSensitive(run, "compare") : run;
      const cJSON* ctl = x ? cJSON_GetObjectItemCaseSensitive(x, "controller") : NULL;
      const cJSON* steps = x ? cJSON_GetObjectItemCaseSensitive(x, "steps") : NULL;
      const cJSON* stp;
      cJSON_ArrayForEach(stp, steps) {
        fprintf(f, "<tr><td>%s</td><td>", k_engine_runs[k][1]);
        report_html_escape(f, cJSON_IsString(ctl) ? ctl->valuestring : "-");
        fprintf(f, "</td><td class=n>%g -&gt; %g</td>", json_num(stp, "from"), json_num(stp, "to"));
        num_cell(f, json_num(stp, "rise_time_s"));
        num_cell(f, json_num(stp, "overshoot_pct"));
        num_cell(f, json_num(stp, "settling_time_s"));
        num_cell(f, json_num(stp, "ss_error"));
        num_cell(f, json_num(stp, "undershoot_pct"));
        fputs("</tr>\n", f);
      }
    }
  }
  fputs("</table>\n<p>Settling &ndash;: the angle did not stay within 2 % of the step before the next one. JSON: "
        "data/engine_step*.json (the rotor runs: their <code>compare</code>).</p>\n",
        f);
}

static void write_engine(FILE* f, const report_doc* doc) {
  fputs("<h2 id=engine>Engine dynamics</h2>\n", f);
  write_engine_intro(f, doc);
  write_figure_list(f, doc, "engine", NULL);
  write_engine_sweep(f, doc);
  write_engine_steps(f, doc);
}

static void write_strip(FILE* f, const report_strip* st) {
  fputs("<h3>", f);
  report_html_escape(f, st->title);
  fputs("</h3>\n", f);
  if (st->n == 0) {
    fputs("<p class=na>not yet available: ", f);
    report_html_escape(f, st->missing);
    fputs("</p>\n", f);
    return;
  }
  if (st->video_rel[0]) fprintf(f, "<p>Video: <a href=\"%s\">%s</a></p>\n", st->video_rel, st->video_rel);
  fputs("<div class=strip>\n", f);
  for (int k = 0; k < st->n; k++)
    fprintf(f, "<figure><img src=\"%s/%s\" alt=\"t = %.2f s\"><figcaption>t = %.2f s</figcaption></figure>\n",
            st->dir_rel, st->file[k], st->t_s[k], st->t_s[k]);
  fputs("</div>\n", f);
}

static void write_strips(FILE* f, const report_doc* doc) {
  fputs("<h2 id=frames>Rendered frames</h2>\n", f);
  for (int s = 0; s < doc->n_strips; s++)
    if (!doc->strips[s].own) write_strip(f, &doc->strips[s]);
}

/* One's own scenarios: each with how its run ended, its table, the figure of its log, its frames. */
static void write_own(FILE* f, const report_doc* doc) {
  if (!doc->n_own) return;
  fputs("<h2 id=own>Your scenarios</h2>\n<p>The scenario files given with <code>--scenario</code>, each run as "
        "<code>mmcsim run FILE --json</code> with the report's frames; their outputs in <code>data/own_NAME/</code>."
        "</p>\n",
        f);
  for (int i = 0; i < doc->n_own; i++) {
    const report_own* w = &doc->own[i];
    fprintf(f, "<h3 id=\"%s\"><code>", w->name);
    report_html_escape(f, w->file);
    fputs("</code></h3>\n", f);
    const cJSON* status = w->json ? cJSON_GetObjectItemCaseSensitive(w->json, "status") : NULL;
    if (cJSON_IsString(status)) {
      fputs("<p>status: <b>", f);
      report_html_escape(f, status->valuestring);
      fprintf(f, "</b>; summary <a href=\"data/%s/summary.json\">data/%s/summary.json</a></p>\n", w->name, w->name);
    } else {
      fputs("<p class=na>", f);
      report_html_escape(f, w->note[0] ? w->note : "no result");
      fputs("</p>\n", f);
    }
    if (w->txt) write_pre_file(f, w->txt);
    if (w->fig.fig && w->fig.status == REPORT_FIG_DRAWN) {
      write_figure(f, w->fig.fig);
    } else if (w->fig.fig) {
      fputs("<ul>", f);
      write_missing_figure(f, &w->fig);
      fputs("</ul>\n", f);
    } else if (w->json) {
      fputs("<p>Its kind writes no <code>log.csv</code>: no time series to draw.</p>\n", f);
    }
    if (w->strip >= 0) write_strip(f, &doc->strips[w->strip]);
  }
}

static void write_footer(FILE* f) { fputs("</body></html>\n", f); }

int report_html_write(const char* path, const report_doc* doc, mmc_err* e) {
  mmc_fs_file a; /* through PATH.tmp and a rename: the page is whole or absent */
  char ferr[2400];
  FILE* f = mmc_fs_open(&a, path, ferr, sizeof ferr);
  if (!f) return mmc_err_set(e, MMC_ERR_IO, "%s", ferr);
  write_head(f);
  write_made(f, doc);
  write_params_section(f, doc);
  write_quantities_section(f, doc);
  write_gazebo_section(f, doc);
  write_figures(f, doc);
  write_engine(f, doc);
  write_strips(f, doc);
  write_own(f, doc);
  write_footer(f);
  if (mmc_fs_commit(&a, ferr, sizeof ferr) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", ferr);
  return 0;
}
