#define _GNU_SOURCE /* fopencookie */
#include "mmc_fs.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mmc_outdir.h"

/* Names tried for a temporary before giving up: .NAME.incomplete-PID, then -2 .. -k_tmp_tries. */
enum { k_tmp_tries = 100 };

static void set_err(char* err, size_t errsz, const char* what, const char* path, int e) {
  if (err && errsz) snprintf(err, errsz, "%s '%s': %s", what, path, strerror(e));
}

int mmc_fs_path(char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int k = n ? vsnprintf(buf, n, fmt, ap) : -1;
  va_end(ap);
  if (k < 0 || (size_t)k >= n) {
    errno = ENAMETOOLONG;
    return -1;
  }
  return 0;
}

int mmc_fs_dir_fits(const char* dir, size_t extra, const char* what, char* err, size_t errsz) {
  size_t n = dir ? strlen(dir) : 0;
  if (n + extra < MMC_FS_DIR_MAX) return 0;
  if (err && errsz)
    snprintf(err, errsz,
             "%s '%.48s...': path too long (%zu bytes; at most %d here, so that the paths of the files written "
             "there fit in %d)",
             what, dir, n + extra, MMC_FS_DIR_MAX - 1 - (int)extra, MMC_FS_PATH_MAX - 1);
  errno = ENAMETOOLONG;
  return -1;
}

int mmc_fs_mkdir_p(const char* dir) {
  char buf[4096];
  size_t n = dir ? strlen(dir) : 0;
  if (n == 0 || n >= sizeof buf) {
    errno = n == 0 ? ENOENT : ENAMETOOLONG;
    return -1;
  }
  memcpy(buf, dir, n + 1);
  for (size_t i = 1; i <= n; i++) {
    if (buf[i] == '/' || buf[i] == '\0') {
      char keep = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
      buf[i] = keep;
    }
  }
  struct stat st;
  if (stat(dir, &st) != 0) return -1;
  if (!S_ISDIR(st.st_mode)) {
    errno = ENOTDIR;
    return -1;
  }
  return 0;
}

