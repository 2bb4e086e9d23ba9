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

# The FMI 2.0 co-simulation units (`ftsim fmu`, docs/embedding.md "FMUs"): the FMU's binary, a
# thin layer over libftsim.so.0 that exports only the fmi2* functions, and the bundle of it with
# libftsim.so.0 and the libraries they need (tools/fmu_bundle.sh -> fmu/linux64/, next to the
# ftsim program, which zips it into each FMU). Only here: it needs the shared C library.
add_library(ftsim_fmu MODULE ${PROJECT_SOURCE_DIR}/src/fmu/fmu_slave.cpp
  ${PROJECT_SOURCE_DIR}/src/fmu/variables.cpp)
target_include_directories(ftsim_fmu PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(ftsim_fmu PRIVATE ${FTSIM_WARNINGS} -fvisibility=hidden
  -fvisibility-inlines-hidden)
target_link_libraries(ftsim_fmu PRIVATE ftsim_c)
target_link_options(ftsim_fmu PRIVATE -Wl,--no-undefined -Wl,--as-needed)
set_target_properties(ftsim_fmu PROPERTIES PREFIX "" OUTPUT_NAME ftsim_fmu)
set(FTSIM_FMU_BUNDLE ${PROJECT_BINARY_DIR}/fmu/linux64)
add_custom_command(OUTPUT ${FTSIM_FMU_BUNDLE}/ftsim_fmu.so
  COMMAND ${PROJECT_SOURCE_DIR}/tools/fmu_bundle.sh $<TARGET_FILE:ftsim_fmu>
          $<TARGET_FILE:ftsim_c> ${FTSIM_FMU_BUNDLE}
  DEPENDS ftsim_fmu ftsim_c ${PROJECT_SOURCE_DIR}/tools/fmu_bundle.sh
  COMMENT "Bundling the FMU binaries (fmu/linux64)" VERBATIM)
add_custom_target(ftsim_fmu_bundle ALL DEPENDS ${FTSIM_FMU_BUNDLE}/ftsim_fmu.so)
install(DIRECTORY ${FTSIM_FMU_BUNDLE}/ DESTINATION ${CMAKE_INSTALL_LIBDIR}/ftsim/fmu/linux64
  USE_SOURCE_PERMISSIONS)
