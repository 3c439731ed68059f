#include "approach.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "helmsman/errors.hpp"

namespace helmsman::manoeuvre {

Approach FindSteadyApproach(const Scenario& s, std::size_t vi, const ApproachOptions& o) {
  const Vessel& v = s.vessels()[vi];
  const std::size_t off = v.hull_states.offset, nh = v.hull_states.specs.size();
  auto d = s.AllocateData();
  std::vector<double> x = s.initial_state(), dx(x.size(), 0.0);
  // the vessel's own states: hull states and its actuators' states
  std::vector<std::size_t> own;
  for (std::size_t k = 0; k < nh; ++k) own.push_back(off + k);
  for (const auto& a : v.actuators)
    for (std::size_t k = 0; k < a.states.specs.size(); ++k) own.push_back(a.states.offset + k);
  for (std::size_t k : own) x[k] = 0.0;
  for (const auto& a : v.actuators)
    for (std::size_t k = 0; k < a.states.specs.size(); ++k)
      x[a.states.offset + k] = a.states.specs[k].initial;
  x[off + 3] = o.u;

  const std::size_t rudder = v.layout.CommandIndex(o.rudder_command);
  const std::size_t command =
      v.approach_command.empty() ? std::string::npos : v.layout.CommandIndex(v.approach_command);
  const bool command_given = command != std::string::npos && std::isfinite(o.command_value);
  Commands& held = d->held[vi];
  if (command != std::string::npos) held[command] = command_given ? o.command_value : v.approach_guess;
  if (rudder != std::string::npos) held[rudder] = 0.0;

  // unknowns (as pointers) and residual rows (state indices)
  std::vector<double*> z;
  std::vector<std::size_t> rows;
  if (command != std::string::npos) {
    z.push_back(command_given ? &x[off + 3] : &held[command]);
    rows.push_back(off + 3);
  }
  // The zero-rudder start (trim_rudder false) keeps v = 0 and the hull's other states at 0:
  // only the approach command and the actuators' states are made steady.
  if (o.trim_rudder) {
    z.push_back(&x[off + 4]);  // v
    rows.push_back(off + 4);
    if (rudder != std::string::npos) {
      z.push_back(&held[rudder]);
      rows.push_back(off + 5);  // dr = 0
    }
  }
  for (std::size_t k : own) {
    if (k < off + 6 || (!o.trim_rudder && k < off + nh)) continue;
    z.push_back(&x[k]);
    rows.push_back(k);
  }
  const std::size_t n = z.size();
  auto residual = [&](Eigen::VectorXd& F) {
    d->Derivatives(0.0, x, dx);
    for (std::size_t i = 0; i < n; ++i) F(i) = dx[rows[i]];
  };
  Eigen::VectorXd F(n), F1(n), F0(n);
  Eigen::MatrixXd J(n, n);
  Approach a;
  residual(F);
  for (a.iterations = 0; a.iterations < 60 && F.cwiseAbs().maxCoeff() > 1e-13; ++a.iterations) {
    for (std::size_t j = 0; j < n; ++j) {
      const double z0 = *z[j], h = 1e-7 * (1.0 + std::fabs(z0));
      *z[j] = z0 + h;
      residual(F1);
      *z[j] = z0 - h;
      residual(F0);
      *z[j] = z0;
      J.col(j) = (F1 - F0) / (2 * h);
    }
    const Eigen::VectorXd step = J.fullPivLu().solve(-F);
    // damped: halve the step until the residual decreases
    std::vector<double> z0(n);
    for (std::size_t j = 0; j < n; ++j) z0[j] = *z[j];
    const double f0 = F.cwiseAbs().maxCoeff();
    double lambda = 1.0;
    for (int tries = 0; tries < 30; ++tries, lambda *= 0.5) {
      for (std::size_t j = 0; j < n; ++j) *z[j] = z0[j] + lambda * step(j);
      try {
        residual(F);
      } catch (const std::exception&) {  // e.g. a model's domain (negative shaft speed)
        continue;
      }
      if (F.allFinite() && F.cwiseAbs().maxCoeff() < f0) break;
    }
  }
  residual(F);
  a.residual = F.cwiseAbs().maxCoeff();
  if (!(a.residual < 1e-9)) {
    std::ostringstream os;
    os << s.file() << ": error: vessel '" << v.name << "': no steady straight approach found (largest d/dT "
       << a.residual << " after " << a.iterations << " Newton steps); give the approach command's value "
       << "(--propeller-speed) or use --approach zero_rudder";
    throw ConfigError(os.str());
  }
  a.rudder_deg = rudder != std::string::npos ? held[rudder] : 0.0;
  if (command != std::string::npos) {
    a.command = v.approach_command;
    a.command_value = held[command];
  }
  a.u = x[off + 3];
  const std::string prefix = v.name + ".";
  for (std::size_t k : own) {
    if (k < off + 3) continue;  // positions and heading stay as the scenario gives them
    a.states.emplace_back(s.state_names()[k].substr(prefix.size()), x[k]);
  }
  return a;
}

}  // namespace helmsman::manoeuvre
