/* Running a sweep: the shard's cases in threads, rows in case order, stop requests (sweep.h). */
#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mmc_fs.h"
#include "mmc_outdir.h"
#include "mmc_time.h"
#include "sim_setup.h"
#include "sim_stop.h"
#include "sweep_internal.h"

/* ------------------------------------------------------------ threads */

typedef struct sweep_shared {
  const sweep_spec* sw;
  long n_local;           /* cases of this shard */
  int shard_i, shard_n;
  case_result* res;       /* n_local slots, in case order */
  long next;              /* next local index to take (under lock) */
  long n_done;
  int n_running;          /* workers not yet returned (under lock) */
  int halt;               /* the CSV cannot be written: take no more cases (under lock) */
  int jfd;                /* the journal, open for appending (-1: none) */
  const char* out_dir;
  long keep_logs;         /* sweep_opts.keep_logs */
  unsigned long long keep_t; /* its threshold (sweep_keep_threshold; 0: every case) */
  int log_width;          /* digits of the case numbers in the logs' directory names */
  int jerr;               /* errno of its first failed write (under lock) */
  pthread_mutex_t lock;
  pthread_cond_t cond;
} sweep_shared;

typedef struct worker_arg {
  sweep_shared* sh;
  sweep_worker w;
  int ok;
  char err[512];
} worker_arg;

/* All n bytes of s to fd (a write cut short by a signal goes on).  0, or -1 with errno. */
static int write_all(int fd, const char* s, size_t n) {
  while (n > 0) {
    ssize_t w = write(fd, s, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = EIO;
      return -1;
    }
    s += w;
    n -= (size_t)w;
  }
  return 0;
}

/* One finished row and its newline into the journal, in one write(2): a process killed meanwhile
 * leaves at most an unfinished last line, which a resume ignores. */
static int journal_row(int fd, const char* row) {
  size_t n = row ? strlen(row) : 0;
  char small[1024];
  char* buf = n + 1 <= sizeof small ? small : malloc(n + 1);
  if (!buf) return -1;
  if (n) memcpy(buf, row, n);
  buf[n] = '\n';
  int rc = write_all(fd, buf, n + 1);
  if (buf != small) free(buf);
  return rc;
}

/* DIR/logs/case-IDX of a case whose log is kept (IDX zero-padded to the sweep's digits). */
static void case_log_dir(const sweep_shared* sh, long idx, char* buf, size_t n) {
  mmc_fs_path(buf, n, "%s/logs/case-%0*ld", sh->out_dir, sh->log_width, idx);
}

static void* worker_main(void* varg) {
  worker_arg* a = varg;
  sweep_shared* sh = a->sh;
  for (;;) {
    pthread_mutex_lock(&sh->lock);
    while (sh->next < sh->n_local && sh->res[sh->next].done) sh->next++; /* rows kept by a resume */
    long k = sh->next < sh->n_local && !sim_stop_requested() && !sh->halt ? sh->next++ : -1; /* stop: no more */
    pthread_mutex_unlock(&sh->lock);
    if (k < 0) break;
    case_result r;
    memset(&r, 0, sizeof r);
    long idx = sh->shard_i + k * (long)sh->shard_n;
    char log_dir[MMC_FS_PATH_MAX];
    int keep = sh->keep_logs != 0 && (sh->keep_t == 0 || sweep_case_hash(sh->sw, idx) <= sh->keep_t);
    if (keep) case_log_dir(sh, idx, log_dir, sizeof log_dir);
    sweep_run_case(&a->w, idx, keep ? log_dir : NULL, &r);
    if (sim_stop_requested()) { /* the case ran while the stop came: its loop may have been cut short */
      free(r.row);
      free(r.metric);
      break;
    }
    pthread_mutex_lock(&sh->lock);
    if (sh->jfd >= 0 && !sh->jerr && journal_row(sh->jfd, r.row) != 0) {
      sh->jerr = errno ? errno : EIO; /* no row is lost that was written, but none is kept now: stop */
      sh->halt = 1;
    }
    sh->res[k] = r;
    sh->res[k].done = 1;
    sh->n_done++;
    pthread_cond_signal(&sh->cond);
    pthread_mutex_unlock(&sh->lock);
  }
  pthread_mutex_lock(&sh->lock);
  sh->n_running--;
  pthread_cond_signal(&sh->cond);
  pthread_mutex_unlock(&sh->lock);
  return NULL;
}

