# mmc_params: the canonical parameter set; mmc_paper: the paper's printed values (mmc_paper.h)
add_library(mmc_params STATIC mmc_params.c mmc_paper.c)
target_include_directories(mmc_params PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_params PUBLIC mmc_util ${MATH_LIB})
