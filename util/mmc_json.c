#include "mmc_json.h"

#include <math.h>

cJSON* mmc_json_num(double v) { return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull(); }

void mmc_json_add(cJSON* o, const char* key, double v) { cJSON_AddItemToObject(o, key, mmc_json_num(v)); }

void mmc_json_stamp(cJSON* o, const char* name) {
  /* added as usual (cJSON owns the keys), then moved to the front: name first, then the version */
  cJSON* v = cJSON_AddNumberToObject(o, "schema_version", MMC_JSON_SCHEMA_VERSION);
  cJSON* n = cJSON_AddStringToObject(o, "schema", name);
  if (!v || !n) return;
  cJSON_InsertItemInArray(o, 0, cJSON_DetachItemViaPointer(o, v)); /* an object is a list of named items */
  cJSON_InsertItemInArray(o, 0, cJSON_DetachItemViaPointer(o, n));
}