static int worker_init(sweep_worker* w, const sweep_spec* sw, const sim_model* model, mmc_err* e) {
  memset(w, 0, sizeof *w);
  w->sw = sw;
  w->model = model;
  w->m = mj_copyModel(NULL, model->m);
  w->d = w->m ? mj_makeData(w->m) : NULL;
  if (!w->m || !w->d) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for a worker's model and data");
  for (int j = 0; j < sw->n_vary; j++)
    if (sw->vary[j].param < 0 && !w->sc && !(w->sc = malloc(sizeof *w->sc)))
      return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for a worker's scenario");
  return 0;
}

static void worker_free(sweep_worker* w) {
  if (w->d) mj_deleteData(w->d);
  if (w->m) mj_deleteModel(w->m);
  w->d = NULL;
  w->m = NULL;
  free(w->sc);
  w->sc = NULL;
}

/* ------------------------------------------------------------ the run */

/* One execution: the shard's rows, the threads, the file being written. */
typedef struct sweep_run {
  const sweep_spec* sw;
  const sweep_opts* o;
  sweep_stats* st;
  sim_model model;        /* loaded once; every case copies it into its worker's model */
  sweep_shared sh;
  int jobs, started;
  worker_arg* args;
  pthread_t* th;
  char csv[MMC_FS_PATH_MAX], sjson[MMC_FS_PATH_MAX];
  char journal[MMC_FS_PATH_MAX], journal_tmp[MMC_FS_PATH_MAX]; /* sweep.h: the rows as they finish */
  char* header;           /* the CSV header line, without its newline */
  mmc_fs_file csv_file;   /* cases*.csv through a temporary: whole or absent */
  FILE* f;
  long written, n_written;
  int io_err;
  double t0_s, last_line_s; /* the start; the last progress line (not a terminal) */
} sweep_run;

/* On a terminal, a bar redrawn in place; elsewhere a line per SWEEP_PROGRESS_LINE_S (often enough
 * to see a sweep move, rare enough for the log of a long one; final: one more at the end, when lines
 * were printed). */
static void progress(sweep_run* R, long done, int final) {
  FILE* f = R->o->progress;
  long n = R->sh.n_local;
  double elapsed_s = mmc_now_s() - R->t0_s;
  int tty = isatty(fileno(f));
  if (!tty && (final ? R->last_line_s == 0.0 : elapsed_s - R->last_line_s < SWEEP_PROGRESS_LINE_S)) return;
  const int width = 30;
  int fill = n > 0 ? (int)((double)width * (double)done / (double)n) : width;
  char bar[64];
  for (int i = 0; i < width; i++) bar[i] = i < fill ? '#' : '.';
  bar[width] = '\0';
  long resumed = R->st->n_resumed; /* kept from an earlier run: not part of this run's rate */
  double rate = elapsed_s > 0 ? (double)(done - resumed) / elapsed_s : 0.0;
  double left = rate > 0 ? (double)(n - done) / rate : NAN;
  char eta[32];
  if (isnan(left))
    snprintf(eta, sizeof eta, "--");
  else if (left >= 3600)
    snprintf(eta, sizeof eta, "%.1f h", left / 3600);
  else if (left >= 60)
    snprintf(eta, sizeof eta, "%.0f min", left / 60);
  else
    snprintf(eta, sizeof eta, "%.0f s", left);
  if (tty) {
    fprintf(f, "\r[%s] %ld/%ld cases  %.2f cases/s  %s left   %s", bar, done, n, rate, eta, final ? "\n" : "");
  } else {
    char kept[48] = "";
    if (resumed) snprintf(kept, sizeof kept, " (%ld resumed)", resumed);
    fprintf(f, "mmcsim sweep: %ld/%ld cases (%.0f %%) in %.0f s, %.2f cases/s, %s left%s\n", done, n,
            n > 0 ? 100.0 * (double)done / (double)n : 100.0, elapsed_s, rate, eta, kept);
    R->last_line_s = elapsed_s;
  }
  fflush(f);
}

/* ------------------------------------------------------------ resume and journal */

/* The first line of a journal (sweep.h). */
#define JOURNAL_MAGIC "# mmcsim sweep journal: inputs "

