// waves_uhrin1976: the thesis's simple wave generator (ch. II.D.2, Programs #4, #7, #10)
// as a ForceModel plugin around the kernel in wave_model.hpp. See README.md.
#include <cmath>
#include <stdexcept>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "hull_signals.hpp"  // plugins/linear_3dof
#include "wave_model.hpp"

namespace helmsman::waves {
namespace {

constexpr double kPiCoded = 3.1415926;  // the listing's PI (seed lines 551, 6922)

struct WaveMemory : RunMemory {
  State state;
  bool primed = false;
};

class WavesForce : public ForceModel {
 public:
  WavesForce(Params p, Coupling c, bool apply) : p_(p), c_(c), apply_(apply) {}
  // The waves enter the thesis hulls through their rudder coefficients and the surge speed
  // after the speed integrator (plugins/linear_3dof/hull_signals.hpp).
  std::vector<ChannelSpec> SignalsWritten() const override {
    if (!apply_) return {};
    return {{ThesisHullSignals::kEqY, "rad", 0.0},
            {ThesisHullSignals::kEqN, "rad", 0.0},
            {ThesisHullSignals::kEqX, "rad", 0.0},
            {ThesisHullSignals::kSpeedOffset, "u1", 0.0}};
  }
  void Connect(const ChannelMap& m) override {
    if (!apply_) return;
    wy_ = m.Signal(ThesisHullSignals::kEqY);
    wn_ = m.Signal(ThesisHullSignals::kEqN);
    wx_ = m.Signal(ThesisHullSignals::kEqX);
    off_ = m.Signal(ThesisHullSignals::kSpeedOffset);
  }
  std::unique_ptr<RunMemory> AllocateMemory() const override {
    auto m = std::make_unique<WaveMemory>();
    m->state = MakeState(p_, 0.0);
    return m;
  }
  void BeginStep(double T, const Kinematics& kin, RunMemory* mem) const override {
    auto* m = static_cast<WaveMemory*>(mem);
    if (!m->primed) {
      waves::EndStep(p_, m->state, 0.0, EncounterFrequency(p_, kin.u, kin.psi * 180.0 / kPiCoded));
      m->primed = true;
    }
    waves::BeginStep(p_, m->state, T);
  }
  void Apply(double T, const Kinematics& kin, const RunMemory* mem, VesselSignals& s) const override {
    const auto* m = static_cast<const WaveMemory*>(mem);
    const Components c = Evaluate(p_, m->state, T, kin.u, kin.psi * 180.0 / kPiCoded);
    if (!apply_) return;  // record only (Program #4 tabulates the waves alone)
    const ShipInputs in = ApplyCoupling(c_, c);
    s[wy_] += in.wy_rad;
    s[wn_] += in.wn_rad;
    s[wx_] += in.wx_rad;
    s[off_] += in.speed_offset;
  }
  void EndStep(double, double dT, const Kinematics& kin, RunMemory* mem) const override {
    auto* m = static_cast<WaveMemory*>(mem);
    waves::EndStep(p_, m->state, dT, EncounterFrequency(p_, kin.u, kin.psi * 180.0 / kPiCoded));
  }
  Columns RecordColumns() const override { return {{"WF", "WEF", "WE", "WRV", "WX", "WY", "WN"}}; }
  void Record(double T, const Kinematics& kin, const RunMemory* mem, double* out) const override {
    const auto* m = static_cast<const WaveMemory*>(mem);
    const Components c = Evaluate(p_, m->state, T, kin.u, kin.psi * 180.0 / kPiCoded);
    const double v[] = {c.WF, c.WEF, c.WE, c.WRV, c.WX, c.WY, c.WN};
    for (int i = 0; i < 7; ++i) out[i] = v[i];
  }

 private:
  Params p_;
  Coupling c_;
  std::size_t wy_ = 0, wn_ = 0, wx_ = 0, off_ = 0;
  bool apply_;
};

std::unique_ptr<ForceModel> Make(const ConfigNode& n, const BuildContext&) {
  Params p;
  p.WL = n.Number("WL", 1e-6, 1e6);
  p.WD_deg = n.Number("WD_deg", -720, 720);
  p.WS_kt = n.Number("WS_kt", 5.0, -1e3, 1e3);
  p.WFMA = n.Number("WFMA", 0.0, 10.0);
  p.ramp_T = n.Number("ramp_T", 4.548, 1e-9, 1e9);
  p.noise = ParseNoise(n.Choice("noise", {"randu", "mt19937", "off"}, "randu"));
  p.seed = static_cast<unsigned>(n.Number("seed", 1975, 1, 2147483647.0));
  if (p.noise == Params::Noise::kRanduFaithful && p.seed % 2 == 0)
    n.Child("seed").Fail("RANDU needs an odd seed", "use an odd integer such as 1975");
  p.phase = ParsePhase(n.Choice("phase", {"faithful", "integrated"}, "faithful"));
  Coupling c;
  c.surge = ParseSurgeCoupling(
      n.Choice("surge_coupling", {"rudder_path", "after_speed_integrator"}, "rudder_path"));
  c.KS2 = n.Number("KS2", -1.0, -1e3, 1e3);
  const bool apply = n.Optional<bool>("apply", true);
  try {
    Validate(p);
  } catch (const std::invalid_argument& e) {
    n.Fail(e.what(), "see plugins/waves_uhrin1976/README.md");
  }
  return std::make_unique<WavesForce>(p, c, apply);
}

void Register(Registry& r) {
  r.Add<ForceModel>("waves_uhrin1976", &Make,
                    "simple wave generator of Uhrin 1976 ch. II.D.2 (rudder-equivalent wave inputs)");
}

}  // namespace
}  // namespace helmsman::waves

HELMSMAN_PLUGIN("waves_uhrin1976", "1.0.0", helmsman::waves::Register)
