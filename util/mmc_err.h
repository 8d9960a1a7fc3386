/* mmc_err: typed errors.  A failing function of the simulation, experiment,
 * sweep, report and library layers fills an mmc_err (a kind and a message) and
 * returns -1; the command line maps the kind alone to an exit code
 * (cli/cli.h: cli_exit_code), so no exit code depends on a message's words.
 *
 * The lower layers (params/, plugin/, analysis/, render/, util/mmc_fs) keep
 * MuJoCo's convention, a caller's char buffer (like mj_loadXML's error); the
 * layer above says what kind of failure it was when it passes the text on. */
#ifndef MMC_ERR_H
#define MMC_ERR_H

#include <stddef.h>

typedef enum mmc_status {
  MMC_OK = 0,
  MMC_ERR_INPUT,       /* bad input: scenario, sweep or model file, parameter, option, camera (exit 2) */
  MMC_ERR_IO,          /* a file or directory could not be read, written or renamed (exit 1) */
  MMC_ERR_NOMEM,       /* out of memory (exit 1) */
  MMC_ERR_DIVERGED,    /* the simulation left its physical bounds (exit 1) */
  MMC_ERR_INTERRUPTED, /* stopped by a signal (exit 128 + signal) */
  MMC_ERR_TOOL,        /* a tool the command needs failed or is missing (gnuplot, ffmpeg) (exit 1) */
  MMC_ERR_INTERNAL,    /* a broken invariant (exit 1) */
  MMC_STATUS_COUNT
} mmc_status;

enum { MMC_ERR_MSG_MAX = 1024 };

typedef struct mmc_err {
  mmc_status code;           /* MMC_OK until something fails */
  int signal;                /* MMC_ERR_INTERRUPTED: the signal number */
  char msg[MMC_ERR_MSG_MAX]; /* one line: what failed, naming the file, field and allowed range */
} mmc_err;

/* Clear e (code MMC_OK, empty message).  e may be NULL (then nothing is done). */
void mmc_err_clear(mmc_err* e);
/* Set the kind and the message (printf format); returns -1 for `return mmc_err_set(...)`.  e may be
 * NULL: nothing is recorded. */
int mmc_err_set(mmc_err* e, mmc_status code, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
/* Put "PREFIX: " in front of the message, keeping the kind; returns -1. */
int mmc_err_prefix(mmc_err* e, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
/* The lower layers' convention, a caller's buffer: the message (printf format) into err[0..errsz), NUL-
 * terminated and truncated to fit; nothing when err is NULL or errsz is 0. */
void mmc_err_text(char* err, size_t errsz, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
/* strerror(errnum) in the words a user needs where they differ: ELOOP is "a loop of symbolic links
 * (a link that leads back to itself)", ENOSPC "no space left on device". */
const char* mmc_err_reason(int errnum);
/* "input", "io", "nomem", "diverged", "interrupted", "tool", "internal" ("ok" for MMC_OK). */
const char* mmc_status_name(mmc_status code);

#endif
