/* mmc_fs (util/): a result file appears whole or not at all.
 *   - mmc_fs_write_file replaces an existing file with the new content, leaves no
 *     temporary, and on a path it cannot write fails with a message naming it
 *     and leaves the old file untouched;
 *   - mmc_fs_open/commit: nothing at PATH until commit, the temporary is
 *     DIR/.NAME.incomplete-PID (-2 when that name is taken: a link planted there
 *     is neither followed nor replaced); abort leaves neither PATH nor the temporary;
 *   - mmc_fs_mkdir_p: parents created, an existing directory accepted, a path
 *     through or onto a regular file refused with ENOTDIR;
 *   - mmc_fs_first_missing / mmc_fs_remove_tree: the top of what creating a
 *     path adds, and its removal (nothing else touched).
 * (The stop request, once here too, is tested by tests/sim/sim_stop_test.c.) */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "test_util.h"

static char g_dir[] = "/tmp/mmc_atomic_XXXXXX";

static int read_all(const char* path, char* buf, size_t n) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = '\0';
  fclose(f);
  return (int)k;
}

int main(void) {
  if (!mkdtemp(g_dir)) return 2;
  char p[600], tmp[700], buf[256], err[1024];
  snprintf(p, sizeof p, "%s/summary.json", g_dir);
  snprintf(tmp, sizeof tmp, "%s/.summary.json.incomplete-%ld", g_dir, (long)getpid());

  CHECK(mmc_fs_write_file(p, "{\"a\": 1}\n", 9, err, sizeof err) == 0);
  CHECK(read_all(p, buf, sizeof buf) == 9 && !strcmp(buf, "{\"a\": 1}\n"));
  CHECK(access(tmp, F_OK) != 0);
  CHECK(mmc_fs_write_file(p, "{\"b\": 22}\n", 10, err, sizeof err) == 0); /* replaces */
  CHECK(read_all(p, buf, sizeof buf) == 10 && !strcmp(buf, "{\"b\": 22}\n"));

  /* a path under a regular file cannot be written, even by root */
  char bad[700];
  snprintf(bad, sizeof bad, "%s/x.json", p);
  CHECK(mmc_fs_write_file(bad, "x", 1, err, sizeof err) == -1);
  CHECK(strstr(err, bad) != NULL && strstr(err, "Not a directory") != NULL);
  CHECK(read_all(p, buf, sizeof buf) == 10); /* the old file is untouched */

  /* piece by piece: invisible until commit */
  char q[600], qtmp[700];
  snprintf(q, sizeof q, "%s/cases.csv", g_dir);
  snprintf(qtmp, sizeof qtmp, "%s/.cases.csv.incomplete-%ld", g_dir, (long)getpid());
  mmc_fs_file a;
  FILE* f = mmc_fs_open(&a, q, err, sizeof err);
  CHECK(f != NULL);
  if (f) {
    fprintf(f, "case,value\n");
    fprintf(f, "0,1.5\n");
    CHECK(access(q, F_OK) != 0 && access(qtmp, F_OK) == 0);
    CHECK(mmc_fs_commit(&a, err, sizeof err) == 0);
    CHECK(read_all(q, buf, sizeof buf) == 17);
    CHECK(access(qtmp, F_OK) != 0);
    mmc_fs_abort(&a); /* after commit: nothing happens */
    CHECK(access(q, F_OK) == 0);
  }
  char r[600], rtmp[700];
  snprintf(r, sizeof r, "%s/aborted.csv", g_dir);
  snprintf(rtmp, sizeof rtmp, "%s/.aborted.csv.incomplete-%ld", g_dir, (long)getpid());
  f = mmc_fs_open(&a, r, err, sizeof err);
  CHECK(f != NULL);
  if (f) {
    fprintf(f, "half a line");
    mmc_fs_abort(&a);
    mmc_fs_abort(&a); /* twice: safe */
    CHECK(access(r, F_OK) != 0 && access(rtmp, F_OK) != 0);
  }

  /* what creating a path adds, and removing exactly that */
  char deep[700], top[700], got[700];
  snprintf(top, sizeof top, "%s/new", g_dir);
  snprintf(deep, sizeof deep, "%s/new/er/dir", g_dir);
  mmc_fs_first_missing(deep, got, sizeof got);
  CHECK(!strcmp(got, top));
  mmc_fs_first_missing(g_dir, got, sizeof got);
  CHECK(got[0] == '\0'); /* exists */
  mmc_fs_first_missing(NULL, got, sizeof got);
  CHECK(got[0] == '\0');
  CHECK(mkdir(top, 0755) == 0);
  snprintf(got, sizeof got, "%s/new/er", g_dir);
  CHECK(mkdir(got, 0755) == 0 && mkdir(deep, 0755) == 0);
  snprintf(got, sizeof got, "%s/new/er/dir/log.csv", g_dir);
  CHECK(mmc_fs_write_file(got, "t_s\n", 4, err, sizeof err) == 0);
  CHECK(mmc_fs_remove_tree(top) == 0);
  CHECK(access(top, F_OK) != 0);
  CHECK(access(p, F_OK) == 0 && access(q, F_OK) == 0); /* siblings untouched */

  /* a link planted at the temporary's name (to a file elsewhere) is not followed: the next name is
   * taken, the file elsewhere keeps its bytes, the link stays a link */
  char h[600], htmp[700], htmp2[720], victim[700];
  snprintf(h, sizeof h, "%s/log.csv", g_dir);
  snprintf(htmp, sizeof htmp, "%s/.log.csv.incomplete-%ld", g_dir, (long)getpid());
  snprintf(htmp2, sizeof htmp2, "%s-2", htmp);
  snprintf(victim, sizeof victim, "%s/victim", g_dir);
  CHECK(mmc_fs_write_file(victim, "keep", 4, err, sizeof err) == 0);
  CHECK(symlink(victim, htmp) == 0);
  f = mmc_fs_open(&a, h, err, sizeof err);
  CHECK(f != NULL && !strcmp(a.tmp, htmp2));
  if (f) {
    fprintf(f, "t_s\n");
    CHECK(access(htmp2, F_OK) == 0 && access(h, F_OK) != 0);
    CHECK(mmc_fs_commit(&a, err, sizeof err) == 0);
    CHECK(access(htmp2, F_OK) != 0 && read_all(h, buf, sizeof buf) == 4);
  }
  CHECK(read_all(victim, buf, sizeof buf) == 4 && !strcmp(buf, "keep"));
  struct stat lst;
  CHECK(lstat(htmp, &lst) == 0 && S_ISLNK(lst.st_mode));
  unlink(htmp);
  unlink(victim);
  CHECK(mmc_fs_commit(&a, err, sizeof err) == -1 && strstr(err, "not open") != NULL); /* twice: refused */
  /* a failed open leaves a struct that abort accepts */
  CHECK(mmc_fs_open(&a, bad, err, sizeof err) == NULL && strstr(err, "Not a directory") != NULL);
  mmc_fs_abort(&a);

  /* mkdir -p: parents made, an existing directory accepted, a file refused */
  char mk[700], mkfile[700];
  snprintf(mk, sizeof mk, "%s/a/b/c", g_dir);
  CHECK(mmc_fs_mkdir_p(mk) == 0);
  struct stat st;
  CHECK(stat(mk, &st) == 0 && S_ISDIR(st.st_mode));
  CHECK(mmc_fs_mkdir_p(mk) == 0); /* exists: fine */
  errno = 0;
  CHECK(mmc_fs_mkdir_p(p) == -1 && errno == ENOTDIR); /* p is a regular file */
  snprintf(mkfile, sizeof mkfile, "%s/under", p);
  errno = 0;
  CHECK(mmc_fs_mkdir_p(mkfile) == -1 && errno == ENOTDIR); /* through a regular file */
  CHECK(mmc_fs_mkdir_p("") == -1);
  CHECK(mmc_fs_exists(mk) == 1 && mmc_fs_exists(mkfile) == 0);
  snprintf(mk, sizeof mk, "%s/a", g_dir);
  CHECK(mmc_fs_remove_tree(mk) == 0 && mmc_fs_exists(mk) == 0);

  remove(p);
  remove(q);
  remove(h);
  rmdir(g_dir);
  return TEST_SUMMARY();
}