/* The next line of *p (NUL-terminated in place) or NULL at the end; *whole: it ended in a newline
 * (a line without one is what a killed writer left unfinished). */
static char* next_line(char** p, int* whole) {
  char* s = *p;
  if (!*s) return NULL;
  char* nl = strchr(s, '\n');
  *whole = nl != NULL;
  if (nl) {
    *nl = '\0';
    *p = nl + 1;
  } else {
    *p = s + strlen(s);
  }
  return s;
}

/* The inputs hash an earlier whole run recorded in summary.json ("inputs_hash"), into hash (17
 * bytes); -1 when there is none. */
static int summary_hash(const char* path, char* hash) {
  char* text = mmc_fs_read_text(path, NULL);
  cJSON* o = text ? cJSON_Parse(text) : NULL;
  const cJSON* h = o ? cJSON_GetObjectItemCaseSensitive(o, "inputs_hash") : NULL;
  int rc = cJSON_IsString(h) && strlen(h->valuestring) == 16 ? 0 : -1;
  if (rc == 0) memcpy(hash, h->valuestring, 17);
  cJSON_Delete(o);
  free(text);
  return rc;
}

/* The rows of text (a journal or an earlier cases.csv, from) into the shard's results, each case
 * once; its unfinished last line and '#' lines skipped.  0, or -1 with e. */
static int resume_rows(sweep_run* R, char* text, const char* from, mmc_err* e) {
  const sweep_spec* sw = R->sw;
  sweep_shared* sh = &R->sh;
  int whole = 0, n_cols = sw->n_vary + sw->n_metrics + 3, st_col = sw->n_vary + 1;
  char* p = text;
  char* line = next_line(&p, &whole);
  if (line && line[0] == '#') line = next_line(&p, &whole); /* the journal's first line, checked */
  if (!line || !whole || strcmp(line, R->header) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "%s: its columns are not those of %s (rerun without --resume to start again)",
                       from, sw->path);
  for (long no = 3; (line = next_line(&p, &whole)) != NULL; no++) {
    if (!whole) break; /* cut short by a kill: that case runs again */
    if (line[0] == '#' || line[0] == '\0') continue;
    long idx;
    case_status status;
    double* metric = malloc(sizeof(double) * (size_t)(sw->n_metrics ? sw->n_metrics : 1));
    if (!metric) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
    if (sweep_row_parse(line, n_cols, st_col, &idx, &status, metric) != 0 || idx >= sw->n_cases ||
        idx % R->o->shard_n != R->o->shard_i) {
      free(metric);
      return mmc_err_set(e, MMC_ERR_INPUT, "%s: line %ld is not a row of this sweep%s ('%.80s'): rerun without --resume",
                         from, no, R->o->shard_n > 1 ? "'s shard" : "", line);
    }
    case_result* c = &sh->res[(idx - R->o->shard_i) / R->o->shard_n];
    if (c->done) { /* a case twice (rerun after a kill that left its row): the first one */
      free(metric);
      continue;
    }
    c->row = strdup(line);
    c->metric = metric;
    c->status = status;
    c->done = 1;
    if (!c->row) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
    if (sh->keep_logs && (sh->keep_t == 0 || sweep_case_hash(sw, idx) <= sh->keep_t)) {
      char log_dir[MMC_FS_PATH_MAX]; /* its log, kept by the earlier run: this run's too (not stale) */
      case_log_dir(sh, idx, log_dir, sizeof log_dir);
      if (mmc_fs_is_real_dir(log_dir)) mmc_outdir_record_dir(log_dir);
    }
    R->st->n_resumed++;
  }
  return 0;
}

/* --resume: the rows of the earlier run into out_dir, from its journal (an interrupted or killed
 * run) or its whole cases.csv, when they came from the same inputs.  Nothing there: nothing kept.
 * 0, or -1 with e. */
