// The planner's values, hand-computed from its formula (planner.hpp) with the default
// config: a_max 2, max decel 8, s0 2 m, T 1.5 s, delta 4, corridor |y| < 1.6 m.
#include <gtest/gtest.h>

#include "coopsim/agent/planner.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::agent {
namespace {

BevBox box_at(double x, double y, double length = 4.0) {
  BevBox b;
  b.x_m = x;
  b.y_m = y;
  b.length_m = length;
  b.width_m = 1.8;
  return b;
}

PlannerInput input(double v, double v0, std::vector<BevBox> boxes = {}) {
  PlannerInput in;
  in.speed_mps = v;
  in.target_speed_mps = v0;
  in.front_offset_m = 2.0;
  in.step_s = 0.1;
  in.perceived = std::move(boxes);
  return in;
}

TEST(PlannerSpeed, FreeRoadAcceleratesFromStandstillAtMaxAccel) {
  const PlannerOutput o = plan_speed(input(0.0, 10.0));
  EXPECT_NEAR(o.accel_mps2, 2.0, 1e-12);
  EXPECT_NEAR(o.speed_mps, 0.2, 1e-12);
  EXPECT_EQ(o.lead_index, -1);
}

TEST(PlannerSpeed, FreeRoadAtTargetSpeedHoldsIt) {
  EXPECT_NEAR(plan_speed(input(10.0, 10.0)).speed_mps, 10.0, 1e-12);
}

TEST(PlannerSpeed, LeadInCorridorBrakesByTheGapTerm) {
  // gap = 30 - 2 - 2 = 26 m; s* = 2 + 10 * 1.5 = 17 m; a = 2 (0 - (17/26)^2).
  const PlannerOutput o = plan_speed(input(10.0, 10.0, {box_at(30.0, 0.5)}));
  const double a = -2.0 * (17.0 / 26.0) * (17.0 / 26.0);
  EXPECT_EQ(o.lead_index, 0);
  EXPECT_NEAR(o.gap_m, 26.0, 1e-12);
  EXPECT_NEAR(o.accel_mps2, a, 1e-9);
  EXPECT_NEAR(o.speed_mps, 10.0 + 0.1 * a, 1e-9);
}

TEST(PlannerSpeed, BoxesOutsideTheCorridorOrBehindAreIgnored) {
  const PlannerOutput o =
      plan_speed(input(10.0, 10.0, {box_at(20.0, 1.7), box_at(20.0, -2.0), box_at(-8.0, 0.0)}));
  EXPECT_EQ(o.lead_index, -1);
  EXPECT_NEAR(o.speed_mps, 10.0, 1e-12);
}

TEST(PlannerSpeed, NearestLeadIsChosen) {
  const PlannerOutput o = plan_speed(input(5.0, 10.0, {box_at(50.0, 0.0), box_at(20.0, -1.0)}));
  EXPECT_EQ(o.lead_index, 1);
  EXPECT_NEAR(o.gap_m, 16.0, 1e-12);
}

TEST(PlannerSpeed, CloseLeadIsClampedToTheBrakingLimit) {
  // gap 1 m at 10 m/s: the formula asks for -578 m/s^2; the limit is 8.
  const PlannerOutput o = plan_speed(input(10.0, 10.0, {box_at(5.0, 0.0)}));
  EXPECT_NEAR(o.accel_mps2, -8.0, 1e-12);
  EXPECT_NEAR(o.speed_mps, 9.2, 1e-12);
}

TEST(PlannerSpeed, OverlapBrakesHardAndSpeedNeverGoesNegative) {
  const PlannerOutput o = plan_speed(input(0.5, 10.0, {box_at(3.0, 0.0)}));  // gap -1 m
  EXPECT_NEAR(o.gap_m, -1.0, 1e-12);
  EXPECT_EQ(o.speed_mps, 0.0);
  EXPECT_NEAR(o.accel_mps2, -5.0, 1e-12);  // what was actually applied in the step
}

TEST(PlannerSpeed, BadInputIsAnError) {
  EXPECT_THROW(plan_speed(input(5.0, 0.0)), Error);
  EXPECT_THROW(plan_speed(input(-1.0, 10.0)), Error);
  PlannerConfig c;
  c.time_headway_s = 0.0;
  EXPECT_THROW(c.validate(), Error);
}

}  // namespace
}  // namespace coopsim::agent
