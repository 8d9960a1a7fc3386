#include "mmc_yaml.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_parse.h"

const cyaml_schema_value_t mmc_yaml_str_value = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, CYAML_UNLIMITED),
};

void mmc_yaml_log_fn(cyaml_log_t level, void* ctx, const char* fmt, va_list args) {
  mmc_yaml_log* c = ctx;
  (void)level;
  if (c->len + 1 >= sizeof c->text) return;
  int n = vsnprintf(c->text + c->len, sizeof c->text - c->len, fmt, args);
  if (n > 0) c->len += (size_t)n;
  if (c->len >= sizeof c->text) c->len = sizeof c->text - 1;
}

int mmc_yaml_log_line(const char* log) {
  const char* p = strstr(log, "(line: ");
  return p ? atoi(p + 7) : 0;
}

void mmc_yaml_log_field_path(const char* log, char* out, size_t outsz) {
  const char* items[16];
  int n = 0;
  for (const char* p = strstr(log, "  in "); p && n < 16; p = strstr(p + 1, "  in ")) items[n++] = p + 5;
  out[0] = '\0';
  size_t len = 0;
  for (int i = n - 1; i >= 0; i--) {
    const char* q = strchr(items[i], '\'');
    const char* r = q ? strchr(q + 1, '\'') : NULL;
    if (!q || !r) continue;
    int w = (int)(r - q - 1);
    int is_entry = strncmp(items[i], "sequence entry", 14) == 0;
    /* libcyaml counts sequence entries from 1; our messages index from 0 */
    int k = is_entry ? (atoi(q + 1) > 0 ? snprintf(out + len, outsz - len, "[%d]", atoi(q + 1) - 1) : 0)
                     : snprintf(out + len, outsz - len, "%s%.*s", len ? "." : "", w, q + 1);
    if (k < 0 || (size_t)k >= outsz - len) break;
    len += (size_t)k;
  }
}

void mmc_yaml_log_first_message(const char* log, char* out, size_t outsz) {
  const char* p = log;
  if (strncmp(p, "Load: ", 6) == 0) p += 6;
  size_t n = strcspn(p, "\n");
  if (n >= outsz) n = outsz - 1;
  memcpy(out, p, n);
  out[n] = '\0';
}

/* What a libcyaml "Expecting X, got event: Y" names, in words. */
static const char* yaml_kind_words(const char* t) {
  if (!strncmp(t, "MAPPING", 7)) return "a mapping (key: value)";
  if (!strncmp(t, "SEQUENCE", 8)) return "a list";
  if (!strncmp(t, "ALIAS", 5)) return "an alias";
  return "a single value"; /* SCALAR, STRING, INT, FLOAT, ... */
}

/* "a.b[2].c" -> "a.b[2]", "a[1]" stays, "a" -> "". */
static void strip_last_key(char* path) {
  char* dot = strrchr(path, '.');
  char* br = strrchr(path, '[');
  if (dot && (!br || dot > br))
    *dot = '\0';
  else if (!br)
    path[0] = '\0';
}

void mmc_yaml_describe(const char* log, cyaml_err_t ce, char* out, size_t outsz) {
  char msg[256], path[128], what[320];
  mmc_yaml_log_first_message(log, msg, sizeof msg);
  mmc_yaml_log_field_path(log, path, sizeof path);
  unsigned a = 0, b = 0;
  const char* p;
  if (ce == CYAML_ERR_ALIAS || ce == CYAML_ERR_INVALID_ALIAS) {
    snprintf(what, sizeof what, "YAML anchors and aliases (&name, *name) are not accepted: write the value out");
  } else if ((p = strstr(msg, "Expecting ")) != NULL) {
    const char* got = strstr(p, "got event: ");
    snprintf(what, sizeof what, "expected %s, found %s", yaml_kind_words(p + 10),
             got ? yaml_kind_words(got + 11) : "something else");
  } else if ((p = strstr(msg, "Mapping field already seen: ")) != NULL) {
    snprintf(what, sizeof what, "key '%s' given twice", p + 28);
    strip_last_key(path); /* libcyaml's path ends at the repeated key itself */
  } else if (sscanf(msg, "Excessive entries (%u max)", &a) == 1) {
    /* libcyaml's path names the last entry it kept: the first one too many is the next */
    char* br = strrchr(path, '[');
    if (br) snprintf(br, sizeof path - (size_t)(br - path), "[%u]", a);
    snprintf(what, sizeof what, "one entry too many: at most %u entries ([0] to [%u])", a, a - 1);
  } else if (sscanf(msg, "Insufficient entries (%u of %u min)", &a, &b) == 2) {
    snprintf(what, sizeof what, "%u entries, at least %u needed", a, b);
  } else if ((p = strstr(msg, "Missing required mapping field: ")) != NULL) {
    snprintf(what, sizeof what, "required key '%s' missing", p + 32);
    strip_last_key(path); /* libcyaml's path ends at the last key it read, not the mapping's */
  } else if ((p = strstr(msg, "libyaml: ")) != NULL) {
    snprintf(what, sizeof what, "YAML syntax error: %s", p + 9);
  } else if (msg[0] && strncmp(msg, "Backtrace", 9) != 0) {
    snprintf(what, sizeof what, "%s", msg);
  } else {
    snprintf(what, sizeof what, "%s", cyaml_strerror(ce));
  }
  snprintf(out, outsz, "%s%s%s", path, path[0] ? ": " : "", what);
}

