# nonlinear_3dof: Hull type `nonlinear_3dof` (Abkowitz-style Taylor expansion from data).
helmsman_add_plugin(nonlinear_3dof nonlinear_3dof.cpp nonlinear_3dof_plugin.cpp)
# hull_signals.hpp: the thesis-style hull signals, shared with linear_3dof
target_include_directories(nonlinear_3dof PRIVATE ${CMAKE_SOURCE_DIR}/plugins/linear_3dof)

if(HELMSMAN_BUILD_TESTS)
  # The model source is compiled in (not the plugin file, so no second manifest symbol);
  # linear_3dof is loaded as a plugin library for the linear-limit comparison.
  add_executable(test_nonlinear_3dof test/test_nonlinear_3dof.cpp nonlinear_3dof.cpp)
  target_link_libraries(test_nonlinear_3dof PRIVATE helmsman_core GTest::gtest_main)
  target_include_directories(test_nonlinear_3dof PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins/linear_3dof)
  target_compile_definitions(test_nonlinear_3dof PRIVATE
    HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NONLINEAR_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test"
    LINEAR_3DOF_PLUGIN="$<TARGET_FILE:linear_3dof>"
    NONLINEAR_3DOF_PLUGIN="$<TARGET_FILE:nonlinear_3dof>"
    HELMSMAN_PLUGIN_OUTPUT_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}")
  set_target_properties(test_nonlinear_3dof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(test_nonlinear_3dof linear_3dof nonlinear_3dof)
  gtest_discover_tests(test_nonlinear_3dof DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS unit TIMEOUT 120)
endif()
# No SLP vectorisation: the integrator writes the stage state element by element, and a
# 16-byte load of two of its elements (v and r, which SLP makes) cannot be forwarded from
# two 8-byte stores: it waits for them to reach the cache, on the critical path of every
# evaluation (tools/bench/README.md, seventh pass: -2 to -4 % of the time).
target_compile_options(nonlinear_3dof PRIVATE -fno-tree-slp-vectorize)
