#include "exp_plant.h"

#include <math.h>
#include <string.h>

#include "ana_vehicle.h"
#include "mmc_json.h"

void exp_plant_params(const mmc_params* p, const sim_plant* pl, mmc_params* out) {
  *out = *p;
  out->M = pl->mass_kg;
  out->I_xx = pl->inertia_kgm2[0];
  out->I_yy = pl->inertia_kgm2[1];
  out->I_zz = pl->inertia_kgm2[2];
  out->z_m = pl->z_m_m;
}

int exp_plant_analyse(const mmc_params* p0, const sim_plant* pl, exp_plant_lin* out) {
  memset(out, 0, sizeof *out);
  for (int a = 0; a < 2; a++) {
    mmc_params q, p;
    exp_plant_params(p0, pl, &q);
    ana_free_flight_servo(&q, &p); /* the servo the flying vehicle of this mass has (mu = m / M') */
    if (a == 0) p.I_yy = p.I_xx; /* (38) for roll: the same with I_xx */
    exp_plant_axis* x = &out->axis[a];
    ana_tf gc, gd, lr, outer, lo;
    if (ana_g_mm(&p, 0, &gc) || ana_tf_c2d_zoh(&gc, p.T_s, &gd) || ana_critical_gain(&gd, &x->kp_in_crit) ||
        ana_tf_scale(&gd, p.Kp_in, &lr) || ana_margins_compute(&lr, &x->rate) ||
        ana_cascade_exact_critical_gain(&gc, p.T_s, p.Kp_in, &x->kp_out_crit) ||
        ana_outer_plant(&gd, p.Kp_in, &outer) || ana_tf_scale(&outer, p.Kp_out, &lo) ||
        ana_margins_compute(&lo, &x->outer))
      return -1;
    x->beyond = !(p.Kp_in < x->kp_in_crit) || !(p.Kp_out < x->kp_out_crit);
  }
  return 0;
}

static const char* const k_axis[2] = {"roll", "pitch"};

void exp_plant_print(FILE* f, const sim_summary* s) {
  if (!sim_summary_plant_changed(s)) return;
  const mmc_params* p = &s->params;
  fprintf(f, "%-14s %-5s %10s %8s %8s %11s %8s %8s   (linear analysis of the phase's plant, Kp_in %g, Kp_out %g)\n",
          "phase", "axis", "Kp_in_crit", "rate_GM", "rate_PM", "Kp_out_crit", "out_GM", "out_PM", p->Kp_in,
          p->Kp_out);
  for (int i = 0; i < s->n_phases; i++) {
    exp_plant_lin lin;
    if (exp_plant_analyse(p, &s->phase[i].plant, &lin) != 0) {
      fprintf(f, "%-14s the linear analysis failed\n", s->phase[i].name);
      continue;
    }
    for (int a = 0; a < 2; a++) {
      const exp_plant_axis* x = &lin.axis[a];
      fprintf(f, "%-14s %-5s %10.4f %8.3f %8.2f %11.4f %8.3f %8.2f\n", a == 0 ? s->phase[i].name : "", k_axis[a],
              x->kp_in_crit, x->rate.gm, x->rate.pm_deg, x->kp_out_crit, x->outer.gm, x->outer.pm_deg);
    }
    for (int a = 0; a < 2; a++)
      if (lin.axis[a].beyond)
        fprintf(f,
                "warning: phase %s (from %g s), %s: the fixed gains Kp_in = %g, Kp_out = %g are beyond what this "
                "plant tolerates (critical Kp_in %.4g, Kp_out %.4g at z_m = %.4g m, I = %.4g kg m^2)\n",
                s->phase[i].name, s->phase[i].t0_s, k_axis[a], p->Kp_in, p->Kp_out, lin.axis[a].kp_in_crit,
                lin.axis[a].kp_out_crit, s->phase[i].plant.z_m_m, s->phase[i].plant.inertia_kgm2[a]);
  }
}

static void margins_json(cJSON* o, const char* key, const ana_margins* m) {
  cJSON* x = cJSON_AddObjectToObject(o, key);
  if (!x) return;
  mmc_json_add(x, "gain_margin", m->gm);
  mmc_json_add(x, "phase_margin_deg", m->pm_deg);
  mmc_json_add(x, "crossover_rad_s", m->gc_rad_s);
}

void exp_plant_json(cJSON* doc, const sim_summary* s) {
  cJSON* phases = cJSON_GetObjectItemCaseSensitive(doc, "phases");
  for (int i = 0; phases && i < s->n_phases && i < cJSON_GetArraySize(phases); i++) {
    exp_plant_lin lin;
    cJSON* e = cJSON_GetArrayItem(phases, i);
    if (exp_plant_analyse(&s->params, &s->phase[i].plant, &lin) != 0) {
      cJSON_AddNullToObject(e, "analysis");
      continue;
    }
    cJSON* o = cJSON_AddObjectToObject(e, "analysis");
    for (int a = 0; o && a < 2; a++) {
      const exp_plant_axis* x = &lin.axis[a];
      cJSON* ax = cJSON_AddObjectToObject(o, k_axis[a]);
      if (!ax) break;
      mmc_json_add(ax, "kp_in_crit", x->kp_in_crit);
      margins_json(ax, "rate_loop", &x->rate);
      mmc_json_add(ax, "kp_out_crit", x->kp_out_crit);
      margins_json(ax, "outer_loop", &x->outer);
      cJSON_AddBoolToObject(ax, "gains_beyond_critical", x->beyond);
    }
  }
}
