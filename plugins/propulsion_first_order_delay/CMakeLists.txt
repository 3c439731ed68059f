helmsman_add_plugin(propulsion_first_order_delay propulsion.cpp)
target_include_directories(propulsion_first_order_delay PRIVATE ${CMAKE_SOURCE_DIR}/plugins/linear_3dof)  # hull_signals.hpp
