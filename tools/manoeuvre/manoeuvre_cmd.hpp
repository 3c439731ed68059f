// helmsman manoeuvre HULL.yaml [--type T|all] [--out DIR] [--dt_T X] [--sample_T X] [--side starboard|port]
// [--no-plots]
#pragma once
#include <string>
#include <vector>

int CmdManoeuvre(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs,
                 bool quiet);
