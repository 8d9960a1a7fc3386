# Tests of params/ (the parameter list, the paper's printed values).
foreach(t params params_paper)
  mmc_test(${t} LIBS mmc_params)
endforeach()
