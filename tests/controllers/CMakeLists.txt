# Tests of controllers/ (pure C: mmc_controllers, mmc_params, libm).
foreach(t ctl_pt1 ctl_pid ctl_attitude ctl_height ctl_yaw ctl_position ctl_mixer ctl_flight ctl_setters ctl_design ctl_adapt)
  mmc_test(${t} LIBS mmc_controllers mmc_params)
endforeach()

# User controllers (controllers/ctl_plugin.c) through mmcsim run: the built-in cascade as a plugin, the
# PD example of examples/, bad plugins.
add_library(ctl_plugin_cascade MODULE ctl_plugin_cascade.c)
target_link_libraries(ctl_plugin_cascade PRIVATE mmc_controllers mmc_params)
add_library(ctl_plugin_pd MODULE ${PROJECT_SOURCE_DIR}/examples/pd_attitude.c)
target_include_directories(ctl_plugin_pd PRIVATE ${PROJECT_SOURCE_DIR}/include)
# the cascade re-implemented on the public header alone (nothing of the project linked)
add_library(ctl_plugin_mmc MODULE ${PROJECT_SOURCE_DIR}/examples/mmc_cascade.c)
target_include_directories(ctl_plugin_mmc PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(ctl_plugin_mmc PRIVATE m)
foreach(bad BAD_ABI NO_SYMBOL NAN_AFTER_1S)
  string(TOLOWER ${bad} b)
  add_library(ctl_plugin_${b} MODULE ctl_plugin_bad.c)
  target_include_directories(ctl_plugin_${b} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(ctl_plugin_${b} PRIVATE ${bad})
endforeach()
mmc_test(ctl_plugin LIBS PkgConfig::CJSON MMCSIM TIMEOUT 300
  ARGS $<TARGET_FILE:ctl_plugin_cascade> $<TARGET_FILE:ctl_plugin_pd> $<TARGET_FILE:ctl_plugin_bad_abi>
       $<TARGET_FILE:ctl_plugin_no_symbol> $<TARGET_FILE:ctl_plugin_nan_after_1s> $<TARGET_FILE:ctl_plugin_mmc>)
# The position loop's design check runs the analysis (transfer functions, margins) on the cascade.
mmc_test(ctl_position_design LIBS mmc_controllers mmc_analysis mmc_params)
