# GuidanceLaw `python`: guidance laws written in Python, run by the embedded interpreter of
# Debian's /usr/bin/python3 (README.md). Skipped, with a message, without pybind11 or the
# Python development files (python3-pybind11, python3-dev).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the helmsman package is built for (Debian's)")
find_package(Python3 QUIET COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_Development_FOUND OR NOT pybind11_FOUND)
  message(STATUS "guidance_python plugin: skipped (needs python3-dev and python3-pybind11)")
  return()
endif()
helmsman_add_plugin(guidance_python python_law.cpp)
target_link_libraries(guidance_python PRIVATE pybind11::embed Boost::filesystem)