int mmc_fs_is_real_dir(const char* path) {
  struct stat st;
  return path && lstat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The stream's write function: everything through write(2), errno and the byte count kept. */
static ssize_t cookie_write(void* c, const char* buf, size_t n) {
  mmc_fs_file* a = c;
  size_t done = 0;
  while (done < n && !a->err) {
    ssize_t k = write(a->fd, buf + done, n - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      a->err = k < 0 ? errno : EIO;
      break;
    }
    done += (size_t)k;
    a->written += k;
  }
  return (ssize_t)done; /* short (0 on error): the stream marks its error */
}

/* The temporary of a->path, created exclusively and never through a link.  0, or -1 with errno. */
static int create_tmp(mmc_fs_file* a) {
  const char* slash = strrchr(a->path, '/');
  int dlen = slash ? (int)(slash - a->path + 1) : 0;
  const char* base = slash ? slash + 1 : a->path;
  for (int k = 1; k <= k_tmp_tries; k++) {
    char suffix[24] = "";
    if (k > 1) snprintf(suffix, sizeof suffix, "-%d", k);
    if (mmc_fs_path(a->tmp, sizeof a->tmp, "%.*s.%s.incomplete-%ld%s", dlen, a->path, base, (long)getpid(), suffix))
      return -1;
    a->fd = open(a->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (a->fd >= 0) {
      a->is_open = 1;
      return 0;
    }
    if (errno != EEXIST) return -1;
  }
  errno = EEXIST;
  return -1;
}

int mmc_fs_open_fd(mmc_fs_file* a, const char* path, char* err, size_t errsz) {
  memset(a, 0, sizeof *a);
  a->fd = -1;
  if (!path || !path[0] || mmc_fs_path(a->path, sizeof a->path, "%s", path) != 0) {
    if (err && errsz) snprintf(err, errsz, "cannot write '%.64s...': path too long (at most %d bytes)", path ? path : "",
                               MMC_FS_PATH_MAX - 1);
    a->path[0] = a->tmp[0] = '\0';
    return -1;
  }
  if (create_tmp(a) != 0) {
    int e = errno;
    if (e == ENAMETOOLONG && err && errsz)
      snprintf(err, errsz, "cannot write '%s': path too long for its temporary (at most %d bytes)", path,
               MMC_FS_PATH_MAX - 1);
    else
      set_err(err, errsz, "cannot write", path, e); /* the final name: the temporary is ours to know */
    a->fd = -1;
    a->tmp[0] = '\0';
    errno = e;
    return -1;
  }
  return 0;
}

FILE* mmc_fs_open(mmc_fs_file* a, const char* path, char* err, size_t errsz) {
  if (mmc_fs_open_fd(a, path, err, errsz) != 0) return NULL;
  cookie_io_functions_t io = {.read = NULL, .write = cookie_write, .seek = NULL, .close = NULL};
  a->f = fopencookie(a, "w", io);
  if (!a->f) {
    set_err(err, errsz, "cannot write", a->tmp, errno);
    close(a->fd);
    unlink(a->tmp);
    a->fd = -1;
    a->is_open = 0;
  }
  return a->f;
}

void mmc_fs_write_error(const mmc_fs_file* a, char* err, size_t errsz) {
  if (err && errsz)
    snprintf(err, errsz, "error writing '%s': %s (after %lld bytes; the incomplete file was removed)", a->path,
             strerror(a->err ? a->err : EIO), a->written);
}

/* Flush and close the stream and the descriptor; 0, or -1 with a->err set. */
static int close_all(mmc_fs_file* a) {
  int bad = 0;
  if (a->f) {
    bad |= fflush(a->f) != 0;
    bad |= ferror(a->f) != 0;
    fclose(a->f); /* the cookie has no close: the descriptor is ours */
    a->f = NULL;
  }
  if (close(a->fd) != 0 && !a->err) a->err = errno;
  a->fd = -1;
  a->is_open = 0;
  if (bad && !a->err) a->err = EIO;
  return a->err ? -1 : 0;
}

int mmc_fs_commit(mmc_fs_file* a, char* err, size_t errsz) {
  if (!a->is_open) {
    if (err && errsz) snprintf(err, errsz, "cannot write '%s': not open", a->path);
    return -1;
  }
  if (close_all(a) != 0) {
    mmc_fs_write_error(a, err, errsz);
    unlink(a->tmp);
    return -1;
  }
  if (rename(a->tmp, a->path) != 0) {
    if (err && errsz) snprintf(err, errsz, "cannot rename '%s' to '%s': %s", a->tmp, a->path, strerror(errno));
    unlink(a->tmp);
    return -1;
  }
  mmc_outdir_record(a->path); /* the file this process wrote (util/mmc_outdir.h) */
  return 0;
}

void mmc_fs_abort(mmc_fs_file* a) {
  if (!a->is_open) return;
  int keep = a->err;
  close_all(a);
  a->err = keep;
  unlink(a->tmp);
}

int mmc_fs_write_file(const char* path, const char* data, size_t len, char* err, size_t errsz) {
  mmc_fs_file a;
  if (mmc_fs_open_fd(&a, path, err, errsz) != 0) return -1;
  size_t done = 0;
  while (done < len && !a.err) {
    ssize_t k = write(a.fd, data + done, len - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) a.err = k < 0 ? errno : EIO;
    else done += (size_t)k, a.written += k;
  }
  if (a.err) {
    mmc_fs_abort(&a);
    mmc_fs_write_error(&a, err, errsz);
    return -1;
  }
  return mmc_fs_commit(&a, err, errsz);
}

int mmc_fs_exists(const char* path) {
  struct stat st;
  return path && lstat(path, &st) == 0;
}

void mmc_fs_first_missing(const char* path, char* buf, size_t bufsz) {
  if (!bufsz) return;
  buf[0] = '\0';
  if (!path || !path[0] || mmc_fs_exists(path)) return;
  size_t n = strlen(path);
  if (n >= bufsz) return;
  memcpy(buf, path, n + 1);
  for (size_t i = 1; i < n; i++) {
    if (buf[i] != '/') continue;
    buf[i] = '\0';
    if (!mmc_fs_exists(buf)) return; /* buf is the first missing prefix */
    buf[i] = '/';
  }
}

int mmc_fs_remove_tree_at(int dfd, const char* name) {
  struct stat st;
  if (fstatat(dfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return -1;
  if (!S_ISDIR(st.st_mode)) return unlinkat(dfd, name, 0);
  int fd = openat(dfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  DIR* d = fd >= 0 ? fdopendir(fd) : NULL;
  if (!d) {
    if (fd >= 0) close(fd);
    return -1;
  }
  struct dirent* e;
  int rc = 0;
  while (rc == 0 && (e = readdir(d))) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    rc = mmc_fs_remove_tree_at(dirfd(d), e->d_name);
  }
  closedir(d);
  return rc == 0 ? unlinkat(dfd, name, AT_REMOVEDIR) : -1;
}

int mmc_fs_remove_tree(const char* path) { return mmc_fs_remove_tree_at(AT_FDCWD, path); }

char* mmc_fs_read_text(const char* path, size_t* len) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  struct stat st; /* a directory opens, then reads as garbage */
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
    int e = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
    fclose(f);
    errno = e;
    return NULL;
  }
  char* s = malloc((size_t)st.st_size + 1);
  size_t got = s ? fread(s, 1, (size_t)st.st_size, f) : 0;
  int e = s ? (ferror(f) ? EIO : 0) : ENOMEM;
  fclose(f);
  if (!s || e) {
    free(s);
    errno = e;
    return NULL;
  }
  s[got] = '\0';
  if (len) *len = got;
  return s;
}
