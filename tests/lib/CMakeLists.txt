# Tests of lib/ (the library API, mmcsim.h).
mmc_test(lib_api LIBS mmc_lib PkgConfig::CJSON MMCSIM)
