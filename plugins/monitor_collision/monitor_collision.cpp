// Monitor `collision_warning`: the thesis's collision message (Uhrin 1976, seed lines 6778,
// 7037): "separation less than 25 ft" when |ADY| < ady_L and |ADX| < adx_L, with ADX, ADY
// the position of another vessel in the reference vessel's heading axes (the core's
// Relative(), the thesis's TRANS). Checked once per step; an event is recorded when the
// condition starts and when it clears. See README.md beside this file.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::collision {
namespace {

struct Memory : RunMemory {
  std::vector<char> warned;  // per vessel: the condition held at the last check
};

class CollisionWarning : public Monitor {
 public:
  CollisionWarning(std::size_t reference, double ady_L, double adx_L)
      : reference_(reference), ady_L_(ady_L), adx_L_(adx_L) {}
  std::unique_ptr<RunMemory> AllocateMemory() const override { return std::make_unique<Memory>(); }
  // Positions and headings only.
  bool ReadsStatesOnly() const override { return true; }
  void Check(const WorldView& w, RunMemory* mem, std::vector<MonitorEvent>& events) const override {
    auto& m = *static_cast<Memory*>(mem);
    m.warned.resize(w.vessels.size(), 0);
    const Kinematics& a = w.vessels[reference_].kin;
    // The message names the threshold in feet of the reference hull, as the thesis prints it.
    const double L_ft = w.vessels[reference_].hull->length_ft();
    for (std::size_t i = 0; i < w.vessels.size(); ++i) {
      if (i == reference_) continue;
      const RelativePosition rp = Relative(a, w.vessels[i].kin);
      const bool now = std::fabs(rp.starboard) < ady_L_ && std::fabs(rp.ahead) < adx_L_;
      if (now == static_cast<bool>(m.warned[i])) continue;
      std::ostringstream os;
      os.precision(5);
      os << (now ? "collision warning: separation less than " +
                       std::to_string(static_cast<int>(std::lround(ady_L_ * L_ft))) + " ft between "
                 : std::string("collision warning cleared: "))
         << w.names[reference_] << " and " << w.names[i] << " (ADX = " << rp.ahead
         << " L, ADY = " << rp.starboard << " L)";
      events.push_back({w.T, os.str()});
      m.warned[i] = now;
    }
  }

 private:
  std::size_t reference_;
  double ady_L_, adx_L_;
};

std::unique_ptr<Monitor> Make(const ConfigNode& p, const BuildContext& ctx) {
  std::size_t ref = 0;
  if (p.Has("reference")) {
    const std::string name = p.Require<std::string>("reference");
    ref = ctx.vessel_names.size();
    for (std::size_t i = 0; i < ctx.vessel_names.size(); ++i)
      if (ctx.vessel_names[i] == name) ref = i;
    if (ref == ctx.vessel_names.size()) {
      std::string known;
      for (const auto& n : ctx.vessel_names) known += (known.empty() ? "" : ", ") + n;
      p.Child("reference").Fail("no vessel named '" + name + "'", "vessels: " + known);
    }
  }
  // 0.04744 L = 25 ft of the 527 ft Mariner (seed line 6778); 1 L along.
  return std::make_unique<CollisionWarning>(ref, p.Number("ady_L", 0.04744, 0.0, 1e6),
                                            p.Number("adx_L", 1.0, 0.0, 1e6));
}

void Register(Registry& r) {
  r.Add<Monitor>(
      "collision_warning", &Make,
      "collision warning: |ADY| < ady_L and |ADX| < adx_L against the reference vessel (thesis seed 6778)");
}

}  // namespace
}  // namespace helmsman::collision

HELMSMAN_PLUGIN("monitor_collision", "1.0.0", helmsman::collision::Register)
