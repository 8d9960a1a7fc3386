# Tests of sim/ (the simulation core).  A test that loads a scenario of the kinds (exp_scenario_load,
# which knows every kind and block) or opens a run through a kind's setup (tests/test_exp.h) links
# mmc_exp as well.
foreach(t sim_metrics sim_log sim_stop sim_check_model)
  mmc_test(${t} LIBS mmc_sim)
endforeach()
foreach(t sim_scenario sim_diverge sim_sensors sim_plausible sim_wind sim_mission sim_payload sim_engine)
  mmc_test(${t} LIBS mmc_sim mmc_exp)
endforeach()
# Counting allocations interposes malloc on glibc's entry points: not with the sanitizers' own.
if(NOT MMC_SANITIZE)
  mmc_test(sim_noalloc LIBS mmc_sim mmc_exp)
endif()
mmc_test(sim_frames LIBS mmc_sim mmc_exp TIMEOUT 120 LSAN)
mmc_test(sim_determinism LIBS mmc_sim mmc_exp MMCSIM TIMEOUT 120 LSAN)
mmc_test(sim_threads LIBS mmc_sim mmc_exp Threads::Threads)
