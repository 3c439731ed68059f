#include "nonlinear_3dof.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HELMSMAN_NONLINEAR_AVX512 1
#endif

namespace helmsman::nonlinear3dof {

namespace {
inline double IPow(double x, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}
const char* kGrammar =
    "a term name is X, Y or N followed by a monomial in u, v, r, d (repetition = power, e.g. "
    "Yvvr = v^2 r) or by 0 and an optional monomial (Y0, Y0u, Y0uu); added-mass terms "
    "(Xudot, Yvdot, ...) belong under mass:";
}  // namespace

bool ParseTermName(const std::string& name, Term& t, std::string& why) {
  t = Term{};
  t.name = name;
  if (name.size() < 2) {
    why = "too short";
    return false;
  }
  switch (name[0]) {
    case 'X':
      t.force = 0;
      break;
    case 'Y':
      t.force = 1;
      break;
    case 'N':
      t.force = 2;
      break;
    default:
      why = "must start with X, Y or N";
      return false;
  }
  std::size_t i = 1;
  if (name[i] == '0')
    ++i;  // the constant (asymmetry) family: Y0, Y0u, Y0uu
  else if (name.size() == 1) {
    why = "no monomial";
    return false;
  }
  if (name.size() >= 4 && name.compare(name.size() - 3, 3, "dot") == 0) {
    why = "acceleration derivatives go under mass:, not terms:";
    return false;
  }
  for (; i < name.size(); ++i) {
    switch (name[i]) {
      case 'u':
        ++t.pu;
        break;
      case 'v':
        ++t.pv;
        break;
      case 'r':
        ++t.pr;
        break;
      case 'd':
        ++t.pd;
        break;
      default:
        why = std::string("unexpected character '") + name[i] + "' at position " + std::to_string(i + 1);
        return false;
    }
  }
  return true;
}

Expansion Expansion::Read(const ConfigNode& root) {
  Expansion e;
  ConfigNode c = root.Child("conventions");
  c.Optional<std::string>("description", "");
  e.conv_.instantaneous_speed = c.Choice("speed", {"instantaneous", "service"}) == "instantaneous";
  e.conv_.surge_perturbation = c.Choice("surge_variable", {"du", "u"}) == "du";
  e.conv_.u0 = c.Number("u0", 1e-6, INFINITY);
  e.conv_.coefficient_scale = c.Number("coefficient_scale", 1e-12, INFINITY);
  e.conv_.half_rho = c.Choice("force_denominator", {"half_rho_U2", "rho_U2"}) == "half_rho_U2";
  e.conv_.rigid_body_coriolis =
      c.Choice("rigid_body_coriolis", {"in_coefficients", "explicit"}) == "explicit";
  const double s = e.conv_.coefficient_scale;

  ConfigNode m = root.Child("mass");
  e.mass_.m = s * m.Number("m", 0, INFINITY);
  e.mass_.xG = m.Number("xG", -1, 1);  // in ship lengths, never scaled
  e.mass_.Iz = s * m.Number("Iz", 0, INFINITY);
  e.mass_.Xudot = s * m.Number("Xudot");
  e.mass_.Yvdot = s * m.Number("Yvdot");
  e.mass_.Yrdot = s * m.Number("Yrdot");
  e.mass_.Nvdot = s * m.Number("Nvdot");
  e.mass_.Nrdot = s * m.Number("Nrdot");
  const MassData& md = e.mass_;
  e.M_ = {md.m - md.Xudot, 0, 0, 0, md.m - md.Yvdot, md.m * md.xG - md.Yrdot, 0, md.m * md.xG - md.Nvdot,
          md.Iz - md.Nrdot};
  if (!(e.M_[0] > 0)) m.Fail("m - Xudot must be > 0 (surge mass plus added mass)", "check m and Xudot");
  const double det = e.M_[4] * e.M_[8] - e.M_[5] * e.M_[7];
  if (!(e.M_[4] > 0 && e.M_[8] > 0 && det > 0))
    m.Fail(
        "the sway-yaw mass matrix [[m-Yvdot, m xG-Yrdot],[m xG-Nvdot, Iz-Nrdot]] must have positive "
        "diagonal and determinant",
        "check m, xG, Iz, Yvdot, Yrdot, Nvdot, Nrdot and their signs (SNAME: Yvdot, Nrdot < 0)");

  ConfigNode terms = root.Child("terms");
  if (!terms.IsMap()) terms.Fail("expected a map of term names to values", kGrammar);
  std::map<std::tuple<int, int, int, int, int>, std::string> seen;
  for (const std::string& key : terms.Keys()) {
    Term t;
    std::string why;
    if (!ParseTermName(key, t, why))
      terms.Child(key).Fail("unknown or malformed term name '" + key + "': " + why, kGrammar);
    t.coeff = s * terms.Number(key);
    auto id = std::make_tuple(t.force, t.pu, t.pv, t.pr, t.pd);
    auto it = seen.find(id);
    if (it != seen.end())
      terms.Child(key).Fail("term '" + key + "' is the same monomial as '" + it->second + "'",
                            "list each monomial once");
    seen[id] = key;
    if (std::max({t.pu, t.pv, t.pr, t.pd}) > kMaxPower)
      terms.Child(key).Fail("term '" + key + "' has a power above " + std::to_string(kMaxPower),
                            "at most " + std::to_string(kMaxPower) + " repetitions of one letter");
    if (t.pd == 1 && t.pu == 0 && t.pv == 0 && t.pr == 0) e.rudder_lin_[t.force] = t.coeff;
    e.terms_.push_back(t);
    if (std::count_if(e.terms_.begin(), e.terms_.end(), [&t](const Term& o) { return o.force == t.force; }) >
        kMaxTermsPerForce)
      terms.Child(key).Fail(
          std::string("more than ") + std::to_string(kMaxTermsPerForce) + " " + key[0] + " terms",
          "at most " + std::to_string(kMaxTermsPerForce) + " terms per force");
  }
  if (e.terms_.empty()) terms.Fail("no terms", kGrammar);
  e.det_sway_yaw_ = det;
  e.Compile();
  return e;
}

void Expansion::Compile() {
  // The power table: u'^1..u'^pu_max, then v', r' and d likewise.
  max_power_ = {0, 0, 0, 0};
  int count[3] = {0, 0, 0};
  for (const Term& t : terms_) {
    const int pw[4] = {t.pu, t.pv, t.pr, t.pd};
    for (int j = 0; j < 4; ++j) max_power_[j] = std::max(max_power_[j], pw[j]);
    ++count[t.force];
  }
  int base[4];
  for (int j = 0, b = 0; j < 4; b += max_power_[j], ++j) base[j] = b;
  width_ = std::max({count[0], count[1], count[2]});
  products_.clear();
  int place[3] = {0, 0, 0};
  for (const Term& t : terms_) {
    Product q{t.coeff, static_cast<std::uint16_t>(t.force * width_ + place[t.force]++), 0, {0, 0, 0, 0}};
    const int pw[4] = {t.pu, t.pv, t.pr, t.pd};
    for (int j = 0; j < 4; ++j)
      if (pw[j] > 0) q.factor[q.n++] = static_cast<std::uint8_t>(base[j] + pw[j] - 1);
    products_.push_back(q);
  }
  // The shorter sums are padded to width_ with -0.0, which adds nothing (x + -0.0 == x for
  // every x, zeros of either sign included).
  for (int k = 0; k < 3; ++k)
    for (int i = place[k]; i < width_; ++i)
      products_.push_back({-0.0, static_cast<std::uint16_t>(k * width_ + i), 0, {0, 0, 0, 0}});
  std::stable_sort(products_.begin(), products_.end(),
                   [](const Product& a, const Product& b) { return a.n < b.n; });
  by_n_.fill(0);
  for (const Product& q : products_) ++by_n_[q.n + 1];
  for (int n = 1; n < 6; ++n) by_n_[n] += by_n_[n - 1];
  CompileBlocks();
}

void Expansion::CompileBlocks() {
  blocks_.clear();
#ifdef HELMSMAN_NONLINEAR_AVX512
  if (!__builtin_cpu_supports("avx512f")) return;
  for (int j = 0; j < 4; ++j)
    if (max_power_[j] > 3) return;  // the table would not fit in two registers
  const int places = 4 * width_;
  blocks_.resize(static_cast<std::size_t>((places + 7) / 8));
  for (Block& b : blocks_) {
    b.n = 0;
    for (int l = 0; l < 8; ++l) {
      b.coeff[l] = -0.0;
      for (int k = 0; k < 4; ++k) b.factor[k][l] = 12;  // 1.0
    }
  }
  int place[3] = {0, 0, 0};
  for (const Term& t : terms_) {
    const int at = 4 * place[t.force]++ + t.force;
    Block& b = blocks_[static_cast<std::size_t>(at / 8)];
    b.coeff[at % 8] = t.coeff;
    const int pw[4] = {t.pu, t.pv, t.pr, t.pd};
    int n = 0;
    for (int j = 0; j < 4; ++j)
      if (pw[j] > 0) b.factor[n++][at % 8] = 4 * (pw[j] - 1) + j;
    b.n = std::max(b.n, n);
  }
#endif
}

Expansion::Primes Expansion::ToPrime(double u, double v, double r) const {
  Primes p;
  p.U = conv_.instantaneous_speed ? std::sqrt(u * u + v * v) : conv_.u0;
  if (!(p.U > 1e-9)) p.U = 1e-9;  // a ship at rest: the prime system is undefined
  p.u = (conv_.surge_perturbation ? u - conv_.u0 : u) / p.U;
  p.v = v / p.U;
  p.r = r / p.U;  // r [rad/T] = r_dim L/u1, so r' = r_dim L/U = r/(U/u1)
  // u/U enters only the explicit rigid-body terms: a division per evaluation saved without them.
  p.u_total = conv_.rigid_body_coriolis ? u / p.U : 0.0;
  return p;
}

// Each term is  coeff * u'^pu * v'^pv * r'^pr * d^pd  multiplied left to right, a variable
// with power 0 left out (a factor 1 changes nothing), and x^k = x^(k-1) * x. Each force is
// the sum of its terms from 0 in the order of the hull file. (This is the arithmetic of the
// plain loop  f[t.force] += t.coeff * IPow(u, pu) * IPow(v, pv) * IPow(r, pr) * IPow(d, pd),
// bit for bit; the loop took 3-4 times as long.) The term values are computed first, grouped
// by their number of factors, then summed: three independent sums side by side.
std::array<double, 3> Expansion::ForcesPortable(const Primes& p, double d) const {
  double table[4 * kMaxPower];
  double* t = table;
  const double x[4] = {p.u, p.v, p.r, d};
  for (int j = 0; j < 4; ++j) {
    double pw = 1.0;
    for (int k = 0; k < max_power_[j]; ++k) *t++ = pw *= x[j];
  }
  double value[3 * kMaxTermsPerForce];
  const Product* q = products_.data();
  for (std::size_t i = by_n_[0]; i < by_n_[1]; ++i) value[q[i].value] = q[i].coeff;
  for (std::size_t i = by_n_[1]; i < by_n_[2]; ++i) value[q[i].value] = q[i].coeff * table[q[i].factor[0]];
  for (std::size_t i = by_n_[2]; i < by_n_[3]; ++i)
    value[q[i].value] = q[i].coeff * table[q[i].factor[0]] * table[q[i].factor[1]];
  for (std::size_t i = by_n_[3]; i < by_n_[4]; ++i)
    value[q[i].value] = q[i].coeff * table[q[i].factor[0]] * table[q[i].factor[1]] * table[q[i].factor[2]];
  for (std::size_t i = by_n_[4]; i < by_n_[5]; ++i)
    value[q[i].value] = q[i].coeff * table[q[i].factor[0]] * table[q[i].factor[1]] * table[q[i].factor[2]] *
                        table[q[i].factor[3]];
  std::array<double, 3> f{0, 0, 0};
  const double *vx = value, *vy = value + width_, *vn = value + 2 * width_;
  for (int i = 0; i < width_; ++i) {
    f[0] += vx[i];
    f[1] += vy[i];
    f[2] += vn[i];
  }
  return RigidBody(p, f);
}

std::array<double, 3> Expansion::RigidBody(const Primes& p, std::array<double, 3> f) const {
  if (conv_.rigid_body_coriolis) {
    const double m = mass_.m, xG = mass_.xG;
    f[0] += m * (p.v * p.r + xG * p.r * p.r);
    f[1] -= m * p.u_total * p.r;
    f[2] -= m * xG * p.u_total * p.r;
  }
  return f;
}

std::array<double, 3> Expansion::Forces(const Primes& p, double d) const {
  return blocks_.empty() ? ForcesPortable(p, d) : ForcesAvx512(p, d);
}

#ifdef HELMSMAN_NONLINEAR_AVX512
// The arithmetic of ForcesPortable(), eight places at a time: x^2 = x x, x^3 = x^2 x, each
// place  ((coeff f0) f1) ...  up to the block's n factors (a place with fewer has 1.0 for the
// missing ones), and the sums X, Y, N as the
// lanes 0-2 of one 4-lane accumulator, from 0 and in the hull file's order. (The build has
// -ffp-contract=off: no product and sum are fused into one multiply-add.)
__attribute__((target("avx512f"))) std::array<double, 3> Expansion::ForcesAvx512(const Primes& p,
                                                                                 double d) const {
  // (The maskz_ forms with every lane kept are the plain instructions; GCC 12's plain
  // intrinsics start from an "undefined" register and warn about it, PR 105593.)
  const __m256d a = _mm256_set_pd(d, p.r, p.v, p.u);
  const __m256d a2 = _mm256_mul_pd(a, a);
  const __m256d a3 = _mm256_mul_pd(a2, a);
  const __m512d lo =
      _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_insertf64x4(0xFF, _mm512_setzero_pd(), a, 0), a2, 1);
  const __m512d hi = _mm512_maskz_insertf64x4(0xFF, _mm512_set1_pd(1.0), a3, 0);
  __m512d sum = _mm512_setzero_pd();  // lanes 0-2: X, Y, N (lanes 4-7 are not used)
  const int steps = width_;
  const Block* b = blocks_.data();
  for (int i = 0; i < steps; i += 2, ++b) {
    __m512d v = _mm512_load_pd(b->coeff);
    for (int k = 0; k < b->n; ++k)  // no multiplication by 1.0 past the block's factors
      v = _mm512_mul_pd(v, _mm512_permutex2var_pd(lo, _mm512_load_si512(b->factor[k]), hi));
    sum = _mm512_add_pd(sum, v);                                                                // step i
    if (i + 1 < steps) sum = _mm512_add_pd(sum, _mm512_maskz_shuffle_f64x2(0xFF, v, v, 0x4E));  // step i + 1
  }
  // Lanes 0-2 taken from the register (a store and three loads would wait for the store).
  const __m256d s4 = _mm512_maskz_extractf64x4_pd(0xFF, sum, 0);
  const __m128d xy = _mm256_castpd256_pd128(s4);
  return RigidBody(p, {_mm_cvtsd_f64(xy), _mm_cvtsd_f64(_mm_unpackhi_pd(xy, xy)),
                       _mm_cvtsd_f64(_mm256_extractf128_pd(s4, 1))});
}
#else
std::array<double, 3> Expansion::ForcesAvx512(const Primes& p, double d) const {
  return ForcesPortable(p, d);
}
#endif

