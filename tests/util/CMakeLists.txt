# util/: file-system helpers, parsing, did-you-mean, errors, random numbers, YAML helpers (pure C, no MuJoCo)
foreach(t util_fs util_suggest util_parse util_err util_rng util_yaml)
  mmc_test(${t} LIBS mmc_util)
endforeach()
