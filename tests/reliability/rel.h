/* Helpers of the fault-injection tests (tests/reliability/, header-only like test_cli.h): run mmcsim
 * with an environment and its stderr kept, a fingerprint of a directory tree (to show that nothing
 * outside --out changed), and the checks every test makes of what a run left (the log whole, no
 * temporary left). */
#ifndef MMC_REL_H
#define MMC_REL_H

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_cli.h"
#include "test_util.h"

/* Start exe with args (NULL-terminated, args[0] the subcommand), env "NAME=VALUE" entries added
 * (NULL-terminated, may be NULL), stdout to /dev/null, stderr to err_path.  Its pid. */
static inline pid_t rel_spawn(const char* exe, char* const* args, char* const* env, const char* err_path) {
  fflush(stdout); /* what the test printed is not the child's to print again */
  fflush(stderr);
  pid_t pid = fork();
  if (pid == 0) {
    for (int i = 0; env && env[i]; i++) {
      char kv[1400];
      snprintf(kv, sizeof kv, "%s", env[i]);
      char* eq = strchr(kv, '=');
      if (eq) *eq = '\0', setenv(kv, eq + 1, 1);
    }
    if (!freopen("/dev/null", "w", stdout) || !freopen(err_path, "w", stderr)) _exit(126);
    char* argv[32];
    int n = 0;
    argv[n++] = (char*)exe;
    for (int i = 0; args[i] && n < 31; i++) argv[n++] = args[i];
    argv[n] = NULL;
    execv(exe, argv);
    _exit(127);
  }
  return pid;
}

/* Wait for pid: its exit code, or 1000 + the signal that killed it. */
static inline int rel_wait(pid_t pid) {
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 1000 + WTERMSIG(st) : -1;
}

/* Run to the end: the exit code (rel_wait's), stderr into err (NUL-terminated, malloc'd: free it). */
static inline int rel_run(const char* exe, char* const* args, char* const* env, const char* dir, char** err) {
  char err_path[1200];
  snprintf(err_path, sizeof err_path, "%s/stderr.txt", dir);
  int rc = rel_wait(rel_spawn(exe, args, env, err_path));
  *err = test_slurp(err_path);
  if (!*err) *err = calloc(1, 1);
  remove(err_path);
  return rc;
}

/* FNV-1a of a buffer: a fingerprint of a file's bytes. */
static inline unsigned long long rel_hash(const char* s, size_t n, unsigned long long h) {
  for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 1099511628211ULL;
  return h;
}

/* 1 when path is one of skip[] (NULL-terminated; skip may be NULL). */
static inline int rel_skipped(const char* path, const char* const* skip) {
  for (int i = 0; skip && skip[i]; i++)
    if (!strcmp(path, skip[i])) return 1;
  return 0;
}

/* Append to *buf (size *cap, used *len) "REL TYPE SIZE HASH\n" for every entry below dir (sorted by
 * name, links not followed), skipping the subtrees skip[]: a fingerprint of the tree. */
static inline void rel_tree_(const char* dir, const char* rel, const char* const* skip, char** buf, size_t* len,
                             size_t* cap) {
  struct dirent** names = NULL;
  int n = scandir(dir, &names, NULL, alphasort);
  for (int i = 0; i < n; i++) {
    const char* nm = names[i]->d_name;
    char path[2400], sub[2400], line[3000];
    snprintf(path, sizeof path, "%s/%s", dir, nm);
    snprintf(sub, sizeof sub, "%s%s%s", rel, rel[0] ? "/" : "", nm);
    struct stat st;
    if (strcmp(nm, ".") && strcmp(nm, "..") && !rel_skipped(path, skip) && lstat(path, &st) == 0) {
      unsigned long long h = 0;
      if (S_ISREG(st.st_mode)) {
        size_t fl = 0;
        char* t = test_slurp_len(path, &fl);
        h = t ? rel_hash(t, fl, 14695981039346656037ULL) : 0;
        free(t);
      } else if (S_ISLNK(st.st_mode)) {
        char target[2048];
        ssize_t k = readlink(path, target, sizeof target - 1);
        h = rel_hash(target, k > 0 ? (size_t)k : 0, 14695981039346656037ULL);
      }
      char type = S_ISDIR(st.st_mode) ? 'd' : S_ISLNK(st.st_mode) ? 'l' : S_ISREG(st.st_mode) ? 'f' : 'o';
      int k = snprintf(line, sizeof line, "%s %c %lld %llx\n", sub, type, (long long)st.st_size, h);
      if (*len + (size_t)k + 1 > *cap) {
        *cap = 2 * (*len + (size_t)k + 1);
        *buf = realloc(*buf, *cap);
      }
      memcpy(*buf + *len, line, (size_t)k + 1);
      *len += (size_t)k;
      if (S_ISDIR(st.st_mode)) rel_tree_(path, sub, skip, buf, len, cap);
    }
    free(names[i]);
  }
  free(names);
}

