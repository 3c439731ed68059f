// Formation scenarios of configs/formation: station errors after settling and through the
// guide's 36 deg turn, no collision warning, and pairwise interaction in N-ship scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

std::string Config(const std::string& name) { return SourcePath("configs/formation/" + name); }

// max |col| over T in [a, b)
double MaxAbs(const RunOutput& r, const std::string& col, double a, double b) {
  const auto T = r.Col("T");
  const auto v = r.Col(col);
  double m = 0;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (T[i] >= a && T[i] < b) m = std::max(m, std::fabs(v[i]));
  return m;
}

void ExpectNoCollisionWarning(const RunOutput& r) {
  for (const auto& e : r.result.events)
    EXPECT_EQ(e.what.find("collision warning:"), std::string::npos) << "T = " << e.T << ": " << e.what;
}

struct Window {
  double from, to, along, cross;
};

void ExpectStation(const RunOutput& r, const std::string& law, const std::vector<Window>& ws) {
  for (const auto& w : ws) {
    const double ea = MaxAbs(r, law + ".along_err_L", w.from, w.to);
    const double ec = MaxAbs(r, law + ".cross_err_L", w.from, w.to);
    EXPECT_LT(ea, w.along) << law << " along error, T in [" << w.from << ", " << w.to << ")";
    EXPECT_LT(ec, w.cross) << law << " cross error, T in [" << w.from << ", " << w.to << ")";
    std::printf("  %-12s T [%4.0f, %4.0f): max |along| %.4f L, max |cross| %.4f L\n", law.c_str(), w.from,
                w.to, ea, ec);
  }
}

}  // namespace

// Column of four, each 3 L astern of the next ahead. Bounds:
//  * settled (T 15-25, 15 T after starting up to 0.3 L off station): 0.05 L both ways;
//  * through the turn (T 25-45): along 0.1 L; cross 1.0 L. The station is fixed in the
//    leader's axes, so when the leader turns 36.4 deg the station point 3 L astern swings
//    3 sin(36.4 deg) = 1.78 L sideways within ~2 T; the follower, turning at most 25 deg off
//    the leader's heading, lags by up to ~0.8 L (measured 0.78, 0.55, 0.45 L);
//  * settled after the turn (T 50-70): 0.02 L; and the true positions in the guide's
//    axes (rel.G.*) are 3, 6, 9 L astern within 0.05 L.
TEST(Formation, ColumnKeepsStationThroughTheTurn) {
  auto r = RunScenario(Config("column.yaml"));
  ExpectNoCollisionWarning(*r);
  for (const char* law : {"station_C1", "station_C2", "station_C3"})
    ExpectStation(*r, law, {{15, 25, 0.05, 0.05}, {25, 45, 0.1, 1.0}, {50, 70.1, 0.02, 0.02}});
  const auto psi = r->Col("G.psi_deg");
  EXPECT_GT(psi.back(), 30.0);  // the guide turned at least 30 deg
  const double expect[] = {-3.0, -6.0, -9.0};
  const char* names[] = {"C1", "C2", "C3"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r->Col(std::string("rel.G.") + names[i] + ".ADX").back(), expect[i], 0.05) << names[i];
    EXPECT_NEAR(r->Col(std::string("rel.G.") + names[i] + ".ADY").back(), 0.0, 0.05) << names[i];
  }
}

// Line abreast, 1.0 L each side of the guide. Bounds: settled 0.02 L (T 15-25); through the
// turn 0.2 L both ways (T 25-45): the station points turn about the guide on radii of
// about 2.35 +- 1 L (10 deg rudder), so the outer ship needs 1.43 u1 and the inner 0.57 u1
// with the engine's 0.23 T delay and 0.52 T lag (measured 0.15 L along, 0.12 L cross);
// settled after the turn 0.02 L (T 50-60).
TEST(Formation, LineAbreastKeepsStationThroughTheTurn) {
  auto r = RunScenario(Config("line_abreast.yaml"));
  ExpectNoCollisionWarning(*r);
  for (const char* law : {"station_S", "station_P"})
    ExpectStation(*r, law, {{15, 25, 0.02, 0.02}, {25, 45, 0.2, 0.2}, {50, 60.1, 0.02, 0.02}});
  EXPECT_GT(r->Col("G.psi_deg").back(), 30.0);
}

// Every ship of an N-ship scenario feels pairwise interaction: with `pairs: all` and
// `apply_to: both`, the G-S and G-P pairs (0.3 L abeam, inside SLOPES's |ADY| < 0.4734 L)
// give non-zero Y on both ships of the pair; the S-P pair (0.6 L apart) gives exactly zero.
TEST(Formation, CloseAbreastFeelsPairwiseInteraction) {
  auto r = RunScenario(Config("close_abreast.yaml"));
  ExpectNoCollisionWarning(*r);
  ExpectStation(*r, "station_S", {{20, 40.1, 0.02, 0.06}});
  ExpectStation(*r, "station_P", {{20, 40.1, 0.02, 0.06}});
  const auto& ins = r->scenario->interactions();
  ASSERT_EQ(ins.size(), 3u);  // G-S, G-P, S-P
  for (const char* pair_ship : {"G-S.G", "G-S.S", "G-P.G", "G-P.P"}) {
    const std::string col = std::string("interaction_slopes.") + pair_ship + ".Y";
    EXPECT_GT(MaxAbs(*r, col, 5, 40.1), 1e-5) << col;  // prime units; the table is in 1e-5
  }
  for (const char* pair_ship : {"S-P.S", "S-P.P"}) {
    const std::string col = std::string("interaction_slopes.") + pair_ship + ".Y";
    EXPECT_EQ(MaxAbs(*r, col, 0, 40.1), 0.0) << col;
    EXPECT_EQ(MaxAbs(*r, std::string("interaction_slopes.") + pair_ship + ".N", 0, 40.1), 0.0);
  }
}

// The same pair feels nothing once beyond the cut-offs: the column (3 L apart, |ADX| > 1.15 L)
// and the 1.0 L line abreast (|ADY| > 0.4734 L) have all-zero interaction columns once settled.
TEST(Formation, NoInteractionBeyondTheCutOffs) {
  auto r = RunScenario(Config("line_abreast.yaml"));
  for (const char* c : {"G-S.G", "G-S.S", "G-P.G", "G-P.P", "S-P.S", "S-P.P"})
    EXPECT_EQ(MaxAbs(*r, std::string("interaction_slopes.") + c + ".Y", 0, 60.1), 0.0) << c;
  auto col = RunScenario(Config("column.yaml"));
  EXPECT_EQ(col->scenario->interactions().size(), 6u);  // 4 ships: 6 pairs
  for (const auto& in : col->scenario->interactions())
    for (std::size_t w : {in.a, in.b})
      EXPECT_EQ(MaxAbs(*col, in.id + "." + col->scenario->vessels()[w].name + ".Y", 0, 70.1), 0.0) << in.id;
}

// A station given as bearing/distance is the same station as along/across.
TEST(Formation, BearingDistanceStationEqualsAlongAcross) {
  auto a = RunScenario(Config("line_abreast.yaml"), {"time.t_end_T=10"});
  auto b = RunScenario(Config("line_abreast.yaml"),
                       {"time.t_end_T=10", "guidance[0].station={bearing_deg: 90, distance_L: 1.0}"});
  const auto xa = a->Col("S.y_L"), xb = b->Col("S.y_L");
  ASSERT_EQ(xa.size(), xb.size());
  EXPECT_NEAR(xa.back(), xb.back(), 1e-9);
}
