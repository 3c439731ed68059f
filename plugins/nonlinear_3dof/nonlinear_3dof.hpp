// nonlinear_3dof: an Abkowitz-style 3-DOF (surge, sway, yaw) Taylor-expansion hull model,
// driven entirely by data. The hull YAML lists the expansion terms by name (Xuu, Yvvr, N0u...)
// and states its conventions; see README.md.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/model.hpp"
#include "hull_signals.hpp"  // plugins/linear_3dof

namespace helmsman::nonlinear3dof {

// One term  coefficient * u'^pu v'^pv r'^pr d^pd  of the X (0), Y (1) or N (2) expansion.
struct Term {
  std::string name;  // as written in the YAML, e.g. "Yvvr"
  int force = 0;     // 0 = X, 1 = Y, 2 = N
  int pu = 0, pv = 0, pr = 0, pd = 0;
  double coeff = 0;  // already multiplied by conventions.coefficient_scale
};

// Parses a term name: [XYN] then either "0" followed by an optional monomial, or a
// non-empty monomial, the monomial being letters from {u, v, r, d} (repetition = power).
// Returns false with a reason when the name is malformed.
bool ParseTermName(const std::string& name, Term& out, std::string& why);

struct Conventions {
  bool instantaneous_speed = true;   // primes use U = sqrt(u^2+v^2) (true) or the service speed u0
  bool surge_perturbation = true;    // term letter 'u' means du' = (u - u0)/U (true) or u' = u/U
  double u0 = 1.0;                   // service speed / perturbation reference, units of u1
  double coefficient_scale = 1.0;    // every coefficient and mass term is multiplied by it
  bool half_rho = true;              // denominators 1/2 rho U^2 L^2 (true) or rho U^2 L^2
  bool rigid_body_coriolis = false;  // add m(vr + xG r^2), -m u r, -m xG u r explicitly
};

struct MassData {
  double m = 0, xG = 0, Iz = 0;  // m', xG' (in L, not scaled), Iz'
  double Xudot = 0, Yvdot = 0, Yrdot = 0, Nvdot = 0, Nrdot = 0;
};

// The whole model data, independent of the framework (tests build it directly).
class Expansion {
 public:
  // Reads `conventions`, `mass` and `terms` from the hull YAML root; errors at file:line:col.
  static Expansion Read(const ConfigNode& root);

  const Conventions& conventions() const { return conv_; }
  const MassData& mass() const { return mass_; }
  const std::vector<Term>& terms() const { return terms_; }
  // M = [[m-Xudot,0,0],[0,m-Yvdot,m xG-Yrdot],[0,m xG-Nvdot,Iz-Nrdot]] (scaled prime units).
  const std::array<double, 9>& M() const { return M_; }

  // Primed motion variables from the model's states (u, v in units of u1, r in rad/T).
  // u_total = u/U is computed only with conventions.rigid_body_coriolis (it enters only those
  // terms); it is 0 otherwise.
  struct Primes {
    double U, u, v, r, u_total;
  };
  Primes ToPrime(double u, double v, double r) const;
  // Hydrodynamic prime forces (X, Y, N) from the primed variables and the rudder d (rad),
  // including the explicit rigid-body terms if conventions ask for them.
  std::array<double, 3> Forces(const Primes& p, double d) const;
  // The same numbers from the portable loop only (Forces() takes the AVX-512 form when the CPU
  // has it and every power is at most 3; the two are equal bit for bit, which a test checks).
  std::array<double, 3> ForcesPortable(const Primes& p, double d) const;
  bool UsesAvx512() const { return !blocks_.empty(); }
  // Analytic partial derivatives d(X,Y,N)/d(u', v', r', d) of Forces (row = force).
  std::array<std::array<double, 4>, 3> ForceJacobian(const Primes& p, double d) const;
  // Linear rudder coefficients X_d, Y_d, N_d (the terms "Xd", "Yd", "Nd"; 0 if absent).
  const std::array<double, 3>& rudder_linear() const { return rudder_lin_; }
  // Solves M a = f.
  std::array<double, 3> SolveMass(const std::array<double, 3>& f) const;

  // Limits of the evaluation tables (Read() reports a term beyond them as a config error).
  static constexpr int kMaxPower = 15;  // of one variable in one term
  static constexpr int kMaxTermsPerForce = 128;

 private:
  // Forces() as precomputed data (built by Compile() from terms_): every term is its
  // coefficient times its powers, taken from a table of u'^k, v'^k, r'^k, d^k computed once
  // per call, so each power is one load instead of a loop. See Forces() for the order.
  struct Product {
    double coeff;
    std::uint16_t value;                 // where its value goes: force * width_ + its place in that sum
    std::uint8_t n;                      // number of factors (variables with a non-zero power)
    std::array<std::uint8_t, 4> factor;  // indices into the power table, in the order u, v, r, d
  };
  void Compile();
  void CompileBlocks();
  std::array<double, 3> ForcesAvx512(const Primes& p, double d) const;
  std::array<double, 3> RigidBody(const Primes& p, std::array<double, 3> f) const;

  // Forces() in AVX-512 form, built by CompileBlocks() when every power is at most 3 and the
  // CPU has AVX-512F. The table of powers is then 16 numbers in two registers: u', v', r', d
  // (0-3), their squares (4-7), their cubes (8-11) and 1.0 (12-15). Place 4 i + k holds term i
  // of force k (k = 3 and places past a shorter sum: -0.0 times 1.0, which adds nothing); each
  // block is 8 places, i.e. two steps of the three sums. Each place's value is its coefficient
  // times its factors, left to right; a place with fewer factors than the block's `n` has
  // 1.0 for the missing ones, which changes nothing (x * 1.0 == x for every x).
  struct alignas(64) Block {
    double coeff[8];
    std::int64_t factor[4][8];  // table indices, in the order u, v, r, d
    int n;                      // the most factors of any place in the block (0-4)
  };
  std::vector<Block> blocks_;

  Conventions conv_;
  MassData mass_;
  std::vector<Term> terms_;
  std::array<double, 9> M_{};
  double det_sway_yaw_ = 0;  // M_[4] M_[8] - M_[5] M_[7]
  std::array<double, 3> rudder_lin_{};
  std::vector<Product> products_;      // sorted by n (the loops in Forces() then do not branch)
  std::array<std::size_t, 6> by_n_{};  // products_[by_n_[n], by_n_[n + 1]) have n factors
  std::array<int, 4> max_power_{};     // of u', v', r', d over all terms
  int width_ = 0;                      // the longest of the three sums
};

class Nonlinear3Dof : public ThesisHull {
 public:
  explicit Nonlinear3Dof(const HullContext& ctx);
  Nonlinear3Dof(const Expansion& e, const HullContext& ctx);
  std::vector<StateSpec> States() const override;
  void Derivatives(double T, const double* x, const VesselSignals& s, double* dxdT) const override;
  const Expansion& expansion() const { return e_; }

 private:
  Expansion e_;
};

}  // namespace helmsman::nonlinear3dof
