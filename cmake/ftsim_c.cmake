# The C interface (include/ftsim/c/ftsim.h, docs/embedding.md): the shared library libftsim.so.0
# (the library's objects, only the ftsim_* symbols exported by a linker version script), and
# `cmake --install` rules for it, its header, a CMake package (find_package(ftsim) ->
# ftsim::ftsim) and a pkg-config file (ftsim.pc).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(ftsim_c SHARED)
target_link_libraries(ftsim_c PRIVATE ftsim_lib)
set(FTSIM_C_MAP ${PROJECT_SOURCE_DIR}/src/capi/ftsim.map)
target_link_options(ftsim_c PRIVATE -Wl,--version-script=${FTSIM_C_MAP} -Wl,--no-undefined
  -Wl,--as-needed)
set_target_properties(ftsim_c PROPERTIES OUTPUT_NAME ftsim EXPORT_NAME ftsim
  VERSION ${PROJECT_VERSION} SOVERSION 0 LINK_DEPENDS ${FTSIM_C_MAP})
target_include_directories(ftsim_c INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS ftsim_c EXPORT ftsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/ftsim/c/ftsim.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ftsim/c)
install(EXPORT ftsimTargets NAMESPACE ftsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ftsim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ftsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ftsimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ftsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ftsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ftsimConfig.cmake ${PROJECT_BINARY_DIR}/ftsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ftsim)
# The .pc file finds its prefix from where it is installed (--prefix at install time).
string(REGEX REPLACE "[^/]+" ".." FTSIM_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(${PROJECT_SOURCE_DIR}/cmake/ftsim.pc.in ${PROJECT_BINARY_DIR}/ftsim.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/ftsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
