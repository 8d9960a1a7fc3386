# The scenario loader's fuzz target.  The libFuzzer build is
# scripts/fuzz.sh (clang -fsanitize=fuzzer); here the same file is a replay
# program run by ctest over the seed corpus and the regression cases, so that a
# crash found once stays fixed.
add_executable(fuzz_scenario_replay fuzz_scenario.c)
target_compile_definitions(fuzz_scenario_replay PRIVATE MMC_FUZZ_REPLAY)
target_link_libraries(fuzz_scenario_replay PRIVATE mmc_exp)
add_test(NAME fuzz_replay COMMAND fuzz_scenario_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus
         ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${CMAKE_SOURCE_DIR}/tests/bad_inputs/scenarios)
