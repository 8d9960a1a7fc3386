# mmc_report: `mmcsim report` as a library (report_make; report_jobs.c: the experiments as child processes; the
# figures with gnuplot, the self-contained HTML page).  It links mmc_exp for the kinds' report runs.
add_library(mmc_report STATIC report.c report_jobs.c report_figs.c report_html.c report_plot.c)
target_include_directories(mmc_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_report PUBLIC mmc_exp mmc_util mmc_params mmc_render PkgConfig::CJSON)
