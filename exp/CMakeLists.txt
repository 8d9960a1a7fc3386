# mmc_exp: the kinds of `mmcsim run` as one table (exp_kinds.c), each checked against analysis/.
add_library(mmc_exp STATIC
  exp_kinds.c
  exp_flight.c
  exp_plant.c
  exp_presets.c
  exp_freq.c
  exp_gain.c
  exp_rate.c
  exp_lin.c
  exp_ident.c
  exp_ident_kinds.c
  exp_conv.c
  exp_parts.c)
target_include_directories(mmc_exp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_exp PUBLIC mmc_sim mmc_analysis Threads::Threads)
