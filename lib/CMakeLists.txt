# mmc_lib: the library API (include/mmcsim/mmcsim.h) over the simulation core and the kinds, as an
# archive for the tests; libmmcsim: every layer in one shared library with a versioned soname, the
# public headers, the pkg-config file and the CMake package, installed by `cmake --install`.
add_library(mmc_lib STATIC mmcsim.c)
target_include_directories(mmc_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(mmc_lib PUBLIC mmc_exp mmc_sim)

# The archives whose objects make up libmmcsim, highest layer first.
set(MMC_LIB_PARTS mmc_lib mmc_view mmc_sweep mmc_report mmc_exp mmc_analysis mmc_sim mmc_render mmc_controllers
  mmc_plugin mmc_params mmc_util)
set(objs)
set(incs)
foreach(t ${MMC_LIB_PARTS})
  list(APPEND objs $<TARGET_OBJECTS:${t}>)
  list(APPEND incs $<TARGET_PROPERTY:${t},INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
add_library(libmmcsim SHARED ${objs})
set_target_properties(libmmcsim PROPERTIES
  OUTPUT_NAME mmcsim
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libmmcsim.map
  EXPORT_NAME mmcsim)
# The stable API (mmcsim_*) under the version node MMCSIM_0; the layers' own functions, which the
# mmcsim command uses, under MMCSIM_PRIVATE (no promise to programs); nothing else is exported.
target_link_options(libmmcsim PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libmmcsim.map
  -Wl,--no-undefined)
target_link_libraries(libmmcsim PRIVATE mujoco::mujoco PkgConfig::GSL PkgConfig::CYAML PkgConfig::CJSON
  PkgConfig::OSMESA PkgConfig::PNG PkgConfig::CCD PkgConfig::YAML PkgConfig::GLFW Threads::Threads ${CMAKE_DL_LIBS} ${MATH_LIB})
target_include_directories(libmmcsim
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${incs})
add_library(mmcsim::mmcsim ALIAS libmmcsim)
# The layers' headers, for the mmcsim command (which links libmmcsim like any other program, and
# is the one user of MMCSIM_PRIVATE).
add_library(mmc_private_headers INTERFACE)
target_include_directories(mmc_private_headers INTERFACE ${incs})

install(TARGETS libmmcsim EXPORT mmcsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/mmcsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mmcsimTargets NAMESPACE mmcsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmcsim)
include(CMakePackageConfigHelpers)
configure_package_config_file(mmcsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mmcsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmcsim PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmcsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmcsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mmcsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmcsim)
# relocatable: the prefix found from the .pc file's own place (pkg-config's pcfiledir)
file(RELATIVE_PATH MMC_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(mmcsim.pc.in ${CMAKE_CURRENT_BINARY_DIR}/mmcsim.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmcsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# The models and scenarios, so that an installed mmcsim runs them (share/mmcsim/scenarios/*.yaml name
# their models as ../models/, as in the source tree).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mmcsim)
