# The plugin conformance suite (tests/conformance/README.md): generated from the registry of
# the plugin directory of this build, plus a deliberately broken test plugin that shows the
# checks can fail.
add_library(test_plugin_conformance_bad MODULE conformance_bad/conformance_bad.cpp)
target_link_libraries(test_plugin_conformance_bad PRIVATE helmsman_core)
set_target_properties(test_plugin_conformance_bad PROPERTIES
  PREFIX "lib"
  OUTPUT_NAME "helmsman_plugin_conformance_bad"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/conformance
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_executable(helmsman_conformance_tests conformance.cpp test_conformance.cpp test_conformance_proof.cpp)
target_link_libraries(helmsman_conformance_tests PRIVATE helmsman_core GTest::gtest_main Threads::Threads)
target_include_directories(helmsman_conformance_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(helmsman_conformance_tests PRIVATE
  HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HELMSMAN_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}"
  CONFORMANCE_BAD_PLUGIN="$<TARGET_FILE:test_plugin_conformance_bad>")
set_target_properties(helmsman_conformance_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Every in-tree plugin: the suite covers whatever the plugin directory holds.
file(GLOB _conformance_plugin_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*)
foreach(dir ${_conformance_plugin_dirs})
  get_filename_component(_name ${dir} NAME)
  if(TARGET ${_name})
    add_dependencies(helmsman_conformance_tests ${_name})
  endif()
endforeach()
add_dependencies(helmsman_conformance_tests test_plugin_conformance_bad)
gtest_discover_tests(helmsman_conformance_tests DISCOVERY_MODE PRE_TEST
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS conformance TIMEOUT 120)
