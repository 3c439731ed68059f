helmsman_add_plugin(thruster thruster.cpp)  # Actuator `tunnel_thruster`; README.md
