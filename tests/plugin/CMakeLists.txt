# Tests of plugin/ (ctest names plugin_*); the MJCF fixtures here are loaded by absolute path
# (MMC_SOURCE_DIR) and include the vehicle from models/.
foreach(t laws model dynamics threads gimbal engine)
  mmc_test(plugin_${t} LIBS mmc_plugin)
endforeach()
