# steering_machine: Actuator `steering_machine` (rate-limited steering gear). See README.md.
helmsman_add_plugin(steering_machine steering_machine.cpp)
