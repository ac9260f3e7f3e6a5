// A multirotor that loses motion capture mid-manoeuvre, flown by the real agent (estimator, LQR,
// safety filter, flatness map) on lf-sim's robot model: it must stop near where it went blind,
// not run away on a stale estimate, keep its height, report where it really is, and take its
// plan up again once poses return. What it reports has an uncertainty that covers its error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "control_agents/control_agent.hpp"
#include "sim_fleet/motion_capture.hpp"
#include "sim_fleet/multirotor_model.hpp"

namespace lf::control {
namespace {

constexpr fleet::TimeNs kT0 = 1'700'000'000'000'000'000;
constexpr fleet::TimeNs kPhysicsStep = 1'000'000;  // 1 ms
constexpr fleet::TimeNs kControlStep = 10'000'000;
constexpr double kWaypointStep = 0.2;  // s between waypoints
constexpr double kMass = 0.034;        // kg

// 1.2 m/s along +x for 3 m, a right-angle turn, then 3 m along +y: the acceleration changes
// sign and direction, which is when an estimate that knows nothing of the commands goes wrong.
fleet::PlanMessage corner_plan(const Eigen::Vector3d& start) {
  fleet::PlanMessage plan{"cf1", 1, kT0, kWaypointStep, {}};
  const double step = 1.2 * kWaypointStep;
  for (double s = 0; s <= 3.0 + 1e-9; s += step)
    plan.waypoints.push_back(start + Eigen::Vector3d(s, 0, 0));
  for (double s = step; s <= 3.0 + 1e-9; s += step)
    plan.waypoints.push_back(start + Eigen::Vector3d(3.0, s, 0));
  for (int k = 0; k < 10; ++k) plan.waypoints.push_back(plan.waypoints.back());
  return plan;
}

struct BlindFlight {
  double speed_at_loss = 0;  // m/s, true
  double travel = 0;         // m the true position moved horizontally from the loss to its end
  double climb = 0;          // m above the height at the loss, at most
  // m between the reported and the true position while blind, horizontally and vertically
  double worst_report = 0;
  double worst_report_z = 0;
  double worst_beyond_uncertainty = -1;  // m the report was off by more than its uncertainty
  double final_error = 0;  // m from the plan's end at the end: 8 s after the poses returned
  bool failsafe_while_blind = false;
};

BlindFlight fly_losing_poses(double loss_from, double loss_for, std::uint64_t seed) {
  // A Crazyflie's mass, as lf-sim flies: its drag is a disturbance the observer learns in flight.
  AgentParameters parameters;
  parameters.mass = kMass;
  ControlAgent agent("cf1", parameters);
  const Eigen::Vector3d start(0, 0, 1);
  sim::MultirotorModel robot({}, kMass, kMass, start, 0);
  sim::MotionCapture mocap({}, kT0, seed);
  EXPECT_TRUE(agent.on_plan(corner_plan(start)).accepted);
  const fleet::TimeNs lost = kT0 + fleet::nanoseconds(loss_from);
  const fleet::TimeNs found = lost + fleet::nanoseconds(loss_for);
  const fleet::TimeNs end = found + fleet::nanoseconds(8.0);
  BlindFlight flight;
  Eigen::Vector3d at_loss = start;
  fleet::Command command;
  for (fleet::TimeNs now = kT0; now < end; now += kPhysicsStep) {
    const sim::MultirotorState& truth = robot.state();
    if (now == lost) {
      at_loss = truth.position;
      flight.speed_at_loss = truth.velocity.norm();
    }
    const bool blind = now >= lost && now < found;
    if (mocap.due(now)) mocap.measure(now, {{"cf1", now, truth.position, robot.orientation()}});
    for (const fleet::Pose& pose : mocap.take_delivered(now))
      if (!blind) agent.on_pose(pose);
    if ((now - kT0) % kControlStep == 0) command = agent.step(now);
    if (blind) {
      flight.travel = (truth.position - at_loss).head<2>().norm();
      flight.climb = std::max(flight.climb, truth.position.z() - at_loss.z());
      const fleet::RobotState reported = agent.state(now);
      flight.worst_report =
          std::max(flight.worst_report, (reported.position - truth.position).head<2>().norm());
      flight.worst_report_z =
          std::max(flight.worst_report_z, std::abs(reported.position.z() - truth.position.z()));
      flight.worst_beyond_uncertainty =
          std::max(flight.worst_beyond_uncertainty,
                   (reported.position - truth.position).norm() - reported.position_uncertainty);
      flight.failsafe_while_blind |= reported.status == fleet::AgentStatus::failsafe;
    }
    robot.step(1e-9 * kPhysicsStep, command.attitude, Eigen::Vector3d::Zero());
  }
  flight.final_error = (robot.state().position - corner_plan(start).waypoints.back()).norm();
  return flight;
}

TEST(ControlBlind, AMultirotorLosingPosesMidManoeuvreStopsWhereItWentBlind) {
  const double braking = AgentParameters{}.safety.braking;
  const double blind_after = AgentParameters{}.failsafe.blind_after;
  const double unbroken = fly_losing_poses(1.0, 0.0, 1).final_error;
  for (double loss_from = 1.0; loss_from < 6.0; loss_from += 0.25) {
    const BlindFlight f = fly_losing_poses(loss_from, 2.0, 1);
    // Tracking on until it is judged blind, then braking at the limit, plus what the reckoning
    // gets wrong (docs/safety.md has what tracking on the estimate alone did here).
    const double bound =
        f.speed_at_loss * blind_after + f.speed_at_loss * f.speed_at_loss / (2 * braking) + 0.25;
    EXPECT_LT(f.travel, bound) << "lost at " << loss_from << " s";
    EXPECT_LT(f.climb, 0.05) << "lost at " << loss_from << " s";
    EXPECT_LT(f.worst_report, 0.3) << "lost at " << loss_from << " s";
    EXPECT_LT(f.worst_report_z, 0.2) << "lost at " << loss_from << " s";
    EXPECT_TRUE(f.failsafe_while_blind) << "lost at " << loss_from << " s";
    // The others keep its uncertainty farther from it: it must cover the error, up to what the
    // estimate had wrong when the poses stopped.
    EXPECT_LT(f.worst_beyond_uncertainty, 0.05) << "lost at " << loss_from << " s";
    EXPECT_LT(f.final_error, unbroken + 0.02) << "lost at " << loss_from << " s";
  }
}

}  // namespace
}  // namespace lf::control
