# Tests mirror the source layout: tests/<folder>/ holds the tests of <folder>/.
#
# mmc_test(<name> LIBS <libraries> [ARGS <arguments>...] [MMCSIM] [TIMEOUT s] [LSAN] [TEST <ctest name>]
#          [CASES <case>...] [LABELS <label>...])
#   builds tests/<folder>/<name>_test.c, linked with LIBS, as the ctest <name> (or TEST); MMCSIM passes
#   the mmcsim executable as the first argument; LSAN points LeakSanitizer at Mesa's per-context leak
#   (tests/render/lsan.supp).  CASES: one executable, one ctest <name>_<case> per case, the case as its
#   last argument.  A missing source file is a configuration error, never a silently dropped test.
function(mmc_test name)
  cmake_parse_arguments(T "MMCSIM;LSAN" "TIMEOUT;TEST" "LIBS;ARGS;SOURCES;CASES;LABELS" ${ARGN})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.c)
  if(NOT EXISTS ${src})
    message(FATAL_ERROR "mmc_test(${name}): ${src} does not exist")
  endif()
  add_executable(${name}_test ${src} ${T_SOURCES})
  target_include_directories(${name}_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${name}_test PRIVATE ${T_LIBS} mmc_util ${MATH_LIB})
  set(args ${T_ARGS})
  if(T_MMCSIM)
    set(args $<TARGET_FILE:mmcsim> ${args})
  endif()
  if(NOT T_TEST)
    set(T_TEST ${name})
  endif()
  set(tests ${T_TEST})
  if(T_CASES)
    set(tests)
    foreach(c ${T_CASES})
      add_test(NAME ${T_TEST}_${c} COMMAND ${name}_test ${args} ${c})
      list(APPEND tests ${T_TEST}_${c})
    endforeach()
  else()
    add_test(NAME ${T_TEST} COMMAND ${name}_test ${args})
  endif()
  if(T_TIMEOUT)
    set_tests_properties(${tests} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_LABELS)
    set_tests_properties(${tests} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_LSAN)
    set_tests_properties(${tests} PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
  endif()
endfunction()

foreach(layer ${MMC_LAYERS}) # tests/<folder>/ of each product folder (CMakeLists.txt)
  add_subdirectory(${layer})
endforeach()
add_subdirectory(layers)     # the layers of docs/ARCHITECTURE.md, checked
add_subdirectory(json)       # the JSON contract: every --json against docs/schema/
add_subdirectory(bad_inputs) # the bad-input corpus
add_subdirectory(fuzz)       # the scenario loader's fuzz target, replayed over its corpus
add_subdirectory(reliability) # faults: concurrent writers, signals, a full disk, planted links, long paths
add_subdirectory(slurm)       # scripts/slurm/ on a one-node Slurm cluster (label slurm)
