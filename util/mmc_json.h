/* mmc_json: numbers into cJSON documents.  JSON has no NaN or Inf: a value that is not finite
 * becomes null (a missing measurement, an infinite margin), never a number that parses as garbage. */
#ifndef MMC_JSON_H
#define MMC_JSON_H

#include <cjson/cJSON.h>

/* A number, or null when v is not finite. */
cJSON* mmc_json_num(double v);
/* o[key] = mmc_json_num(v). */
void mmc_json_add(cJSON* o, const char* key, double v);

#endif
