#include "sim_log.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const sim_log_column k_columns[] = {
#define SIM_LOG_X(name, unit, desc, value) {#name, unit, desc, offsetof(sim_log_row, name)},
    SIM_LOG_FIELDS(SIM_LOG_X)
#undef SIM_LOG_X
};

enum { k_ncol = (int)(sizeof k_columns / sizeof k_columns[0]) };

int sim_log_column_count(void) { return k_ncol; }
const sim_log_column* sim_log_columns(void) { return k_columns; }

int sim_log_column_find(const char* name) {
  for (int i = 0; i < k_ncol; i++)
    if (strcmp(k_columns[i].name, name) == 0) return i;
  return -1;
}

double sim_log_get(const sim_log_row* row, int column) {
  double v;
  memcpy(&v, (const char*)row + k_columns[column].offset, sizeof v);
  return v;
}

int sim_log_write_header(FILE* f) {
  int n = 0;
#define SIM_LOG_X(name, unit, desc, value) n += fprintf(f, "%s" #name, n ? "," : "");
  SIM_LOG_FIELDS(SIM_LOG_X)
#undef SIM_LOG_X
  return n + fprintf(f, "\n");
}

/* Exact powers of ten (10^0 .. 10^22 are representable), for scaling. */
static const double k_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* v with 9 significant digits, like "%.9g" (trailing zeros trimmed; fixed
 * notation for exponents -4..8, else d.ddde+XX), into buf (>= 32 bytes);
 * returns the length.  printf's exact decimal conversion costs about as much as
 * a controller tick per row; this one scales by an exact power of ten (one
 * rounding, ~1e-16 relative, far below the 9 digits kept).  Values outside
 * 1e-22..1e22 and non-finite ones go through snprintf. */
int sim_log_format_g9(char* buf, double v) {
  double a = fabs(v);
  if (!(a >= 1e-22 && a < 1e22)) {
    if (v == 0.0) return (buf[0] = '0', buf[1] = '\0', 1);
    return snprintf(buf, 32, "%.9g", v);
  }
  int e = (int)floor(log10(a));
  /* m = a / 10^(e-8) in [1e8, 1e9) */
  int sh = e - 8;
  double m = sh >= 0 ? (sh <= 22 ? a / k_pow10[sh] : a / pow(10.0, sh))
                     : (-sh <= 22 ? a * k_pow10[-sh] : a * 1e22 * k_pow10[-sh - 22]);
  long long n = llround(m);
  if (n >= 1000000000LL) { /* rounding (or log10) pushed it to 10 digits */
    n = (n + 5) / 10;
    e++;
  } else if (n < 100000000LL) { /* log10 rounded up at an exact power of ten */
    n = llround(m * 10.0);
    e--;
    if (n >= 1000000000LL) {
      n = (n + 5) / 10;
      e++;
    }
  }
  char dig[10];
  for (int i = 8; i >= 0; i--) {
    dig[i] = (char)('0' + n % 10);
    n /= 10;
  }
  int nd = 9;
  while (nd > 1 && dig[nd - 1] == '0') nd--;
  char* p = buf;
  if (v < 0) *p++ = '-';
  if (e >= -4 && e <= 8) { /* where %.9g uses fixed notation */
    if (e < 0) {
      *p++ = '0';
      *p++ = '.';
      for (int i = 0; i < -e - 1; i++) *p++ = '0';
      for (int i = 0; i < nd; i++) *p++ = dig[i];
    } else {
      for (int i = 0; i <= e; i++) *p++ = i < nd ? dig[i] : '0';
      if (nd > e + 1) {
        *p++ = '.';
        for (int i = e + 1; i < nd; i++) *p++ = dig[i];
      }
    }
  } else {
    *p++ = dig[0];
    if (nd > 1) {
      *p++ = '.';
      for (int i = 1; i < nd; i++) *p++ = dig[i];
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    int ae = e < 0 ? -e : e;
    if (ae >= 100) *p++ = (char)('0' + ae / 100);
    *p++ = (char)('0' + (ae / 10) % 10);
    *p++ = (char)('0' + ae % 10);
  }
  *p = '\0';
  return (int)(p - buf);
}

int sim_log_write_row(FILE* f, const sim_log_row* row) {
  char line[32 * (sizeof(sim_log_row) / sizeof(double)) + 2]; /* <= 31 characters a value */
  size_t len = 0;
#define SIM_LOG_X(name, unit, desc, value)                          \
  if (len) line[len++] = ',';                                 \
  len += (size_t)sim_log_format_g9(line + len, row->name);
  SIM_LOG_FIELDS(SIM_LOG_X)
#undef SIM_LOG_X
  line[len++] = '\n';
  return fwrite(line, 1, len, f) == len ? (int)len : -1;
}

int sim_log_open(sim_log* log, const char* dir, char* err, size_t errsz) {
  memset(log, 0, sizeof *log);
  char final_path[sizeof log->file.path];
  if (mmc_fs_path(final_path, sizeof final_path, "%s/log.csv", dir) != 0) {
    snprintf(err, errsz, "cannot write the log in '%.64s...': path too long (at most %d bytes)", dir,
             MMC_FS_PATH_MAX - 1);
    return -1;
  }
  if (mmc_fs_mkdir_p(dir) != 0) {
    snprintf(err, errsz, "cannot create the output directory '%s': %s", dir, strerror(errno));
    return -1;
  }
  FILE* f = mmc_fs_open(&log->file, final_path, err, errsz);
  if (!f) return -1;
  setvbuf(f, log->buf, _IOFBF, sizeof log->buf);
  if (sim_log_write_header(f) < 0) {
    mmc_fs_abort(&log->file);
    sim_log_error(log, err, errsz);
    return -1;
  }
  return 0;
}

int sim_log_append(sim_log* log, const sim_log_row* row) {
  if (!log->file.f) return -1;
  if (sim_log_write_row(log->file.f, row) < 0) return -1;
  log->rows++;
  return 0;
}

int sim_log_close(sim_log* log, char* err, size_t errsz) {
  if (!log->file.f) {
    snprintf(err, errsz, "log not open");
    return -1;
  }
  return mmc_fs_commit(&log->file, err, errsz); /* flush, close, rename; the temporary removed on failure */
}

void sim_log_abort(sim_log* log) { mmc_fs_abort(&log->file); }

const char* sim_log_error(const sim_log* log, char* buf, size_t n) {
  mmc_fs_write_error(&log->file, buf, n);
  return buf;
}
