#include "mmc_outdir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "mmc_fs.h"

enum { k_alias_max = 4, k_tag_max = 48, k_lock_tries = 16 };

/* A list of entries "f REL" (a file) or "d REL" (a directory tree), REL relative to the directory. */
typedef struct entry_list {
  char** v;
  size_t n, cap;
} entry_list;

typedef struct outdir {
  char alias[k_alias_max][MMC_FS_PATH_MAX]; /* its spellings, trailing '/' removed */
  int n_alias;
  char tag[k_tag_max];
  dev_t dev;
  ino_t ino;
  int lock_fd;
  int refs;
  entry_list prev, cur; /* the previous manifest's entries; what this process wrote */
} outdir;

static pthread_mutex_t g_lock = PTHREAD_MUTEX_INITIALIZER;
static outdir* g_dirs[MMC_OUTDIR_MAX];
static int g_n;

/* ------------------------------------------------------------ entries */

static int list_add(entry_list* l, char type, const char* rel) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    char** v = realloc(l->v, cap * sizeof *v);
    if (!v) return -1;
    l->v = v;
    l->cap = cap;
  }
  size_t n = strlen(rel);
  char* s = malloc(n + 3);
  if (!s) return -1;
  s[0] = type;
  s[1] = ' ';
  memcpy(s + 2, rel, n + 1);
  l->v[l->n++] = s;
  return 0;
}

static void list_free(entry_list* l) {
  for (size_t i = 0; i < l->n; i++) free(l->v[i]);
  free(l->v);
  memset(l, 0, sizeof *l);
}

static int cmp_str(const void* a, const void* b) { return strcmp(*(char* const*)a, *(char* const*)b); }

/* Sorted, each entry once. */
static void list_sort_unique(entry_list* l) {
  if (l->n < 2) return;
  qsort(l->v, l->n, sizeof *l->v, cmp_str);
  size_t k = 1;
  for (size_t i = 1; i < l->n; i++) {
    if (!strcmp(l->v[i], l->v[k - 1])) free(l->v[i]);
    else l->v[k++] = l->v[i];
  }
  l->n = k;
}

static int list_has(const entry_list* l, const char* s) {
  return l->n && bsearch(&s, l->v, l->n, sizeof *l->v, cmp_str) != NULL;
}

/* A relative path this module may remove: components that are neither empty, ".", ".." nor
 * (at the top) its own files. */
static int rel_ok(const char* rel) {
  if (!rel[0] || rel[0] == '/' || !strncmp(rel, ".mmcsim", 7) || strchr(rel, '\n')) return 0;
  for (const char* p = rel; *p;) {
    const char* q = strchr(p, '/');
    size_t n = q ? (size_t)(q - p) : strlen(p);
    if (n == 0 || (n == 1 && p[0] == '.') || (n == 2 && p[0] == '.' && p[1] == '.')) return 0;
    p += n + (q ? 1 : 0);
    if (q && !*p) return 0; /* a trailing '/' */
  }
  return 1;
}

/* 1 when entry e ("f a/b") lies below a directory entry of l ("d a"), or, e being a directory, an
 * entry of l lies below it. */
static int list_overlaps(const entry_list* l, const char* e) {
  size_t ne = strlen(e + 2);
  for (size_t i = 0; i < l->n; i++) {
    const char* x = l->v[i];
    size_t nx = strlen(x + 2);
    if (x[0] == 'd' && nx < ne && !strncmp(e + 2, x + 2, nx) && e[2 + nx] == '/') return 1;
    if (e[0] == 'd' && ne < nx && !strncmp(x + 2, e + 2, ne) && x[2 + ne] == '/') return 1;
  }
  return 0;
}

/* ------------------------------------------------------------ removal below the directory */