/* The fingerprint of the tree below dir, the subtrees skip[] (NULL-terminated, or NULL) left out
 * (malloc'd: free it). */
static inline char* rel_tree_but(const char* dir, const char* const* skip) {
  size_t len = 0, cap = 256;
  char* buf = calloc(1, cap);
  rel_tree_(dir, "", skip, &buf, &len, &cap);
  return buf;
}

/* The same with one subtree left out (skip may be NULL). */
static inline char* rel_tree(const char* dir, const char* skip) {
  const char* one[] = {skip, NULL};
  return rel_tree_but(dir, one);
}

/* The number of entries of dir whose name holds what (e.g. ".incomplete-"); -1 when dir cannot be read. */
static inline int rel_count_names(const char* dir, const char* what) {
  DIR* d = opendir(dir);
  if (!d) return -1;
  int n = 0;
  for (struct dirent* e; (e = readdir(d));) n += strstr(e->d_name, what) != NULL;
  closedir(d);
  return n;
}

/* 1 when DIR/NAME exists (whatever it is, a link included). */
static inline int rel_has(const char* dir, const char* name) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return access(p, F_OK) == 0;
}

/* A log read whole: 1 when it ends in a newline, its first line is the header (t_s first) and every
 * other line is a complete row: as many commas as the header, digits only (no '#' line: the log is
 * plain CSV, how a run ended is in summary.json).  *rows gets the rows, *t_last the time of the last. */
static inline int rel_log_whole(const char* path, long* rows, double* t_last) {
  size_t len = 0;
  char* s = test_slurp_len(path, &len);
  int ok = s && len > 0 && s[len - 1] == '\n' && !strncmp(s, "t_s,", 4) && memchr(s, '\0', len) == NULL;
  *rows = 0;
  *t_last = -1.0;
  int header_commas = 0;
  for (const char* c = s; ok && *c != '\n'; c++) header_commas += *c == ',';
  char* line = ok ? strchr(s, '\n') + 1 : NULL;
  while (ok && line && *line) {
    char* end = strchr(line, '\n');
    *end = '\0';
    int commas = 0;
    for (const char* c = line; *c; c++) {
      commas += *c == ',';
      ok = ok && strchr("0123456789+-.eE,", *c) != NULL; /* numbers only */
    }
    ok = ok && commas == header_commas;
    *t_last = atof(line);
    (*rows)++;
    line = end + 1;
  }
  free(s);
  return ok;
}

/* The "status" of DIR/summary.json into status ("" when there is none). */
static inline void rel_summary_status(const char* dir, char* status, size_t n) {
  char p[1200];
  snprintf(p, sizeof p, "%s/summary.json", dir);
  cJSON* o = test_json_load(p);
  const cJSON* st = o ? cJSON_GetObjectItemCaseSensitive(o, "status") : NULL;
  snprintf(status, n, "%s", cJSON_IsString(st) ? st->valuestring : "");
  cJSON_Delete(o);
}

/* A fresh directory from the template (mkdtemp), or exit 2. */
static inline void rel_mkdtemp(char* tmpl) {
  if (!mkdtemp(tmpl)) {
    perror(tmpl);
    exit(2);
  }
}

/* Write text to path, or exit 2. */
static inline void rel_write(const char* path, const char* text) {
  FILE* f = fopen(path, "w");
  if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
    perror(path);
    exit(2);
  }
}

/* Wait (up to limit_ms) until path exists; 1 when it does. */
static inline int rel_wait_for(const char* path, long limit_ms) {
  for (long t = 0; t < limit_ms; t += 2) {
    if (access(path, F_OK) == 0) return 1;
    test_cli_sleep_ms(2);
  }
  return access(path, F_OK) == 0;
}

#endif
