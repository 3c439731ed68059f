// Sensor `range_bearing`: SUBROUTINE RBMEAS of Uhrin (1976) (seed lines 3821-3928, prose
// 709-719). The measuring (own) vessel carries two sensors on its centreline, fwd and aft;
// the target (reference, supply) vessel carries two reflectors. Channels, as the listing:
//   R1, B1, BB1  fwd sensor -> fwd reflector: range (L), bearing + 2 pi (rad), signed bearing (rad)
//   R2, B2, BB2  aft sensor -> aft reflector
// See rbmeas.hpp for the kernel and README.md for the decisions.
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "rbmeas.hpp"

namespace helmsman::range_bearing {

constexpr double kMetresPerFt = 0.3048;

// Spacing (m) of two named frames along the centreline, or NaN if one is missing.
inline double FrameSpacingMetres(const HullGeometry& g, const std::string& fore, const std::string& aft) {
  auto f = g.frames.find(fore), a = g.frames.find(aft);
  if (f == g.frames.end() || a == g.frames.end()) return std::numeric_limits<double>::quiet_NaN();
  return std::fabs(f->second.x_m - a->second.x_m);
}

class RangeBearingSensor : public Sensor {
 public:
  struct Params {
    std::size_t target = 0;
    double spacing_L = 1.0;  // D of the listing: sensor spacing on the own ship
    double target_spacing_L = std::numeric_limits<double>::quiet_NaN();  // NaN: from the target's URDF
    double own_length_m = 0;  // converts the target's frame spacing into own-ship lengths
    std::string fore_frame = "fore_sensor", aft_frame = "aft_sensor";
    bool enabled = true;  // the listing's N flag (N = 1)
  };
  explicit RangeBearingSensor(Params p) : p_(std::move(p)), resolved_target_spacing_(p_.target_spacing_L) {}

  std::vector<std::string> Channels() const override { return {"R1", "B1", "BB1", "R2", "B2", "BB2"}; }

  // Positions and headings only (RBMEAS): no effective speed, command or signal.
  bool ReadsStatesOnly() const override { return true; }
  void Measure(const WorldView& w, std::size_t own, double* out) const override {
    if (!p_.enabled) return;  // IF (N.NE.1) GO TO 7: outputs untouched (RECONSTRUCTED, README R1)
    if (p_.target >= w.vessels.size() || own >= w.vessels.size())
      throw InternalError("range_bearing: vessel index out of range");
    const Kinematics& a = w.vessels[p_.target].kin;  // ship A: reflectors
    const Kinematics& b = w.vessels[own].kin;        // ship B: sensors
    const rbmeas::Result r =
        rbmeas::Measure(a.psi, a.x, a.y, b.psi, b.x, b.y, TargetSpacing(w), p_.spacing_L);
    out[0] = r.R1;
    out[1] = r.B1;
    out[2] = r.BB1;
    out[3] = r.R2;
    out[4] = r.B2;
    out[5] = r.BB2;
  }

  // The reflector spacing on the target: given, or from the target hull's URDF frames
  // (in own-ship lengths), or the own spacing D when the target has no such frames.
  double TargetSpacing(const WorldView& w) const {
    double d = resolved_target_spacing_.load(std::memory_order_relaxed);
    if (!std::isnan(d)) return d;
    const Hull* h = w.vessels[p_.target].hull;
    const double m = h ? FrameSpacingMetres(h->geometry(), p_.fore_frame, p_.aft_frame)
                       : std::numeric_limits<double>::quiet_NaN();
    d = (std::isnan(m) || !(p_.own_length_m > 0)) ? p_.spacing_L : m / p_.own_length_m;
    resolved_target_spacing_.store(d, std::memory_order_relaxed);  // same value from every run
    return d;
  }
  const Params& params() const { return p_; }

 private:
  Params p_;
  mutable std::atomic<double> resolved_target_spacing_;
};

std::unique_ptr<Sensor> MakeRangeBearing(const ConfigNode& c, const BuildContext& ctx) {
  RangeBearingSensor::Params p;
  // target: the reference vessel, by name
  ConfigNode tn = c.Child("target");
  const std::string target = tn.As<std::string>();
  std::string known;
  for (const auto& n : ctx.vessel_names) known += (known.empty() ? "" : ", ") + n;
  std::size_t idx = ctx.vessel_names.size();
  for (std::size_t i = 0; i < ctx.vessel_names.size(); ++i)
    if (ctx.vessel_names[i] == target) idx = i;
  if (idx == ctx.vessel_names.size()) tn.Fail("no vessel named '" + target + "'", "vessels: " + known);
  if (idx == ctx.vessel_index)
    tn.Fail("the target must be another vessel than '" + ctx.vessel + "', which carries the sensor",
            "vessels: " + known);
  p.target = idx;
  p.fore_frame = c.Optional<std::string>("fore_frame", "fore_sensor");
  p.aft_frame = c.Optional<std::string>("aft_frame", "aft_sensor");
  // spacing_L: D, default from the own hull's URDF frames (Mariner: 1.0 L = RD, seed 717, 6629)
  const HullGeometry* g = ctx.hull ? &ctx.hull->geometry() : nullptr;
  p.own_length_m = g ? g->length_ft * kMetresPerFt : 0.0;
  if (c.Has("spacing_L")) {
    p.spacing_L = c.Number("spacing_L", 1e-9, 100.0);
  } else {
    const double m = g ? FrameSpacingMetres(*g, p.fore_frame, p.aft_frame) : std::nan("");
    if (std::isnan(m) || !(p.own_length_m > 0))
      c.Fail("the hull of vessel '" + ctx.vessel + "' (" + (g ? g->urdf_file : std::string("?")) +
                 ") has no frames '" + p.fore_frame + "' and '" + p.aft_frame + "'",
             "add fixed joints for them to base_link, or give spacing_L");
    if (!(m > 0))
      c.Fail("the frames '" + p.fore_frame + "' and '" + p.aft_frame + "' coincide", "give spacing_L");
    p.spacing_L = m / p.own_length_m;
  }
  // target_spacing_L: the reflector spacing on the target, default from its URDF
  if (c.Has("target_spacing_L")) p.target_spacing_L = c.Number("target_spacing_L", 1e-9, 100.0);
  p.enabled = c.Optional<bool>("enabled", true);
  return std::make_unique<RangeBearingSensor>(p);
}

void Register(Registry& r) {
  r.Add<Sensor>(
      "range_bearing", &MakeRangeBearing,
      "RBMEAS: fwd/aft ranges and relative bearings to a target's reflectors (R1 B1 BB1 R2 B2 BB2)");
}

}  // namespace helmsman::range_bearing

HELMSMAN_PLUGIN("sensor_range_bearing", "1.0.0", helmsman::range_bearing::Register)
