# mmc_exp: the experiment kinds of `mmcsim run`, each checked against analysis/.
add_library(mmc_exp STATIC
  exp_kind.c
  exp_freq.c
  exp_gain.c
  exp_rate.c
  exp_lin.c
  exp_ident.c
  exp_ident_kinds.c
  exp_gimbal.c)
target_include_directories(mmc_exp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/cli)
target_link_libraries(mmc_exp PUBLIC mmc_sim mmc_analysis)
