/* The analysis as JSON (ana_report.h: ana_results_json), the object `mmcsim analyze --json` prints
 * and the library's mmcsim_analyze_json returns; the testbed's plant of A2t. */
#include <cjson/cJSON.h>
#include <complex.h>
#include <math.h>

#include "ana_report.h"
#include "mmc_json.h"

int ana_testbed_plant_compute(const ana_results* r, ana_testbed_plant* t) {
  ana_margins m;
  ana_testbed_from_params(&r->p, ANA_GIMBAL_RING_I_KGM2, &t->tb);
  if (ana_g_testbed(&r->p, &t->tb, &t->g) || ana_margins_compute(&t->g, &m)) return -1;
  t->gc_rad_s = m.gc_rad_s;
  t->ratio_1_rad_s = cabs(ana_tf_freq(&t->g, 1.0)) / cabs(ana_tf_freq(&r->plant_c, 1.0));
  return 0;
}

static cJSON* jpoly(const ana_poly* p) {
  cJSON* a = cJSON_CreateArray();
  for (int i = 0; i < p->n; i++) cJSON_AddItemToArray(a, cJSON_CreateNumber(p->c[i]));
  return a;
}

static cJSON* jtf(const ana_tf* g) {
  cJSON* o = cJSON_CreateObject();
  cJSON_AddItemToObject(o, "num", jpoly(&g->num));
  cJSON_AddItemToObject(o, "den", jpoly(&g->den));
  if (g->T_s > 0) cJSON_AddNumberToObject(o, "T_s", g->T_s);
  return o;
}

static cJSON* jtriple(double mmc, double pt1, double rotor) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_add(o, "mmc", mmc);
  mmc_json_add(o, "mmc_pt1", pt1);
  mmc_json_add(o, "rotor", rotor);
  return o;
}

/* The margins of the three loops (MMC, MMC with a PT1 servo, rotor), one object per quantity. */
static void jmargins(cJSON* o, const ana_margins* mmc, const ana_margins* pt1, const ana_margins* rotor) {
  cJSON_AddItemToObject(o, "crossover_rad_s", jtriple(mmc->gc_rad_s, pt1->gc_rad_s, rotor->gc_rad_s));
  cJSON_AddItemToObject(o, "phase_margin_deg", jtriple(mmc->pm_deg, pt1->pm_deg, rotor->pm_deg));
  cJSON_AddItemToObject(o, "gain_margin", jtriple(mmc->gm, pt1->gm, rotor->gm));
  cJSON_AddItemToObject(o, "gain_margin_db", jtriple(mmc->gm_db, pt1->gm_db, rotor->gm_db));
  cJSON_AddItemToObject(o, "phase_crossover_rad_s", jtriple(mmc->pc_rad_s, pt1->pc_rad_s, rotor->pc_rad_s));
}

static cJSON* jstep(const ana_step_info* s) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_add(o, "rise_s", s->rise_s);
  mmc_json_add(o, "overshoot_pct", s->overshoot_pct);
  mmc_json_add(o, "settling_s", s->settling_s);
  mmc_json_add(o, "undershoot", s->undershoot);
  return o;
}

static cJSON* jarr(const double* v, int n) {
  cJSON* a = cJSON_CreateArray();
  for (int i = 0; i < n; i++) cJSON_AddItemToArray(a, cJSON_CreateNumber(v[i]));
  return a;
}