std::array<std::array<double, 4>, 3> Expansion::ForceJacobian(const Primes& p, double d) const {
  std::array<std::array<double, 4>, 3> J{};
  const double x[4] = {p.u, p.v, p.r, d};
  for (const Term& t : terms_) {
    const int pw[4] = {t.pu, t.pv, t.pr, t.pd};
    for (int k = 0; k < 4; ++k) {
      if (pw[k] == 0) continue;
      double g = t.coeff * pw[k];
      for (int j = 0; j < 4; ++j) g *= IPow(x[j], j == k ? pw[j] - 1 : pw[j]);
      J[t.force][k] += g;
    }
  }
  if (conv_.rigid_body_coriolis) {
    // u_total = u' + u0/U (du convention) or u' (u convention): d u_total / d u' = 1.
    const double m = mass_.m, xG = mass_.xG;
    J[0][1] += m * p.r;
    J[0][2] += m * (p.v + 2 * xG * p.r);
    J[1][0] -= m * p.r;
    J[1][2] -= m * p.u_total;
    J[2][0] -= m * xG * p.r;
    J[2][2] -= m * xG * p.u_total;
  }
  return J;
}

std::array<double, 3> Expansion::SolveMass(const std::array<double, 3>& f) const {
  const double det = det_sway_yaw_;
  return {f[0] / M_[0], (M_[8] * f[1] - M_[5] * f[2]) / det, (M_[4] * f[2] - M_[7] * f[1]) / det};
}

