/* mmc_yaml: what every YAML file of mmcsim (scenarios, sweeps) needs around libcyaml.
 *
 * libcyaml loads a file against a schema and reports problems through a log callback; it keeps no
 * line numbers after loading.  These helpers capture its log, read the line and field path of its
 * first message, find the line of a key in the file's text (for problems found after loading), make
 * "FILE:LINE: message" errors, parse numbers against a closed or open range, and offer every key of
 * a schema to a did-you-mean.  Every scalar is loaded as text and parsed here (mmc_parse: libcyaml
 * 1.3.1 takes "3x" as 3). */
#ifndef MMC_YAML_H
#define MMC_YAML_H

#include <cyaml/cyaml.h>
#include <stdarg.h>
#include <stddef.h>

#include "mmc_suggest.h"

/* libcyaml's messages, concatenated (the log callback's context). */
typedef struct mmc_yaml_log {
  char text[2048];
  size_t len;
} mmc_yaml_log;

/* A cyaml_config_t.log_fn: appends to the mmc_yaml_log given as log_ctx (truncated when full). */
void mmc_yaml_log_fn(cyaml_log_t level, void* ctx, const char* fmt, va_list args);
/* The innermost "(line: N" of libcyaml's backtrace, or 0. */
int mmc_yaml_log_line(const char* log);
/* libcyaml's field path, outermost first, e.g. "schedule[1].roll_deg" (sequence entries from 0), or "". */
void mmc_yaml_log_field_path(const char* log, char* out, size_t outsz);
/* The first message without its "Load: " prefix and newline. */
void mmc_yaml_log_first_message(const char* log, char* out, size_t outsz);
/* libcyaml's failure ce in our words, with its field path first: "schedule[256]: more than 256
 * entries (at most 256 allowed)", "duration_s: expected a single value, found a list", "seed: key
 * given twice", "duration_s: YAML aliases (*name) are not accepted: write the value out". */
void mmc_yaml_describe(const char* log, cyaml_err_t ce, char* out, size_t outsz);

/* Line (1-based) of the occurrence-th (0-based) "key:" outside comments, counted from line
 * from_line on; 0 if not found or text is NULL. */
int mmc_yaml_key_line(const char* text, const char* key, int occurrence, int from_line);

/* Offer every key of a schema (through its mappings and sequences, max_depth levels) to sg. */
void mmc_yaml_suggest_walk(const cyaml_schema_field_t* fields, int max_depth, mmc_suggester* sg);

/* A file being converted after loading: its path (for messages) and its text (for lines). */
typedef struct mmc_yaml_doc {
  const char* path;
  const char* text; /* may be NULL: no lines */
} mmc_yaml_doc;

/* err = "PATH:LINE: message" (or "PATH: message" when line <= 0); returns -1. */
int mmc_yaml_fail(const mmc_yaml_doc* d, int line, char* err, size_t errsz, const char* fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* libcyaml fields of a struct whose scalars load as text (a char* member; the converters parse it):
 * optional, required, and an optional list of texts (a char** member with its unsigned _count; flags:
 * more CYAML_FLAG_*, n_min..n_max entries). */
#define MMC_YAML_STR_OPT(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, type, member, 0, CYAML_UNLIMITED)
#define MMC_YAML_STR_REQ(key, type, member) \
  CYAML_FIELD_STRING_PTR(key, CYAML_FLAG_POINTER, type, member, 0, CYAML_UNLIMITED)
#define MMC_YAML_STR_LIST(key, flags, type, member, n_min, n_max)                                    \
  CYAML_FIELD_SEQUENCE(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL | (flags), type, member,      \
                       &mmc_yaml_str_value, n_min, n_max)
/* A list entry loaded as text. */
extern const cyaml_schema_value_t mmc_yaml_str_value;

/* A number's allowed range [lo, hi]; lo_open / hi_open make an end open. */
typedef struct mmc_num_rule {
  double lo, hi;
  int lo_open, hi_open;
  const char* unit;
} mmc_num_rule;

int mmc_num_rule_ok(const mmc_num_rule* r, double v);
/* Parse text as a finite number within r into *out, or fail naming field and the allowed range. */
int mmc_yaml_number(const mmc_yaml_doc* d, int line, const char* field, const char* text, const mmc_num_rule* r,
                    double* out, char* err, size_t errsz);
/* An optional key of a block ("block.key"): absent (text NULL) keeps *out, the default. */
int mmc_yaml_opt_number(const mmc_yaml_doc* d, const char* block, const char* key, const char* text,
                        const mmc_num_rule* r, double* out, char* err, size_t errsz);
/* An optional list of n numbers ("block.key[i]"); absent keeps *out and *n_out. */
int mmc_yaml_opt_list(const mmc_yaml_doc* d, const char* block, const char* key, char* const* text, unsigned n,
                      const mmc_num_rule* r, double* out, int* n_out, char* err, size_t errsz);

#endif
