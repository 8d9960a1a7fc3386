#include "sim_summary.h"

#include "sim.h"

#include <math.h>
#include <string.h>

#include "mmc_json.h"

static void fmt(char* buf, size_t n, const char* f, double v) {
  if (isnan(v))
    snprintf(buf, n, "-");
  else
    snprintf(buf, n, f, v);
}

void sim_summary_print(FILE* f, const sim_summary* s) {
  fprintf(f, "scenario %s (%s controller, %s): %s\n", s->sc->name, s->sc->controller->name,
          s->sc->path, s->status);
  fprintf(f, "%4s %7s %-6s %15s %7s %7s %7s %8s %8s %7s %6s %9s %7s %6s\n", "step", "t_s", "axis", "from -> to",
          "rise_s", "over_%", "settl_s", "ss_err", "wrongway", "wrong_%", "cross", "cross_dev", "alt_dev", "stop");
  for (int i = 0; i < s->n_steps; i++) {
    const sim_step_metrics* m = &s->steps[i];
    const char* unit = m->axis >= SIM_AXIS_HEIGHT ? "m" : "deg";
    char ft[80], rise[16], os[16], st[16], ss[16], uw[16], uwp[16], cd[16], alt[16], stop[16];
    snprintf(ft, sizeof ft, "%g -> %g %s", m->ref_from, m->ref_to, unit);
    fmt(rise, sizeof rise, "%.3f", m->resp.rise_time_s);
    fmt(os, sizeof os, "%.2f", m->resp.overshoot_pct);
    fmt(st, sizeof st, "%.3f", m->resp.settling_time_s);
    fmt(ss, sizeof ss, "%.4f", m->resp.ss_error);
    fmt(uw, sizeof uw, "%.4f", m->resp.undershoot);
    fmt(uwp, sizeof uwp, "%.2f", m->resp.undershoot_pct);
    fmt(cd, sizeof cd, "%.4f", m->cross_dev_deg);
    fmt(alt, sizeof alt, "%.4f", m->altitude_dev_m);
    if (m->mass_at_stop)
      snprintf(stop, sizeof stop, "%.2f", m->mass_stop_t_s);
    else
      snprintf(stop, sizeof stop, "no");
    fprintf(f, "%4d %7.2f %-6s %15s %7s %7s %7s %8s %8s %7s %6s %9s %7s %6s\n", i + 1, m->t_step_s,
            sim_axis_name(m->axis), ft, rise, os, st, ss, uw, uwp,
            m->cross_axis >= 0 ? sim_axis_name(m->cross_axis) : "-", cd, alt, stop);
  }
  const sim_hold_metrics* h = &s->hold;
  fprintf(f,
          "hold (references held, each step's transient up to its 2 %% settling left out): altitude %.4f m, roll "
          "%.4f deg, pitch %.4f deg, yaw %.4f deg",
          h->altitude_dev_m, h->roll_dev_deg, h->pitch_dev_deg, h->yaw_dev_deg);
  if (h->unsettled_steps)
    fprintf(f, " (%d step%s never settled: %s transient%s counted)", h->unsettled_steps,
            h->unsettled_steps > 1 ? "s" : "", h->unsettled_steps > 1 ? "their" : "its",
            h->unsettled_steps > 1 ? "s" : "");
  fprintf(f, "; horizontal drift %.4f m, largest mass displacement %.4f m (stop at %g m)\n", h->horiz_drift_m,
          h->mass_max_m, s->params.dl);
  fprintf(f, "tracking (whole run, transients included): altitude %.4f m, roll %.4f deg, pitch %.4f deg, yaw %.4f deg\n",
          h->altitude_err_max_m, h->roll_err_max_deg, h->pitch_err_max_deg, h->yaw_err_max_deg);
  char settle[32] = "-";
  if (!isnan(s->hold.settle_01_s)) snprintf(settle, sizeof settle, "%.2f", s->hold.settle_01_s);
  if (s->sc->position)
    fprintf(f,
            "mission: position error rms %.4f m, max %.4f m, final %.4f m (horizontal %.4f m); settled into %g m "
            "at %s s; peak tilt %.3f deg; a mass at its stop %.2f %% of the time\n",
            s->hold.pos_err_rms_m, s->hold.pos_err_max_m, s->hold.pos_err_final_m, s->hold.horiz_err_final_m,
            SIM_SETTLE_BAND_M, settle,
            s->hold.tilt_max_deg, 100.0 * s->hold.mass_stop_share);
  if (s->hold.rail_cycle)
    fprintf(f,
            "limit cycle: a mass swung from one end stop to the other %d times in the last quarter of the run "
            "(bounded chatter between the rails, not a settled response)\n",
            s->hold.rail_swings);
  if (s->hold.oscillating)
    fprintf(f,
            "limit cycle: mass %d oscillates +-%.4f m (period %.4f s, %d swings, decay ratio %.3f, period variation "
            "%.3f) through the last quarter of the run, short of its stops (a sustained oscillation, not a settled "
            "response)\n",
            s->hold.osc_mass, s->hold.osc_amp_m, s->hold.osc_period_s, s->hold.osc_swings, s->hold.osc_decay_ratio,
            s->hold.osc_period_cv);
  if (sim_summary_plant_changed(s)) {
    fprintf(f, "%-14s %7s %8s %21s %8s %8s %8s %8s %8s %8s %8s %8s\n", "phase", "from_s", "M_kg", "CoG_m (x, y, z)",
            "I_xx", "I_yy", "I_zz", "z_m", "alt_dip", "tilt", "att_dev", "horiz");
    for (int i = 0; i < s->n_phases; i++) {
      const sim_phase* ph = &s->phase[i];
      const sim_plant* pl = &ph->plant;
      char cog[48];
      snprintf(cog, sizeof cog, "%.4f %.4f %.4f", pl->cog_b_m[0], pl->cog_b_m[1], pl->cog_b_m[2]);
      fprintf(f, "%-14s %7.2f %8.3f %21s %8.4f %8.4f %8.4f %8.5f %8.4f %8.4f %8.4f %8.4f\n", ph->name, ph->t0_s,
              pl->mass_kg, cog, pl->inertia_kgm2[0], pl->inertia_kgm2[1], pl->inertia_kgm2[2], pl->z_m_m,
              ph->alt_dip_max_m, ph->tilt_max_deg, ph->att_dev_max_deg, ph->horiz_dev_max_m);
    }
    fprintf(f, "phases: the plant simulated (model mass properties, masses at mid-arm; CoG in the body frame; z_m "
               "the masses' height above the CoG of the rest), alt_dip = largest ref - height (m), tilt = largest "
               "|roll|, |pitch| (deg), att_dev = largest |angle - ref| (deg), horiz = largest horizontal distance to the "
               "position reference (m; nan without the position loop) in the phase\n");
  }
  fprintf(f, "columns: rise 10-90 %%, overshoot %% of the step, settling 2 %%, ss_err = ref - final, wrongway = "
             "largest excursion opposite to the step (unit of the axis) and %% of the step, cross_dev = peak "
             "|angle - ref| of the held axis (deg), alt_dev = peak |height - ref| (m), stop = time a mass reached "
             "its stop\n");
  double sim_s = s->physics_steps * s->sc->timestep_s;
  if (s->wall_s > 0)
    fprintf(f, "%ld physics steps in %.3f s wall: %.0f steps/s, %.1fx real time\n", s->physics_steps, s->wall_s,
            s->physics_steps / s->wall_s, sim_s / s->wall_s);
  if (s->log_path[0]) fprintf(f, "log: %s\n", s->log_path);
}

