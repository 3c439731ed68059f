# Helmsman tests (GoogleTest; run with ctest).
#   unit/            models, integrators, configuration errors, numerical errors, output
#   plugin_loading/  PluginHost against small test plugins in ${CMAKE_BINARY_DIR}/test_plugins
#   integration/     every configs/ YAML, and the helmsman CLI as a separate process
#   validation/      thesis validation targets (V10, V47, Program #3)
# Test executables go to ${CMAKE_BINARY_DIR}/bin (next to the CLI); they load the real
# plugins from HELMSMAN_PLUGIN_OUTPUT_DIR, passed in as HELMSMAN_PLUGIN_DIR.

set(HELMSMAN_REAL_PLUGINS linear_3dof nonlinear_3dof rudder_servo propulsion_first_order_delay waves_uhrin1976
  interaction_slopes interaction_famic sensor_range_bearing guidance_ras_heading guidance_ras_speed)
set(HELMSMAN_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)

# --- test plugins: MODULE libraries in their own directory, never the real plugin dir ---
# helmsman_add_test_plugin(NAME SUBDIR): tests/plugin_loading/plugins/NAME.cpp ->
#   test_plugins/SUBDIR/libhelmsman_plugin_test_NAME.so
function(helmsman_add_test_plugin name subdir)
  set(target test_plugin_${name})
  add_library(${target} MODULE plugin_loading/plugins/${name}.cpp)
  target_link_libraries(${target} PRIVATE helmsman_core)
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "helmsman_plugin_test_${name}"
    LIBRARY_OUTPUT_DIRECTORY ${HELMSMAN_TEST_PLUGIN_DIR}/${subdir}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

helmsman_add_test_plugin(good good)
helmsman_add_test_plugin(no_manifest bad)
helmsman_add_test_plugin(wrong_abi bad)
helmsman_add_test_plugin(wrong_registry_size bad)
helmsman_add_test_plugin(wrong_fingerprint bad)
helmsman_add_test_plugin(duplicate_type bad)

set(HELMSMAN_TEST_PLUGIN_DEFS
  TEST_PLUGIN_GOOD="$<TARGET_FILE:test_plugin_good>"
  TEST_PLUGIN_GOOD_DIR="${HELMSMAN_TEST_PLUGIN_DIR}/good"
  TEST_PLUGIN_NO_MANIFEST="$<TARGET_FILE:test_plugin_no_manifest>"
  TEST_PLUGIN_WRONG_ABI="$<TARGET_FILE:test_plugin_wrong_abi>"
  TEST_PLUGIN_WRONG_REGISTRY_SIZE="$<TARGET_FILE:test_plugin_wrong_registry_size>"
  TEST_PLUGIN_WRONG_FINGERPRINT="$<TARGET_FILE:test_plugin_wrong_fingerprint>"
  TEST_PLUGIN_DUPLICATE_TYPE="$<TARGET_FILE:test_plugin_duplicate_type>")

# --- test executables --------------------------------------------------------------------
# helmsman_add_test(NAME LABEL SOURCES...)
function(helmsman_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE helmsman_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HELMSMAN_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(${name} ${HELMSMAN_REAL_PLUGINS})
  # PRE_TEST: list the tests when ctest runs, not at build time.
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS ${label} TIMEOUT 60)
endfunction()

# Unit tests. linear_3dof.cpp is compiled in (its HELMSMAN_PLUGIN manifest symbol is
# harmless in an executable) so the model class can be used directly.
helmsman_add_test(helmsman_unit_tests unit
  unit/test_linear_3dof.cpp
  unit/test_rudder_servo.cpp
  unit/test_propulsion.cpp
  unit/test_integrators.cpp
  unit/test_config_errors.cpp
  unit/test_numerical_and_output.cpp
  unit/test_robustness.cpp
  unit/test_json.cpp
  ${CMAKE_SOURCE_DIR}/plugins/linear_3dof/linear_3dof.cpp)
target_include_directories(helmsman_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/plugins/linear_3dof
                           ${CMAKE_SOURCE_DIR}/plugins/rudder_servo)

helmsman_add_test(helmsman_plugin_loading_tests plugin_loading
  plugin_loading/test_plugin_loading.cpp)
target_compile_definitions(helmsman_plugin_loading_tests PRIVATE ${HELMSMAN_TEST_PLUGIN_DEFS})
add_dependencies(helmsman_plugin_loading_tests
  test_plugin_good test_plugin_no_manifest test_plugin_wrong_abi test_plugin_wrong_registry_size
  test_plugin_wrong_fingerprint test_plugin_duplicate_type)

helmsman_add_test(helmsman_integration_tests integration
  integration/test_configs.cpp
  integration/test_cli.cpp
  integration/test_cli_failures.cpp)
target_compile_definitions(helmsman_integration_tests PRIVATE
  HELMSMAN_CLI="$<TARGET_FILE:helmsman>"
  TEST_PLUGIN_GOOD_DIR="${HELMSMAN_TEST_PLUGIN_DIR}/good"
  TEST_PLUGIN_BAD_DIR="${HELMSMAN_TEST_PLUGIN_DIR}/bad"
  TEST_PLUGIN_WRONG_ABI="$<TARGET_FILE:test_plugin_wrong_abi>")
add_dependencies(helmsman_integration_tests helmsman test_plugin_good test_plugin_wrong_abi test_plugin_duplicate_type)

helmsman_add_test(helmsman_validation_tests validation
  validation/test_reference_turn.cpp
  validation/test_ras_targets.cpp
  validation/test_collision_warning.cpp
  validation/test_mixed_sizes.cpp)
target_link_libraries(helmsman_validation_tests PRIVATE helmsman_reproduce)

# The plot tool's own self-test.
add_test(NAME plot_selftest COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/plot_lib/test_plot.py)
set_tests_properties(plot_selftest PROPERTIES LABELS integration TIMEOUT 120)
# helmsman fit (least-squares polynomial fits): tests/fit/
add_subdirectory(fit)
# Optimisation (tunables, objectives, helmsman optimize): tests/optim/
add_subdirectory(optim)
add_subdirectory(out_of_tree)  # out-of-tree plugin kit: install, build examples/pid_heading_plugin, run
add_subdirectory(formation)  # formation station keeping, pairwise/dissimilar interaction: tests/formation
add_subdirectory(manoeuvres)  # standard manoeuvres and the IMO check: tests/manoeuvres/
# Golden regression (tests/golden/): every scenario's decimated trajectory and final state,
# the manoeuvre metrics of every hull and the 49 reproduce values, frozen. A deliberate change
# rewrites tests/golden/data/golden.json with `golden.py --update` in the same commit.
add_test(NAME golden_regression
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/golden/golden.py --helmsman $<TARGET_FILE:helmsman> --jobs 2)
set_tests_properties(golden_regression PROPERTIES LABELS "golden;validation" TIMEOUT 1200 RUN_SERIAL TRUE)
add_subdirectory(open_core)  # the open core: channels, MMG and 4-DOF plugins in scenarios: tests/open_core
add_subdirectory(sweep)  # helmsman sweep: threads, MPI, resume, bad files: tests/sweep
add_subdirectory(fuzz)  # libFuzzer harnesses of the loaders (HELMSMAN_FUZZ) and their regression inputs: tests/fuzz
add_subdirectory(conformance)  # every registered plugin type: minimal configuration, finite, no trace, threads, NaN named: tests/conformance
add_subdirectory(output)  # HDF5 output, column selection, decimation; sweep results.h5 and series: tests/output
