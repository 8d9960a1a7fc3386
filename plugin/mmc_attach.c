/* The only code that knows MuJoCo 2.2.2's global actuator callbacks (mjcb_act_gain, mjcb_act_bias,
 * mjcb_act_dyn).  They are installed once; a registry maps each attached const mjModel* to its own
 * plugin data, guarded by a rwlock, so several models (and threads) never share state.  A port to the
 * engine-plugin API of later MuJoCo versions replaces this file only. */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_plugin.h"
#include "mmc_rotor.h"
#include "mmc_servo.h"

/* KIND_SERVO + j for servo j (0-based): the PID law's held force of servo j is its integral d->userdata[j]
 * plus its D's reference kick d->userdata[4 + j] (sim/sim_servo.h) */
enum { KIND_OTHER = 0, KIND_ROTOR = 1, KIND_SERVO = 2 };

struct mmc_plugin {
  const mjModel* m;      /* the model this data belongs to (registry key) */
  mmc_rotor_cfg rotor;   /* thrust gain b_f (speed dynamics: MuJoCo's filter) */
  mmc_servo_cfg servo;   /* PT2S law and force bound */
  double thrust_scale;   /* fraction of the thrust applied (0 on the gimbal testbed) */
  unsigned char* kind;   /* per actuator: KIND_* (nu entries) */
  int nstateless;        /* nu - na: act index of actuator i is i - nstateless */
  struct mmc_plugin* next;
};

static pthread_once_t g_once = PTHREAD_ONCE_INIT;
static pthread_rwlock_t g_lock = PTHREAD_RWLOCK_INITIALIZER;
static mmc_plugin* g_head = NULL; /* the guarded registry: the one mutable global of mmcsim */

/* Generation of the registry: bumped (under the write lock) by every attach and detach. */
static atomic_uint g_gen = 1;

/* One-entry cache per thread: the model this thread last stepped, its plugin data and the
 * registry generation it was looked up in.  A hit costs no lock: the rwlock's two atomic
 * read-modify-writes on a cache line shared by every thread, in each of the 16 gain/bias calls
 * per step, were 4 % of a run (perf) and grew with threads.  A miss (first call, or any
 * attach/detach since) looks up under the read lock.  As before, detach only a model that no
 * thread is stepping; plugin data never changes after attach, so reading it unlocked is safe. */
static _Thread_local const mjModel* tl_model = NULL;
static _Thread_local const mmc_plugin* tl_plugin = NULL;
static _Thread_local unsigned tl_gen = 0;

static const mmc_plugin* lookup(const mjModel* m);

static const mmc_plugin* find(const mjModel* m) {
  unsigned gen = atomic_load_explicit(&g_gen, memory_order_acquire);
  if (tl_model == m && tl_gen == gen) return tl_plugin;
  pthread_rwlock_rdlock(&g_lock);
  const mmc_plugin* p = lookup(m);
  gen = atomic_load_explicit(&g_gen, memory_order_relaxed); /* stable while the lock is held */
  pthread_rwlock_unlock(&g_lock);
  tl_model = m;
  tl_plugin = p;
  tl_gen = gen;
  return p;
}

/* Caller holds g_lock (read or write). */
static const mmc_plugin* lookup(const mjModel* m) {
  for (mmc_plugin* p = g_head; p; p = p->next)
    if (p->m == m) return p;
  return NULL;
}

static mjtNum cb_gain(const mjModel* m, const mjData* d, int id) {
  mjtNum g = 0;
  const mmc_plugin* p = find(m);
  if (p && p->kind[id] == KIND_ROTOR) {
    /* force = gain * act = thrust_scale b_f Omega^2 (the drag moment follows through the gear) */
    g = p->thrust_scale * p->rotor.b_f_kg_m * d->act[id - p->nstateless];
  }
  return g; /* servos: the force is all bias */
}

static mjtNum cb_bias(const mjModel* m, const mjData* d, int id) {
  mjtNum f = 0;
  const mmc_plugin* p = find(m);
  if (p && p->kind[id] >= KIND_SERVO) {
    /* joint transmission with gear 1: length = slide displacement, velocity = its rate;
     * d->ctrl is the raw reference (the law clamps it to +-dl itself) */
    if (p->servo.pid)
      f = mmc_servo_force_law(&p->servo, d->ctrl[id], d->actuator_length[id], d->actuator_velocity[id],
                              d->userdata[p->kind[id] - KIND_SERVO] + d->userdata[4 + p->kind[id] - KIND_SERVO]);
    else
      f = mmc_servo_force(&p->servo, d->ctrl[id], d->actuator_length[id], d->actuator_velocity[id]);
  }
  return f;
}

