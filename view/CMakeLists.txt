# mmc_view: the window of `mmcsim view` (GLFW from Debian's libglfw3-dev, MuJoCo's mjv_/mjr_): a
# simulation opened by exp_open, flown with sim_tick, paced to real time; the keys apart (view_keys).
add_library(mmc_view STATIC view.c view_keys.c)
target_include_directories(mmc_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_view PUBLIC mmc_exp mmc_sim mmc_render mmc_util PkgConfig::GLFW)
