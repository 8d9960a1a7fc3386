# Tests mirror the source layout: tests/<folder>/ holds the tests of <folder>/.
#
# mmc_test(NAME <ctest name> LIBS <libraries> [ARGS <arguments>...] [MMCSIM] [TIMEOUT s] [LSAN])
#   builds tests/<folder>/<name>_test.c, linked with LIBS; MMCSIM passes the mmcsim executable as the
#   first argument; LSAN points LeakSanitizer at Mesa's per-context leak (tests/render/lsan.supp).
#   A missing source file is a configuration error, never a silently dropped test.
function(mmc_test name)
  cmake_parse_arguments(T "MMCSIM;LSAN" "TIMEOUT" "LIBS;ARGS;SOURCES" ${ARGN})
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
  add_test(NAME ${name} COMMAND ${name}_test ${args})
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_LSAN)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
  endif()
endfunction()

add_subdirectory(util)
add_subdirectory(params)
add_subdirectory(controllers)
add_subdirectory(analysis)
add_subdirectory(plugin)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(exp)
add_subdirectory(sweep)
add_subdirectory(report)
add_subdirectory(lib)
add_subdirectory(cli)
add_subdirectory(layers)     # the layers of docs/ARCHITECTURE.md, checked
add_subdirectory(bad_inputs) # the bad-input corpus
add_subdirectory(fuzz)       # the scenario loader's fuzz target, replayed over its corpus
