# Tests of controllers/ (pure C: mmc_controllers, mmc_params, libm).
foreach(t ctl_pt1 ctl_pid ctl_attitude ctl_height ctl_yaw ctl_mixer ctl_flight ctl_setters ctl_design)
  add_executable(${t}_test ${t}_test.c)
  target_include_directories(${t}_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${t}_test PRIVATE mmc_controllers mmc_params ${MATH_LIB})
  add_test(NAME ${t} COMMAND ${t}_test)
endforeach()
