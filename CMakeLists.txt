cmake_minimum_required(VERSION 3.16)
project(Helmsman VERSION 0.1.0 LANGUAGES CXX)

# Helmsman: ship manoeuvring simulation and control, built from plugins.
# Layout: framework/ (core library), plugins/ (one shared library per folder),
# tools/ (the helmsman CLI), tests/ (integration and validation tests).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Every product and sum is rounded on its own: GCC would otherwise fuse them into one
# multiply-add in code compiled for a CPU that has one (nonlinear_3dof's AVX-512 form), and a
# number would depend on the CPU. Baseline x86-64 has no FMA, so this changes no result.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffp-contract=off)
endif()

include(GNUInstallDirs)
# Build tree mirrors the install tree: bin/helmsman finds ../lib/helmsman/plugins.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(HELMSMAN_PLUGIN_SUBDIR lib/helmsman/plugins)
set(HELMSMAN_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${HELMSMAN_PLUGIN_SUBDIR})
set(HELMSMAN_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/helmsman)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

option(HELMSMAN_BUILD_TESTS "Build the tests" ON)
option(HELMSMAN_BUILD_BENCHMARKS "Build the benchmarks" ON)
# HELMSMAN_WARNINGS, HELMSMAN_WERROR, HELMSMAN_SANITIZE, CMAKE_EXPORT_COMPILE_COMMANDS
# (cmake/HelmsmanBuildOptions.cmake; this tree only, not the installed package).
include(${CMAKE_SOURCE_DIR}/cmake/HelmsmanBuildOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# HDF5 output (timeseries.h5, sweep results.h5): the C library of Debian's libhdf5-dev,
# through its pkg-config file (FindHDF5 needs the C language enabled).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)

if(HELMSMAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(framework)

# helmsman_add_plugin(NAME SOURCES...): a plugin shared library in the plugin directory.
# The same file is installed with the CMake package, for out-of-tree plugins.
include(${CMAKE_SOURCE_DIR}/cmake/HelmsmanPlugin.cmake)

set(HELMSMAN_SKIP_PLUGINS "" CACHE STRING "Plugin folders (names under plugins/) not to build")
file(GLOB _plugin_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*)
foreach(dir ${_plugin_dirs})
  get_filename_component(_name ${dir} NAME)
  if(EXISTS ${dir}/CMakeLists.txt AND NOT _name IN_LIST HELMSMAN_SKIP_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(tools)

# --- install: the CMake package (find_package(Helmsman)) and the data --------------------
# <prefix>/lib/cmake/Helmsman: HelmsmanConfig.cmake (+ version), HelmsmanTargets.cmake
# (Helmsman::helmsman_core) and HelmsmanPlugin.cmake (helmsman_add_plugin). The example
# examples/pid_heading_plugin builds against it (test: tests/out_of_tree).
include(CMakePackageConfigHelpers)
set(HELMSMAN_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Helmsman)
install(EXPORT HelmsmanTargets NAMESPACE Helmsman:: DESTINATION ${HELMSMAN_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/HelmsmanConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/HelmsmanConfig.cmake
  INSTALL_DESTINATION ${HELMSMAN_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR
            HELMSMAN_PLUGIN_SUBDIR HELMSMAN_DATA_SUBDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/HelmsmanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/cmake/HelmsmanConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/HelmsmanConfigVersion.cmake
  cmake/HelmsmanPlugin.cmake
  DESTINATION ${HELMSMAN_CMAKE_INSTALL_DIR})

# Hull data and scenarios in <prefix>/share/helmsman (an installed `helmsman reproduce`
# finds <prefix>/share/helmsman/configs; the scenarios' ../../hulls paths still hold), the
# plot tool in <prefix>/share/helmsman/tools and bin/helmsman-plot linking to it (the
# script finds plot_lib/ beside its real path).
install(DIRECTORY hulls configs DESTINATION ${HELMSMAN_DATA_SUBDIR})
install(PROGRAMS tools/plot DESTINATION ${HELMSMAN_DATA_SUBDIR}/tools)
install(DIRECTORY tools/plot_lib DESTINATION ${HELMSMAN_DATA_SUBDIR}/tools
  PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
# After tools/ (CMP0082: install rules run in declaration order): replaces the copy that
# tools/CMakeLists.txt installs as bin/helmsman-plot with a relative symlink.
install(CODE "
  set(_bin \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  file(MAKE_DIRECTORY \"\${_bin}\")
  file(REMOVE \"\${_bin}/helmsman-plot\")
  file(RELATIVE_PATH _rel \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\"
       \"\${CMAKE_INSTALL_PREFIX}/${HELMSMAN_DATA_SUBDIR}/tools/plot\")
  message(STATUS \"Installing: \${_bin}/helmsman-plot -> \${_rel}\")
  file(CREATE_LINK \"\${_rel}\" \"\${_bin}/helmsman-plot\" SYMBOLIC)
")

if(HELMSMAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The benchmarks (tools/bench/README.md; tools/bench/run runs them and prints the table).
# Their sources are in tests/bench, not under tools/: their hand-written reference loops
# call plugins' physics kernels, and nothing under tools/ includes a plugin's header.
if(HELMSMAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()

# The warning flags on every target defined above (the framework, the tools, the plugins
# and the tests of this tree).
helmsman_apply_warnings(${CMAKE_SOURCE_DIR})

# The Python package `helmsman` (python/README.md): built only when pybind11 and the
# Python 3 development files are found; the rest of the tree builds without them.
if(EXISTS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
