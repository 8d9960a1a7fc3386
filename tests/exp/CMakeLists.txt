# Tests of exp/ (the experiment kinds, each against analysis/).
foreach(t exp_flight exp_hybrid exp_adapt exp_freq exp_gain exp_rate exp_lin exp_ident_inertia exp_ident_servo exp_gimbal exp_gimbal_freq exp_conv exp_compare exp_presets)
  mmc_test(${t} LIBS mmc_exp MMCSIM)
endforeach()
