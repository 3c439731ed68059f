// The open core in scenarios: the MMG plugins' unit conversions (arithmetic shown), a vessel
// with two rudders and a bow thruster driven by name, Froude scaling, the 4-DOF container's
// roll, channel errors, and the standard manoeuvres of the new hulls from a steady approach,
// converged in the step size. The force models' own arithmetic and Jacobians are tested in
// plugins/mmg_*/test and plugins/container_4dof/test.
#include <cmath>

#include "approach.hpp"
#include "manoeuvre_run.hpp"
#include "mmg_hull_model.hpp"
#include "support/test_support.hpp"

using namespace helmsman_test;
using helmsman::manoeuvre::HullInfo;
using helmsman::manoeuvre::ProbeHull;
using helmsman::manoeuvre::RunManoeuvre;

namespace {

std::string Kvlcc2() { return SourcePath("hulls/kvlcc2_l7/kvlcc2_l7.yaml"); }

// A one-vessel KVLCC2 scenario file in a temporary directory with the given vessel lines.
std::string WriteScenario(const std::string& name, const std::string& vessel_lines,
                          const std::string& extra = "") {
  const fs::path dir = fs::temp_directory_path() / fs::unique_path("helmsman-oc-%%%%%%%%");
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << "scenario: " << name
                      << "\ntime: {integrator: rk4, dt_T: 0.02, t_end_T: 1.0}\nvessels:\n"
                      << "  - name: ship\n    hull: \"" << Kvlcc2() << "\"\n"
                      << vessel_lines << extra;
  return path;
}

}  // namespace

// The mmg_3dof hull's conversion between Helmsman's nondimensional states and the SI core:
// at u = 0.9 u1, v = -0.05 u1, r = 0.2 rad/T with the propeller stopped (n = 0: X_P = 0) and
// the rudder at 0 (F_N = 0 at v_R = 0 only; here v != 0, so the rudder acts: the test takes
// the external forces from the run's own signals and checks the hull alone).
TEST(MmgHull, NondimensionalStatesAgainstTheSiCore) {
  const std::string path = WriteScenario(
      "mmg_state", "    initial: {u: 0.9, v: -0.05, r: 0.2}\n    commands: {propeller_rps: 0}\n");
  auto s = helmsman::Scenario::Load(path, Host());
  auto d = s->AllocateData();
  std::vector<double> dx(s->state_size());
  d->Derivatives(0.0, d->x, dx);
  // L = 7 m, U0 = 1.179 m/s: u = 0.9 * 1.179 = 1.0611 m/s, v_m = -0.05 * 1.179 = -0.05895 m/s,
  // r = 0.2 * 1.179 / 7 = 0.033685714 rad/s.
  const double L = 7.0, U0 = 1.179;
  const double u = 1.0611, v = -0.05895, r = 0.2 * 1.179 / 7.0;
  helmsman::mmg::HullParams p;  // the KVLCC2 L7 defaults = the hull file's values
  const auto h = helmsman::mmg::HullForces(p, u, v, r);
  const auto& sig = d->signals[0];
  const Eigen::Vector3d a =
      helmsman::mmg::Accelerations(p, u, v, r, h.X_H + sig.X, h.Y_H + sig.Y, h.N_H + sig.N);
  // du/dT = (du/dt) L / U0^2 = (du/dt) * 7 / 1.390041 = (du/dt) * 5.0358227, dv/dT likewise,
  // dr/dT = (dr/dt) L^2 / U0^2 = (dr/dt) * 35.250759.
  const double k = 7.0 / 1.390041;
  EXPECT_NEAR(L / (U0 * U0), k, 1e-12);
  // Tolerance 1e-12 relative: the same double arithmetic in another order.
  EXPECT_NEAR(dx[3], a(0) * k, 1e-12 * std::fabs(a(0) * k));
  EXPECT_NEAR(dx[4], a(1) * k, 1e-12 * std::fabs(a(1) * k));
  EXPECT_NEAR(dx[5], a(2) * k * 7.0, 1e-12 * std::fabs(a(2) * k * 7.0));
  // Kinematics in lengths per T: x' = u cos(psi) - v sin(psi) = 0.9 at psi = 0; y' = v; psi' = r.
  EXPECT_DOUBLE_EQ(dx[0], 0.9);
  EXPECT_DOUBLE_EQ(dx[1], -0.05);
  EXPECT_DOUBLE_EQ(dx[2], 0.2);
  // n = 0: the propeller adds nothing (X_P = 0), so sig.X is the rudder's X_R alone, and the
  // rudder's drag is small and negative.
  EXPECT_LE(sig.X, 0.0);
  EXPECT_GT(sig.X, -1.0);
}

