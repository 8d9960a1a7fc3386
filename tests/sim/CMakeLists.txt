# Tests of sim/ (the simulation core).
foreach(t sim_scenario sim_metrics sim_log sim_stop sim_diverge sim_sensors sim_check_model)
  mmc_test(${t} LIBS mmc_sim)
endforeach()
# Counting allocations interposes malloc on glibc's entry points: not with the sanitizers' own.
if(NOT MMC_SANITIZE)
  mmc_test(sim_noalloc LIBS mmc_sim)
endif()
mmc_test(sim_frames LIBS mmc_sim TIMEOUT 120 LSAN)
mmc_test(sim_determinism LIBS mmc_sim MMCSIM TIMEOUT 120 LSAN)
mmc_test(sim_threads LIBS mmc_sim Threads::Threads)