/* summary.json's "hold": the held deviations, the rails, the oscillation and the run's end. */
static void hold_json(cJSON* h, const sim_hold_metrics* hm) {
  static const char* const held[4] = {"altitude_dev_m", "roll_dev_deg", "pitch_dev_deg", "yaw_dev_deg"};
  const double v[4] = {hm->altitude_dev_m, hm->roll_dev_deg, hm->pitch_dev_deg, hm->yaw_dev_deg};
  for (int k = 0; k < 4; k++) mmc_json_add(h, held[k], v[k]);
  cJSON_AddNumberToObject(h, "unsettled_steps", hm->unsettled_steps);
  mmc_json_add(h, "horiz_drift_m", hm->horiz_drift_m);
  mmc_json_add(h, "mass_max_m", hm->mass_max_m);
  cJSON_AddNumberToObject(h, "rail_swings", hm->rail_swings);
  cJSON_AddBoolToObject(h, "rail_cycle", hm->rail_cycle);
  cJSON* osc = cJSON_AddObjectToObject(h, "oscillation");
  if (osc) {
    cJSON_AddBoolToObject(osc, "sustained", hm->oscillating);
    if (hm->osc_mass)
      cJSON_AddNumberToObject(osc, "mass", hm->osc_mass);
    else
      cJSON_AddNullToObject(osc, "mass");
    cJSON_AddNumberToObject(osc, "swings", hm->osc_swings);
    mmc_json_add(osc, "amplitude_m", hm->osc_amp_m);
    mmc_json_add(osc, "period_s", hm->osc_period_s);
    mmc_json_add(osc, "decay_ratio", hm->osc_decay_ratio);
    mmc_json_add(osc, "period_cv", hm->osc_period_cv);
  }
  cJSON_AddBoolToObject(h, "limit_cycle", hm->limit_cycle);
  cJSON* fin = cJSON_AddObjectToObject(h, "final");
  for (int k = 0; fin && k < 2; k++) {
    cJSON* ax = cJSON_AddObjectToObject(fin, k ? "pitch" : "roll");
    mmc_json_add(ax, "err_deg", hm->final_err_deg[k]);
    mmc_json_add(ax, "mass_m", hm->final_mass_m[k]);
    mmc_json_add(ax, "domega_rad_s", hm->final_domega_rad_s[k]);
    mmc_json_add(ax, "rate_rms_deg_s", hm->final_rate_rms_deg_s[k]);
  }
}

