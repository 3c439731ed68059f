// helmsman check FILE...: exit 1 if any file has an error (each printed on stderr).
#include <iostream>

#include "app/check.hpp"
#include "verbs.hpp"

using namespace helmsman;

int CliCheck(const std::vector<std::string>& args, const CliContext& ctx) {
  if (args.empty()) throw UsageError("check needs at least one FILE");
  const app::CheckResult r = app::Check(app::CheckOptions{args}, CliHost(ctx));
  for (const auto& f : r.files) {
    if (!f.ok)
      std::cerr << f.error << "\n";
    else if (f.optimisation)
      std::cout << f.file << ": ok (optimisation of " << f.optimised_scenario << ", " << f.parameters
                << " parameters)\n";
    else
      std::cout << f.file << ": ok (" << f.scenario << ", " << f.vessels << " vessels, " << f.states
                << " states)\n";
    for (const auto& n : f.notes) std::cerr << n << "\n";
  }
  return r.failed ? 1 : 0;
}
