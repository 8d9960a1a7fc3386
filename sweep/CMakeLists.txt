# mmc_sweep: parameter grids and Monte Carlo over a base scenario, in threads; shards and merge.
add_library(mmc_sweep STATIC sweep_file.c sweep_case.c sweep_exec.c sweep_summary.c sweep_merge.c sweep_envelope.c)
target_include_directories(mmc_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_sweep PUBLIC mmc_exp mmc_sim mmc_analysis PkgConfig::GSL Threads::Threads)