cJSON* sim_summary_json(const sim_summary* s) {
  cJSON* o = cJSON_CreateObject();
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "scenario", s->sc->name);
  cJSON_AddStringToObject(o, "file", s->sc->path);
  cJSON_AddStringToObject(o, "model", s->sc->model_path);
  cJSON_AddStringToObject(o, "kind", s->sc->kind_name);
  cJSON_AddStringToObject(o, "controller", s->sc->controller->name);
  cJSON_AddStringToObject(o, "status", s->status);
  cJSON_AddBoolToObject(o, "diverged", s->diverged);
  mmc_json_add(o, "t_end_s", s->t_end_s);
  mmc_json_add(o, "duration_s", s->sc->duration_s);
  mmc_json_add(o, "timestep_s", s->sc->timestep_s);
  cJSON_AddStringToObject(o, "physics_integrator", sim_integrator_name(s->integrator));
  if (s->log_path[0])
    cJSON_AddStringToObject(o, "log", s->log_path);
  else
    cJSON_AddNullToObject(o, "log");

  cJSON* p = cJSON_AddObjectToObject(o, "params");
  for (int i = 0; p && i < mmc_param_count(); i++)
    mmc_json_add(p, mmc_param_table()[i].name, mmc_param_get(&s->params, i));

  cJSON* steps = cJSON_AddArrayToObject(o, "steps");
  for (int i = 0; steps && i < s->n_steps; i++) {
    const sim_step_metrics* m = &s->steps[i];
    cJSON* e = cJSON_CreateObject();
    if (!e) break;
    cJSON_AddStringToObject(e, "axis", sim_axis_name(m->axis));
    cJSON_AddNumberToObject(e, "entry", m->entry);
    mmc_json_add(e, "t_s", m->t_step_s);
    mmc_json_add(e, "t_end_s", m->t_end_s);
    mmc_json_add(e, "from", m->ref_from);
    mmc_json_add(e, "to", m->ref_to);
    mmc_json_add(e, "rise_time_s", m->resp.rise_time_s);
    mmc_json_add(e, "overshoot_pct", m->resp.overshoot_pct);
    mmc_json_add(e, "peak_time_s", m->resp.peak_time_s);
    mmc_json_add(e, "settling_time_s", m->resp.settling_time_s);
    mmc_json_add(e, "ss_error", m->resp.ss_error);
    mmc_json_add(e, "undershoot", m->resp.undershoot);
    mmc_json_add(e, "undershoot_pct", m->resp.undershoot_pct);
    if (m->cross_axis >= 0)
      cJSON_AddStringToObject(e, "cross_axis", sim_axis_name(m->cross_axis));
    else
      cJSON_AddNullToObject(e, "cross_axis");
    mmc_json_add(e, "cross_dev_deg", m->cross_dev_deg);
    mmc_json_add(e, "altitude_dev_m", m->altitude_dev_m);
    cJSON_AddBoolToObject(e, "mass_at_stop", m->mass_at_stop);
    mmc_json_add(e, "mass_stop_t_s", m->mass_stop_t_s);
    cJSON_AddItemToArray(steps, e);
  }

  cJSON* h = cJSON_AddObjectToObject(o, "hold");
  if (h) hold_json(h, &s->hold);
  cJSON* tr = cJSON_AddObjectToObject(o, "tracking");
  static const char* const err_max[4] = {"altitude_err_max_m", "roll_err_max_deg", "pitch_err_max_deg",
                                         "yaw_err_max_deg"};
  const double v[4] = {s->hold.altitude_err_max_m, s->hold.roll_err_max_deg, s->hold.pitch_err_max_deg,
                       s->hold.yaw_err_max_deg};
  for (int k = 0; tr && k < 4; k++) mmc_json_add(tr, err_max[k], v[k]);
  cJSON* mi = s->sc->position ? cJSON_AddObjectToObject(o, "mission") : NULL;
  if (mi) {
    mmc_json_add(mi, "pos_err_rms_m", s->hold.pos_err_rms_m);
    mmc_json_add(mi, "pos_err_max_m", s->hold.pos_err_max_m);
    mmc_json_add(mi, "pos_err_final_m", s->hold.pos_err_final_m);
    mmc_json_add(mi, "horiz_err_final_m", s->hold.horiz_err_final_m);
    mmc_json_add(mi, "settle_01_s", s->hold.settle_01_s);
    mmc_json_add(mi, "tilt_max_deg", s->hold.tilt_max_deg);
    mmc_json_add(mi, "mass_stop_share", s->hold.mass_stop_share);
  }
  cJSON* phases = cJSON_AddArrayToObject(o, "phases");
  for (int i = 0; phases && i < s->n_phases; i++) {
    const sim_phase* ph = &s->phase[i];
    cJSON* e = cJSON_CreateObject();
    if (!e) break;
    cJSON_AddStringToObject(e, "name", ph->name);
    mmc_json_add(e, "t0_s", ph->t0_s);
    mmc_json_add(e, "mass_kg", ph->plant.mass_kg);
    cJSON* c = cJSON_AddArrayToObject(e, "cog_m");
    for (int k = 0; c && k < 3; k++) cJSON_AddItemToArray(c, mmc_json_num(ph->plant.cog_b_m[k]));
    mmc_json_add(e, "I_xx", ph->plant.inertia_kgm2[0]);
    mmc_json_add(e, "I_yy", ph->plant.inertia_kgm2[1]);
    mmc_json_add(e, "I_zz", ph->plant.inertia_kgm2[2]);
    mmc_json_add(e, "z_m", ph->plant.z_m_m);
    mmc_json_add(e, "altitude_dev_m", ph->alt_dev_max_m);
    mmc_json_add(e, "altitude_dip_m", ph->alt_dip_max_m);
    mmc_json_add(e, "tilt_max_deg", ph->tilt_max_deg);
    mmc_json_add(e, "attitude_dev_deg", ph->att_dev_max_deg);
    mmc_json_add(e, "horiz_dev_m", ph->horiz_dev_max_m); /* null without the position loop */
    cJSON_AddItemToArray(phases, e);
  }
  cJSON* perf = cJSON_AddObjectToObject(o, "performance");
  if (perf) {
    cJSON_AddNumberToObject(perf, "physics_steps", (double)s->physics_steps);
    mmc_json_add(perf, "wall_s", s->wall_s);
    mmc_json_add(perf, "steps_per_s", s->wall_s > 0 ? s->physics_steps / s->wall_s : NAN);
    mmc_json_add(perf, "realtime_factor", s->wall_s > 0 ? s->physics_steps * s->sc->timestep_s / s->wall_s : NAN);
  }
  return o;
}

