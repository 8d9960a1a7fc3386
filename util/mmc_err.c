#include "mmc_err.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void mmc_err_clear(mmc_err* e) {
  if (!e) return;
  e->code = MMC_OK;
  e->signal = 0;
  e->msg[0] = '\0';
}

int mmc_err_set(mmc_err* e, mmc_status code, const char* fmt, ...) {
  if (!e) return -1;
  char msg[MMC_ERR_MSG_MAX]; /* fmt's arguments may be e->msg itself */
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  memcpy(e->msg, msg, sizeof msg);
  e->code = code;
  return -1;
}

int mmc_err_prefix(mmc_err* e, const char* fmt, ...) {
  if (!e) return -1;
  char msg[MMC_ERR_MSG_MAX];
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  size_t len = n < 0 ? 0 : (size_t)n < sizeof msg ? (size_t)n : sizeof msg - 1;
  for (const char* s = ": "; *s && len + 1 < sizeof msg; s++) msg[len++] = *s;
  for (const char* s = e->msg; *s && len + 1 < sizeof msg; s++) msg[len++] = *s; /* truncated when full */
  msg[len] = '\0';
  memcpy(e->msg, msg, sizeof msg);
  return -1;
}

void mmc_err_text(char* err, size_t errsz, const char* fmt, ...) {
  if (!err || !errsz) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errsz, fmt, ap);
  va_end(ap);
}

const char* mmc_status_name(mmc_status code) {
  static const char* const k_names[MMC_STATUS_COUNT] = {"ok",          "input", "io",      "nomem", "diverged",
                                                        "interrupted", "tool",  "internal"};
  return code >= 0 && code < MMC_STATUS_COUNT ? k_names[code] : "?";
}

const char* mmc_err_reason(int errnum) {
  if (errnum == ELOOP) return "a loop of symbolic links (a link that leads back to itself)";
  if (errnum == ENOSPC) return "no space left on device";
  return strerror(errnum);
}
