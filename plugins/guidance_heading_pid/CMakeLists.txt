helmsman_add_plugin(guidance_heading_pid heading_pid.cpp)  # GuidanceLaw `heading_pid`; README.md
