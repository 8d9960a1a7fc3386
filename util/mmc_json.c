#include "mmc_json.h"

#include <math.h>

cJSON* mmc_json_num(double v) { return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull(); }

void mmc_json_add(cJSON* o, const char* key, double v) { cJSON_AddItemToObject(o, key, mmc_json_num(v)); }
