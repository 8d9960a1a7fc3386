/* mmc_json: numbers into cJSON documents.  JSON has no NaN or Inf: a value that is not finite
 * becomes null (a missing measurement, an infinite margin), never a number that parses as garbage. */
#ifndef MMC_JSON_H
#define MMC_JSON_H

#include <cjson/cJSON.h>

/* A number, or null when v is not finite. */
cJSON* mmc_json_num(double v);
/* o[key] = mmc_json_num(v). */
void mmc_json_add(cJSON* o, const char* key, double v);

/* The version of the documents' layouts (docs/JSON.md and docs/schema/): raised when a field is
 * removed, renamed or changes its meaning or unit; new fields do not raise it. */
#define MMC_JSON_SCHEMA_VERSION 3
/* Put "schema": name and "schema_version" first in the document o (name: "mmcsim.run",
 * "mmcsim.analyze", ... as docs/JSON.md lists them). */
void mmc_json_stamp(cJSON* o, const char* name);

#endif
