# mmg_propeller: Actuator `mmg_propeller`. The numerical core mmg_propeller_model.cpp is in the
# mmg_core library (plugins/mmg_hull/CMakeLists.txt), tested by test/test_mmg_propeller_model.cpp.
helmsman_add_plugin(mmg_propeller mmg_propeller_plugin.cpp)
target_link_libraries(mmg_propeller PRIVATE mmg_core)
target_include_directories(mmg_propeller PRIVATE ${CMAKE_SOURCE_DIR}/plugins/mmg_hull)
