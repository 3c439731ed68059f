// Actuator `mmg_rudder`: the MMG standard method's rudder forces (Yasukawa and Yoshimura 2015;
// ../shared/data/mmg-kvlcc2.md "Rudder"). It reads a rudder angle signal (written by a
// steering_machine) and the propeller's signals (<propeller>.n_rps, .w_P, .K_T) for the
// inflow, and adds X_R, Y_R, N_R to the vessel's forces. Sign: the angle signal follows
// Helmsman's convention (positive turns the ship to port); the MMG formulas take
// delta = -angle (positive to starboard). Parameters: the hull file's `rudder:` section.
#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "mmg_config.hpp"

namespace helmsman::mmg {
namespace {

class MmgRudder : public Actuator {
 public:
  MmgRudder(RudderParams p, std::string angle, std::string prop, double L, double U0, double fu, double mu)
      : p_(p), angle_(std::move(angle)), prop_(std::move(prop)), L_(L), U0_(U0), fu_(fu), mu_(mu) {}
  std::vector<ChannelSpec> SignalsRead() const override {
    return {{angle_, "rad", 0.0, true},
            {prop_ + ".n_rps", "rps", 0.0, true},
            {prop_ + ".w_P", "1", 0.0, true},
            {prop_ + ".K_T", "1", 0.0, true}};
  }
  void Connect(const ChannelMap& m) override {
    a_ = m.Signal(angle_);
    n_ = m.Signal(prop_ + ".n_rps");
    w_ = m.Signal(prop_ + ".w_P");
    kt_ = m.Signal(prop_ + ".K_T");
  }
  RudderForcesResult Forces(const ActuatorIO& io, const VesselSignals& s) const {
    return RudderForcesFromRps(p_, io.kin.u * U0_, io.kin.v * U0_, io.kin.r * U0_ / L_, -s[a_], s[w_], s[n_],
                               s[kt_]);
  }
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    const RudderForcesResult f = Forces(io, s);
    s.X += f.X_R / fu_;
    s.Y += f.Y_R / fu_;
    s.N += f.N_R / mu_;
  }

 private:
  RudderParams p_;
  std::string angle_, prop_;
  double L_, U0_, fu_, mu_;
  std::size_t a_ = 0, n_ = 0, w_ = 0, kt_ = 0;
};

std::unique_ptr<Actuator> Make(const ConfigNode& c, const BuildContext& ctx) {
  if (!ctx.hull || !ctx.hull_data)
    c.Fail("mmg_rudder belongs to a vessel", "list it under a vessel's actuators");
  const std::string section = c.Optional<std::string>("hull_data", "rudder");
  const std::string prop_section = c.Optional<std::string>("propeller_data", "propeller");
  for (const auto& sec : {section, prop_section})
    if (!ctx.hull_data->Has(sec))
      c.Fail("the hull file has no '" + sec + "' section", "give the MMG rudder and propeller data there");
  const double L = ctx.hull->length_m(), U0 = ctx.hull->speed_m_s();
  const double rho = ctx.hull_data->Child("hull").Number("rho", 1025.0, 1.0, 1e4);
  const double D_P = ctx.hull_data->Child(prop_section).Number("D_P", 1e-6, 1e3);
  RudderParams p = ReadRudder(ctx.hull_data->Child(section), L, rho, D_P);
  // area_scale: this rudder's share of the tabulated area (e.g. 0.5 each for two rudders
  // sharing the data of one).
  p.A_R *= c.Number("area_scale", 1.0, 1e-6, 100.0);
  return std::make_unique<MmgRudder>(p, c.Optional<std::string>("angle", "rudder_rad"),
                                     c.Optional<std::string>("propeller", "mmg_propeller"), L, U0,
                                     ctx.hull->force_unit_N(), ctx.hull->moment_unit_Nm());
}

void Register(Registry& r) {
  r.Add<Actuator>(
      "mmg_rudder", &Make,
      "MMG rudder: normal force with f_alpha, t_R, a_H, x_H, inflow with epsilon, kappa, gamma_R, l_R");
}

}  // namespace
}  // namespace helmsman::mmg

HELMSMAN_PLUGIN("mmg_rudder", "1.0.0", helmsman::mmg::Register)