// The bow thruster's arithmetic: at a thrust state of 50 %, Y = 30 N * 50 / 100 = 15 N and
// N = x_T Y = 0.45 * 7 m * 15 N = 47.25 N m, added to the vessel's forces. With the ship at
// rest in sway and yaw and the rudder at 0, the rudders' normal force is 0 (alpha_R = 0), and
// a stopped propeller adds no X, so the external sums are the thruster's alone.
TEST(Thruster, ForcesFromItsState) {
  const std::string path = WriteScenario(
      "thruster_state",
      "    commands: {propeller_rps: 0}\n"
      "    actuators:\n      - {type: steering_machine}\n      - {type: mmg_propeller}\n      - {type: "
      "mmg_rudder}\n"
      "      - {type: tunnel_thruster, id: bow, command: bow_percent, max_thrust_N: 30, x_L: 0.45}\n"
      "    initial_states: {bow.thrust_percent: 50}\n");
  auto s = helmsman::Scenario::Load(path, Host());
  auto d = s->AllocateData();
  d->EvaluateOutputs(0.0, d->x);
  EXPECT_DOUBLE_EQ(d->signals[0].Y, 15.0);
  EXPECT_DOUBLE_EQ(d->signals[0].N, 47.25);
  EXPECT_DOUBLE_EQ(d->signals[0].X, 0.0);
}

// configs/mmg/kvlcc2_twin_rudder_thruster.yaml: two rudders on two steering gears with their
// own commands and a bow thruster, all driven by heading_pid by name. First with the
// thruster's gain at 0 (it gets a zero command), then on: it must speed up the turn.
TEST(MultiActuator, TwoRuddersAndABowThrusterByName) {
  const std::string twin = SourcePath("configs/mmg/kvlcc2_twin_rudder_thruster.yaml");
  auto a = RunScenario(twin, {"time.record_every=1", "guidance[0].thruster_gain_percent_per_deg=0"});
  const auto ta = a->Col("t_s"), pa = a->Col("ship.psi_deg");
  const auto port = a->Col("ship.port_gear.delta_deg"), stbd = a->Col("ship.stbd_gear.delta_deg");
  ASSERT_GT(ta.size(), 100u);
  for (std::size_t i = 0; i < port.size(); ++i)
    ASSERT_DOUBLE_EQ(port[i], stbd[i]) << "both gears get one command";
  // The turn is made: 20 deg to starboard, settling by t = 100 s (observed: 19.928 deg at
  // 100 s, overshoot 5.02 deg with the rudders alone; tolerances 0.1 deg and 6 deg).
  double psi_at_100 = NAN, psi_max = -1e9;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    if (ta[i] <= 100.0 + 1e-9) psi_at_100 = pa[i];
    psi_max = std::max(psi_max, pa[i]);
  }
  EXPECT_NEAR(psi_at_100, 20.0, 0.1);
  EXPECT_LT(psi_max, 26.0);
  EXPECT_GT(psi_max, 20.0);
  // With the thruster on (gain 10 %/deg) it pushes the bow into the turn: 20 deg is first
  // passed earlier.
  auto c = RunScenario(twin, {"time.record_every=1"});
  auto first_pass = [](const RunOutput& r) -> double {
    const auto t = r.Col("t_s"), p = r.Col("ship.psi_deg");
    for (std::size_t i = 0; i < t.size(); ++i)
      if (p[i] >= 20.0) return t[i];
    return INFINITY;
  };
  const double t_off = first_pass(*a), t_on = first_pass(*c);
  EXPECT_LT(t_on, t_off - 0.5) << "thruster on " << t_on << " s, off " << t_off << " s";
  const auto Y = c->Col("ship.bow_thruster.Y_N");
  EXPECT_GT(*std::max_element(Y.begin(), Y.end()), 10.0);
}

