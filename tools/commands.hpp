// Verbs of the helmsman CLI implemented outside tools/helmsman.cpp.
#pragma once
#include <string>
#include <vector>

// helmsman optimize OPT.yaml [--out DIR] [--threads N] [--stop-after N]
// Exit codes as the other verbs; 130 when interrupted (SIGINT/SIGTERM or --stop-after),
// with DIR/checkpoint kept so that the same command resumes.
int CmdOptimize(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs,
                bool quiet);

// helmsman sweep SWEEP.yaml [--out DIR] [--threads N] [--stop-after N]: a campaign of cases
// on threads, or on MPI ranks under mpirun (tools/sweep/README.md). 130 when stopped early.
int CmdSweep(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs, bool quiet);
