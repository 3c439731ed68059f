# steering_machine: Actuator `steering_machine` (rate-limited steering gear). See README.md.
helmsman_add_plugin(steering_machine steering_machine.cpp)
# rudder_joint.hpp: the URDF rudder joint, shared with rudder_servo
target_include_directories(steering_machine PRIVATE ${CMAKE_SOURCE_DIR}/plugins/rudder_servo)