/* Only the rotors of a model with the engine dynamics on have user dynamics (mmc_model_engine_hold):
 * MuJoCo holds their speed, the engine law (mmc_rotor.h) writes it. */
static mjtNum cb_dyn(const mjModel* m, const mjData* d, int id) {
  (void)m;
  (void)d;
  (void)id;
  return 0;
}

static void install_callbacks(void) {
  mjcb_act_gain = cb_gain;
  mjcb_act_bias = cb_bias;
  mjcb_act_dyn = cb_dyn;
}

/* The parameters the callbacks use must be the ones mmc_model_apply wrote into the model. */
static int check_applied(const mjModel* m, const mmc_params* p, char* err, size_t errsz) {
  static const char* used[] = {"b_f", "b_m", "T_r", "omega_max", "omega_mm", "zeta_mm", "m",
                               "c_d", "r", "servo_torque_max", "servo_speed_max", "dl", "thrust_scale",
                               "servo_law", "servo_Kp", "servo_Ki", "servo_Kd", "servo_i_max"};
  for (size_t i = 0; i < sizeof(used) / sizeof(used[0]); i++) {
    int id = mj_name2id(m, mjOBJ_NUMERIC, used[i]);
    int k = mmc_param_find(used[i]);
    if (id < 0 || k < 0) {
      snprintf(err, errsz, "mmc_plugin_attach: model lacks numeric '%s'", used[i]);
      return -1;
    }
    double vm = m->numeric_data[m->numeric_adr[id]], vp = mmc_param_get(p, k);
    if (vm != vp) {
      snprintf(err, errsz,
               "mmc_plugin_attach: parameter %s is %g in the model but %g in the parameter set "
               "(call mmc_model_apply with the same parameters first)",
               used[i], vm, vp);
      return -1;
    }
  }
  return 0;
}

mmc_plugin* mmc_plugin_attach(const mjModel* m, const mmc_params* p, char* err, size_t errsz) {
  mmc_vehicle v;
  if (mmc_vehicle_find(m, &v, err, errsz) != 0) return NULL;
  if (check_applied(m, p, err, errsz) != 0) return NULL;
  pthread_once(&g_once, install_callbacks);

  mmc_plugin* pl = calloc(1, sizeof(*pl));
  unsigned char* kind = calloc((size_t)(m->nu > 0 ? m->nu : 1), 1);
  if (!pl || !kind) {
    free(pl);
    free(kind);
    snprintf(err, errsz, "mmc_plugin_attach: out of memory");
    return NULL;
  }
  pl->m = m;
  pl->kind = kind;
  pl->nstateless = m->nu - m->na;
  mmc_rotor_cfg_from_params(p, &pl->rotor);
  mmc_servo_cfg_from_params(p, &pl->servo);
  pl->thrust_scale = p->thrust_scale;
  for (int j = 0; j < 4; j++) {
    kind[v.act_rotor[j]] = KIND_ROTOR;
    kind[v.act_servo[j]] = (unsigned char)(KIND_SERVO + j);
  }

  pthread_rwlock_wrlock(&g_lock);
  int dup = lookup(m) != NULL;
  if (!dup) {
    pl->next = g_head;
    g_head = pl;
    atomic_fetch_add_explicit(&g_gen, 1u, memory_order_release);
  }
  pthread_rwlock_unlock(&g_lock);
  if (dup) {
    free(kind);
    free(pl);
    snprintf(err, errsz, "mmc_plugin_attach: this model is already attached (detach it first)");
    return NULL;
  }
  return pl;
}

void mmc_plugin_detach(mmc_plugin* plugin) {
  if (!plugin) return;
  pthread_rwlock_wrlock(&g_lock);
  for (mmc_plugin** pp = &g_head; *pp; pp = &(*pp)->next) {
    if (*pp == plugin) {
      *pp = plugin->next;
      atomic_fetch_add_explicit(&g_gen, 1u, memory_order_release);
      break;
    }
  }
  pthread_rwlock_unlock(&g_lock);
  free(plugin->kind);
  free(plugin);
}