/* The "paper" object: the printed values beside which the table puts ours. */
static void json_paper(cJSON* pp) {
  double c[MMC_PAPER_POLY_MAX];
  int n;
  cJSON* p39 = cJSON_AddObjectToObject(pp, "plant_zoh");
  n = mmc_paper_poly(MMC_PAPER_POLY_EQ39_NUM, c, MMC_PAPER_POLY_MAX);
  cJSON_AddItemToObject(p39, "num", jarr(c, n));
  n = mmc_paper_poly(MMC_PAPER_POLY_EQ39_DEN, c, MMC_PAPER_POLY_MAX);
  cJSON_AddItemToObject(p39, "den", jarr(c, n));
  cJSON* p61 = cJSON_AddObjectToObject(pp, "outer_plant");
  n = mmc_paper_poly(MMC_PAPER_POLY_EQ61_NUM, c, MMC_PAPER_POLY_MAX);
  cJSON_AddItemToObject(p61, "num", jarr(c, n));
  n = mmc_paper_poly(MMC_PAPER_POLY_EQ61_DEN, c, MMC_PAPER_POLY_MAX);
  cJSON_AddItemToObject(p61, "den", jarr(c, n));
  cJSON* pc = cJSON_AddObjectToObject(pp, "crossover_rad_s");
  mmc_json_add(pc, "mmc", mmc_paper(MMC_PAPER_CROSSOVER_MMC_RAD_S));
  mmc_json_add(pc, "rotor", mmc_paper(MMC_PAPER_CROSSOVER_ROTOR_RAD_S));
  mmc_json_add(pp, "max_ang_acc_rad_s2", mmc_paper(MMC_PAPER_MAX_ANG_ACC_RAD_S2));
  mmc_json_add(pp, "optimal_arm_length_m", mmc_paper(MMC_PAPER_OPTIMAL_ARM_LENGTH_M));
  mmc_json_add(pp, "omega_mm_min_rad_s", mmc_paper(MMC_PAPER_OMEGA_MM_MIN_RAD_S));
  mmc_json_add(pp, "outer_critical_gain", mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN));
  mmc_json_add(pp, "outer_critical_gain_simulation", mmc_paper(MMC_PAPER_OUTER_CRITICAL_GAIN_SIMULATION));
  mmc_json_add(pp, "cascade_rise_s_simulation", mmc_paper(MMC_PAPER_CASCADE_RISE_S_SIMULATION));
  double gm_pt1 = mmc_paper(MMC_PAPER_GAIN_MARGIN_MMC_PT1); /* a claim: infinite */
  if (isinf(gm_pt1))
    cJSON_AddStringToObject(pp, "gain_margin_mmc_pt1_continuous", "infinite");
  else
    mmc_json_add(pp, "gain_margin_mmc_pt1_continuous", gm_pt1);
}

static cJSON* jloop(const ana_margins* m) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_add(o, "crossover_rad_s", m->gc_rad_s);
  mmc_json_add(o, "phase_margin_deg", m->pm_deg);
  mmc_json_add(o, "gain_margin", m->gm);
  return o;
}

/* A cascade's two loops under the names of its inner and outer loop, and its critical gains. */
static cJSON* jcascade(const ana_cascade_margins* m, const char* inner, const char* outer) {
  cJSON* o = cJSON_CreateObject();
  cJSON_AddItemToObject(o, inner, jloop(&m->inner));
  cJSON_AddItemToObject(o, outer, jloop(&m->outer));
  mmc_json_add(o, "critical_inner_gain", m->inner_crit_gain);
  mmc_json_add(o, "critical_outer_gain", m->outer_crit_gain);
  return o;
}

static cJSON* jtuned(const ana_tuned* t) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_add(o, "Kp_in", t->Kp_in);
  mmc_json_add(o, "Kp_out", t->Kp_out);
  cJSON_AddItemToObject(o, "rate", jloop(&t->m.inner));
  cJSON_AddItemToObject(o, "angle", jloop(&t->m.outer));
  cJSON_AddStringToObject(o, "rate_bound", t->inner_pm_bound ? "phase_margin" : "gain_margin");
  cJSON_AddStringToObject(o, "angle_bound", t->outer_pm_bound ? "phase_margin" : "gain_margin");
  mmc_json_add(o, "bandwidth_rad_s", t->bandwidth_rad_s);
  cJSON_AddItemToObject(o, "step", jstep(&t->step));
  return o;
}

static void json_compare(cJSON* o, const ana_compare* c) {
  cJSON_AddStringToObject(o, "rule",
                          "each path's rate P gain the largest with the rate loop's PM >= 60 deg and GM >= 2, then its "
                          "angle P gain the largest with the angle loop's the same (analysis/ana_compare.h)");
  mmc_json_add(o, "phase_margin_deg", ANA_TUNE_PM_DEG);
  mmc_json_add(o, "gain_margin", ANA_TUNE_GM);
  cJSON_AddItemToObject(o, "mmc", jtuned(&c->mmc));
  cJSON* pts = cJSON_AddArrayToObject(o, "rotor");
  for (int i = 0; i < c->n; i++) {
    cJSON* e = jtuned(&c->rotor[i]);
    mmc_json_add(e, "T_r_s", c->T_r_s[i]);
    cJSON_AddItemToArray(pts, e);
  }
  mmc_json_add(o, "cross_bandwidth_T_r_s", c->cross_bandwidth_T_r_s);
  mmc_json_add(o, "cross_rise_T_r_s", c->cross_rise_T_r_s);
}

