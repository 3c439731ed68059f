# GuidanceLaw `python`: guidance laws written in Python, run by the embedded interpreter of
# Debian's /usr/bin/python3 (README.md). Two libraries: the plugin (plugin.cpp), which only
# registers the type, and libhelmsman_guidance_python_impl.so (python_law.cpp, linked with
# libpython), which the plugin loads on the first `type: python` law, from the directory
# above the plugins (<build>/lib/helmsman, <prefix>/lib/helmsman). Skipped, with a message,
# without pybind11 or the Python development files (python3-dev, python3-pybind11).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the helmsman package is built for (Debian's)")
find_package(Python3 QUIET COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_Development_FOUND OR NOT pybind11_FOUND)
  message(STATUS "guidance_python plugin: skipped (needs python3-dev and python3-pybind11)")
  return()
endif()
helmsman_add_plugin(guidance_python plugin.cpp)
target_link_libraries(guidance_python PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})

get_filename_component(_impl_dir ${HELMSMAN_PLUGIN_OUTPUT_DIR} DIRECTORY)
get_filename_component(_impl_install_dir ${HELMSMAN_PLUGIN_SUBDIR} DIRECTORY)
add_library(guidance_python_impl MODULE python_law.cpp)
target_link_libraries(guidance_python_impl PRIVATE Helmsman::helmsman_core pybind11::embed Boost::filesystem)
set_target_properties(guidance_python_impl PROPERTIES
  PREFIX "lib"
  OUTPUT_NAME "helmsman_guidance_python_impl"
  LIBRARY_OUTPUT_DIRECTORY ${_impl_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  BUILD_RPATH "$ORIGIN/.."
  INSTALL_RPATH "$ORIGIN/..")
add_dependencies(guidance_python guidance_python_impl)
install(TARGETS guidance_python_impl LIBRARY DESTINATION ${_impl_install_dir})
