# mmc_analysis: the paper's linear analysis in plain C + GSL (no MuJoCo).
add_library(mmc_analysis STATIC ana_poly.c ana_tf.c ana_vehicle.c ana_hybrid.c ana_design.c ana_report.c ana_json.c ana_fit.c ana_engine.c ana_compare.c ana_loops.c)
target_include_directories(mmc_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_analysis PUBLIC mmc_util mmc_params PkgConfig::GSL PkgConfig::CJSON ${MATH_LIB})
