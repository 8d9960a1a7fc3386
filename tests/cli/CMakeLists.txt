# Tests of cli/: the mmcsim command as a user runs it.
mmc_test(cli_run LIBS mmc_exp MMCSIM)
mmc_test(cli_signal LIBS PkgConfig::CJSON MMCSIM)
mmc_test(cli_gimbal LIBS PkgConfig::CJSON MMCSIM)
mmc_test(cli_exp LIBS mmc_exp MMCSIM)
mmc_test(cli_analyze LIBS mmc_params PkgConfig::CJSON MMCSIM ARGS ${CMAKE_CURRENT_BINARY_DIR}/plot_data)
mmc_test(cli_video LIBS mmc_render MMCSIM TIMEOUT 180)
