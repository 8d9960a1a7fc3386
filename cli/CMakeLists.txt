# mmcsim: the command line (argv, stdout, exit codes, --help); everything else is in the libraries.
add_executable(mmcsim mmcsim.c cli_run.c cli_progress.c cli_analyze.c cli_bench.c cli_sweep.c cli_report.c cli_check_model.c)
set_target_properties(mmcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(mmcsim PRIVATE MMC_VERSION="${PROJECT_VERSION}")
target_link_libraries(mmcsim PRIVATE mmc_sweep mmc_exp mmc_sim mmc_report mmc_analysis mmc_params mujoco::mujoco
  PkgConfig::CJSON)
