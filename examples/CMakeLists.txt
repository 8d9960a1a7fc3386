# The examples, built against an installed mmcsim:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
cmake_minimum_required(VERSION 3.18)
project(mmcsim_examples LANGUAGES C)
find_package(mmcsim 0.1 REQUIRED)
add_executable(hold_pitch hold_pitch.c)
target_link_libraries(hold_pitch PRIVATE mmcsim::mmcsim m)
