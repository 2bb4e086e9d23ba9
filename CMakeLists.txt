cmake_minimum_required(VERSION 3.22)
project(ftsim VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FTSIM_WERROR "Treat warnings as errors" ON)
set(FTSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # GCC 12 false positives (PR105651); clang lacks them
  list(APPEND FTSIM_WARNINGS -Wno-restrict -Wno-array-bounds -Wno-stringop-overflow)
endif()
if(FTSIM_WERROR)
  list(APPEND FTSIM_WARNINGS -Werror)
endif()

# Sanitizer build (CI: tools/test.sh, build-asan/): AddressSanitizer + UBSan on everything.
option(FTSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets of every typed reader (fuzz/, clang only; see fuzz/README.md).
option(FTSIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
# The Python package (python/, built by scikit-build-core: `pip install ./python` sets both):
# the extension module, and position-independent objects of the library for it. Without
# FTSIM_PROGRAMS only the library and the module are built (no CLI, tests, benchmarks).
option(FTSIM_PYTHON "Build the Python extension module ftsim._native (python/)" OFF)
option(FTSIM_PROGRAMS "Build the ftsim executable, the tests and the benchmarks" ON)
option(FTSIM_BENCHMARKS "Build the benchmarks in bench/ (off in the sanitizer build)" ON)
if(FTSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# UBSan alone (no ASan): the fast build for long fuzz runs (tools/fuzz_build.sh, fuzz/README.md).
option(FTSIM_SANITIZE_UB "Build with UndefinedBehaviorSanitizer only" OFF)
if(FTSIM_SANITIZE_UB AND NOT FTSIM_SANITIZE)
  add_compile_options(-fsanitize=undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=undefined)
endif()
if(FTSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FTSIM_FUZZ needs clang (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
# Debian ships two NLoptConfig.cmake: cmake/nlopt (NLopt::nlopt, the C library ftsim links) and
# cmake/nlopt_cxx (NLopt::nlopt_cxx). Which one find_package takes depends on the CMake version:
# CMake 4 (the one FMPy pulls into the venv, used by the Python module's build) takes nlopt_cxx.
if(NOT TARGET NLopt::nlopt)
  get_filename_component(FTSIM_NLOPT_CMAKE_DIR "${NLopt_DIR}/.." ABSOLUTE)
  unset(NLopt_DIR)
  unset(NLopt_DIR CACHE)
  find_package(NLopt REQUIRED CONFIG NO_DEFAULT_PATH PATHS "${FTSIM_NLOPT_CMAKE_DIR}/nlopt")
endif()
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)  # imgcodecs: tests only
find_package(PNG REQUIRED)
find_package(fmt REQUIRED)  # Dragonbox shortest digits for the CSV (record/number_format)
# SUNDIALS (Debian 12 ships 6.4 without CMake config files): find by hand.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
find_library(SUNDIALS_CVODE_LIB sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial REQUIRED)
# Waterway meshes: NetCDF (UGRID, D-Flow FM, FVCOM) and PROJ (coordinate reference systems).
find_package(netCDF CONFIG REQUIRED)
find_package(PROJ CONFIG REQUIRED)
# GDAL: survey rasters (src/environment/raster_grid.cpp) and GIS layers (ftsim export,
# src/cli/gis_export.cpp, docs/gis.md), opened on first use like NetCDF and PROJ
# (core/shared_library.hpp): the headers only, no link.
find_package(GDAL CONFIG REQUIRED)
get_target_property(FTSIM_GDAL_INCLUDE GDAL::GDAL INTERFACE_INCLUDE_DIRECTORIES)

# Every module under src/ (except the CLI) goes into one library; modules are folders.
file(GLOB_RECURSE FTSIM_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER FTSIM_LIB_SOURCES EXCLUDE REGEX "/src/(cli|plot)/|/src/fmu/fmu_slave\\.cpp$")
# OBJECT library: every object (and its static registrations) is linked into each program.
add_library(ftsim_lib OBJECT ${FTSIM_LIB_SOURCES})
target_include_directories(ftsim_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(ftsim_lib SYSTEM PUBLIC ${SUNDIALS_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
target_compile_options(ftsim_lib PRIVATE ${FTSIM_WARNINGS})
# INTERFACE: the programs, tests and fuzz targets find the shipped files by it; the library does
# not, so its objects do not depend on where the checkout is (ccache shares them across clones).
target_compile_definitions(ftsim_lib INTERFACE FTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ftsim_lib PUBLIC Eigen3::Eigen pugixml::pugixml nlohmann_json::nlohmann_json
  NLopt::nlopt Ceres::ceres ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB} opencv_core
  opencv_imgproc PNG::PNG netCDF::netcdf PROJ::proj ${CMAKE_DL_LIBS})
target_link_libraries(ftsim_lib PRIVATE fmt::fmt)
# NetCDF and PROJ (and their ~50 libraries: HDF5, curl, TLS, sqlite, ICU, ...) are opened on first
# use (core/shared_library.hpp) by the only two files that call them, so a command that reads
# no NetCDF mesh and transforms no coordinates never loads them (issue 9). The programs link
# with --as-needed, which drops them from the libraries loaded at start.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/environment/mesh_readers.cpp PROPERTIES
  COMPILE_DEFINITIONS "FTSIM_NETCDF_LIBRARY=\"$<TARGET_SONAME_FILE_NAME:netCDF::netcdf>\"")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/environment/geo_frame.cpp PROPERTIES
  COMPILE_DEFINITIONS "FTSIM_PROJ_LIBRARY=\"$<TARGET_SONAME_FILE_NAME:PROJ::proj>\"")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/environment/raster_grid.cpp PROPERTIES
  COMPILE_OPTIONS "-isystem;${FTSIM_GDAL_INCLUDE}"
  COMPILE_DEFINITIONS "FTSIM_GDAL_LIBRARY=\"$<TARGET_SONAME_FILE_NAME:GDAL::GDAL>\"")
# Position-independent in every build: the Python module (python/, built by scikit-build-core in
# build-python/) links these same objects, so its compile lines equal build/'s and ccache serves
# them instead of compiling the library a second time. -fno-semantic-interposition (GCC; clang's
# default) keeps the inlining across functions of a non-PIC build.
set_target_properties(ftsim_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(ftsim_lib PRIVATE -fno-semantic-interposition)
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/capi/ftsim_c.cpp PROPERTIES
  COMPILE_DEFINITIONS "FTSIM_VERSION_STRING=\"${PROJECT_VERSION}\"")
if(FTSIM_PYTHON)
  add_subdirectory(python)
endif()
# The shared library is for hosts built without sanitizers: a sanitized .so needs the sanitizer
# runtime of the host program (the sanitizer build tests the interface through ftsim_capi_tests,
# which links the objects, and fuzz_capi).
set(FTSIM_SHARED_C OFF)
if((NOT FTSIM_PYTHON OR FTSIM_PROGRAMS) AND NOT FTSIM_SANITIZE AND NOT FTSIM_FUZZ)
  set(FTSIM_SHARED_C ON)
  include(cmake/ftsim_c.cmake)  # libftsim.so.0, the C interface, and its install rules
endif()
if(NOT FTSIM_PROGRAMS)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Plotting in its own library, linked only into the programs that plot. Images are drawn with
# OpenCV core/imgproc (also used by planning) and read/written as PNG through libpng
# (io/png.hpp), never through imgcodecs, whose ~140 codec libraries would load with every
# command (issue 9: `ftsim --help` in a few ms). imgcodecs is linked into the tests only.
file(GLOB FTSIM_PLOT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/plot/*.cpp)
add_library(ftsim_plot OBJECT ${FTSIM_PLOT_SOURCES})
target_include_directories(ftsim_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(ftsim_plot PRIVATE ${FTSIM_WARNINGS})
target_link_libraries(ftsim_plot PUBLIC ftsim_lib opencv_core opencv_imgproc PNG::PNG)

file(GLOB FTSIM_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(ftsim ${FTSIM_CLI_SOURCES})
target_compile_options(ftsim PRIVATE ${FTSIM_WARNINGS})
# minizip (zlib's contrib): `ftsim fmu` writes the FMU's zip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
target_link_libraries(ftsim PRIVATE ftsim_lib ftsim_plot CLI11::CLI11 PkgConfig::MINIZIP)
target_link_options(ftsim PRIVATE -Wl,--as-needed)  # only the libraries it calls (see above)
# (Only that file's compile line changes: the other objects of the CLI stay shared in ccache.)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/cli/gis_export.cpp PROPERTIES
  COMPILE_OPTIONS "-isystem;${FTSIM_GDAL_INCLUDE}"
  COMPILE_DEFINITIONS "FTSIM_GDAL_LIBRARY=\"$<TARGET_SONAME_FILE_NAME:GDAL::GDAL>\"")

enable_testing()
file(GLOB_RECURSE FTSIM_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp)
list(FILTER FTSIM_TEST_SOURCES EXCLUDE REGEX "/tests/capi/")
add_executable(ftsim_tests ${FTSIM_TEST_SOURCES})
target_compile_options(ftsim_tests PRIVATE ${FTSIM_WARNINGS})
target_include_directories(ftsim_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ftsim_tests PRIVATE ftsim_lib ftsim_plot ${OpenCV_LIBS} GTest::gtest
  GTest::gtest_main)  # the tests read plots back with imgcodecs
target_compile_definitions(ftsim_tests PRIVATE FTSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(ftsim_tests ftsim)
include(GoogleTest)
# The calibration reruns (CalibrationReproducibleSlow.*) run each stage's zigzags on two threads:
# ctest gives them both cores (PROCESSORS 2), so a -j2 run does not halve their speed.
gtest_discover_tests(ftsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "-CalibrationReproducibleSlow.*")
gtest_discover_tests(ftsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "CalibrationReproducibleSlow.*" PROPERTIES PROCESSORS 2)
# The C interface's tests (tests/capi/, docs/embedding.md): their own small program, so they
# build without the whole suite; and the embedding example against the installed package.
file(GLOB FTSIM_CAPI_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/capi/*.cpp)
add_executable(ftsim_capi_tests ${FTSIM_CAPI_TEST_SOURCES})
target_compile_options(ftsim_capi_tests PRIVATE ${FTSIM_WARNINGS})
target_link_libraries(ftsim_capi_tests PRIVATE ftsim_lib GTest::gtest GTest::gtest_main)
gtest_discover_tests(ftsim_capi_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60)
if(FTSIM_SHARED_C)
  add_test(NAME Embed.InstalledPackageKeepsTheFoldingLine
    COMMAND ${PROJECT_SOURCE_DIR}/tools/test_embed.sh ${PROJECT_BINARY_DIR}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The FMUs (`ftsim fmu`, python/tests/test_fmu.py) checked with FMPy in the project's venv
  # (tools/setup.sh: python/requirements.txt): only where the shared C library and the FMU
  # bundle are built.
  set(FTSIM_TEST_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH
    "the Python of the pytest tests run by ctest (FMPy installed)")
  add_test(NAME Fmu.FmpyCoSimulation
    COMMAND ${FTSIM_TEST_PYTHON} -m pytest -q -p no:cacheprovider python/tests/test_fmu.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Fmu.FmpyCoSimulation PROPERTIES
    ENVIRONMENT "FTSIM_CLI=$<TARGET_FILE:ftsim>")
endif()
# GIS layers and the study report (docs/gis.md): ogrinfo, pyproj and headless Chromium.
add_test(NAME Gis.ExportAndStudyReport COMMAND ${PROJECT_SOURCE_DIR}/tools/test_gis.sh
  ${PROJECT_BINARY_DIR} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The run results the docs quote (docs/studies.md, ...) are this build's: tools/doc_results.py
# reruns them (a subset of the Western Scheldt study against its committed digest) and diffs.
add_test(NAME Docs.ResultsAreCurrent
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/doc_results.py --check --ftsim $<TARGET_FILE:ftsim>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.ResultsAreCurrent PROPERTIES PROCESSORS 2)
# Style: every C++ source is clang-formatted (.clang-format); fails when clang-format is missing.
add_test(NAME Style.ClangFormat COMMAND ${PROJECT_SOURCE_DIR}/tools/format_check.sh)

file(GLOB FTSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
if(NOT FTSIM_BENCHMARKS)
  set(FTSIM_BENCH_SOURCES "")
endif()
foreach(src ${FTSIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ftsim_lib benchmark::benchmark benchmark::benchmark_main)
endforeach()

# The fuzz targets, and the replay of every input kept under tests/data/fuzz_regressions/<target>/
# (the findings of earlier runs, fuzz/README.md) through the target's entry point, as a ctest test
# FuzzRegressions.<target>: by the libFuzzer binary itself in a fuzzing build, by
# ftsim_fuzz_replay (all targets in one program, fuzz/replay_main.cpp) in any other.
file(GLOB FTSIM_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
set(FTSIM_FUZZ_TARGET_LIST "")
foreach(src ${FTSIM_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(APPEND FTSIM_FUZZ_TARGET_LIST "FTSIM_FUZZ_TARGET(${name})\n")
  if(FTSIM_FUZZ)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ftsim_lib)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    set_source_files_properties(${src} PROPERTIES
      COMPILE_DEFINITIONS "LLVMFuzzerTestOneInput=${name}_entry")
  endif()
endforeach()
if(NOT FTSIM_FUZZ)
  file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/fuzz_replay/fuzz_targets.inc
       CONTENT "${FTSIM_FUZZ_TARGET_LIST}")
  add_executable(ftsim_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp
                 ${FTSIM_FUZZ_SOURCES})
  target_include_directories(ftsim_fuzz_replay PRIVATE ${PROJECT_BINARY_DIR}/fuzz_replay)
  target_link_libraries(ftsim_fuzz_replay PRIVATE ftsim_lib)
  add_dependencies(ftsim_tests ftsim_fuzz_replay)
endif()
foreach(src ${FTSIM_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  set(dir ${PROJECT_SOURCE_DIR}/tests/data/fuzz_regressions/${name})
  file(GLOB inputs CONFIGURE_DEPENDS ${dir}/*)
  if(inputs)
    if(FTSIM_FUZZ)
      add_test(NAME FuzzRegressions.${name} COMMAND ${name} ${inputs}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(FuzzRegressions.${name} PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
    else()
      add_test(NAME FuzzRegressions.${name} COMMAND ftsim_fuzz_replay ${name} ${dir}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()
