# mmc_sim: the simulation core. A scenario file, one setup path (model numerics ->
# params: -> overrides), the tick loop with its hook table, sensors, the log, the
# stop request, metrics, the summary, frames, and the model checks of check-model.
add_library(mmc_sim STATIC
  sim_scenario.c
  sim_scenario_ctl.c
  sim_setup.c
  sim.c
  sim_sensors.c
  sim_engine.c
  sim_servo.c
  sim_wind.c
  sim_forces.c
  sim_waypoints.c
  sim_payload.c
  sim_plant.c
  sim_step_check.c
  sim_modules.c
  sim_log.c
  sim_stop.c
  sim_metrics.c
  sim_summary.c
  sim_frames.c
  sim_hud.c
  sim_check_model.c)
target_include_directories(mmc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_sim PUBLIC mmc_util mmc_params mmc_plugin mmc_controllers mmc_render
  mujoco::mujoco PkgConfig::CYAML PkgConfig::YAML PkgConfig::CJSON PkgConfig::CCD PkgConfig::GSL ${MATH_LIB})
