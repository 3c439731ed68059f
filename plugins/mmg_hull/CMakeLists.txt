# mmg_hull: Hull `mmg_3dof`, the MMG standard method's hull forces and motion equations.
#   mmg_hull_model.{hpp,cpp}   the numerical core (SI, no framework types): tested alone
#   mmg_hull_plugin.cpp        the plugin: hull YAML -> core, nondimensional states
add_library(mmg_core STATIC mmg_hull_model.cpp ${CMAKE_SOURCE_DIR}/plugins/mmg_propeller/mmg_propeller_model.cpp
  ${CMAKE_SOURCE_DIR}/plugins/mmg_rudder/mmg_rudder_model.cpp)
target_include_directories(mmg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins/mmg_propeller
  ${CMAKE_SOURCE_DIR}/plugins/mmg_rudder)
target_link_libraries(mmg_core PUBLIC Eigen3::Eigen)
set_target_properties(mmg_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

helmsman_add_plugin(mmg_hull mmg_hull_plugin.cpp)
target_link_libraries(mmg_hull PRIVATE mmg_core)

if(HELMSMAN_BUILD_TESTS)
  foreach(t hull propeller rudder)
    add_executable(test_mmg_${t}_model ${CMAKE_SOURCE_DIR}/plugins/mmg_${t}/test/test_mmg_${t}_model.cpp)
    target_link_libraries(test_mmg_${t}_model PRIVATE mmg_core GTest::gtest_main)
    set_target_properties(test_mmg_${t}_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    gtest_discover_tests(test_mmg_${t}_model DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit TIMEOUT 60)
  endforeach()
endif()
