# Tests of analysis/ (and of `mmcsim analyze`).
foreach(t tf vehicle fit engine)
  mmc_test(ana_${t} TEST analysis_${t} LIBS mmc_analysis)
endforeach()
