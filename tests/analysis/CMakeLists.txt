# Tests of analysis/ (and of `mmcsim analyze`).
foreach(t ana_tf_test ana_vehicle_test ana_fit_test)
  add_executable(${t} ${t}.c)
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${t} PRIVATE mmc_analysis)
endforeach()
add_test(NAME analysis_tf COMMAND ana_tf_test)
add_test(NAME analysis_vehicle COMMAND ana_vehicle_test)
add_test(NAME analysis_fit COMMAND ana_fit_test)
