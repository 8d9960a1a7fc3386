# mmc_controllers: the flight controllers, pure C (no MuJoCo): PID, PT1, attitude
# cascade, height, yaw, horizontal position, mixer and the complete ctl_flight.
add_library(mmc_controllers STATIC
  ctl_pt1.c
  ctl_pid.c
  ctl_attitude.c
  ctl_height.c
  ctl_yaw.c
  ctl_position.c
  ctl_mixer.c
  ctl_hybrid.c
  ctl_adapt.c
  ctl_flight.c
  ctl_law.c
  ctl_plugin.c)
target_include_directories(mmc_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(mmc_controllers PUBLIC ${PROJECT_SOURCE_DIR}/include) # mmcsim/controller.h
target_link_libraries(mmc_controllers PUBLIC mmc_params ${CMAKE_DL_LIBS} ${MATH_LIB})