static int is_key_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
}

int mmc_yaml_key_line(const char* text, const char* key, int occurrence, int from_line) {
  if (!text) return 0;
  size_t kl = strlen(key);
  int line = 1, seen = 0;
  for (const char* p = text; *p;) {
    const char* eol = strchr(p, '\n');
    const char* end = eol ? eol : p + strlen(p);
    if (line >= from_line)
      for (const char* q = p; q + kl <= end && *q != '#'; q++) {
        if (strncmp(q, key, kl) != 0 || (q > p && is_key_char(q[-1]))) continue;
        const char* r = q + kl;
        while (r < end && (*r == ' ' || *r == '\t')) r++;
        if (r < end && *r == ':' && seen++ == occurrence) return line;
      }
    if (!eol) break;
    p = eol + 1;
    line++;
  }
  return 0;
}

static void walk(const cyaml_schema_field_t* f, int depth, int max_depth, mmc_suggester* sg) {
  for (; f && f->key && depth < max_depth; f++) {
    mmc_suggest_offer(sg, f->key);
    const cyaml_schema_value_t* v = &f->value;
    if ((v->type == CYAML_SEQUENCE || v->type == CYAML_SEQUENCE_FIXED) && v->sequence.entry) v = v->sequence.entry;
    if (v->type == CYAML_MAPPING) walk(v->mapping.fields, depth + 1, max_depth, sg);
  }
}

void mmc_yaml_suggest_walk(const cyaml_schema_field_t* fields, int max_depth, mmc_suggester* sg) {
  walk(fields, 0, max_depth, sg);
}

int mmc_yaml_fail(const mmc_yaml_doc* d, int line, char* err, size_t errsz, const char* fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (line > 0)
    snprintf(err, errsz, "%s:%d: %s", d->path, line, msg);
  else
    snprintf(err, errsz, "%s: %s", d->path, msg);
  return -1;
}

int mmc_num_rule_ok(const mmc_num_rule* r, double v) {
  if (r->lo_open ? !(v > r->lo) : !(v >= r->lo)) return 0;
  if (r->hi_open ? !(v < r->hi) : !(v <= r->hi)) return 0;
  return 1;
}

int mmc_yaml_number(const mmc_yaml_doc* d, int line, const char* field, const char* text, const mmc_num_rule* r,
                    double* out, char* err, size_t errsz) {
  double v;
  if (mmc_parse_double(text, &v) != MMC_PARSE_OK)
    return mmc_yaml_fail(d, line, err, errsz, "%s: '%s' is not a finite number (allowed %c%g, %g%c %s)", field, text,
                         r->lo_open ? '(' : '[', r->lo, r->hi, r->hi_open ? ')' : ']', r->unit);
  if (!mmc_num_rule_ok(r, v))
    return mmc_yaml_fail(d, line, err, errsz, "%s = %s is out of range (allowed %c%g, %g%c %s)", field, mmc_num_str(v).s,
                         r->lo_open ? '(' : '[', r->lo, r->hi, r->hi_open ? ')' : ']', r->unit);
  *out = v;
  return 0;
}

int mmc_yaml_opt_number(const mmc_yaml_doc* d, const char* block, const char* key, const char* text,
                        const mmc_num_rule* r, double* out, char* err, size_t errsz) {
  if (!text) return 0;
  char field[96];
  snprintf(field, sizeof field, "%s.%s", block, key);
  int line = mmc_yaml_key_line(d->text, key, 0, mmc_yaml_key_line(d->text, block, 0, 1));
  return mmc_yaml_number(d, line, field, text, r, out, err, errsz);
}

int mmc_yaml_opt_list(const mmc_yaml_doc* d, const char* block, const char* key, char* const* text, unsigned n,
                      const mmc_num_rule* r, double* out, int* n_out, char* err, size_t errsz) {
  if (!text) return 0;
  char field[96];
  int line = mmc_yaml_key_line(d->text, key, 0, mmc_yaml_key_line(d->text, block, 0, 1));
  for (unsigned i = 0; i < n; i++) {
    snprintf(field, sizeof field, "%s.%s[%u]", block, key, i);
    if (mmc_yaml_number(d, line, field, text[i], r, &out[i], err, errsz)) return -1;
  }
  *n_out = (int)n;
  return 0;
}
