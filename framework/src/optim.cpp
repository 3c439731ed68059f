#include "helmsman/optim.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "helmsman/errors.hpp"

namespace helmsman {

namespace {
double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::string Coord(const OptimProblem& p, std::size_t i) {
  return i < p.names.size() && !p.names[i].empty() ? "'" + p.names[i] + "'"
                                                   : "coordinate " + std::to_string(i);
}
}  // namespace

void ValidateProblem(const OptimProblem& p, const std::string& who) {
  const std::size_t n = p.lower.size();
  if (n == 0) throw ConfigError(who + ": error: the problem has no variables");
  if (p.upper.size() != n || p.start.size() != n)
    throw ConfigError(who + ": error: lower, upper and start must have the same size (" + std::to_string(n) +
                      ", " + std::to_string(p.upper.size()) + ", " + std::to_string(p.start.size()) + ")");
  if (!p.evaluate) throw InternalError(who + ": no evaluation callback");
  for (std::size_t i = 0; i < n; ++i) {
    std::ostringstream os;
    os.precision(10);
    if (!std::isfinite(p.lower[i]) || !std::isfinite(p.upper[i]) || !(p.lower[i] < p.upper[i])) {
      os << who << ": error: " << Coord(p, i) << ": bounds [" << p.lower[i] << ", " << p.upper[i]
         << "] are not finite with lower < upper";
      throw ConfigError(os.str());
    }
    if (!std::isfinite(p.start[i])) {
      os << who << ": error: " << Coord(p, i) << ": start " << p.start[i] << " is not finite";
      throw ConfigError(os.str());
    }
  }
}

double EvaluationCounter::ElapsedSeconds() const { return t0_ < 0 ? 0.0 : Now() - t0_; }

void EvaluationCounter::Evaluate(const std::vector<std::vector<double>>& x, std::vector<double>& f) {
  if (t0_ < 0) t0_ = Now();
  f.assign(x.size(), 0.0);
  if (x.empty()) return;
  p_.evaluate(x, f);
  if (f.size() != x.size())
    throw InternalError("evaluator returned " + std::to_string(f.size()) + " costs for " +
                        std::to_string(x.size()) + " points");
  for (std::size_t i = 0; i < x.size(); ++i) {
    ++progress_.evaluations;
    // NaN never becomes the best.
    if (f[i] < progress_.best_f) {
      progress_.best_f = f[i];
      progress_.best_x = x[i];
    }
  }
  if (p_.progress) p_.progress(progress_);
}

double EvaluationCounter::Evaluate1(const std::vector<double>& x) {
  std::vector<double> f;
  Evaluate({x}, f);
  return f[0];
}

}  // namespace helmsman
