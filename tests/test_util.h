/* Minimal test helpers shared by every test executable: each check prints what
 * failed with file and line; a test program exits non-zero if any check failed.
 * Every tolerance passed to CHECK_NEAR / CHECK_REL needs a comment at the call
 * site saying where it comes from (physics, the paper, numerical accuracy). */
#ifndef MMC_TEST_UTIL_H
#define MMC_TEST_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mmc_fs.h"

static int test_failures = 0;
static int test_checks = 0;

#define CHECK(cond)                                                          \
  do {                                                                       \
    test_checks++;                                                           \
    if (!(cond)) {                                                           \
      test_failures++;                                                       \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                        \
  } while (0)

/* CHECK_NEAR and CHECK_REL: a_, b_ and l_ (the limit) hold the arguments, evaluated once; ok is the
 * condition, diff and what the number (and its name) a failure prints against the limit. */
#define CHECK_CLOSE_(macro, sa, sb, a, b, lim, ok, diff, what)                                           \
  do {                                                                                                  \
    double a_ = (a), b_ = (b), l_ = (lim);                                                              \
    test_checks++;                                                                                      \
    if (!(ok)) {                                                                                        \
      test_failures++;                                                                                  \
      fprintf(stderr, "%s:%d: " macro " failed: %s = %.10g, %s = %.10g, " what " %.3g > %.3g\n", __FILE__, \
              __LINE__, sa, a_, sb, b_, diff, l_);                                                      \
    }                                                                                                   \
  } while (0)

/* |a - b| <= tol */
#define CHECK_NEAR(a, b, tol) \
  CHECK_CLOSE_("CHECK_NEAR", #a, #b, a, b, tol, fabs(a_ - b_) <= l_, fabs(a_ - b_), "|diff|")

/* |a - b| <= rel * |b| */
#define CHECK_REL(a, b, rel) \
  CHECK_CLOSE_("CHECK_REL", #a, #b, a, b, rel, fabs(a_ - b_) <= l_ * fabs(b_), fabs(a_ - b_) / fabs(b_), "rel diff")

/* The whole file at path, NUL-terminated, malloc'd (free it); NULL when it cannot be read whole
 * (util/mmc_fs.h's reader: every test links mmc_util). *len (when not NULL) gets its length. */
static inline char* test_slurp_len(const char* path, size_t* len) { return mmc_fs_read_text(path, len); }

static inline char* test_slurp(const char* path) { return test_slurp_len(path, NULL); }

/* Write text as the file dir/name; a file the test cannot write ends it (exit 2). */
static inline void test_write_in(const char* dir, const char* name, const char* text) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  FILE* f = fopen(p, "w");
  if (!f) {
    perror(p);
    exit(2);
  }
  fputs(text, f);
  fclose(f);
}

/* Write dir/name: a scenario of kind on models/<model> for duration_s of 1 ms steps under the mmc
 * controller, then rest (its other fields and blocks); as test_write_in. */
static inline void test_write_scenario(const char* dir, const char* name, const char* kind, const char* model,
                                       double duration_s, const char* rest) {
  char text[4096];
  snprintf(text, sizeof text, "kind: %s\nmodel: %s/models/%s\nduration_s: %g\ntimestep_s: 0.001\ncontroller: mmc\n%s",
           kind, MMC_SOURCE_DIR, model, duration_s, rest);
  test_write_in(dir, name, text);
}

/* Call at the end of main.  A test that made no check fails: it tested nothing. */
#define TEST_SUMMARY()                                                                  \
  (printf("%s: %d checks, %d failed%s\n", __FILE__, test_checks, test_failures,        \
          test_checks ? "" : " (no check ran: a test that checks nothing fails)"),      \
   test_failures || !test_checks ? 1 : 0)

#endif
