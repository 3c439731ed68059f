# The open core: channels, the MMG and 4-DOF container plugins in scenarios, a multi-actuator
# vessel, the steady approach (tests/open_core).
add_executable(helmsman_open_core_tests test_open_core.cpp)
target_link_libraries(helmsman_open_core_tests PRIVATE helmsman_core helmsman_manoeuvre GTest::gtest_main)
target_compile_definitions(helmsman_open_core_tests PRIVATE
  HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HELMSMAN_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}")
target_include_directories(helmsman_open_core_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests
  ${CMAKE_SOURCE_DIR}/plugins/mmg_hull ${CMAKE_SOURCE_DIR}/plugins/mmg_propeller ${CMAKE_SOURCE_DIR}/plugins/mmg_rudder)
target_link_libraries(helmsman_open_core_tests PRIVATE mmg_core)
set_target_properties(helmsman_open_core_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(helmsman_open_core_tests mmg_hull mmg_propeller mmg_rudder steering_machine thruster container_4dof
  guidance_heading_pid manoeuvres rudder_servo nonlinear_3dof linear_3dof)
gtest_discover_tests(helmsman_open_core_tests DISCOVERY_MODE PRE_TEST
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS "unit;open_core" TIMEOUT 300)
