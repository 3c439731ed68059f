# monitor_collision: Monitor `collision_warning` (the thesis's collision message). See README.md.
helmsman_add_plugin(monitor_collision monitor_collision.cpp)