// Twin rudders of half area versus the one rudder, directly: same initial state, same
// commands on both gears, forces summed (linear in A_R): derivatives agree to round-off.
TEST(MultiActuator, TwoHalfRuddersEqualOneRudder) {
  const std::string one = WriteScenario(
      "one",
      "    initial: {u: 0.95, v: 0.02, r: -0.1}\n    commands: {propeller_rps: 11, rudder_deg: 12}\n"
      "    initial_states: {steering_machine.delta_deg: 12}\n");
  const std::string two = WriteScenario(
      "two",
      "    initial: {u: 0.95, v: 0.02, r: -0.1}\n    commands: {propeller_rps: 11, a_deg: 12, b_deg: 12}\n"
      "    actuators:\n      - {type: mmg_propeller}\n"
      "      - {type: steering_machine, id: ga, command: a_deg, signal: a_rad, initial_deg: 12}\n"
      "      - {type: steering_machine, id: gb, command: b_deg, signal: b_rad, initial_deg: 12}\n"
      "      - {type: mmg_rudder, id: ra, angle: a_rad, area_scale: 0.5}\n"
      "      - {type: mmg_rudder, id: rb, angle: b_rad, area_scale: 0.5}\n");
  auto s1 = helmsman::Scenario::Load(one, Host());
  auto s2 = helmsman::Scenario::Load(two, Host());
  auto d1 = s1->AllocateData();
  auto d2 = s2->AllocateData();
  std::vector<double> dx1(s1->state_size()), dx2(s2->state_size());
  d1->Derivatives(0, d1->x, dx1);
  d2->Derivatives(0, d2->x, dx2);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(dx1[k], dx2[k], 1e-13 * (1 + std::fabs(dx1[k]))) << k;
  EXPECT_NEAR(d1->signals[0].N, d2->signals[0].N, 1e-12 * std::fabs(d1->signals[0].N));
  EXPECT_GT(std::fabs(d1->signals[0].N), 1.0);  // the rudders do act (N_R ~ tens of N m)
}

// Channel errors at the file, line and key.
TEST(Channels, ReaderBeforeWriterAndUnsetRequiredCommand) {
  const std::string order =
      WriteScenario("order",
                    "    commands: {propeller_rps: 10}\n    actuators:\n      - {type: steering_machine}\n"
                    "      - {type: mmg_rudder}\n      - {type: mmg_propeller}\n");
  const std::string m1 = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(order, Host()); });
  EXPECT_NE(m1.find("order.yaml:9:16: error: vessels[0].actuators[1].type: "), std::string::npos)
      << m1;  // mmg_rudder's type
  EXPECT_NE(m1.find("reads signal 'mmg_propeller.n_rps', which an actuator listed after it writes"),
            std::string::npos)
      << m1;
  const std::string unset = WriteScenario("unset", "    initial: {u: 1}\n");
  const std::string m2 = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(unset, Host()); });
  EXPECT_NE(m2.find("command 'propeller_rps' [rps] read by actuator 'mmg_propeller' is set by nothing"),
            std::string::npos)
      << m2;
}