void sim_summary_from_result(sim_summary* sum, const sim_scenario* sc, const mmc_params* p, const struct sim_result* res,
                             const char* out_dir) {
  memset(sum, 0, sizeof *sum);
  sum->sc = sc;
  sum->params = *p;
  snprintf(sum->status, sizeof sum->status, "%s", res->status);
  sum->diverged = res->diverged;
  sum->t_end_s = res->t_end_s;
  sum->wall_s = res->wall_s;
  sum->physics_steps = res->physics_steps;
  sum->integrator = res->integrator;
  if (out_dir) snprintf(sum->log_path, sizeof sum->log_path, "%s/log.csv", out_dir);
  sum->hold = res->hold;
  sum->n_phases = res->n_phases;
  memcpy(sum->phase, res->phase, sizeof sum->phase);
  sum->n_steps = res->n_steps < SIM_STEPS_MAX ? res->n_steps : SIM_STEPS_MAX;
  if (sum->n_steps > 0) memcpy(sum->steps, res->steps, sizeof sum->steps[0] * (size_t)sum->n_steps);
}

static int differs(double a, double b) { return !(fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b))); }

int sim_summary_plant_changed(const sim_summary* s) {
  if (s->n_phases > 1) return 1;
  if (s->n_phases < 1) return 0;
  const sim_plant* pl = &s->phase[0].plant;
  const mmc_params* p = &s->params;
  return differs(pl->mass_kg, p->M) || differs(pl->inertia_kgm2[0], p->I_xx) ||
         differs(pl->inertia_kgm2[1], p->I_yy) || differs(pl->inertia_kgm2[2], p->I_zz) || differs(pl->z_m_m, p->z_m);
}
