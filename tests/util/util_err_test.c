/* util/mmc_err: typed errors, the message kept with its kind. */
#include <string.h>

#include "mmc_err.h"
#include "mmc_units.h"
#include "test_util.h"

int main(void) {
  mmc_err e;
  mmc_err_clear(&e);
  CHECK(e.code == MMC_OK && e.msg[0] == '\0');
  CHECK(mmc_err_set(&e, MMC_ERR_INPUT, "%s:%d: dl = %g is out of range", "a.yaml", 3, 0.5) == -1);
  CHECK(e.code == MMC_ERR_INPUT);
  CHECK(!strcmp(e.msg, "a.yaml:3: dl = 0.5 is out of range"));
  CHECK(mmc_err_prefix(&e, "sweep %s", "s.yaml") == -1);
  CHECK(e.code == MMC_ERR_INPUT); /* the kind is kept */
  CHECK(!strcmp(e.msg, "sweep s.yaml: a.yaml:3: dl = 0.5 is out of range"));
  /* the message may be an argument of its own replacement */
  mmc_err_set(&e, MMC_ERR_IO, "again: %s", e.msg);
  CHECK(e.code == MMC_ERR_IO && !strncmp(e.msg, "again: sweep s.yaml", 19));
  /* a long prefix or message is truncated, never overflows */
  char big[3000];
  memset(big, 'x', sizeof big - 1);
  big[sizeof big - 1] = '\0';
  mmc_err_set(&e, MMC_ERR_IO, "%s", big);
  CHECK(strlen(e.msg) == MMC_ERR_MSG_MAX - 1);
  mmc_err_prefix(&e, "%s", big);
  CHECK(strlen(e.msg) == MMC_ERR_MSG_MAX - 1);
  CHECK(mmc_err_set(NULL, MMC_ERR_IO, "ignored") == -1);
  /* the lower layers' buffer: formatted, truncated to fit, nothing without a buffer */
  char buf[8] = "";
  mmc_err_text(buf, sizeof buf, "%s %d", "frames:", 42);
  CHECK(!strcmp(buf, "frames:"));
  mmc_err_text(buf, 0, "%s", "untouched");
  mmc_err_text(NULL, 8, "%s", "ignored");
  CHECK(!strcmp(buf, "frames:"));
  CHECK(!strcmp(mmc_status_name(MMC_ERR_DIVERGED), "diverged"));
  CHECK(!strcmp(mmc_status_name(MMC_OK), "ok"));
  CHECK(!strcmp(mmc_status_name(MMC_STATUS_COUNT), "?"));
  /* units: one pi; degrees <-> radians exactly as the log converts them */
  CHECK(MMC_TWO_PI == 2.0 * MMC_PI);
  CHECK_NEAR(MMC_DEG_PER_RAD, 180.0 / MMC_PI, 1e-14); /* the literal is 180/pi to its last digit */
  CHECK(mmc_clamp(5.0, -1.0, 1.0) == 1.0 && mmc_clamp(-5.0, -1.0, 1.0) == -1.0 && mmc_clamp(0.5, -1.0, 1.0) == 0.5);
  return TEST_SUMMARY();
}