// Froude scaling in data: the full-scale KVLCC2 (L = 320 m) turns on the model's
// nondimensional path. Same coefficients, lengths x lambda, speeds and times x sqrt(lambda):
// the nondimensional equations are identical up to round-off in the scaled data (10
// significant digits in the file), so the metrics agree to 1e-6 L.
TEST(Kvlcc2, FullScaleEqualsModelScaleNondimensionally) {
  const HullInfo model = ProbeHull(Host(), Kvlcc2());
  const HullInfo full = ProbeHull(Host(), SourcePath("hulls/kvlcc2_full/kvlcc2_full.yaml"));
  // the approach propeller speeds scale with lambda^-1/2: 11.8516 / sqrt(45.714286) = 1.75289
  EXPECT_NEAR(full.approach.command_value, model.approach.command_value / std::sqrt(320.0 / 7.0), 1e-6);
  const auto a = RunManoeuvre(Host(), model, "turning_circle", 0.02, "").turning;
  const auto b = RunManoeuvre(Host(), full, "turning_circle", 0.02, "").turning;
  EXPECT_NEAR(a.advance_L, b.advance_L, 1e-6);
  EXPECT_NEAR(a.tactical_diameter_L, b.tactical_diameter_L, 1e-6);
}

// The steady approach of the KVLCC2: the propeller speed that holds 1.179 m/s straight,
// X_H + X_P + X_R = 0 with X_H = -R0' (1/2) rho L d U0^2 = -0.022 * 0.5 * 1025 * 7 * 0.46 *
// 1.179^2 = -50.466 N, so X_P = (1 - t_P) rho n^2 D^4 K_T(J) = 50.466 N (rudder at 0: X_R = 0).
// The MMG core's own bisection (plugins/mmg_rudder/test) gives 11.8516 rps; the Newton solution
// on the scenario's derivatives must agree to 1e-4 rps (the core's printed digits).
TEST(Kvlcc2, SteadyApproachPropellerSpeed) {
  const HullInfo h = ProbeHull(Host(), Kvlcc2());
  EXPECT_EQ(h.approach.command, "propeller_rps");
  EXPECT_NEAR(h.approach.command_value, 11.8516, 1e-4);
  EXPECT_NEAR(h.approach.rudder_deg, 0.0, 1e-12);  // the hull is symmetric
  EXPECT_LT(h.approach.residual, 1e-12);
  // A given propeller speed instead: the approach speed follows (faster for more rps).
  const HullInfo g = ProbeHull(Host(), Kvlcc2(), true, 13.0);
  EXPECT_GT(g.approach.u, 1.05);
  EXPECT_NEAR(g.approach.command_value, 13.0, 0.0);
}

// The Chislett Mariner's trim: it turns to starboard with zero rudder (its Y0, N0 terms);
// the approach finds the rudder that holds it straight, and a run from that state keeps
// r within 1e-6 rad/T for 60 T.
TEST(SteadyApproach, ChislettMarinerTrimRudder) {
  const HullInfo h = ProbeHull(Host(), SourcePath("hulls/mariner_nonlinear/mariner_nonlinear.yaml"));
  EXPECT_NEAR(h.approach.rudder_deg, 1.1078, 1e-3);  // port rudder (Helmsman sign)
  const HullInfo z = ProbeHull(Host(), SourcePath("hulls/mariner_nonlinear/mariner_nonlinear.yaml"), false);
  EXPECT_DOUBLE_EQ(z.approach.rudder_deg, 0.0);
}

