/* util/mmc_yaml: key lines, libcyaml's log, number rules. */
#include <string.h>

#include "mmc_yaml.h"
#include "test_util.h"

int main(void) {
  const char* text =
      "name: x   # kind: not this one\n"
      "params:\n"
      "  dl: 0.2\n"
      "schedule:\n"
      "  - {t_s: 1, roll_deg: 5}\n"
      "  - {t_s: 2}\n"
      "my_dl: 3\n";
  CHECK(mmc_yaml_key_line(text, "name", 0, 1) == 1);
  CHECK(mmc_yaml_key_line(text, "kind", 0, 1) == 0);    /* only in a comment */
  CHECK(mmc_yaml_key_line(text, "dl", 0, 1) == 3);      /* not "my_dl" */
  CHECK(mmc_yaml_key_line(text, "t_s", 1, 4) == 6);     /* the second entry after "schedule:" */
  CHECK(mmc_yaml_key_line(text, "dl", 0, 4) == 0);      /* my_dl is not dl */
  CHECK(mmc_yaml_key_line(NULL, "dl", 0, 1) == 0);

  const char* log = "Load: Invalid value\n  in sequence entry '2' (line: 9)\n  in mapping field 'schedule' (line: 4)\n";
  char buf[128];
  CHECK(mmc_yaml_log_line(log) == 9);
  mmc_yaml_log_field_path(log, buf, sizeof buf);
  CHECK(!strcmp(buf, "schedule[1]"));
  mmc_yaml_log_first_message(log, buf, sizeof buf);
  CHECK(!strcmp(buf, "Invalid value"));

  /* libcyaml's failures in our words, the field path first (as libcyaml 1.3.1 logs them) */
  mmc_yaml_describe("Load: Excessive entries (256 max) in sequence.\n  in sequence entry '256' (line: 300)\n"
                    "  in mapping field 'schedule' (line: 8)\n",
                    CYAML_ERR_SEQUENCE_ENTRIES_MAX, buf, sizeof buf);
  CHECK(!strcmp(buf, "schedule[256]: one entry too many: at most 256 entries ([0] to [255])"));
  mmc_yaml_describe("Load: Mapping field already seen: kind\n  in mapping field 'kind' (line: 6)\n",
                    CYAML_ERR_UNEXPECTED_EVENT, buf, sizeof buf);
  CHECK(!strcmp(buf, "key 'kind' given twice"));
  mmc_yaml_describe("Load: Expecting STRING, got event: SEQUENCE_START\n  in mapping field 'Kp_in' (line: 7)\n"
                    "  in mapping field 'params' (line: 6)\n",
                    CYAML_ERR_INVALID_VALUE, buf, sizeof buf);
  CHECK(!strcmp(buf, "params.Kp_in: expected a single value, found a list"));
  mmc_yaml_describe("Load: Backtrace:\n  in mapping field 'duration_s' (line: 4)\n", CYAML_ERR_ALIAS, buf, sizeof buf);
  CHECK(!strncmp(buf, "duration_s: YAML anchors and aliases", 36) && !strstr(buf, "Backtrace"));

  mmc_yaml_doc d = {"s.yaml", text};
  char err[256];
  double v = -1;
  mmc_num_rule r = {0.0, 1.0, 1, 0, "m"};
  CHECK(mmc_yaml_number(&d, 3, "params.dl", "0.2", &r, &v, err, sizeof err) == 0 && v == 0.2);
  CHECK(mmc_yaml_number(&d, 3, "params.dl", "0", &r, &v, err, sizeof err) == -1);
  CHECK(!strcmp(err, "s.yaml:3: params.dl = 0 is out of range (allowed (0, 1] m)"));
  CHECK(mmc_yaml_number(&d, 0, "params.dl", "3x", &r, &v, err, sizeof err) == -1);
  CHECK(!strcmp(err, "s.yaml: params.dl: '3x' is not a finite number (allowed (0, 1] m)"));
  CHECK(mmc_yaml_opt_number(&d, "params", "dl", NULL, &r, &v, err, sizeof err) == 0 && v == 0.2); /* absent */
  CHECK(mmc_yaml_opt_number(&d, "params", "dl", "2", &r, &v, err, sizeof err) == -1);
  CHECK(!strncmp(err, "s.yaml:3: params.dl = 2", 23)); /* the key's line, found under its block */
  char* list[2] = {"0.5", "nan"};
  double out[2];
  int n = 0;
  CHECK(mmc_yaml_opt_list(&d, "params", "dl", list, 2, &r, out, &n, err, sizeof err) == -1);
  CHECK(strstr(err, "params.dl[1]: 'nan' is not a finite number") != NULL);
  return TEST_SUMMARY();
}
