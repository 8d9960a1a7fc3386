#include "mmc_fs.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void set_err(char* err, size_t errsz, const char* what, const char* path, int e) {
  if (err && errsz) snprintf(err, errsz, "%s '%s': %s", what, path, strerror(e));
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

FILE* mmc_fs_open_tmp(mmc_fs_file* a, const char* path, const char* tmp, char* err, size_t errsz) {
  memset(a, 0, sizeof *a);
  if ((size_t)snprintf(a->path, sizeof a->path, "%s", path) >= sizeof a->path ||
      (size_t)snprintf(a->tmp, sizeof a->tmp, "%s", tmp) >= sizeof a->tmp) {
    if (err && errsz) snprintf(err, errsz, "cannot write '%s': path too long", path);
    a->path[0] = a->tmp[0] = '\0';
    return NULL;
  }
  a->f = fopen(a->tmp, "wb");
  if (!a->f) set_err(err, errsz, "cannot write", a->tmp, errno);
  return a->f;
}

FILE* mmc_fs_open(mmc_fs_file* a, const char* path, char* err, size_t errsz) {
  char tmp[sizeof a->tmp];
  if ((size_t)snprintf(tmp, sizeof tmp, "%s.tmp", path) >= sizeof tmp) {
    memset(a, 0, sizeof *a);
    if (err && errsz) snprintf(err, errsz, "cannot write '%s': path too long", path);
    return NULL;
  }
  return mmc_fs_open_tmp(a, path, tmp, err, errsz);
}

int mmc_fs_commit(mmc_fs_file* a, char* err, size_t errsz) {
  if (!a->f) {
    if (err && errsz) snprintf(err, errsz, "cannot write '%s': not open", a->path);
    return -1;
  }
  errno = 0;
  int bad = ferror(a->f) != 0;
  bad |= fflush(a->f) != 0;
  int e = errno;
  bad |= fclose(a->f) != 0;
  if (!e) e = errno;
  a->f = NULL;
  if (bad) {
    set_err(err, errsz, "error writing", a->tmp, e ? e : EIO);
    remove(a->tmp);
    return -1;
  }
  if (rename(a->tmp, a->path) != 0) {
    if (err && errsz) snprintf(err, errsz, "cannot rename '%s' to '%s': %s", a->tmp, a->path, strerror(errno));
    remove(a->tmp);
    return -1;
  }
  return 0;
}

void mmc_fs_abort(mmc_fs_file* a) {
  if (!a->f) return;
  fclose(a->f);
  a->f = NULL;
  remove(a->tmp);
}

int mmc_fs_write_file(const char* path, const char* data, size_t len, char* err, size_t errsz) {
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, err, errsz);
  if (!f) return -1;
  errno = 0;
  if (len && fwrite(data, 1, len, f) != len) {
    set_err(err, errsz, "error writing", a.tmp, errno ? errno : EIO);
    mmc_fs_abort(&a);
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

int mmc_fs_remove_tree(const char* path) {
  struct stat st;
  if (lstat(path, &st) != 0) return -1;
  if (S_ISDIR(st.st_mode)) {
    DIR* d = opendir(path);
    if (!d) return -1;
    struct dirent* e;
    int rc = 0;
    while (rc == 0 && (e = readdir(d))) {
      if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
      char sub[4096];
      if ((size_t)snprintf(sub, sizeof sub, "%s/%s", path, e->d_name) >= sizeof sub) {
        errno = ENAMETOOLONG;
        rc = -1;
      } else {
        rc = mmc_fs_remove_tree(sub);
      }
    }
    closedir(d);
    return rc == 0 ? rmdir(path) : -1;
  }
  return unlink(path);
}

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
