/* mmc_outdir: an output directory owned by one process at a time, and the files it wrote there.
 *
 * Lock.  mmc_outdir_claim takes DIR/.mmcsim.lock (DIR/.mmcsim-TAG.lock for a tagged set of files,
 * a sweep's shard) with flock(LOCK_EX | LOCK_NB) and writes "pid PID" and "command CMD" into it.
 * While one process holds it, another claim of the same directory and tag is refused at once,
 * naming that process and its command (MMC_ERR_IO: the directory is busy, a run-time refusal; the
 * command line exits 1).  The lock ends with the process (the kernel drops it even after SIGKILL);
 * mmc_outdir_release_all removes the file.  The lock file is opened with O_NOFOLLOW: a symbolic
 * link planted at its name is refused, never followed.
 *
 * Stale files.  Every file mmc_fs_commit renames into place below a claimed directory is recorded
 * (mmc_outdir_record; a directory tree a child process wrote: mmc_outdir_record_dir).  At release
 * the list is written to DIR/.mmcsim.manifest (DIR/.mmcsim-TAG.manifest), and after a success
 * every entry of the previous manifest that this process did not write again is removed: a shorter
 * run into a frames directory leaves no frames of the longer one, a run of another kind no CSV of the
 * other.  After a failure nothing is removed and the manifest lists both runs' files (so the next
 * success removes them).  Files this program did not write (no manifest names them) are never
 * touched.  Entries are relative paths without "." or ".." components; removal walks them with
 * O_NOFOLLOW, so it never follows a link nor leaves DIR.
 *
 * Incomplete temporaries.  A claim removes DIR's ".NAME.incomplete-PID[-K]" files (util/mmc_fs.h)
 * whose process is no longer alive: what a killed run left.
 *
 * Process-wide (a signal-free registry behind a mutex): the directories one command writes; every
 * thread may record. */
#ifndef MMC_OUTDIR_H
#define MMC_OUTDIR_H

#include "mmc_err.h"

enum { MMC_OUTDIR_MAX = 8 }; /* directories claimed at once by one process */

/* Claim the existing directory dir (its tag: NULL or "" for the plain one) for this process; command
 * is written into the lock for a refused one to show.  Claiming a directory this process already
 * claimed with the same tag (by another spelling too, e.g. --frames DIR equal to --out DIR) shares
 * that claim.  0, or -1 with e: MMC_ERR_IO (in use, a lock that is a link, a directory not usable),
 * MMC_ERR_INPUT (path too long). */
int mmc_outdir_claim(const char* dir, const char* tag, const char* command, mmc_err* e);

/* A file at path was written (called by mmc_fs_commit; a file written otherwise, a gnuplot figure:
 * by its owner): recorded in the claimed directory its path is below (the longest spelling that
 * prefixes it); nothing when there is none. */
void mmc_outdir_record(const char* path);
/* The same for a directory tree written by a child process (a report's run): removed whole when
 * the next run does not write it again. */
void mmc_outdir_record_dir(const char* path);

/* Now, before the end: remove the previous manifest's entries below prefix (relative to dir, e.g.
 * "data/"; "" for all) of the claimed directory dir that this process has not written yet (a report,
 * before it draws figures from what is there). */
void mmc_outdir_prune(const char* dir, const char* prefix);

/* End every claim: manifests written, stale entries removed when ok, locks removed and released.
 * A directory removed meanwhile (a failed run cleaning up) is just let go. */
void mmc_outdir_release_all(int ok);

/* Remove dir's incomplete temporaries of processes no longer alive (also done by a claim). */
void mmc_outdir_clean_incomplete(const char* dir);

#endif
