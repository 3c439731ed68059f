// The steady approach of the standard manoeuvres (IMO MSC.137(76), ITTC 7.5-04-02-01: "after a
// steady approach with zero yaw rate"): the straight run at the approach speed in which every
// state is at rest, found from the vessel's own derivatives (tools/manoeuvre/README.md).
#pragma once
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "helmsman/scenario.hpp"

namespace helmsman::manoeuvre {

struct ApproachOptions {
  std::string rudder_command = "rudder_deg";
  bool trim_rudder = true;  // false: the rudder command stays 0 (the zero-rudder start)
  double u = 1.0;           // approach speed, units of u1 (held when the command is free)
  // The vessel's approach command (Vessel::approach_command, e.g. propeller_rps): free (found
  // so that the surge is steady at u) unless `command_value` is given; then u is found.
  double command_value = kNaNApproach();
  static double kNaNApproach() { return std::numeric_limits<double>::quiet_NaN(); }
};

struct Approach {
  double rudder_deg = 0;     // trim rudder command
  std::string command;       // the approach command ("" if the vessel has none)
  double command_value = 0;  // its value
  double u = 1.0;            // approach speed, u1
  // Every state of the vessel at the steady approach, by name without the vessel prefix
  // (v, r, hull extra states, actuator states), for the scenario's initial_states.
  std::vector<std::pair<std::string, double>> states;
  double residual = 0;  // max |d state / dT| at the solution
  int iterations = 0;
};

// Newton's method on the vessel's derivatives (finite-difference Jacobian): unknowns v, the
// hull's states beyond the six, the actuator states, the rudder command (if trimmed) and the
// approach command (or u, if the command is given); residuals: du (when the vessel has an
// approach command), dv, dr and the derivatives of those states. Positions, heading and
// r = 0 are held. Throws ConfigError naming the vessel if it does not converge.
Approach FindSteadyApproach(const Scenario& s, std::size_t vessel, const ApproachOptions& o);

}  // namespace helmsman::manoeuvre