static int resume_load(sweep_run* R, mmc_err* e) {
  const sweep_spec* sw = R->sw;
  char want[17], have[17] = "";
  snprintf(want, sizeof want, "%016llx", sw->inputs_hash);
  const char* from = R->journal;
  char* text = mmc_fs_read_text(from, NULL);
  if (!text && errno == ENOENT) {
    from = R->csv;
    text = mmc_fs_read_text(from, NULL);
    if (!text && errno == ENOENT) return 0; /* no earlier run: every case */
    if (text && summary_hash(R->sjson, have) != 0) {
      free(text);
      return mmc_err_set(e, MMC_ERR_INPUT,
                         "%s: no inputs hash in %s to check it against %s: rerun without --resume to start again",
                         from, R->sjson, sw->path);
    }
  } else if (text) {
    if (strncmp(text, JOURNAL_MAGIC, strlen(JOURNAL_MAGIC)) == 0) snprintf(have, sizeof have, "%.16s", text + strlen(JOURNAL_MAGIC));
  }
  if (!text) return mmc_err_set(e, MMC_ERR_IO, "cannot read '%s': %s", from, mmc_err_reason(errno));
  int rc = 0;
  if (strcmp(have, want) != 0)
    rc = mmc_err_set(e, MMC_ERR_INPUT,
                     "%s: written from other inputs (%s: inputs %s there, %s now: the sweep file, its base "
                     "scenario %s or its model changed): rerun without --resume to start again",
                     from, sw->path, have[0] ? have : "unknown", want, sw->base.path);
  else
    rc = resume_rows(R, text, from, e);
  free(text);
  if (rc == 0 && R->st->n_resumed > 0) snprintf(R->st->resumed_from, sizeof R->st->resumed_from, "%s", from);
  return rc;
}

/* The journal, new: its first line, the header and the rows kept, written to a temporary and
 * renamed over the earlier one (a kill meanwhile leaves that one whole); then open for appending.
 * 0, or -1 with e. */
