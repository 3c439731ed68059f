// The random-number facility of Helmsman: every model that draws numbers uses one of these
// generators, so that a run is reproducible from its seeds on every platform (the standard
// library's distributions differ between implementations; these do not).
//
//   Lcg65539      x_{k+1} = 65539 x_k mod 2^31, U = x * 0.4656613e-9: the IBM System/360
//                 Scientific Subroutine Package generator of 1968, as the
//                 1970s programs Helmsman reproduces listed it. Poor by modern standards
//                 (its triples lie on 15 planes); selectable where a faithful stream matters.
//   std::mt19937  the modern default, with StdNormal() below.
//   StreamSeed    independent, reproducible seeds per case from a master seed and an index.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace helmsman::random {

class Lcg65539 {
 public:
  explicit Lcg65539(std::uint32_t seed = 1975) : state_(seed & 0x7FFFFFFFu) {}
  // Advances the generator and returns the new integer state x_{k+1} in [1, 2^31) (for an
  // odd seed; with 32-bit two's-complement wrap-around this is IQR = IQR*65539, IF (IQR.LT.0)
  // IQR = IQR+2147483647+1).
  std::uint32_t NextInt() {
    state_ = static_cast<std::uint32_t>((static_cast<std::uint64_t>(state_) * 65539u) & 0x7FFFFFFFu);
    return state_;
  }
  // U = x_{k+1} * 0.4656613e-9, in [0, 1); in double (the IBM hex-float rounding is not emulated).
  double Next() { return static_cast<double>(NextInt()) * 0.4656613e-9; }
  std::uint32_t state() const { return state_; }

 private:
  std::uint32_t state_;
};

// The SSP GAUSS convention: V = (sum of 12 uniforms - 6) * sd + mean (|V - mean| <= 6 sd).
template <class Uniform>
double Gauss12(Uniform& rng, double mean, double sd) {
  double a = 0.0;
  for (int i = 0; i < 12; ++i) a += rng.Next();
  return (a - 6.0) * sd + mean;
}

// A portable standard normal from mt19937 (Box-Muller, cosine branch only).
inline double StdNormal(std::mt19937& mt) {
  constexpr double k2to32 = 4294967296.0;
  constexpr double kTwoPi = 6.283185307179586;
  const double u1 = (static_cast<double>(mt()) + 0.5) / k2to32;  // in (0, 1)
  const double u2 = (static_cast<double>(mt()) + 0.5) / k2to32;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

// The seed of stream `index` of a campaign with seed `master` (SplitMix64 of both): never
// from the clock or the process, so a case gets the same numbers wherever it runs.
inline std::uint64_t StreamSeed(std::uint64_t master, std::uint64_t index) {
  std::uint64_t z = master + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace helmsman::random
