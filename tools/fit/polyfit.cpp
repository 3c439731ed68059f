#include "polyfit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace helmsman::fit {
namespace {

Eigen::MatrixXd Vandermonde(const std::vector<double>& x, int order, double s) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(x.size()), order + 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = x[i] / s;
    double p = 1.0;
    for (int k = 0; k <= order; ++k) {
      A(static_cast<Eigen::Index>(i), k) = p;
      p *= t;
    }
  }
  return A;
}

double Cond(const Eigen::MatrixXd& A) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const auto& sv = svd.singularValues();
  const double lo = sv(sv.size() - 1);
  return lo > 0 ? sv(0) / lo : std::numeric_limits<double>::infinity();
}

}  // namespace

double EvalPolynomial(const std::vector<double>& c, double x) {
  double p = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) p = p * x + *it;
  return p;
}

PolyFit FitPolynomial(const std::vector<double>& x, const std::vector<double>& y, int order) {
  if (order < 0) throw std::invalid_argument("polynomial order must be >= 0");
  if (x.size() != y.size()) throw std::invalid_argument("x and y differ in length");
  if (x.size() < static_cast<std::size_t>(order) + 1)
    throw std::invalid_argument("order " + std::to_string(order) + " needs at least " +
                                std::to_string(order + 1) + " points, got " + std::to_string(x.size()));
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw std::invalid_argument("non-finite data value");
    s = std::max(s, std::fabs(x[i]));
  }
  if (s == 0.0) s = 1.0;

  PolyFit f;
  f.order = order;
  f.n = static_cast<int>(x.size());
  f.x_scale = s;
  const Eigen::MatrixXd A = Vandermonde(x, order, s);
  Eigen::VectorXd b(f.n);
  for (int i = 0; i < f.n; ++i) b(i) = y[static_cast<std::size_t>(i)];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::VectorXd a = qr.solve(b);
  f.rank = static_cast<int>(qr.rank());
  f.cond_scaled = Cond(A);
  f.cond_raw = Cond(Vandermonde(x, order, 1.0));

  const Eigen::VectorXd r = b - A * a;  // residuals in the well-scaled basis
  f.residuals.assign(r.data(), r.data() + r.size());
  f.sse = r.squaredNorm();
  f.rms = std::sqrt(f.sse / f.n);
  f.coefficients.resize(static_cast<std::size_t>(order) + 1);
  double sk = 1.0;
  for (int k = 0; k <= order; ++k) {
    f.coefficients[static_cast<std::size_t>(k)] = a(k) / sk;
    sk *= s;
  }
  if (f.rank < order + 1) {
    f.ill_conditioned = true;
    f.note = "rank-deficient Vandermonde (rank " + std::to_string(f.rank) + " < " +
             std::to_string(order + 1) + ")";
  } else if (!(f.cond_scaled <= kIllConditioned)) {
    f.ill_conditioned = true;
    std::ostringstream os;
    os << "scaled Vandermonde condition number " << f.cond_scaled << " > " << kIllConditioned;
    f.note = os.str();
  }
  return f;
}

int AutoOrder(const std::vector<double>& x, const std::vector<double>& y, int max_order) {
  const double n = static_cast<double>(x.size());
  int best = 0;
  double best_c = std::numeric_limits<double>::infinity();
  for (int m = 1; m <= max_order; ++m) {
    const double k = m + 1;
    if (n - k - 1 <= 0) break;
    const PolyFit f = FitPolynomial(x, y, m);
    if (f.ill_conditioned || !(f.sse > 0)) continue;
    const double c = n * std::log(f.sse / n) + 2 * k + 2 * k * (k + 1) / (n - k - 1);
    if (c < best_c) {
      best_c = c;
      best = m;
    }
  }
  return best;
}

}  // namespace helmsman::fit
