# Tests of controllers/ (pure C: mmc_controllers, mmc_params, libm).
foreach(t ctl_pt1 ctl_pid ctl_attitude ctl_height ctl_yaw ctl_mixer ctl_flight ctl_setters ctl_design)
  mmc_test(${t} LIBS mmc_controllers mmc_params)
endforeach()
