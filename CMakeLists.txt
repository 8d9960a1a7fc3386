cmake_minimum_required(VERSION 3.18)
project(mmcsim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# Every layer's objects go into the shared libmmcsim (lib/CMakeLists.txt) as well as the tests' archives.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(MMC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_compile_options(-Wall -Wextra -pedantic -fno-semantic-interposition)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(MMC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(mujoco 2.2.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(CYAML REQUIRED IMPORTED_TARGET libcyaml)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng16)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_library(MATH_LIB m REQUIRED)
find_package(Threads REQUIRED)

# Absolute path of the source tree, for tests that load models and scenarios.
add_compile_definitions(MMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

enable_testing()

# The layers of docs/ARCHITECTURE.md, lowest first (util: mmc_util, mkdir -p, atomic writes, did-you-mean);
# tests/ mirrors the same folders.
set(MMC_LAYERS util params controllers analysis plugin render sim exp sweep report view lib cli)
foreach(layer ${MMC_LAYERS})
  add_subdirectory(${layer})
endforeach()
add_subdirectory(tests)
add_subdirectory(python)    # the Python package and its pytest tests
