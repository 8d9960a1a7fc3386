# Tests of lib/ (the library API, mmcsim.h).
mmc_test(lib_api LIBS mmc_lib PkgConfig::CJSON Threads::Threads MMCSIM)
# Installed into a temporary prefix, the example built through pkg-config and find_package and run.
add_test(NAME lib_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(lib_install PROPERTIES TIMEOUT 120)
