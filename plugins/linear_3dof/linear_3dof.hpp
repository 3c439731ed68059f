// linear_3dof: the thesis's linearised 3-DOF surface-ship equations (Uhrin 1976, ch. II.A,
// seed lines 142-236; code form P#1 seed lines 6123-6169), in the SNAME prime system.
#pragma once
#include "helmsman/config.hpp"
#include "helmsman/model.hpp"
#include "hull_signals.hpp"

namespace helmsman::linear3dof {

// SNAME-form coefficients (Table II-3, seed lines 315-345).
struct Coefficients {
  double Xudot_minus_m, Xu, Xdelta;
  double Yv, Yvdot_minus_m, Yr_minus_mu, Yrdot, Ydelta;
  double Nv, Nvdot, Nr, Nrdot_minus_Iz, Ndelta;
  double u0;
};

Coefficients ReadCoefficients(const ConfigNode& c);

// The thesis's code variables (digest 2.2): A11 = m - Yvdot, B11 = -Yv, ...
struct CodeForm {
  double A11, B11, A21, B21, A12, B12, A22, B22, A33, B33, KA1, KB1, KC1, NC, D;
  explicit CodeForm(const Coefficients& c);
};

class Linear3Dof : public ThesisHull {
 public:
  explicit Linear3Dof(const HullContext& ctx);
  std::vector<StateSpec> States() const override;
  void Derivatives(double T, const double* x, const VesselSignals& s, double* dxdT) const override;
  const CodeForm& code() const { return k_; }

 private:
  CodeForm k_;
};

}  // namespace helmsman::linear3dof