/* Remove rel below dir without following a link on the way (a directory entry: its tree). */
static void remove_below(const char* dir, const char* entry) {
  char rel[MMC_FS_PATH_MAX];
  if (mmc_fs_path(rel, sizeof rel, "%s", entry + 2) != 0 || !rel_ok(rel)) return;
  int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  char* p = rel;
  char* slash;
  while (fd >= 0 && (slash = strchr(p, '/'))) {
    *slash = '\0';
    int sub = openat(fd, p, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    close(fd);
    fd = sub;
    p = slash + 1;
  }
  if (fd < 0) return;
  struct stat st;
  if (fstatat(fd, p, &st, AT_SYMLINK_NOFOLLOW) == 0) { /* a folder entry: a real folder; a file: no folder */
    if (entry[0] == 'd' && S_ISDIR(st.st_mode)) mmc_fs_remove_tree_at(fd, p);
    else if (entry[0] == 'f' && !S_ISDIR(st.st_mode)) unlinkat(fd, p, 0);
  }
  close(fd);
}

/* Remove the entries of o->prev below prefix that o->cur does not have; they leave prev. */
static void prune_locked(outdir* o, const char* prefix) {
  list_sort_unique(&o->cur);
  size_t k = 0, np = strlen(prefix);
  for (size_t i = 0; i < o->prev.n; i++) {
    char* e = o->prev.v[i];
    if (strncmp(e + 2, prefix, np) || list_has(&o->cur, e) || list_overlaps(&o->cur, e)) {
      o->prev.v[k++] = e;
      continue;
    }
    remove_below(o->alias[0], e);
    free(e);
  }
  o->prev.n = k;
}

/* ------------------------------------------------------------ files of the directory */

static int own_path(const outdir* o, const char* kind, char* buf, size_t n) {
  return mmc_fs_path(buf, n, "%s/.mmcsim%s%s.%s", o->alias[0], o->tag[0] ? "-" : "", o->tag, kind);
}

/* The previous manifest into o->prev (none, unreadable or a link: empty). */
static void manifest_read(outdir* o) {
  char path[MMC_FS_PATH_MAX];
  if (own_path(o, "manifest", path, sizeof path) != 0) return;
  int fd = open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  FILE* f = fd >= 0 ? fdopen(fd, "r") : NULL;
  if (!f) {
    if (fd >= 0) close(fd);
    return;
  }
  char* line = NULL;
  size_t cap = 0;
  ssize_t len;
  while ((len = getline(&line, &cap, f)) >= 0) {
    if (len > 0 && line[len - 1] == '\n') line[--len] = '\0';
    if (len > 2 && (line[0] == 'f' || line[0] == 'd') && line[1] == ' ' && rel_ok(line + 2))
      list_add(&o->prev, line[0], line + 2);
  }
  free(line);
  fclose(f);
  list_sort_unique(&o->prev);
}

/* The manifest: the entries of l (none: no manifest). */
static void manifest_write(const outdir* o, const entry_list* l) {
  char path[MMC_FS_PATH_MAX];
  if (own_path(o, "manifest", path, sizeof path) != 0) return;
  if (l->n == 0) {
    unlink(path);
    return;
  }
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, path, NULL, 0);
  if (!f) return;
  fprintf(f, "# mmcsim: the files the last command wrote here; the next one removes those it does not write again\n");
  for (size_t i = 0; i < l->n; i++) fprintf(f, "%s\n", l->v[i]);
  mmc_fs_commit(&a, NULL, 0);
}

/* pid and command of the lock's holder, as its file says, into buf. */
static void lock_holder(int fd, char* buf, size_t n) {
  char text[1024];
  /* the holder writes its name just after taking the lock: give it up to 200 ms (a loaded machine) */
  for (int tries = 0; tries < 100; tries++) {
    ssize_t k = pread(fd, text, sizeof text - 1, 0);
    text[k > 0 ? k : 0] = '\0';
    const char* c = strstr(text, "\ncommand ");
    if (!strncmp(text, "pid ", 4) && c && strchr(c + 9, '\n')) break; /* whole */
    struct timespec ts = {0, 2000000};
    nanosleep(&ts, NULL);
  }
  long pid = 0;
  const char* cmd = strstr(text, "\ncommand ");
  char* end = cmd ? strchr(cmd + 9, '\n') : NULL;
  if (end) *end = '\0';
  if (sscanf(text, "pid %ld", &pid) == 1)
    snprintf(buf, n, "process %ld%s%s%s", pid, cmd ? " (" : "", cmd ? cmd + 9 : "", cmd ? ")" : "");
  else
    snprintf(buf, n, "another process");
}

