# mmc_lib: the library API (mmcsim.h) over the simulation core and the kinds.
add_library(mmc_lib STATIC mmcsim.c)
target_include_directories(mmc_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_lib PUBLIC mmc_exp mmc_sim)
