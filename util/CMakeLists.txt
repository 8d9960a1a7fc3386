# mmc_util: the one utility layer every other folder shares (pure C + POSIX, libcyaml for the YAML
# helpers): files (mkdir -p, atomic writes, reading, removal), output directories (lock, manifest),
# strict number parsing, did-you-mean, typed errors, time, seeded random numbers, units and clamping,
# YAML error helpers.
add_library(mmc_util STATIC mmc_fs.c mmc_outdir.c mmc_parse.c mmc_suggest.c mmc_err.c mmc_time.c mmc_rng.c mmc_yaml.c mmc_json.c)
target_include_directories(mmc_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_util PUBLIC PkgConfig::CYAML PkgConfig::CJSON Threads::Threads ${MATH_LIB})