static void json_engine(cJSON* o, const ana_engine_study* st) {
  cJSON_AddStringToObject(o, "model",
                          "sampled loops (ZOH at T_s) on the near-hover plants K / (s (T_r s + 1)), dead time by Pade "
                          "order 3 (analysis/ana_engine.h); mmc: (38) with the free-flight servo, no T_r");
  mmc_json_add(o, "T_dead_s", st->T_dead_s);
  cJSON_AddItemToObject(o, "mmc", jcascade(&st->mmc, "rate", "angle"));
  cJSON* pts = cJSON_AddArrayToObject(o, "points");
  for (int i = 0; i < st->n; i++) {
    const ana_engine_point* pt = &st->pt[i];
    cJSON* e = cJSON_CreateObject();
    mmc_json_add(e, "T_r_s", pt->T_r_s);
    cJSON_AddItemToObject(e, "rotor", jcascade(&pt->rotor, "rate", "angle"));
    cJSON_AddItemToObject(e, "height", jcascade(&pt->height, "climb_rate", "height"));
    cJSON_AddItemToObject(e, "yaw", jcascade(&pt->yaw, "rate", "angle"));
    cJSON_AddItemToArray(pts, e);
  }
}

cJSON* ana_results_json(const ana_results* r) {
  cJSON* o = cJSON_CreateObject();
  mmc_json_stamp(o, "mmcsim.analyze");
  cJSON* pj = cJSON_AddObjectToObject(o, "params");
  for (int i = 0; i < mmc_param_count(); i++) mmc_json_add(pj, mmc_param_table()[i].name, mmc_param_get(&r->p, i));
  cJSON_AddBoolToObject(o, "gimbal", r->gimbal);
  cJSON* pl = cJSON_AddObjectToObject(o, "plant");
  cJSON_AddStringToObject(pl, "model", r->gimbal ? "G_gb (47)" : "G_mm (38)");
  cJSON_AddItemToObject(pl, "continuous", jtf(&r->plant_c));
  cJSON_AddItemToObject(pl, "zoh", jtf(&r->plant_d));
  ana_testbed_plant tp;
  if (r->gimbal && ana_testbed_plant_compute(r, &tp) == 0) {
    cJSON* pt = cJSON_AddObjectToObject(o, "plant_testbed");
    cJSON_AddStringToObject(pt, "model", "G_tb: (47) with the testbed's gravity stiffness (analysis/ana_vehicle.h)");
    cJSON* c = jtf(&tp.g);
    cJSON_AddItemToObject(pt, "num", cJSON_DetachItemFromObject(c, "num"));
    cJSON_AddItemToObject(pt, "den", cJSON_DetachItemFromObject(c, "den"));
    cJSON_Delete(c);
    mmc_json_add(pt, "stiffness_nm_rad", tp.tb.k_nm_rad);
    mmc_json_add(pt, "stiffness_printed_44_nm_rad", tp.tb.k_printed_nm_rad);
    mmc_json_add(pt, "inertia_kgm2", tp.tb.I_p_kgm2);
    mmc_json_add(pt, "mass_height_m", tp.tb.z_arm_m);
    mmc_json_add(pt, "crossover_rad_s", tp.gc_rad_s);
    mmc_json_add(pt, "mag_ratio_to_47_at_1_rad_s", tp.ratio_1_rad_s);
  }
  jmargins(o, &r->m_mmc, &r->m_pt1, &r->m_rotor);
  jmargins(cJSON_AddObjectToObject(o, "continuous"), &r->mc_mmc, &r->mc_pt1, &r->mc_rotor);
  mmc_json_add(o, "inner_critical_gain", r->inner_critical_gain);
  cJSON_AddItemToObject(o, "outer_plant", jtf(&r->outer));
  mmc_json_add(o, "outer_critical_gain", r->outer_critical_gain);
  mmc_json_add(o, "outer_critical_gain_exact", r->outer_critical_gain_exact);
  cJSON_AddItemToObject(o, "cascade_step", jstep(&r->cascade_step));
  cJSON_AddItemToObject(o, "cascade_step_exact", jstep(&r->cascade_step_exact));
  if (!r->gimbal) {
    cJSON* f = cJSON_AddObjectToObject(o, "free_flight");
    cJSON_AddStringToObject(f, "model", "(38) with the free-flight servo omega_mm / sqrt(1 - 2 mu), zeta_mm / sqrt(1 - 2 mu)");
    mmc_json_add(f, "omega_mm_rad_s", r->ff_omega_mm_rad_s);
    mmc_json_add(f, "zeta_mm", r->ff_zeta_mm);
    mmc_json_add(f, "crossover_rad_s", r->mc_ff.gc_rad_s);
    mmc_json_add(f, "crossover_zoh_rad_s", r->m_ff.gc_rad_s);
    mmc_json_add(f, "phase_margin_zoh_deg", r->m_ff.pm_deg);
    mmc_json_add(f, "gain_margin_zoh", r->m_ff.gm);
    mmc_json_add(f, "inner_critical_gain", r->ff_inner_critical_gain);
    mmc_json_add(f, "outer_critical_gain_exact", r->ff_outer_critical_gain_exact);
    cJSON* pl = cJSON_AddObjectToObject(o, "position_loop");
    cJSON_AddStringToObject(pl, "model", "near hover on the free-flight plant: L_att = Kp_out T_rate / s, L_v = (Kp_vxy + Ki_vxy / s) T_att / s, L_p = Kp_xy T_v / s");
    const char* key[3] = {"attitude", "velocity", "position"};
    const ana_margins* m[3] = {&r->pos_att, &r->pos_vel, &r->pos_pos};
    for (int i = 0; i < 3; i++) {
      cJSON* l = cJSON_AddObjectToObject(pl, key[i]);
      mmc_json_add(l, "crossover_rad_s", m[i]->gc_rad_s);
      mmc_json_add(l, "phase_margin_deg", m[i]->pm_deg);
      mmc_json_add(l, "gain_margin", m[i]->gm);
    }
    mmc_json_add(pl, "disturbance_peak_m_per_m_s2", r->pos_dist_peak_m_per_m_s2);
    mmc_json_add(pl, "disturbance_peak_t_s", r->pos_dist_peak_t_s);
    mmc_json_add(pl, "disturbance_within_1m_m_s2", 1.0 / r->pos_dist_peak_m_per_m_s2);
  }
  if (r->has_hybrid) cJSON_AddItemToObject(o, "hybrid", ana_hybrid_json(&r->hybrid));
  mmc_json_add(o, "I_b_yy_kgm2", r->I_b_yy);
  mmc_json_add(o, "I_b_yy_nu_kgm2", r->I_b_yy_nu);
  mmc_json_add(o, "I_b_yy_points_kgm2", r->I_b_yy_points);
  mmc_json_add(o, "max_ang_acc_rad_s2", r->max_ang_acc_rad_s2);
  mmc_json_add(o, "optimal_arm_length_m", r->optimal_arm_length_m);
  mmc_json_add(o, "max_ang_acc_opt_rad_s2", r->max_ang_acc_opt_rad_s2);
  mmc_json_add(o, "ang_acc_rail_rad_s2", r->ang_acc_rail_rad_s2);
  mmc_json_add(o, "omega_mm_min_rad_s", r->omega_mm_min_rad_s);
  mmc_json_add(o, "omega_mm_min_zm0_rad_s", r->omega_mm_min_zm0_rad_s);
  mmc_json_add(o, "servo_peak_torque_nm", r->servo.peak_torque_nm);
  mmc_json_add(o, "servo_peak_speed_rad_s", r->servo.peak_speed_rad_s);
  cJSON_AddBoolToObject(o, "servo_inside_curve", r->servo.inside);
  cJSON* a7 = cJSON_AddArrayToObject(o, "rate_loop_critical_gain_vs_z_m");
  for (int i = 0; i < ANA_A7_NZ; i++) {
    cJSON* e = cJSON_CreateObject();
    mmc_json_add(e, "z_m", r->a7_z_m[i]);
    mmc_json_add(e, "critical_gain", r->a7_critical_gain[i]);
    mmc_json_add(e, "critical_gain_continuous", r->a7_critical_gain_continuous[i]);
    cJSON_AddItemToArray(a7, e);
  }
  cJSON* a6 = cJSON_AddArrayToObject(o, "sensitivity_peak_vs_z_m");
  for (int i = 0; i < ANA_A6_NZ; i++) {
    cJSON* e = cJSON_CreateObject();
    mmc_json_add(e, "z_m", r->a6_z_m[i]);
    mmc_json_add(e, "peak_rad_s", r->a6_peak_rad_s[i]);
    cJSON_AddItemToArray(a6, e);
  }
  cJSON* a8 = cJSON_AddArrayToObject(o, "rate_steps");
  for (int i = 0; i < ANA_A8_NZ; i++) {
    cJSON* e = jstep(&r->a8_step[i]);
    mmc_json_add(e, "z_m", r->a8_z_m[i]);
    mmc_json_add(e, "Kp", ANA_A8_KP);
    mmc_json_add(e, "critical_gain", r->a8_critical_gain[i]);
    cJSON_AddItemToArray(a8, e);
  }
  if (r->engine.n > 0) json_engine(cJSON_AddObjectToObject(o, "engine_lag"), &r->engine);
  if (r->has_compare) json_compare(cJSON_AddObjectToObject(o, "comparison"), &r->compare);
  json_paper(cJSON_AddObjectToObject(o, "paper"));
  return o;
}

