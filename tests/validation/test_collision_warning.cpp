// V43's mechanism: the collision warning (|ADY| < 0.04744 L and |ADX| < 1.0 L, checked once
// per step; seed lines 6778, 7037) is recorded as an event with its time, and cleared.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

using namespace helmsman_test;

TEST(CollisionWarning, RecordedWithItsTimeAndCleared) {
  auto s = helmsman::Scenario::Load(DataPath("collision_pass.yaml"), Host());
  auto d = s->AllocateData();
  auto r = helmsman::Simulate(*s, *d, nullptr);
  ASSERT_EQ(r.events.size(), 2u);
  // ADX = -2 + 0.5 T: |ADX| < 1 for 2 < T < 6; the check runs at the start of each 0.04 step,
  // so the first warning is at the first step after T = 2 and the clearing at the first
  // step at or after T = 6 (one step of tolerance for the floating-point grid).
  EXPECT_NEAR(r.events[0].T, 2.04, 0.04 + 1e-9);
  EXPECT_EQ(r.events[0].what.rfind("collision warning: separation less than 25 ft between A and B", 0), 0u)
      << r.events[0].what;
  EXPECT_NEAR(r.events[1].T, 6.0, 0.04 + 1e-9);
  EXPECT_EQ(r.events[1].what.rfind("collision warning cleared", 0), 0u) << r.events[1].what;
}

// The warning is the Monitor plugin `collision_warning` (plugins/monitor_collision), no longer
// built in and on by default: it is switched off by removing the monitor, and a scenario that
// lists no monitor records no event on the same pass.
TEST(CollisionWarning, CanBeSwitchedOff) {
  auto s = helmsman::Scenario::Load(DataPath("collision_pass.yaml"), Host(), {"monitors=[]"});
  EXPECT_TRUE(s->monitors().empty());
  auto d = s->AllocateData();
  EXPECT_TRUE(helmsman::Simulate(*s, *d, nullptr).events.empty());
  // The file as written has the one monitor.
  auto on = helmsman::Scenario::Load(DataPath("collision_pass.yaml"), Host());
  ASSERT_EQ(on->monitors().size(), 1u);
  EXPECT_EQ(on->monitors()[0].type, "collision_warning");
}

// The thresholds are the monitor's parameters: a narrower ady_L than the 0.03 L offset of the
// pass gives no warning, a shorter adx_L a later start and an earlier end (|ADX| < 0.5 for
// 3 < T < 5, with the same one-step tolerance as above).
TEST(CollisionWarning, ThresholdsAreTheMonitorsParameters) {
  {
    auto s = helmsman::Scenario::Load(DataPath("collision_pass.yaml"), Host(), {"monitors[0].ady_L=0.02"});
    auto d = s->AllocateData();
    EXPECT_TRUE(helmsman::Simulate(*s, *d, nullptr).events.empty());
  }
  auto s = helmsman::Scenario::Load(DataPath("collision_pass.yaml"), Host(), {"monitors[0].adx_L=0.5"});
  auto d = s->AllocateData();
  auto r = helmsman::Simulate(*s, *d, nullptr);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_NEAR(r.events[0].T, 3.04, 0.04 + 1e-9);
  EXPECT_NEAR(r.events[1].T, 5.0, 0.04 + 1e-9);
}
