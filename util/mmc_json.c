#include "mmc_json.h"

#include <math.h>
#include <string.h>

cJSON* mmc_json_num(double v) { return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull(); }

void mmc_json_add(cJSON* o, const char* key, double v) { cJSON_AddItemToObject(o, key, mmc_json_num(v)); }

void mmc_json_stamp(cJSON* o, const char* name) {
  if (!o) return;
  cJSON* v = cJSON_CreateNumber(MMC_JSON_SCHEMA_VERSION);
  cJSON* n = cJSON_CreateString(name);
  if (v) v->string = strdup("schema_version");
  if (n) n->string = strdup("schema");
  if (!v || !n || !v->string || !n->string) {
    cJSON_Delete(v);
    cJSON_Delete(n);
    return;
  }
  cJSON_InsertItemInArray(o, 0, v); /* an object is a list of named items: these two go first */
  cJSON_InsertItemInArray(o, 0, n);
}
