# Tests of sweep/ (loading and case values; running: threads, shards, merge; signals; resume).
mmc_test(sweep_cases LIBS mmc_sweep)
mmc_test(sweep_run LIBS mmc_sweep MMCSIM)
mmc_test(sweep_signal LIBS PkgConfig::CJSON MMCSIM)
mmc_test(sweep_resume LIBS PkgConfig::CJSON MMCSIM TIMEOUT 300)
mmc_test(sweep_fields LIBS mmc_sweep PkgConfig::CJSON MMCSIM TIMEOUT 300)
mmc_test(sweep_logs LIBS mmc_sweep mmc_report PkgConfig::CJSON MMCSIM TIMEOUT 300)
mmc_test(sweep_engine_lag LIBS mmc_sweep mmc_analysis PkgConfig::CJSON MMCSIM TIMEOUT 900)
