# mmcsim: the command line (argv, stdout, exit codes, --help); everything else is in libmmcsim, which
# it links like any other program (the layers' headers through mmc_private_headers).
add_executable(mmcsim mmcsim.c cli_run.c cli_progress.c cli_analyze.c cli_bench.c cli_sweep.c cli_report.c cli_check_model.c cli_plot.c cli_view.c)
set_target_properties(mmcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_compile_definitions(mmcsim PRIVATE MMC_VERSION="${PROJECT_VERSION}")
target_link_libraries(mmcsim PRIVATE libmmcsim mmc_private_headers mujoco::mujoco PkgConfig::CJSON PkgConfig::GSL
  PkgConfig::CYAML ${MATH_LIB})
install(TARGETS mmcsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
