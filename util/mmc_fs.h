/* mmc_fs: the file-system helpers every layer shares (pure C + POSIX).
 *
 * Results are never half-written: a file is written to "PATH.tmp" beside its
 * final place (or to a temporary the caller names), flushed, closed, then
 * renamed to PATH (rename is atomic within one file system): a reader sees the
 * old file or the whole new one, never a part; on any failure the temporary is
 * removed and PATH is untouched.
 *
 * Errors: functions with an err buffer fill it with a message naming the file
 * and the system's reason; the others set errno.  err may be NULL (errsz 0).
 */
#ifndef MMC_FS_H
#define MMC_FS_H

#include <stddef.h>
#include <stdio.h>

/* Create a directory and its parents (mkdir -p).  0, or -1 with errno set
 * (ENOTDIR when dir exists and is not a directory, ENAMETOOLONG when too long). */
int mmc_fs_mkdir_p(const char* dir);

/* A file being written atomically.  Caller-owned; no allocation. */
typedef struct mmc_fs_file {
  FILE* f;         /* the open temporary; NULL when not open (after commit / abort) */
  char path[1100]; /* the final path */
  char tmp[1100];  /* the temporary, PATH.tmp unless named */
} mmc_fs_file;

/* Open PATH.tmp for writing and return its FILE (NULL with err on failure);
 * write to it with stdio; mmc_fs_commit flushes, closes and renames it to PATH
 * (0, or -1 with err, the temporary removed); mmc_fs_abort closes and removes
 * the temporary (after a failed or interrupted job; safe twice, after commit,
 * and after a failed open). */
FILE* mmc_fs_open(mmc_fs_file* a, const char* path, char* err, size_t errsz);

/* The same with the temporary's path given (e.g. a hidden "DIR/.log.csv.tmp"). */
FILE* mmc_fs_open_tmp(mmc_fs_file* a, const char* path, const char* tmp, char* err, size_t errsz);

int mmc_fs_commit(mmc_fs_file* a, char* err, size_t errsz);
void mmc_fs_abort(mmc_fs_file* a);

/* Write len bytes of data to path through path.tmp and a rename.  Returns 0, or
 * -1 with err naming the file and the system's reason. */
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

#endif
