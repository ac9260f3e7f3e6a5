// Which robot states the readers of lf/robot_state refuse as no robot's
// (fleet_api/state_plausibility.hpp): each limit names its field, states just inside pass, and a
// planar workspace bounds z as tightly.
#include <gtest/gtest.h>

#include "fleet_api/state_plausibility.hpp"
#include "planner/instance.hpp"

namespace lf::fleet {
namespace {

planner::Workspace arena() {
  return {planner::Vec3(0, 0, 0), planner::Vec3(6, 6, 2)};
}

RobotState at(const planner::Vec3& position) {
  RobotState state;
  state.robot = "cf01";
  state.position = position;
  return state;
}

std::string why(const RobotState& state, const planner::Workspace& workspace = arena()) {
  return implausible(state, workspace.min, workspace.max).value_or("");
}

TEST(StatePlausibility, EachLimitNamesItsField) {
  EXPECT_EQ(why(at({3, 3, 1})), "");
  EXPECT_EQ(why(at({-0.9, 6.9, 2.9})), "");  // a metre's slack all round
  EXPECT_EQ(why(at({-1.5, 3, 1})).rfind("RobotState.position.x: -1.5 is 1.5 m outside", 0), 0u);
  EXPECT_EQ(why(at({3, 1e300, 1})).rfind("RobotState.position.y: ", 0), 0u);
  EXPECT_EQ(why(at({3, 3, -1e6})).rfind("RobotState.position.z: ", 0), 0u);
  auto fast = at({3, 3, 1});
  fast.velocity = {0, 25, 0};
  EXPECT_EQ(why(fast).rfind("RobotState.velocity: 25 ", 0), 0u);
  fast.velocity = {0, 19, 0};
  EXPECT_EQ(why(fast), "");
  auto jolted = at({3, 3, 1});
  jolted.acceleration = {1e200, 0, 0};
  EXPECT_EQ(why(jolted).rfind("RobotState.acceleration: ", 0), 0u);
  auto off = at({3, 3, 1});
  off.tracking_error = -0.1;
  EXPECT_EQ(why(off).rfind("RobotState.tracking_error: ", 0), 0u);
  off.tracking_error = 2e3;
  EXPECT_EQ(why(off).rfind("RobotState.tracking_error: ", 0), 0u);
  auto lost = at({3, 3, 1});
  lost.position_uncertainty = 1e300;
  EXPECT_EQ(why(lost).rfind("RobotState.position_uncertainty: ", 0), 0u);
}

TEST(StatePlausibility, WithoutBoundsOnlyTheHundredKilometreBox) {
  EXPECT_EQ(implausible(at({-5e4, 3, 1e4})), std::nullopt);
  EXPECT_NE(implausible(at({3, 1e300, 1})), std::nullopt);
}

TEST(StatePlausibility, APlanarWorkspaceBoundsHeightToo) {
  const planner::Workspace floor{planner::Vec3(0, 0, 0), planner::Vec3(6, 6, 0)};
  EXPECT_EQ(why(at({3, 3, 0.5}), floor), "");
  EXPECT_EQ(why(at({3, 3, 1.5}), floor).rfind("RobotState.position.z: 1.5 is 1.5 m outside", 0),
            0u);
}

}  // namespace
}  // namespace lf::fleet
