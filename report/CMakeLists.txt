# mmc_report: the figures (gnuplot scripts) and the self-contained HTML page of `mmcsim report`.
add_library(mmc_report STATIC report_figs.c report_html.c)
target_include_directories(mmc_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_report PUBLIC mmc_util mmc_params mmc_render PkgConfig::CJSON)
