/* Concurrency: models stepped in threads of one process give the same
 * logs, byte for byte, as each run alone.  Three jobs: the free-flight model
 * with its own parameters, the same XML with others where the plugin's
 * callbacks read their model's own data (b_f: rotor thrust; omega_mm, zeta_mm:
 * the mass servo law; T_r: the rotor filter), and the gimbal testbed (another
 * model, hinges, friction); each with seeded sensor noise.  A callback that
 * dispatched to another model's data, or any state shared between threads (the
 * noise generator's too), changes a log.  Deterministic simulation: no
 * tolerance, the bytes must match.  Three rounds, so that the threads
 * interleave differently. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exp_flight.h"
#include "sim.h"
#include "test_exp.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_threads_XXXXXX";
static sim_scenario g_sc, g_sc_gimbal;

typedef struct job {
  const sim_scenario* sc;
  const char* const* sets;
  int n_sets;
  char out[600];
  sim_summary* sum;
  int rc;
  mmc_err err;
} job;

static void* fly(void* arg) {
  job* j = arg;
  j->rc = exp_fly(j->sc, j->sets, j->n_sets, j->out, j->sum, &j->err);
  return NULL;
}

/* 1 same bytes, 0 different, -1 unreadable */
static int compare(const char* dir1, const char* dir2) {
  char p1[700], p2[700];
  snprintf(p1, sizeof p1, "%s/log.csv", dir1);
  snprintf(p2, sizeof p2, "%s/log.csv", dir2);
  size_t l1 = 0, l2 = 0;
  char* a = test_slurp_len(p1, &l1);
  char* b = test_slurp_len(p2, &l2);
  int r = (!a || !b || !l1 || !l2) ? -1 : (l1 == l2 && memcmp(a, b, l1) == 0);
  free(a);
  free(b);
  return r;
}

int main(void) {
  if (!mkdtemp(g_dir)) return 2;
  char scen[512];
  snprintf(scen, sizeof scen, "%s/tests/data/determinism.yaml", MMC_SOURCE_DIR);
  CHECK(test_scenario(scen, &g_sc) == 0); /* prints the error */
  snprintf(scen, sizeof scen, "%s/tests/data/threads_gimbal.yaml", MMC_SOURCE_DIR);
  CHECK(test_scenario(scen, &g_sc_gimbal) == 0);
  static const char* const sets_b[] = {"b_f=5.2e-4", "omega_mm=12", "zeta_mm=0.6", "T_r=0.1"};
  enum { k_jobs = 3 };
  sim_summary* sum[k_jobs];
  for (int i = 0; i < k_jobs; i++)
    if (!(sum[i] = malloc(sizeof(sim_summary)))) return 2;

  job alone[k_jobs] = {{.sc = &g_sc, .sets = NULL, .n_sets = 0},
                       {.sc = &g_sc, .sets = sets_b, .n_sets = 4},
                       {.sc = &g_sc_gimbal, .sets = NULL, .n_sets = 0}};
  for (int i = 0; i < k_jobs; i++) {
    snprintf(alone[i].out, sizeof alone[i].out, "%s/alone_%c", g_dir, 'a' + i);
    alone[i].sum = sum[i];
    fly(&alone[i]);
    CHECK(alone[i].rc == 0 && !sum[i]->diverged);
    if (alone[i].rc) fprintf(stderr, "%s\n", alone[i].err.msg);
  }
  CHECK(compare(alone[0].out, alone[1].out) == 0); /* the two parameter sets really differ */

  for (int round = 0; round < 3; round++) {
    job j[k_jobs];
    pthread_t th[k_jobs];
    for (int i = 0; i < k_jobs; i++) {
      j[i] = alone[i];
      snprintf(j[i].out, sizeof j[i].out, "%s/thread_%d_%c", g_dir, round, 'a' + i);
      CHECK(pthread_create(&th[i], NULL, fly, &j[i]) == 0);
    }
    for (int i = 0; i < k_jobs; i++) pthread_join(th[i], NULL);
    for (int i = 0; i < k_jobs; i++) {
      CHECK(j[i].rc == 0);
      if (j[i].rc) fprintf(stderr, "%s\n", j[i].err.msg);
      CHECK(compare(alone[i].out, j[i].out) == 1);
    }
  }
  for (int i = 0; i < k_jobs; i++) free(sum[i]);
  if (test_failures == 0) {
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", g_dir);
  }
  return TEST_SUMMARY();
}
