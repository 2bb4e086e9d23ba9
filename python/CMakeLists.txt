# ftsim._native, the extension module of the Python package (included from the root
# CMakeLists.txt with FTSIM_PYTHON=ON; `pip install .` from the project root configures it
# through scikit-build-core, pyproject.toml). It links the position-independent objects of
# ftsim_lib, so the module is self-contained apart from the system libraries the CLI uses too.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  # Outside scikit-build-core (which puts site-packages on CMAKE_PREFIX_PATH): ask nanobind.
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_native NB_STATIC src/native.cpp src/steering.cpp src/mesh.cpp)
target_link_libraries(_native PRIVATE ftsim_lib)
target_compile_options(_native PRIVATE -Wall -Wextra)
# The one version (project(... VERSION) in CMakeLists.txt; pyproject.toml reads it there too).
target_compile_definitions(_native PRIVATE FTSIM_VERSION="${PROJECT_VERSION}")
# NetCDF and PROJ stay direct dependencies of the module (the CLI drops them with --as-needed and
# opens them on first use): a wheel repair (auditwheel) then bundles them with the module, and
# core/shared_library.cpp finds the bundled, renamed copies when it opens them.
target_link_options(_native PRIVATE -Wl,--no-as-needed)
install(TARGETS _native LIBRARY DESTINATION ftsim)
# PROJ's database (CRS definitions), for a wheel whose bundled PROJ runs on a machine without
# PROJ's data: ftsim/__init__.py points PROJ_DATA at it when PROJ_DATA is not set.
find_file(FTSIM_PROJ_DB proj.db PATHS /usr/share/proj /usr/local/share/proj NO_DEFAULT_PATH)
if(FTSIM_PROJ_DB)
  install(FILES ${FTSIM_PROJ_DB} DESTINATION ftsim/proj)
endif()

# Type stubs of the module (ftsim/_native.pyi), generated from the compiled module.
nanobind_add_stub(_native_stub MODULE _native OUTPUT _native.pyi
                  PYTHON_PATH $<TARGET_FILE_DIR:_native> DEPENDS _native)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_native.pyi DESTINATION ftsim)
