/* mmc_parse: strict number parsing, the one place every input number goes through
 * (scenario and sweep files, --set, command-line options).  strtod alone accepts
 * "3x" as 3 and "" as 0; these do not. */
#ifndef MMC_PARSE_H
#define MMC_PARSE_H

enum {
  MMC_PARSE_OK = 0,
  MMC_PARSE_NOT_A_NUMBER = -1, /* empty, trailing text, or out of double's range */
  MMC_PARSE_NOT_FINITE = -2,   /* "nan", "inf", "infinity": numbers to strtod, never to us */
};

/* Parse s as a finite double: the whole string (trailing blanks or tabs allowed), not beyond
 * double's range (1e400); an underflow is the nearest double (4.9e-324, the smallest denormal, is a
 * number).  Returns MMC_PARSE_OK and sets *out, or a negative code and leaves *out alone. */
int mmc_parse_double(const char* s, double* out);

/* Parse s as a whole decimal integer in [lo, hi] (strtol's leading blanks and sign; nothing after the
 * digits): 0 and *out set, or -1 and *out left alone.  The command-line counts (--jobs, --shard, ...). */
int mmc_parse_long(const char* s, long lo, long hi, long* out);

/* v as text with as few digits as read back to v exactly (at least %g's 6, at most 17), for
 * messages: "1000000.0000001 is out of range (allowed (0, 1e+06])" shows why.  In an argument list:
 * printf("%s", mmc_num_str(v).s) (C11: the temporary lives to the end of the full expression). */
typedef struct mmc_num_text {
  char s[32];
} mmc_num_text;
mmc_num_text mmc_num_str(double v);

#endif
