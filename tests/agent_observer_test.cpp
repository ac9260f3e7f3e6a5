// ControlAgent while motion capture has lost its robot (the case lf-sim's --lose-tracking makes):
// the disturbance observer must not learn from a bare prediction, or the failsafe inherits it.
#include <gtest/gtest.h>

#include "control_agents/control_agent.hpp"
#include "control_agents/tools/agent_options.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kMs = 1'000'000;

fleet::Pose pose_at(fleet::TimeNs stamp) {
  return {"cf01", stamp, Eigen::Vector3d(1, 1, 1), Eigen::Quaterniond::Identity()};
}

// While poses are lost the estimate is a bare prediction: the observer must not learn from it.
TEST(AgentWithoutPoses, DisturbanceEstimateIsFrozen) {
  ControlAgent agent("cf01", default_tool_parameters(fleet::RobotKind::multirotor));
  fleet::TimeNs t = 0;
  for (; t <= 3000 * kMs; t += 10 * kMs) {
    agent.on_pose(pose_at(t));
    agent.step(t);
  }
  agent.on_plan({"cf01", 1, t, 0.2, {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1.2, 1.1, 1)}});
  const Eigen::Vector3d before = agent.disturbance_estimate(t);
  for (fleet::TimeNs end = t + 500 * kMs; t < end; t += 10 * kMs) agent.step(t);
  EXPECT_LT((agent.disturbance_estimate(t) - before).norm(), 1e-12);
}

}  // namespace
}  // namespace lf::control
