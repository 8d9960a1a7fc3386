/* Helpers for tests that run the mmcsim executable as a user would (header-only, like test_util.h). */
#ifndef MMC_TEST_CLI_H
#define MMC_TEST_CLI_H

#include <cjson/cJSON.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "test_util.h"

/* The start of a test of the executable: argv[1] is it (else a usage line), and dir, a mkdtemp
 * template, becomes a fresh directory.  0 to go on, else 2 (main's exit code). */
static inline int test_cli_begin(int argc, char** argv, char* dir) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s MMCSIM\n", argv[0]);
    return 2;
  }
  return mkdtemp(dir) ? 0 : 2;
}

/* rm -rf dir; 0, or -1 after saying so. */
static inline int test_cli_remove(const char* dir) {
  char cmd[4200];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) == 0) return 0;
  fprintf(stderr, "could not remove %s\n", dir);
  return -1;
}

/* The exit code of a shell command, or -1 when it could not run or did not exit normally. */
static inline int test_cli_system(const char* cmd) {
  int st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static inline void test_cli_sleep_ms(long ms) {
  struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&ts, NULL);
}

/* Start args[0] with args, stdout to /dev/null and stderr to err_path (NULL: the test's own); its pid. */
static inline pid_t test_cli_spawn(char* const* args, const char* err_path) {
  pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    if (err_path && !freopen(err_path, "w", stderr)) _exit(126);
    execv(args[0], args);
    _exit(127);
  }
  return pid;
}

/* Wait for pid (after sending it sig, when sig is not 0); its exit code, or -1 when it did not exit. */
static inline int test_cli_wait(pid_t pid, int sig) {
  if (sig) kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* A stop-signal test: one(exe, sig, name) for SIGINT and SIGTERM in the fresh directory dir (as
 * test_cli_begin), removed when no check failed.  0, or 2 (main's exit code). */
static inline int test_cli_stop_signals(int argc, char** argv, char* dir, void (*one)(const char*, int, const char*)) {
  int rc = test_cli_begin(argc, argv, dir);
  if (rc) return rc;
  one(argv[1], SIGINT, "SIGINT");
  one(argv[1], SIGTERM, "SIGTERM");
  if (test_failures == 0) test_cli_remove(dir);
  return 0;
}

/* The JSON document in the file at path (cJSON_Delete it), NULL when it cannot be read or parsed. */
static inline cJSON* test_json_load(const char* path) {
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* o = text ? cJSON_Parse(text) : NULL;
  free(text);
  return o;
}

/* Run 'exe' args (from directory dir when not NULL), capture stdout, and stderr too when merge
 * (otherwise stderr is dropped), into out (NUL-terminated, truncated to outsz - 1).
 * Returns the exit code, or -1 when it could not run or did not exit normally. */
static inline int test_cli_run(const char* exe, const char* dir, const char* args, char* out,
                               size_t outsz, int merge) {
  char cmd[4096];
  if (dir)
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s%s", dir, exe, args, merge ? " 2>&1" : " 2>/dev/null");
  else
    snprintf(cmd, sizeof cmd, "'%s' %s%s", exe, args, merge ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd, "r");
  if (!p) return -1;
  size_t n = fread(out, 1, outsz - 1, p);
  out[n] = '\0';
  int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The number at key of a JSON object, NaN when absent or not a number. */
static inline double test_json_num(const cJSON* o, const char* key) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(o, key);
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

#endif