static int journal_open(sweep_run* R, mmc_err* e) {
  sweep_shared* sh = &R->sh;
  sh->jfd = -1;
  unlink(R->journal_tmp); /* ours (our pid): an earlier process of the same pid was killed */
  int fd = open(R->journal_tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return mmc_err_set(e, MMC_ERR_IO, "cannot create '%s': %s", R->journal_tmp, mmc_err_reason(errno));
  char head[64];
  snprintf(head, sizeof head, JOURNAL_MAGIC "%016llx\n", R->sw->inputs_hash);
  int bad = write_all(fd, head, strlen(head)) || journal_row(fd, R->header);
  for (long k = 0; !bad && k < sh->n_local; k++)
    if (sh->res[k].done) bad = journal_row(fd, sh->res[k].row);
  if (bad || rename(R->journal_tmp, R->journal) != 0) {
    int why = errno;
    close(fd);
    unlink(R->journal_tmp);
    return mmc_err_set(e, MMC_ERR_IO, "error writing '%s': %s", R->journal, mmc_err_reason(why));
  }
  sh->jfd = fd;
  return 0;
}

/* Paths, the model, the workers, the CSV's header.  0, or -1 with e. */
static int run_prepare(sweep_run* R, mmc_err* e) {
  const sweep_spec* sw = R->sw;
  const sweep_opts* o = R->o;
  if (o->shard_n < 1 || o->shard_i < 0 || o->shard_i >= o->shard_n || o->jobs < 1)
    return mmc_err_set(e, MMC_ERR_INPUT, "bad shard %d/%d or jobs %d", o->shard_i, o->shard_n, o->jobs);
  if (mmc_fs_mkdir_p(o->out_dir) != 0)
    return mmc_err_set(e, MMC_ERR_IO, "cannot create the output directory '%s': %s", o->out_dir, strerror(errno));
  int bad;
  if (o->shard_n > 1)
    bad = mmc_fs_path(R->csv, sizeof R->csv, "%s/cases.shard-%d-of-%d.csv", o->out_dir, o->shard_i, o->shard_n) |
          mmc_fs_path(R->sjson, sizeof R->sjson, "%s/summary.shard-%d-of-%d.json", o->out_dir, o->shard_i, o->shard_n);
  else
    bad = mmc_fs_path(R->csv, sizeof R->csv, "%s/cases.csv", o->out_dir) |
          mmc_fs_path(R->sjson, sizeof R->sjson, "%s/summary.json", o->out_dir);
  if (o->shard_n > 1)
    bad |= mmc_fs_path(R->journal, sizeof R->journal, "%s/.cases.shard-%d-of-%d.journal", o->out_dir, o->shard_i,
                       o->shard_n);
  else
    bad |= mmc_fs_path(R->journal, sizeof R->journal, "%s/.cases.journal", o->out_dir);
  bad |= mmc_fs_path(R->journal_tmp, sizeof R->journal_tmp, "%s.incomplete-%ld", R->journal, (long)getpid());
  if (bad || mmc_fs_path(R->st->csv_path, sizeof R->st->csv_path, "%s", R->csv) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long", o->out_dir);
  if (sim_model_load(&R->model, sw->base.model_path, sw->base.path, e) != 0) return -1;
  sweep_shared* sh = &R->sh;
  sh->sw = sw;
  sh->shard_i = o->shard_i;
  sh->shard_n = o->shard_n;
  sh->n_local = sw->n_cases > o->shard_i ? (sw->n_cases - o->shard_i + o->shard_n - 1) / o->shard_n : 0;
  sh->out_dir = o->out_dir;
  sh->keep_logs = o->keep_logs;
  sh->keep_t = o->keep_logs ? sweep_keep_threshold(sw, o->keep_logs) : 0;
  sh->log_width = 1;
  for (long c = sw->n_cases - 1; c >= 10; c /= 10) sh->log_width++;
  if (o->keep_logs && mmc_fs_dir_fits(o->out_dir, 32, "--out", NULL, 0) != 0)
    return mmc_err_set(e, MMC_ERR_INPUT, "output directory '%.64s...': path too long for its logs", o->out_dir);
  sh->res = calloc((size_t)(sh->n_local ? sh->n_local : 1), sizeof *sh->res);
  R->header = sweep_header_text(sw);
  if (!sh->res || !R->header) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %ld cases", sh->n_local);
  if (o->resume && resume_load(R, e) != 0) return -1;
  sh->n_done = R->st->n_resumed;
  long todo = sh->n_local - R->st->n_resumed;
  R->jobs = o->jobs;
  if (R->jobs > todo && todo > 0) R->jobs = (int)todo;
  R->args = calloc((size_t)R->jobs, sizeof *R->args);
  R->th = calloc((size_t)R->jobs, sizeof *R->th);
  if (!sh->res || !R->args || !R->th) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory for %ld cases", sh->n_local);
  for (int j = 0; j < R->jobs; j++) {
    R->args[j].sh = sh;
    if (worker_init(&R->args[j].w, sw, &R->model, e) != 0) return -1;
  }
  char err[1200];
  if (journal_open(R, e) != 0) return -1;
  R->f = mmc_fs_open(&R->csv_file, R->csv, err, sizeof err);
  if (!R->f) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  fprintf(R->f, "%s\n", R->header);
  return 0;
}

/* Start the workers (as many as start). */
static void run_start(sweep_run* R, mmc_err* e) {
  sweep_shared* sh = &R->sh;
  pthread_mutex_init(&sh->lock, NULL);
  pthread_cond_init(&sh->cond, NULL);
  for (int j = 0; j < R->jobs; j++) {
    pthread_mutex_lock(&sh->lock);
    sh->n_running++;
    pthread_mutex_unlock(&sh->lock);
    if (pthread_create(&R->th[j], NULL, worker_main, &R->args[j]) != 0) {
      pthread_mutex_lock(&sh->lock);
      sh->n_running--;
      pthread_mutex_unlock(&sh->lock);
      mmc_err_set(e, MMC_ERR_INTERNAL, "cannot start thread %d", j);
      break;
    }
    R->started++;
  }
}

/* Write the finished row k (freeing its text; the metrics stay, for the summary). */
static void write_row(sweep_run* R, long k) {
  case_result* c = &R->sh.res[k];
  if (fprintf(R->f, "%s\n", c->row ? c->row : "") < 0) R->io_err = 1;
  free(c->row);
  c->row = NULL;
  R->n_written++;
}

/* Wait until row `written` is done (or the workers stopped on a stop request), drawing the bar.
 * Returns 1 when stopped.  Called with the lock held. */
static int wait_row(sweep_run* R, double* last_bar) {
  sweep_shared* sh = &R->sh;
  while (!sh->res[R->written].done) {
    if (sh->n_running == 0 && (sim_stop_requested() || sh->halt)) return 1;
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    ts.tv_nsec += 200000000L;
    if (ts.tv_nsec >= 1000000000L) {
      ts.tv_sec++;
      ts.tv_nsec -= 1000000000L;
    }
    pthread_cond_timedwait(&sh->cond, &sh->lock, &ts);
    if (R->o->progress && mmc_now_s() - *last_bar > 0.2) {
      long d = sh->n_done;
      pthread_mutex_unlock(&sh->lock);
      progress(R, d, 0);
      *last_bar = mmc_now_s();
      pthread_mutex_lock(&sh->lock);
    }
  }
  return 0;
}

/* The main thread writes rows in case order as they complete and draws the bar; on a stop request it
 * waits for the workers to return, then writes the finished rows that follow a gap (cases dropped by
 * the stop) and the status line. */
static void run_collect(sweep_run* R) {
  sweep_shared* sh = &R->sh;
  double last_bar = -1.0;
  R->t0_s = mmc_now_s();
  int stopped = 0;
  while (R->written < sh->n_local && R->started > 0 && !stopped && !R->io_err) {
    pthread_mutex_lock(&sh->lock);
    stopped = wait_row(R, &last_bar);
    long upto = R->written;
    while (upto < sh->n_local && sh->res[upto].done) upto++;
    long d = sh->n_done;
    pthread_mutex_unlock(&sh->lock);
    for (; R->written < upto; R->written++) write_row(R, R->written);
    /* rows reach the temporary as cases finish (one write per batch: what a watcher sees); a write
     * that fails (disk full) ends the sweep: no more cases are taken */
    if (fflush(R->f) != 0 || ferror(R->f) || R->csv_file.err) {
      R->io_err = 1;
      pthread_mutex_lock(&sh->lock);
      sh->halt = 1;
      pthread_mutex_unlock(&sh->lock);
    }
    if (R->o->progress) {
      progress(R, d, 0);
      last_bar = mmc_now_s();
    }
  }
  for (int j = 0; j < R->started; j++) pthread_join(R->th[j], NULL);
  R->st->wall_s = mmc_now_s() - R->t0_s;
  if (R->o->progress) progress(R, sh->n_done, 1);
  pthread_mutex_destroy(&sh->lock);
  pthread_cond_destroy(&sh->cond);
}

static void interrupted_why(const sweep_run* R, char* buf, size_t n) {
  snprintf(buf, n, "interrupted by %s at case %ld (%ld of %ld rows)", sim_signal_name(R->st->stop_signal),
           R->st->stop_case, R->n_written, R->sh.n_local);
}

/* An interrupted shard: the rest of the finished rows, then why.  A shard whose threads did not all
 * start and that is not whole: -1. */
static int run_finish_rows(sweep_run* R, mmc_err* e) {
  sweep_shared* sh = &R->sh;
  sweep_stats* st = R->st;
  char err[1200];
  if (sh->jerr && !R->io_err) {
    R->f = NULL;
    mmc_fs_abort(&R->csv_file);
    return mmc_err_set(e, MMC_ERR_IO, "error writing '%s': %s (the rows it holds are kept for --resume)",
                       R->journal, mmc_err_reason(sh->jerr));
  }
  if (R->io_err) {
    R->f = NULL;
    mmc_fs_abort(&R->csv_file);
    mmc_fs_write_error(&R->csv_file, err, sizeof err);
    return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  }
  if (R->written < sh->n_local && sim_stop_requested()) {
    st->stop_signal = sim_stop_requested();
    st->stop_case = R->o->shard_i + R->written * (long)R->o->shard_n;
    for (long k = R->written; k < sh->n_local; k++)
      if (sh->res[k].done) write_row(R, k);
    char why[160];
    interrupted_why(R, why, sizeof why);
    if (fprintf(R->f, "# status: %s\n", why) < 0) R->io_err = 1;
  } else if (R->started < R->jobs && R->written < sh->n_local) {
    return -1; /* e says which thread did not start */
  }
  st->n_written = R->n_written;
  R->f = NULL;
  if (mmc_fs_commit(&R->csv_file, err, sizeof err) != 0) return mmc_err_set(e, MMC_ERR_IO, "%s", err);
  if (R->n_written == sh->n_local) { /* whole: its rows are in cases.csv, a resume reads them there */
    close(sh->jfd);
    sh->jfd = -1;
    unlink(R->journal);
  }
  return 0;
}

/* The workers' costs, the counts, summary.json and the printed summary. */
static int run_summary(sweep_run* R, mmc_err* e) {
  const sweep_spec* sw = R->sw;
  sweep_shared* sh = &R->sh;
  sweep_stats* st = R->st;
  for (int j = 0; j < R->jobs; j++) {
    st->setup_s += R->args[j].w.setup_s;
    st->sim_s += R->args[j].w.sim_s;
    st->post_s += R->args[j].w.post_s;
    st->case_s += R->args[j].w.case_s;
    st->physics_steps += R->args[j].w.steps;
  }
  st->n_run = R->n_written;
  const char** cols = malloc(sizeof(char*) * (size_t)(sw->n_metrics + 1));
  const double** met = malloc(sizeof(double*) * (size_t)(sh->n_local + 1));
  long* cidx = malloc(sizeof(long) * (size_t)(sh->n_local + 1));
  int rc = -1;
  if (!cols || !met || !cidx) {
    mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
    goto done;
  }
  static const double k_none[SWEEP_METRICS_MAX] = {0};
  sweep_table t = {.n_rows = R->n_written, .n_metrics = sw->n_metrics, .columns = cols, .metric = met, .case_idx = cidx};
  for (int i = 0; i < sw->n_metrics; i++) cols[i] = sw->metrics[i].column;
  for (long k = 0, r = 0; k < sh->n_local; k++) { /* the rows written (all of them unless interrupted) */
    if (!sh->res[k].done) continue;
    t.n_status[sh->res[k].status]++;
    met[r] = sh->res[k].metric ? sh->res[k].metric : k_none;
    cidx[r++] = R->o->shard_i + k * (long)R->o->shard_n;
  }
  st->n_ok = t.n_status[CASE_OK];
  st->n_diverged = t.n_status[CASE_DIVERGED];
  st->n_failed = t.n_status[CASE_FAILED];
  cJSON* js = sweep_summary_build(sw, &t, st, R->jobs, R->csv, R->o->out);
  if (js) {
    cJSON_AddNumberToObject(js, "shard", R->o->shard_i);
    cJSON_AddNumberToObject(js, "shards", R->o->shard_n);
    if (st->stop_signal) {
      char why[160];
      interrupted_why(R, why, sizeof why);
      cJSON_AddStringToObject(js, "interrupted", why);
      cJSON_AddStringToObject(js, "signal", sim_signal_name(st->stop_signal));
      cJSON_AddNumberToObject(js, "stop_case", (double)st->stop_case);
      if (R->o->out) fprintf(R->o->out, "  %s\n", why);
    }
  }
  rc = js ? sweep_write_json(R->sjson, js, e) : mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  cJSON_Delete(js);
done:
  free(cols), free(met), free(cidx);
  return rc;
}

static void run_free(sweep_run* R) {
  if (R->f) mmc_fs_abort(&R->csv_file);
  if (R->sh.jfd >= 0) close(R->sh.jfd);
  free(R->header);
  for (int j = 0; R->args && j < R->jobs; j++) worker_free(&R->args[j].w);
  for (long k = 0; R->sh.res && k < R->sh.n_local; k++) {
    free(R->sh.res[k].row);
    free(R->sh.res[k].metric);
  }
  free(R->sh.res);
  free(R->args);
  free(R->th);
  sim_model_free(&R->model);
}

int sweep_execute(const sweep_spec* sw, const sweep_opts* o, sweep_stats* st, mmc_err* e) {
  memset(st, 0, sizeof *st);
  static const sweep_run k_zero;
  sweep_run* R = malloc(sizeof *R);
  if (!R) return mmc_err_set(e, MMC_ERR_NOMEM, "out of memory");
  *R = k_zero;
  R->sh.jfd = -1;
  R->sw = sw;
  R->o = o;
  R->st = st;
  int rc = -1;
  if (run_prepare(R, e) == 0) {
    run_start(R, e);
    run_collect(R);
    if (run_finish_rows(R, e) == 0) rc = run_summary(R, e);
    long n_logs = 0; /* a whole sweep's kept logs: their band (a sharded one's: by the merge) */
    if (rc == 0 && !st->stop_signal && o->shard_n == 1 && o->keep_logs && sw->n_env_cols) {
      rc = sweep_envelope(sw, o->out_dir, &n_logs, e);
      if (rc == 0 && o->out) fprintf(o->out, "  envelope of %ld logs: %s/envelope.csv\n", n_logs, o->out_dir);
    }
  }
  run_free(R);
  free(R);
  return rc;
}
