/* The simulation loop allocates nothing per tick: the number of heap
 * allocations made by sim_run is the same for a run of 2 s and one of 6 s
 * (everything is allocated before the loop).  malloc and friends are
 * interposed on glibc's own entry points to count the calls. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "sim.h"
#include "test_exp.h"
#include "test_util.h"

extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void __libc_free(void*);

static long g_allocs = 0;

void* malloc(size_t n) {
  g_allocs++;
  return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
  g_allocs++;
  return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
  g_allocs++;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }

static sim_scenario sc;

static long allocs_for(double duration_s, const char* out_dir) {
  sc.duration_s = duration_s;
  sim sim;
  test_ctx t;
  mmc_err err;
  if (test_sim_open(&sim, &sc, NULL, 0, &t) != 0) { /* the model loaded, the run opened: before counting */
    fprintf(stderr, "%s\n", t.e.msg);
    return -1;
  }
  sim_result r;
  long before = g_allocs;
  int rc = sim_run(&sim, out_dir, &r, &err);
  long n = g_allocs - before;
  if (rc) fprintf(stderr, "%s\n", err.msg);
  CHECK(rc == 0 && !r.diverged);
  CHECK(r.n_rows == (size_t)(duration_s / 0.01 + 0.5) + 1); /* one row a tick, t = 0 included */
  sim_result_free(&r);
  sim_close(&sim);
  test_ctx_close(&t);
  return n;
}

int main(void) {
  char path[512];
  snprintf(path, sizeof path, "%s/scenarios/flight_steps.yaml", MMC_SOURCE_DIR);
  if (test_scenario(path, &sc) != 0) return 1;
  char dir[] = "/tmp/mmc_noalloc_testXXXXXX";
  if (!mkdtemp(dir)) return 1;
  /* 2 s: hover and the start of the first step; 6 s: the step and its settling */
  long a = allocs_for(2.0, NULL), b = allocs_for(6.0, NULL);
  printf("allocations in sim_run: %ld (2 s), %ld (6 s), no log\n", a, b);
  CHECK(a >= 0 && a == b);
  a = allocs_for(2.0, dir);
  b = allocs_for(6.0, dir);
  printf("allocations in sim_run: %ld (2 s), %ld (6 s), with the CSV log\n", a, b);
  CHECK(a >= 0 && a == b);
  char logp[600];
  snprintf(logp, sizeof logp, "%s/log.csv", dir);
  remove(logp);
  return TEST_SUMMARY();
}
