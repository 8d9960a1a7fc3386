/* Fuzz target for the scenario loader: libFuzzer feeds arbitrary bytes
 * as a scenario file to sim_scenario_load, through exp_scenario_load (the schema
 * of every kind and block: the blocks' converters are fuzzed too).  Besides the
 * sanitizers' findings (crash, leak, overflow, undefined behaviour) it checks the
 * loader's contract:
 *   - it returns 0 or -1, nothing else;
 *   - on -1 the error has a kind (not MMC_OK) and its message is a non-empty line
 *     starting with the file's path;
 *   - on 0 every number is finite and within its documented range, the schedule
 *     times strictly increase within [0, duration_s].
 * Built two ways: with clang -fsanitize=fuzzer (scripts/fuzz.sh), and with
 * -DMMC_FUZZ_REPLAY as a plain program that runs the files or directories given
 * on its command line once each (ctest fuzz_replay: the seed corpus and every
 * regression case). */
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "exp.h"
#include "sim_scenario.h"

static void contract_failed(const char* what, const char* err) {
  fprintf(stderr, "fuzz_scenario: contract violated: %s (%s)\n", what, err);
  abort();
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static char path[64];
  static sim_scenario sc; /* large: not on the stack */
  if (!path[0]) snprintf(path, sizeof path, "/tmp/mmc_fuzz_%ld.yaml", (long)getpid());
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  if (size && fwrite(data, 1, size, f) != size) {
    fclose(f);
    return 0;
  }
  fclose(f);
  mmc_err e;
  mmc_err_clear(&e);
  int rc = exp_scenario_load(path, &sc, &e);
  const char* err = e.msg;
  if (rc != 0 && rc != -1) contract_failed("return code not 0 or -1", err);
  if (rc == -1) {
    if (e.code == MMC_OK) contract_failed("error without a kind", err);
    if (!err[0] || strncmp(err, path, strlen(path)) != 0) contract_failed("message does not name the file", err);
    if (strchr(err, '\n')) contract_failed("message spans lines", err);
  } else {
    if (!exp_kind_of(&sc) || strcmp(exp_kind_of(&sc)->decl.name, sc.kind_name) != 0) contract_failed("kind", "loaded");
    if (!sc.controller) contract_failed("controller", "loaded");
    if (!(sc.duration_s > 0.0 && isfinite(sc.duration_s))) contract_failed("duration_s", "loaded");
    if (!(sc.timestep_s > 0.0 && sc.timestep_s <= sc.duration_s)) contract_failed("timestep_s", "loaded");
    if (!isfinite(sc.init_height_m)) contract_failed("initial.height_m", "loaded");
    if (sc.n_schedule < 0 || sc.n_schedule > SIM_SCHEDULE_MAX) contract_failed("n_schedule", "loaded");
    for (int i = 0; i < sc.n_schedule; i++) {
      const sim_ref_point* p = &sc.schedule[i];
      if (!(p->t_s >= 0.0 && p->t_s <= sc.duration_s)) contract_failed("schedule t_s range", "loaded");
      if (i > 0 && !(p->t_s > sc.schedule[i - 1].t_s)) contract_failed("schedule order", "loaded");
      for (int a = 0; a < SIM_AXIS_COUNT; a++)
        if (!isfinite(p->ref[a])) contract_failed("schedule reference", "loaded");
    }
    for (int i = 0; i < mmc_param_count(); i++)
      if (sc.param_set[i] && !mmc_param_in_range(i, sc.param_value[i])) contract_failed("params range", "loaded");
  }
  return 0;
}

#ifdef MMC_FUZZ_REPLAY
static int replay_file(const char* p) {
  FILE* f = fopen(p, "rb");
  if (!f) {
    fprintf(stderr, "cannot read %s\n", p);
    return 1;
  }
  static uint8_t buf[1 << 20];
  size_t n = fread(buf, 1, sizeof buf, f);
  fclose(f);
  LLVMFuzzerTestOneInput(buf, n);
  return 0;
}

int main(int argc, char** argv) {
  int files = 0, bad = 0;
  for (int i = 1; i < argc; i++) {
    struct stat st;
    if (stat(argv[i], &st) != 0) {
      fprintf(stderr, "no such file or directory: %s\n", argv[i]);
      bad++;
      continue;
    }
    if (!S_ISDIR(st.st_mode)) {
      bad += replay_file(argv[i]);
      files++;
      continue;
    }
    DIR* d = opendir(argv[i]);
    struct dirent* e;
    while (d && (e = readdir(d))) {
      if (e->d_name[0] == '.') continue;
      char p[2048];
      snprintf(p, sizeof p, "%s/%s", argv[i], e->d_name);
      bad += replay_file(p);
      files++;
    }
    if (d) closedir(d);
  }
  char path[64];
  snprintf(path, sizeof path, "/tmp/mmc_fuzz_%ld.yaml", (long)getpid());
  remove(path);
  /* the ctest closing line: every input ran without a crash or contract failure */
  printf("fuzz replay: %d passed, %d failed\n", files - bad, bad);
  return bad || files == 0;
}
#endif
