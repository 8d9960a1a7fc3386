/* mmc_fs: the file-system helpers every layer shares (C + POSIX; glibc's fopencookie).
 *
 * Results are never half-written: a file is written to a temporary beside its final place,
 * DIR/.NAME.incomplete-PID (a suffix -K when that name is taken), created with O_CREAT | O_EXCL |
 * O_NOFOLLOW: a name planted there (a symbolic link to a file elsewhere) is never followed nor
 * written through, and two processes or threads never share a temporary.  It is flushed, closed,
 * then renamed to PATH (rename is atomic within one file system and replaces a link at PATH, not
 * what it points to): a reader sees the old file or the whole new one, never a part.  On any failure
 * the temporary is removed and PATH is untouched.  A process killed outright (SIGKILL) leaves at
 * most its temporary, whose name says it is incomplete and which process wrote it
 * (util/mmc_outdir.h removes those of dead processes).
 *
 * Writes go through write(2) (a stdio stream over our own write function), so every error is
 * caught with its errno and the number of bytes that reached the file, and a test can make
 * write(2) fail (tests/reliability: an LD_PRELOAD shim).
 *
 * Paths: every path this program writes fits in MMC_FS_PATH_MAX bytes (NUL included); a path
 * that does not is refused ("path too long", errno ENAMETOOLONG), never truncated.
 *
 * Errors: functions with an err buffer fill it with a message naming the file and the system's
 * reason; the others set errno.  err may be NULL (errsz 0). */
#ifndef MMC_FS_H
#define MMC_FS_H

#include <stddef.h>
#include <stdio.h>

enum {
  MMC_FS_PATH_MAX = 1024, /* bytes of any output path, its NUL included */
  /* What an output directory leaves for the names of its files: the longest name written into one
   * (summary.shard-1000000-of-1000000.json, 37 bytes; .mmcsim-shard-...-of-....manifest, 43) with
   * the temporary's '/', leading '.' and ".incomplete-PID-K" (a 7-digit pid, K up to 3 digits):
   * 1 + 1 + 43 + 12 + 7 + 4 = 68, rounded up to 100. */
  MMC_FS_NAME_RESERVE = 100,
  MMC_FS_DIR_MAX = MMC_FS_PATH_MAX - MMC_FS_NAME_RESERVE /* bytes of an output directory, NUL included */
};

/* Build a path with printf's format into buf[0..n): 0, or -1 with errno ENAMETOOLONG (buf then holds
 * the truncated text, for a message only). */
int mmc_fs_path(char* buf, size_t n, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

/* 0 when an output directory dir (plus extra bytes of subdirectories below it) leaves room for its
 * files' paths (strlen(dir) + extra < MMC_FS_DIR_MAX), else -1 with err "path too long: ..." and
 * errno ENAMETOOLONG.  what names the option ("--out") in the message. */
int mmc_fs_dir_fits(const char* dir, size_t extra, const char* what, char* err, size_t errsz);

/* Create a directory and its parents (mkdir -p).  0, or -1 with errno set
 * (ENOTDIR when dir exists and is not a directory, ENAMETOOLONG when too long). */
int mmc_fs_mkdir_p(const char* dir);

/* 1 when path is a directory that is not a symbolic link (lstat), else 0. */
int mmc_fs_is_real_dir(const char* path);

/* A file being written atomically.  Caller-owned, and it must not move while open (its stream
 * writes through it); no allocation.  A zeroed struct is a closed one. */
typedef struct mmc_fs_file {
  FILE* f;                     /* the open temporary (mmc_fs_open); NULL when not open */
  int fd;                      /* its descriptor (valid while is_open) */
  int is_open;                 /* 1 from a successful open to commit / abort; 0 in a zeroed struct */
  char path[MMC_FS_PATH_MAX];  /* the final path */
  char tmp[MMC_FS_PATH_MAX];   /* the temporary: DIR/.NAME.incomplete-PID[-K] */
  long long written;           /* bytes that reached the temporary */
  int err;                     /* errno of the first failed write, 0 while none */
} mmc_fs_file;

/* Create the temporary of path and return a stream on it (NULL with err on failure); write to it
 * with stdio; mmc_fs_commit flushes, closes and renames it to PATH (0, or -1 with err naming PATH,
 * the reason and the bytes written; the temporary removed); mmc_fs_abort closes and removes the
 * temporary (after a failed or interrupted job; safe twice, after commit, and after a failed
 * open). */
FILE* mmc_fs_open(mmc_fs_file* a, const char* path, char* err, size_t errsz);

/* The same with a descriptor only (a->f stays NULL), for output a child process writes (its
 * stdout redirected); commit renames it into place. */
int mmc_fs_open_fd(mmc_fs_file* a, const char* path, char* err, size_t errsz);

int mmc_fs_commit(mmc_fs_file* a, char* err, size_t errsz);
void mmc_fs_abort(mmc_fs_file* a);

/* The message of a failed write of a (its errno, or EIO when unknown): "error writing 'PATH': REASON
 * (after N bytes; the incomplete file was removed)". */
void mmc_fs_write_error(const mmc_fs_file* a, char* err, size_t errsz);

/* Write len bytes of data to path through a temporary and a rename.  Returns 0, or -1 with err
 * naming the file and the system's reason. */
int mmc_fs_write_file(const char* path, const char* data, size_t len, char* err, size_t errsz);

/* The whole regular file at path, NUL-terminated, malloc'd (the caller frees it); *len (when not
 * NULL) gets its length.  NULL with errno set when it cannot be read whole (EISDIR for a directory,
 * EINVAL for another kind of file that is not a regular one). */
char* mmc_fs_read_text(const char* path, size_t* len);

/* 1 if path exists (any kind of file, a dangling symbolic link too), else 0. */
int mmc_fs_exists(const char* path);

/* The shortest prefix of path (cut at a '/') that does not exist yet, i.e. the
 * top of what creating path would add, into buf; "" when path exists or is NULL
 * or empty (or does not fit). */
void mmc_fs_first_missing(const char* path, char* buf, size_t bufsz);

/* Remove path and, for a directory, everything below it (symbolic links are
 * removed, not followed).  For cleaning up what a failed command created
 * itself: a run that fails on bad input leaves no partial output behind.
 * Returns 0, or -1 (errno set) at the first failure. */
int mmc_fs_remove_tree(const char* path);

/* The same below an open directory dfd: name (one component, no '/') and what is below it, without
 * following a symbolic link anywhere.  0, or -1 with errno. */
int mmc_fs_remove_tree_at(int dfd, const char* name);

#endif