/* Take the lock of o: 0 with o->lock_fd, or -1 with e. */
static int lock_take(outdir* o, const char* command, mmc_err* e) {
  char path[MMC_FS_PATH_MAX];
  if (own_path(o, "lock", path, sizeof path) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", o->alias[0]);
  for (int tries = 0; tries < k_lock_tries; tries++) {
    int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
      return mmc_err_set(e, MMC_ERR_IO, "cannot lock the output directory '%s' (%s): %s%s", o->alias[0], path,
                         strerror(errno), errno == ELOOP ? " (a symbolic link is never followed)" : "");
    struct stat fs, ps;
    if (fstat(fd, &fs) != 0 || !S_ISREG(fs.st_mode)) {
      close(fd);
      return mmc_err_set(e, MMC_ERR_IO, "cannot lock the output directory '%s': %s is not a regular file", o->alias[0],
                         path);
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      int err = errno;
      char who[1100];
      lock_holder(fd, who, sizeof who);
      close(fd);
      if (err == EWOULDBLOCK)
        return mmc_err_set(e, MMC_ERR_IO,
                           "output directory '%s' is in use by %s; wait for it to end or choose another directory",
                           o->alias[0], who);
      return mmc_err_set(e, MMC_ERR_IO, "cannot lock '%s': %s", path, strerror(err));
    }
    /* the holder before us may have removed the file it locked: ours must be the one at the path */
    if (lstat(path, &ps) == 0 && ps.st_dev == fs.st_dev && ps.st_ino == fs.st_ino) {
      char text[1100];
      int n = snprintf(text, sizeof text, "pid %ld\ncommand %.1000s\n", (long)getpid(), command ? command : "mmcsim");
      int told = ftruncate(fd, 0) == 0 && pwrite(fd, text, (size_t)n, 0) == n;
      (void)told; /* the lock holds without its text too (a refused process then names no one) */
      o->lock_fd = fd;
      return 0;
    }
    close(fd);
  }
  return mmc_err_set(e, MMC_ERR_IO, "cannot lock the output directory '%s': its lock file keeps changing", o->alias[0]);
}

/* ------------------------------------------------------------ the registry */

static void strip_slashes(char* s) {
  size_t n = strlen(s);
  while (n > 1 && s[n - 1] == '/') s[--n] = '\0';
}

/* An existing claim of (dev, ino, tag), or NULL. */
static outdir* find_claim(dev_t dev, ino_t ino, const char* tag) {
  for (int i = 0; i < g_n; i++)
    if (g_dirs[i]->dev == dev && g_dirs[i]->ino == ino && !strcmp(g_dirs[i]->tag, tag)) return g_dirs[i];
  return NULL;
}

static void add_alias(outdir* o, const char* dir) {
  for (int i = 0; i < o->n_alias; i++)
    if (!strcmp(o->alias[i], dir)) return;
  if (o->n_alias < k_alias_max) snprintf(o->alias[o->n_alias++], sizeof o->alias[0], "%s", dir);
}

int mmc_outdir_claim(const char* dir_in, const char* tag, const char* command, mmc_err* e) {
  char err[600], dir[MMC_FS_PATH_MAX];
  if (!tag) tag = "";
  if (mmc_fs_dir_fits(dir_in, 0, "output directory", err, sizeof err) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s", err);
  if (strlen(tag) >= k_tag_max) return mmc_err_set(e, MMC_ERR_INTERNAL, "output tag '%s' too long", tag);
  snprintf(dir, sizeof dir, "%s", dir_in);
  strip_slashes(dir);
  struct stat st;
  if (stat(dir, &st) != 0) return mmc_err_set(e, MMC_ERR_IO, "output directory '%s': %s", dir, strerror(errno));
  if (!S_ISDIR(st.st_mode)) return mmc_err_set(e, MMC_ERR_IO, "output directory '%s': not a directory", dir);
  pthread_mutex_lock(&g_lock);
  outdir* o = find_claim(st.st_dev, st.st_ino, tag);
  int rc = 0;
  if (o) {
    o->refs++;
    add_alias(o, dir);
  } else if (g_n == MMC_OUTDIR_MAX || !(o = calloc(1, sizeof *o))) {
    rc = mmc_err_set(e, MMC_ERR_NOMEM, "cannot claim the output directory '%s': too many", dir);
  } else {
    add_alias(o, dir);
    snprintf(o->tag, sizeof o->tag, "%s", tag);
    o->dev = st.st_dev;
    o->ino = st.st_ino;
    o->refs = 1;
    o->lock_fd = -1;
    if (lock_take(o, command, e) != 0) {
      free(o);
      rc = -1;
    } else {
      manifest_read(o);
      g_dirs[g_n++] = o;
    }
  }
  pthread_mutex_unlock(&g_lock);
  if (rc == 0) mmc_outdir_clean_incomplete(dir);
  return rc;
}

/* The claim whose spelling prefixes path the longest, and the relative rest; NULL when none. */
static outdir* claim_of(const char* path, const char** rel) {
  outdir* best = NULL;
  size_t best_n = 0;
  for (int i = 0; i < g_n; i++)
    for (int a = 0; a < g_dirs[i]->n_alias; a++) {
      const char* d = g_dirs[i]->alias[a];
      size_t n = strlen(d);
      if (n >= best_n && !strncmp(path, d, n) && (path[n] == '/' || (n == 1 && d[0] == '/'))) {
        best = g_dirs[i];
        best_n = n;
      }
    }
  if (best) {
    const char* r = path + best_n;
    while (*r == '/') r++;
    *rel = r;
  }
  return best;
}

static void record(const char* path, char type) {
  if (!path) return;
  const char* base = strrchr(path, '/');
  if (!strncmp(base ? base + 1 : path, ".mmcsim", 7)) return; /* its own lock and manifest (no lock taken: the
                                                                 manifest is written while holding it) */
  pthread_mutex_lock(&g_lock);
  const char* rel = NULL;
  outdir* o = claim_of(path, &rel);
  if (o && rel_ok(rel)) list_add(&o->cur, type, rel);
  pthread_mutex_unlock(&g_lock);
}

void mmc_outdir_record(const char* path) { record(path, 'f'); }
void mmc_outdir_record_dir(const char* path) { record(path, 'd'); }

void mmc_outdir_prune(const char* dir_in, const char* prefix) {
  char dir[MMC_FS_PATH_MAX];
  if (mmc_fs_path(dir, sizeof dir, "%s", dir_in) != 0) return;
  strip_slashes(dir);
  pthread_mutex_lock(&g_lock);
  for (int i = 0; i < g_n; i++)
    for (int a = 0; a < g_dirs[i]->n_alias; a++)
      if (!strcmp(g_dirs[i]->alias[a], dir)) {
        prune_locked(g_dirs[i], prefix ? prefix : "");
        a = g_dirs[i]->n_alias;
      }
  pthread_mutex_unlock(&g_lock);
}

/* The end of one claim. */
static void release_one(outdir* o, int ok) {
  struct stat fs, ps;
  char lock[MMC_FS_PATH_MAX];
  int gone = fstat(o->lock_fd, &fs) != 0 || fs.st_nlink == 0; /* the directory was removed meanwhile */
  if (!gone) {
    if (ok) {
      prune_locked(o, "");
      manifest_write(o, &o->cur);
    } else {
      for (size_t i = 0; i < o->prev.n; i++) list_add(&o->cur, o->prev.v[i][0], o->prev.v[i] + 2);
      list_sort_unique(&o->cur);
      manifest_write(o, &o->cur);
    }
    if (own_path(o, "lock", lock, sizeof lock) == 0 && lstat(lock, &ps) == 0 && ps.st_dev == fs.st_dev &&
        ps.st_ino == fs.st_ino)
      unlink(lock); /* still holding it: a process waiting for it sees the file gone and retries */
  }
  close(o->lock_fd);
  list_free(&o->prev);
  list_free(&o->cur);
  free(o);
}

void mmc_outdir_release_all(int ok) {
  pthread_mutex_lock(&g_lock);
  for (int i = g_n - 1; i >= 0; i--) release_one(g_dirs[i], ok);
  g_n = 0;
  pthread_mutex_unlock(&g_lock);
}

/* The pid of an incomplete temporary's name ".NAME.incomplete-PID[-K...]", or 0. */
static long incomplete_pid(const char* name) {
  if (name[0] != '.') return 0;
  const char* p = strstr(name, ".incomplete-");
  const char* last = NULL;
  for (; p; p = strstr(p + 1, ".incomplete-")) last = p;
  if (!last) return 0;
  char* end;
  long pid = strtol(last + 12, &end, 10);
  return pid > 0 && (*end == '\0' || *end == '-') ? pid : 0;
}

void mmc_outdir_clean_incomplete(const char* dir) {
  DIR* d = opendir(dir);
  if (!d) return;
  struct dirent* de;
  while ((de = readdir(d))) {
    long pid = incomplete_pid(de->d_name);
    if (pid > 0 && pid != (long)getpid() && kill((pid_t)pid, 0) != 0 && errno == ESRCH)
      unlinkat(dirfd(d), de->d_name, 0);
  }
  closedir(d);
}
