# mmg_rudder: Actuator `mmg_rudder`. The numerical core mmg_rudder_model.cpp is in the mmg_core
# library (plugins/mmg_hull/CMakeLists.txt), tested by test/test_mmg_rudder_model.cpp.
helmsman_add_plugin(mmg_rudder mmg_rudder_plugin.cpp)
target_link_libraries(mmg_rudder PRIVATE mmg_core)
target_include_directories(mmg_rudder PRIVATE ${CMAKE_SOURCE_DIR}/plugins/mmg_hull)
