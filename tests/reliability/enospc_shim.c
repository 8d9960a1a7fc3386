/* An LD_PRELOAD shim that makes the disk full for chosen files (tests/reliability/rel_enospc_test.c).
 *
 *   MMC_SHIM_MATCH=TEXT        the files it fails: regular files whose path (/proc/self/fd) holds TEXT
 *   MMC_SHIM_WRITE_AFTER=N     write(2) to those files succeeds for N bytes in all (the last one
 *                              short), then fails with ENOSPC
 *   MMC_SHIM_RENAME=TEXT       rename(2) onto a path that holds TEXT fails with ENOSPC
 *
 * mmcsim writes every output through write(2) (util/mmc_fs.h), so this is the disk filling up under
 * it, at any byte.  Everything else (stderr, other files) is written normally. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static long long g_used; /* bytes let through to matching files */

/* 1 when fd is a regular file whose path holds MMC_SHIM_MATCH. */
static int matches(int fd) {
  const char* m = getenv("MMC_SHIM_MATCH");
  struct stat st;
  if (!m || !m[0] || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  char link[64], path[PATH_MAX];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  ssize_t k = readlink(link, path, sizeof path - 1);
  if (k <= 0) return 0;
  path[k] = '\0';
  return strstr(path, m) != NULL;
}

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) *(void**)&real = dlsym(RTLD_NEXT, "write"); /* POSIX's way to a function pointer */
  if (n > 0 && matches(fd)) {
    const char* a = getenv("MMC_SHIM_WRITE_AFTER");
    long long limit = a ? atoll(a) : 0, left = limit - __atomic_load_n(&g_used, __ATOMIC_SEQ_CST);
    if (left <= 0) {
      errno = ENOSPC;
      return -1;
    }
    if ((long long)n > left) n = (size_t)left; /* a short write: the disk fills up within this one */
    ssize_t k = real(fd, buf, n);
    if (k > 0) __atomic_add_fetch(&g_used, (long long)k, __ATOMIC_SEQ_CST);
    return k;
  }
  return real(fd, buf, n);
}

int rename(const char* from, const char* to) {
  static int (*real)(const char*, const char*);
  if (!real) *(void**)&real = dlsym(RTLD_NEXT, "rename");
  const char* m = getenv("MMC_SHIM_RENAME");
  if (m && m[0] && to && strstr(to, m)) {
    errno = ENOSPC;
    return -1;
  }
  return real(from, to);
}