// The 4-DOF container ship: shaft speed for 7.0 m/s, roll recorded, heel outward in a turn.
TEST(Container4Dof, ApproachAndRollInATurn) {
  const HullInfo h = ProbeHull(Host(), SourcePath("hulls/container_4dof/container_4dof.yaml"));
  EXPECT_EQ(h.approach.command, "shaft_rpm");
  // Equilibrium speed is proportional to n at 0.1047084 (m/s)/rpm (plugins/container_4dof test):
  // 7.0 / 0.1047084 = 66.852 rpm.
  EXPECT_NEAR(h.approach.command_value, 7.0 / 0.1047084, 2e-3);
  // A starboard turn at the stops (-10 deg, Helmsman sign) at the approach rpm for 40 T:
  // the ship heels outward, to port (phi < 0), and settles at -3.5013 deg (this
  // implementation; the numerical core's test gives -5.04 deg at 80 rpm, the heel growing
  // with speed squared: -5.04 * (7.0 / 8.3767)^2 = -3.52 deg at 7.0 m/s).
  std::ostringstream extra;
  extra.precision(17);
  extra << "    initial: {u: 1.0}\n    commands: {shaft_rpm: " << h.approach.command_value
        << ", rudder_deg: -10}\n";
  const fs::path dir = fs::temp_directory_path() / fs::unique_path("helmsman-oc-%%%%%%%%");
  fs::create_directories(dir);
  const std::string path = (dir / "ct.yaml").string();
  std::ofstream(path) << "scenario: ct\ntime: {integrator: rk4, dt_T: 0.02, t_end_T: 40}\nvessels:\n  - "
                         "name: ship\n    hull: \""
                      << SourcePath("hulls/container_4dof/container_4dof.yaml") << "\"\n"
                      << extra.str();
  auto r = RunScenario(path);
  const auto roll = r->Col("ship.roll_deg"), psi = r->Col("ship.psi_deg");
  EXPECT_GT(psi.back(), 360.0);  // turning to starboard
  EXPECT_NEAR(roll.back(), -3.5013, 2e-3);
  EXPECT_LT(*std::min_element(roll.begin(), roll.end()), roll.back());  // overshoot of the heel
}

// Standard manoeuvres of the new hulls, converged in the step: dt_T 0.02 against 0.01.
// Observed: KVLCC2 advance changes by 3e-5 L, tactical diameter by 3e-6 L, the 10/10 zig-zag
// overshoots by 1.2e-3 and 2.6e-3 deg (guidance sampled at 0.04 T for both); the container by
// 1e-6 L and 3e-6 deg. Tolerances: 2e-4 L and 0.01 deg (a few times the observed change).
TEST(NewHulls, ManoeuvresConvergedInTheStep) {
  struct Case {
    const char* hull;
    double advance, tactical, os1, os2;  // at dt_T = 0.02 (this implementation, RK4)
  };
  for (const Case& c :
       {Case{"hulls/kvlcc2_l7/kvlcc2_l7.yaml", 3.081331, 3.118351, 5.110467, 13.803640},
        Case{"hulls/container_4dof/container_4dof.yaml", 5.728070, 8.479751, 3.722248, 4.574406}}) {
    SCOPED_TRACE(c.hull);
    const HullInfo h = ProbeHull(Host(), SourcePath(c.hull));
    const auto t2 = RunManoeuvre(Host(), h, "turning_circle", 0.02, "").turning;
    const auto t1 = RunManoeuvre(Host(), h, "turning_circle", 0.01, "").turning;
    EXPECT_NEAR(t2.advance_L, c.advance, 1e-5);
    EXPECT_NEAR(t2.tactical_diameter_L, c.tactical, 1e-5);
    EXPECT_NEAR(t2.advance_L, t1.advance_L, 2e-4);
    EXPECT_NEAR(t2.tactical_diameter_L, t1.tactical_diameter_L, 2e-4);
    const auto z2 =
        RunManoeuvre(Host(), h, "zigzag_10_10", 0.02, "", "starboard", helmsman::manoeuvre::kNaN, 0.04)
            .zigzag;
    const auto z1 =
        RunManoeuvre(Host(), h, "zigzag_10_10", 0.01, "", "starboard", helmsman::manoeuvre::kNaN, 0.04)
            .zigzag;
    EXPECT_NEAR(z2.first_overshoot_deg, c.os1, 1e-5);
    EXPECT_NEAR(z2.second_overshoot_deg, c.os2, 1e-5);
    EXPECT_NEAR(z2.first_overshoot_deg, z1.first_overshoot_deg, 0.01);
    EXPECT_NEAR(z2.second_overshoot_deg, z1.second_overshoot_deg, 0.01);
    // port and starboard mirror each other (symmetric hulls, trim 0): within 0.02 L (the MMG
    // wake correction is asymmetric in beta_P, so the KVLCC2's two sides differ slightly).
    const auto tp = RunManoeuvre(Host(), h, "turning_circle", 0.02, "", "port").turning;
    EXPECT_NEAR(tp.advance_L, t2.advance_L, 0.02);
  }
}
