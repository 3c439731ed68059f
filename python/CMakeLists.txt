# The Python package `helmsman` (python/README.md): the extension module _helmsman (pybind11,
# python/src/module.cpp) and the pure-Python package python/helmsman/, for Debian's
# /usr/bin/python3. Skipped, with a message, when pybind11 or the Python development files
# are missing: the rest of the tree builds without them.
#
# Build tree: <build>/python/helmsman/{__init__.py,_helmsman.*.so}, so that
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import helmsman"
# works; the module loads the plugins of <build>/lib/helmsman/plugins.
# Install: <prefix>/${HELMSMAN_PYTHON_INSTALL_DIR}/helmsman (default
# ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/helmsman); the installed module loads
# <prefix>/lib/helmsman/plugins.

option(HELMSMAN_BUILD_PYTHON "Build the Python package helmsman (python3-pybind11, python3-dev)" ON)
if(NOT HELMSMAN_BUILD_PYTHON)
  message(STATUS "helmsman Python package: off (HELMSMAN_BUILD_PYTHON=OFF)")
  return()
endif()

set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the helmsman package is built for (Debian's)")
find_package(Python3 QUIET COMPONENTS Interpreter Development)
if(NOT Python3_Interpreter_FOUND OR NOT Python3_Development_FOUND)
  message(STATUS "helmsman Python package: skipped (no Python 3 interpreter and development files at "
                 "${Python3_EXECUTABLE}; apt-get install python3-dev)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "helmsman Python package: skipped (pybind11 not found; apt-get install python3-pybind11)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(_numpy_missing)
  message(STATUS "helmsman Python package: note: numpy is not importable by ${Python3_EXECUTABLE}; "
                 "the package needs it at run time (apt-get install python3-numpy)")
endif()
message(STATUS "helmsman Python package: pybind11 ${pybind11_VERSION}, Python ${Python3_VERSION} (${Python3_EXECUTABLE})")

set(HELMSMAN_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages
    CACHE STRING "Where `cmake --install` puts the helmsman package (relative to the prefix, or absolute)")
if(IS_ABSOLUTE "${HELMSMAN_PYTHON_INSTALL_DIR}")
  set(_py_install_abs ${HELMSMAN_PYTHON_INSTALL_DIR})
else()
  set(_py_install_abs ${CMAKE_INSTALL_PREFIX}/${HELMSMAN_PYTHON_INSTALL_DIR})
endif()
# From the installed module to the installed plugins (<prefix>/lib/helmsman/plugins).
file(RELATIVE_PATH _py_install_to_plugins ${_py_install_abs}/helmsman ${CMAKE_INSTALL_PREFIX}/${HELMSMAN_PLUGIN_SUBDIR})
file(RELATIVE_PATH _py_install_to_lib ${_py_install_abs}/helmsman ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})

set(_pkg_dir ${CMAKE_BINARY_DIR}/python/helmsman)

pybind11_add_module(_helmsman MODULE src/module.cpp)
target_link_libraries(_helmsman PRIVATE helmsman_core helmsman_manoeuvre helmsman_optimize helmsman_sweep)
if(TARGET helmsman_warnings)
  target_link_libraries(_helmsman PRIVATE $<BUILD_INTERFACE:helmsman_warnings>)
endif()
target_compile_definitions(_helmsman PRIVATE
  HELMSMAN_PY_BUILD_MODULE_DIR="${_pkg_dir}"
  HELMSMAN_PY_BUILD_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}"
  HELMSMAN_PY_INSTALL_PLUGIN_REL="${_py_install_to_plugins}")
set_target_properties(_helmsman PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${_pkg_dir}
  BUILD_RPATH "$ORIGIN/../../lib"
  INSTALL_RPATH "$ORIGIN/${_py_install_to_lib}")

# The pure-Python files, copied next to the module (rebuilt when they change).
file(GLOB _py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/helmsman/*.py)
set(_py_copies "")
foreach(f ${_py_sources})
  get_filename_component(_n ${f} NAME)
  add_custom_command(OUTPUT ${_pkg_dir}/${_n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${_pkg_dir}/${_n}
    DEPENDS ${f} COMMENT "helmsman Python package: ${_n}")
  list(APPEND _py_copies ${_pkg_dir}/${_n})
endforeach()
# `cmake --build B --target helmsman_python`: the module and the package files (the plugins
# and the CLI, which the tests compare with, are targets of their own).
add_custom_target(helmsman_python ALL DEPENDS ${_py_copies})
add_dependencies(helmsman_python _helmsman)
if(TARGET guidance_python)  # guidance laws written in Python (plugins/guidance_python)
  add_dependencies(helmsman_python guidance_python)
endif()

install(TARGETS _helmsman LIBRARY DESTINATION ${HELMSMAN_PYTHON_INSTALL_DIR}/helmsman)
install(FILES ${_py_sources} DESTINATION ${HELMSMAN_PYTHON_INSTALL_DIR}/helmsman)
message(STATUS "helmsman Python package: installs to <prefix>/${HELMSMAN_PYTHON_INSTALL_DIR}/helmsman")

# Tests (LABELS python): pytest on the build tree's package, and the examples with small settings.
if(HELMSMAN_BUILD_TESTS)
  set(_py_env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
              HELMSMAN_CLI=$<TARGET_FILE:helmsman> HELMSMAN_SOURCE_DIR=${CMAKE_SOURCE_DIR})
  add_test(NAME python_package
    COMMAND ${CMAKE_COMMAND} -E env ${_py_env}
            ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(_ex ${CMAKE_SOURCE_DIR}/examples/python)
  add_test(NAME python_example_reproduce_figure
    COMMAND ${CMAKE_COMMAND} -E env ${_py_env}
            ${Python3_EXECUTABLE} ${_ex}/reproduce_figure.py --out ${CMAKE_CURRENT_BINARY_DIR}/examples/reproduce_figure
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python_example_tune_autopilot
    COMMAND ${CMAKE_COMMAND} -E env ${_py_env}
            ${Python3_EXECUTABLE} ${_ex}/tune_autopilot.py --maxiter 12 --out ${CMAKE_CURRENT_BINARY_DIR}/examples/tune_autopilot
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python_example_walkthrough
    COMMAND ${CMAKE_COMMAND} -E env ${_py_env}
            ${Python3_EXECUTABLE} ${_ex}/walkthrough.py ${CMAKE_CURRENT_BINARY_DIR}/examples/walkthrough
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_package python_example_reproduce_figure python_example_tune_autopilot
    python_example_walkthrough PROPERTIES LABELS python TIMEOUT 600)
  # Every script of examples/python has a test above (a new example needs one).
  file(GLOB _examples RELATIVE ${_ex} CONFIGURE_DEPENDS ${_ex}/*.py)
  foreach(_e ${_examples})
    if(NOT _e MATCHES "^(reproduce_figure|tune_autopilot|walkthrough|heading_law)\\.py$")
      message(WARNING "examples/python/${_e} has no ctest test (python/CMakeLists.txt)")
    endif()
  endforeach()
endif()