Nonlinear3Dof::Nonlinear3Dof(const HullContext& ctx) : Nonlinear3Dof(Expansion::Read(*ctx.data), ctx) {}

Nonlinear3Dof::Nonlinear3Dof(const Expansion& e, const HullContext& ctx) : e_(e) {
  geometry_ = ctx.geometry;
  length_ft_ = ctx.length_ft;
  speed_kt_ = ctx.speed_kt;
  time_scale_s_ = ctx.time_scale_s;
}

std::vector<StateSpec> Nonlinear3Dof::States() const {
  return {{"x_L", 0, "L"}, {"y_L", 0, "L"},  {"psi_rad", 0, "rad"}, {"u", e_.conventions().u0, "u1"},
          {"v", 0, "u1"},  {"r", 0, "rad/T"}};
}

// With U_n = U/u1 (instantaneous or service speed) and primes taken with U:
//   M d(nu)/dT = U_n^2 f(u', v', r', d + eq) + c_ext * F_ext
// where F_ext are the external forces in Helmsman prime units (1/2 rho u1^2 L^2...) and
// c_ext = 1 (half_rho_U2 data) or 1/2 (rho_U2 data). See README.md section 2.
void Nonlinear3Dof::Derivatives(double, const double* x, const VesselSignals& s, double* dx) const {
  const double psi = x[2], v = x[4], r = x[5];
  const double u_water = sig_.WaterSpeed(x, s);  // hydrodynamic surge speed
  const double u_e = sig_.Effective(x, s);       // kinematic surge speed
  const double d = s[sig_.rudder];
  const Expansion::Primes p = e_.ToPrime(u_water, v, r);
  std::array<double, 3> f = e_.Forces(p, d);
  const auto& kd = e_.rudder_linear();
  f[0] += kd[0] * s[sig_.eq_X];
  f[1] += kd[1] * s[sig_.eq_Y];
  f[2] += kd[2] * s[sig_.eq_N];
  const double U2 = p.U * p.U;
  const double cext = e_.conventions().half_rho ? 1.0 : 0.5;
  const std::array<double, 3> rhs{U2 * f[0] + cext * s.X, U2 * f[1] + cext * s.Y, U2 * f[2] + cext * s.N};
  const std::array<double, 3> a = e_.SolveMass(rhs);
  dx[0] = u_e * std::cos(psi) - v * std::sin(psi);
  dx[1] = u_e * std::sin(psi) + v * std::cos(psi);
  dx[2] = r;
  dx[3] = sig_.SpeedSet(s) ? 0.0 : a[0];  // a propulsion plant owns the speed: state frozen
  dx[4] = a[1];
  dx[5] = a[2];
}

}  // namespace helmsman::nonlinear3dof
