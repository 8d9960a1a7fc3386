# The fault-injection layer: mmcsim run as a user runs it, under the faults it
# must survive: another process on the same --out, signals at any point (every catchable one, and
# again during the shutdown), a full disk (an LD_PRELOAD shim that fails write(2) and rename(2)),
# links planted in the output directory, paths too long, stale files of an earlier run.  Each test
# checks that nothing outside --out changed, that the final files are whole or absent, and the exit
# code and message.  About 25 s in all (the signal trials the most).
add_library(mmc_enospc_shim MODULE enospc_shim.c)
target_link_libraries(mmc_enospc_shim PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(mmc_enospc_shim PROPERTIES PREFIX "")

mmc_test(rel_enospc LIBS PkgConfig::CJSON MMCSIM ARGS $<TARGET_FILE:mmc_enospc_shim> TIMEOUT 120)
mmc_test(rel_lock LIBS PkgConfig::CJSON MMCSIM TIMEOUT 120)
mmc_test(rel_signal LIBS PkgConfig::CJSON MMCSIM TIMEOUT 180)
mmc_test(rel_symlink LIBS PkgConfig::CJSON MMCSIM TIMEOUT 120)
mmc_test(rel_stale LIBS PkgConfig::CJSON MMCSIM TIMEOUT 120)
mmc_test(rel_progress LIBS mmc_sweep MMCSIM TIMEOUT 180)
target_include_directories(rel_progress_test PRIVATE ${CMAKE_SOURCE_DIR}/cli) # CLI_PROGRESS_LINE_S
mmc_test(rel_paths LIBS PkgConfig::CJSON MMCSIM TIMEOUT 120)
