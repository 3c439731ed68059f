# container_4dof: Hull `container_4dof` and Actuator `container_4dof_shaft` (Son & Nomoto 1982,
# MSS container.m). The numerical core container_4dof_model.* is tested alone.
add_library(container_4dof_core STATIC container_4dof_model.cpp)
target_include_directories(container_4dof_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(container_4dof_core PUBLIC Eigen3::Eigen)
set_target_properties(container_4dof_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

helmsman_add_plugin(container_4dof container_4dof_plugin.cpp)
target_link_libraries(container_4dof PRIVATE container_4dof_core)

if(HELMSMAN_BUILD_TESTS)
  add_executable(test_container_4dof_model test/test_container_4dof_model.cpp)
  target_link_libraries(test_container_4dof_model PRIVATE container_4dof_core GTest::gtest_main)
  set_target_properties(test_container_4dof_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  gtest_discover_tests(test_container_4dof_model DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit TIMEOUT 60)
endif()
