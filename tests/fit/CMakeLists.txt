# helmsman fit: least-squares polynomial fits (tools/fit, tools/app/fit.cpp, tools/cli/fit.cpp).
#   V34  Table III-5 coefficients and sums of squares, orders 1-5
#   V35  the "average error" of seed line 1460
#   polynomial recovery, interaction fit on SLOPES columns, CLI outputs and CSV errors
# No plugins are needed, so (unlike helmsman_add_test) no plugin dependencies are added.
add_executable(helmsman_fit_tests test_polyfit.cpp test_fit_cli.cpp)
target_link_libraries(helmsman_fit_tests PRIVATE helmsman_fit GTest::gtest_main)
target_include_directories(helmsman_fit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(helmsman_fit_tests PRIVATE
  HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HELMSMAN_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}"
  HELMSMAN_CLI="$<TARGET_FILE:helmsman>")
set_target_properties(helmsman_fit_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(helmsman_fit_tests helmsman)
gtest_discover_tests(helmsman_fit_tests
  DISCOVERY_MODE PRE_TEST
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS fit TIMEOUT 60)
