// Closed loop: ControlAgent commands drive a point-mass multirotor (a = (T/m) R e_z - g e_z, ZYX
// Euler R as in sim_fleet) or an ideal holonomic ground robot, with 1 mm motion-capture noise,
// along straight-line plans; RMS tracking error, disturbance rejection and yaw regulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "control_agents/control_agent.hpp"
#include "fleet_api/plan_path.hpp"

namespace lf::control {
namespace {

using fleet::nanoseconds;
using fleet::PlanPath;
using fleet::TimeNs;

constexpr TimeNs kT0 = 1'000'000'000;
constexpr int kSimulationSubsteps = 10;  // the plant integrates 10 times per control period

// The plant, integrated with the command held over the control period.
class PointMassPlant {
 public:
  PointMassPlant(fleet::RobotKind kind, double mass, const Eigen::Vector3d& position, double yaw)
      : kind_(kind), mass_(mass), position_(position), yaw_(yaw) {}

  void set_disturbance(const Eigen::Vector3d& acceleration) { disturbance_ = acceleration; }
  void set_drag(double drag_linear) { drag_linear_ = drag_linear; }
  // Roll and pitch follow their commands as a first-order lag of this time constant (0: at once).
  void set_attitude_lag(double time_constant) { attitude_lag_ = time_constant; }
  // A ground robot's wheels follow the velocity command as a first-order lag (0: at once).
  void set_velocity_lag(double time_constant) { velocity_lag_ = time_constant; }

  void apply(const fleet::Command& command, double period) {
    const double h = period / kSimulationSubsteps;
    for (int i = 0; i < kSimulationSubsteps; ++i) {
      if (kind_ == fleet::RobotKind::ground) {
        const Eigen::Vector3d commanded(command.velocity.velocity.x(),
                                        command.velocity.velocity.y(), 0);
        velocity_ +=
            (commanded - velocity_) * (velocity_lag_ > 0 ? std::min(1.0, h / velocity_lag_) : 1.0);
        yaw_ += command.velocity.yaw_rate * h;
        position_ += velocity_ * h;
        continue;
      }
      yaw_ += command.attitude.yaw_rate * h;
      const double follow = attitude_lag_ > 0 ? std::min(1.0, h / attitude_lag_) : 1.0;
      roll_ += (command.attitude.roll - roll_) * follow;
      pitch_ += (command.attitude.pitch - pitch_) * follow;
      const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(roll_, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
      const Eigen::Vector3d acceleration = command.attitude.thrust / mass_ * rotation.col(2) -
                                           fleet::kGravity * Eigen::Vector3d::UnitZ() +
                                           disturbance_ - drag_linear_ / mass_ * velocity_;
      position_ += velocity_ * h + 0.5 * acceleration * h * h;
      velocity_ += acceleration * h;
    }
  }

  fleet::Pose measure(TimeNs stamp, std::mt19937& random, double noise_std) const {
    std::normal_distribution<double> noise(0, noise_std);
    const Eigen::Vector3d measured =
        position_ + Eigen::Vector3d(noise(random), noise(random), noise(random));
    return {"cf1", stamp, measured,
            Eigen::Quaterniond(Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()))};
  }

  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  double yaw() const { return yaw_; }

 private:
  fleet::RobotKind kind_;
  double mass_;
  Eigen::Vector3d position_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double yaw_;
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();
  double drag_linear_ = 0;   // N/(m/s)
  double attitude_lag_ = 0;  // s
  double velocity_lag_ = 0;  // s
  double roll_ = 0, pitch_ = 0;
};

struct Scenario {
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double rate_hz = 100;
  double noise_std = 0.001;
  int latency_periods = 0;  // poses reach the agent this many control periods after they are taken
  Eigen::Vector3d start{0, 0, 1};
  Eigen::Vector3d goal{2, 1, 1.5};
  double start_yaw = 0;
  Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();
  bool observer = true;
  double hover_before = 1.0;  // s before the plan starts
  double drag = 0;            // N/(m/s), the plant's linear drag
  double modelled_drag = 0;   // N/(m/s), the agent's
  bool compensate_latency = true;
  double velocity_lag = 0;  // s, the ground plant's wheels
};

struct Outcome {
  double rms_to_reference = 0;  // |true - reference| over the plan and 1 s after
  double rms_to_path = 0;       // |true - piecewise-linear plan| over the same time
  double final_error = 0;       // |true - goal| at the end
  double final_yaw = 0;
  fleet::AgentStatus final_status = fleet::AgentStatus::idle;
};

// Keeps the RMS in the test report (--gtest_output=xml).
void record(const std::string& name, const Outcome& outcome) {
  testing::Test::RecordProperty(name + "_rms_mm", std::to_string(1000 * outcome.rms_to_reference));
}

Outcome fly(const Scenario& scenario) {
  AgentParameters parameters;
  parameters.kind = scenario.kind;
  parameters.loop_rate_hz = scenario.rate_hz;
  parameters.disturbance.enabled = scenario.observer;
  parameters.drag_linear = scenario.modelled_drag;
  parameters.compensate_latency = scenario.compensate_latency;
  ControlAgent agent("cf1", parameters);
  PointMassPlant plant(scenario.kind, parameters.mass, scenario.start, scenario.start_yaw);
  plant.set_disturbance(scenario.disturbance);
  plant.set_drag(scenario.drag);
  plant.set_velocity_lag(scenario.velocity_lag);
  std::mt19937 random(11);

  const TimeNs period = nanoseconds(1 / scenario.rate_hz);
  const TimeNs plan_start = kT0 + nanoseconds(scenario.hover_before);
  fleet::PlanMessage plan{"cf1", 1, plan_start, 0.2, {}};
  for (int k = 0; k <= 20; ++k)
    plan.waypoints.push_back(scenario.start + (scenario.goal - scenario.start) * (k / 20.0));
  const PlanPath path(plan);
  const TimeNs end = path.end_time() + nanoseconds(3);

  std::vector<fleet::Pose> in_flight;  // measurements not delivered yet
  double sum_reference = 0, sum_path = 0;
  int samples = 0;
  for (TimeNs now = kT0; now <= end; now += period) {
    in_flight.push_back(plant.measure(now, random, scenario.noise_std));
    if (static_cast<int>(in_flight.size()) > scenario.latency_periods) {
      agent.on_pose(in_flight.front());
      in_flight.erase(in_flight.begin());
    }
    if (now == plan_start - nanoseconds(0.5)) {
      EXPECT_TRUE(agent.on_plan(plan).accepted);
    }
    const fleet::Command command = agent.step(now);
    if (now >= plan_start && now <= path.end_time() + nanoseconds(1)) {
      const Eigen::Vector3d error = plant.position() - agent.reference().position;
      const Eigen::Vector3d path_error = plant.position() - path.position_at(now);
      const int planar = scenario.kind == fleet::RobotKind::ground ? 2 : 3;
      sum_reference += error.head(planar).squaredNorm();
      sum_path += path_error.head(planar).squaredNorm();
      ++samples;
    }
    plant.apply(command, fleet::seconds(period));
  }
  Outcome outcome;
  outcome.rms_to_reference = std::sqrt(sum_reference / samples);
  outcome.rms_to_path = std::sqrt(sum_path / samples);
  const int planar = scenario.kind == fleet::RobotKind::ground ? 2 : 3;
  outcome.final_error = (plant.position() - scenario.goal).head(planar).norm();
  outcome.final_yaw = plant.yaw();
  outcome.final_status = agent.state(end).status;
  return outcome;
}

TEST(ControlClosedLoop, MultirotorTracksAStraightLineAt100Hz) {
  const Outcome outcome = fly({});
  record("multirotor_100hz", outcome);
  EXPECT_LT(outcome.rms_to_reference, 0.02);
  EXPECT_LT(outcome.rms_to_path, 0.05);
  EXPECT_LT(outcome.final_error, 0.01);
  EXPECT_EQ(outcome.final_status, fleet::AgentStatus::holding);
}

TEST(ControlClosedLoop, MultirotorTracksAt50HzWithLatency) {
  const Outcome outcome = fly({.rate_hz = 50, .latency_periods = 1});
  record("multirotor_50hz_latency", outcome);
  EXPECT_LT(outcome.rms_to_reference, 0.02);
  EXPECT_LT(outcome.final_error, 0.01);
}

// A multirotor whose plan runs through a wall 1.5 m ahead, at 0.75 m/s, its poses 50 ms late and
// its attitude lagging 0.07 s as the agent's model says: the closest its centre comes to the wall.
double closest_to_a_wall(bool compensate_latency, int latency_periods = 5) {
  AgentParameters parameters;
  parameters.compensate_latency = compensate_latency;
  ControlAgent agent("cf1", parameters);
  PointMassPlant plant(fleet::RobotKind::multirotor, parameters.mass, {0, 0, 1}, 0);
  plant.set_attitude_lag(parameters.attitude_time_constant);
  std::mt19937 random(11);
  const TimeNs period = nanoseconds(0.01);
  const TimeNs plan_start = kT0 + nanoseconds(1.0);
  fleet::PlanMessage plan{"cf1", 1, plan_start, 0.2, {}};
  for (int k = 0; k <= 20; ++k) plan.waypoints.push_back(Eigen::Vector3d(3 * k / 20.0, 0, 1));
  constexpr double kWall = 1.5;
  std::vector<fleet::Pose> in_flight;
  double closest = 10;
  for (TimeNs now = kT0; now <= plan_start + nanoseconds(6); now += period) {
    in_flight.push_back(plant.measure(now, random, 0.001));
    if (static_cast<int>(in_flight.size()) > latency_periods) {
      agent.on_pose(in_flight.front());
      in_flight.erase(in_flight.begin());
    }
    if (now == plan_start - nanoseconds(0.5)) {
      EXPECT_TRUE(agent.on_plan(plan).accepted);
    }
    const Eigen::Vector3d p = plant.position();
    const SafetyObject wall{SafetyObjectKind::surface,
                            Eigen::Vector3d(kWall, p.y(), p.z()),
                            Eigen::Vector3d::Zero(),
                            parameters.radius,
                            0,
                            true};
    plant.apply(agent.step(now, std::span(&wall, 1)), fleet::seconds(period));
    closest = std::min(closest, kWall - plant.position().x());
  }
  return closest;
}

// 50 ms between a pose and its arrival: carried over the latency on its own commands, the robot
// sees itself where it is and stops for the wall as it does without latency (within the filter's
// tolerance and a few millimetres of the loop's own); on the Kalman filter's acceleration alone,
// it sees itself late and goes on, into the wall's envelope. Tracking stays tight either way.
TEST(ControlClosedLoop, PosesCarriedOverTheirLatencyKeepTheRobotClear) {
  const double radius = AgentParameters{}.radius;
  const double tolerance = AgentParameters{}.safety.surface_tolerance;
  const double without_latency = closest_to_a_wall(true, 0);
  const double compensated = closest_to_a_wall(true);
  const double uncompensated = closest_to_a_wall(false);
  testing::Test::RecordProperty("wall_closest_no_latency_mm",
                                std::to_string(1000 * without_latency));
  testing::Test::RecordProperty("wall_closest_mm", std::to_string(1000 * compensated));
  testing::Test::RecordProperty("wall_closest_uncompensated_mm",
                                std::to_string(1000 * uncompensated));
  EXPECT_GE(without_latency, radius - tolerance - 0.01);
  EXPECT_NEAR(compensated, without_latency, 0.002);
  EXPECT_LT(uncompensated, compensated - 0.005);
  const Outcome tracked = fly({.latency_periods = 5});
  record("multirotor_latency_50ms", tracked);
  EXPECT_LT(tracked.rms_to_reference, 0.02);
  EXPECT_LT(tracked.final_error, 0.01);
}

TEST(ControlClosedLoop, DisturbanceObserverRemovesAConstantBias) {
  // Wind and a 5 % heavier robot than configured: a constant acceleration bias.
  const Eigen::Vector3d bias(0.3, -0.2, -0.5);
  const Outcome with = fly({.disturbance = bias, .hover_before = 8});
  const Outcome without = fly({.disturbance = bias, .observer = false, .hover_before = 8});
  record("with_observer", with);
  record("without_observer", without);
  EXPECT_LT(with.rms_to_reference, 0.02);
  EXPECT_LT(with.final_error, 0.01);
  EXPECT_GT(without.final_error, 0.1);
}

// Drag grows with the speed, so the observer learns it only after each change of speed; modelled,
// the thrust flies against it at once and the observer learns the rest.
TEST(ControlClosedLoop, ModelledDragIsFlownAgainst) {
  const Outcome modelled = fly({.drag = 0.3, .modelled_drag = 0.3});
  const Outcome learnt = fly({.drag = 0.3});
  record("drag_modelled", modelled);
  record("drag_learnt", learnt);
  EXPECT_LT(modelled.rms_to_reference, 0.02);
  EXPECT_LT(modelled.rms_to_reference, 0.7 * learnt.rms_to_reference);
  EXPECT_LT(modelled.final_error, 0.01);
}

TEST(ControlClosedLoop, GroundRobotTracksAStraightLine) {
  const Outcome outcome =
      fly({.kind = fleet::RobotKind::ground, .start = {0, 0, 0}, .goal = {1.5, -1, 0}});
  record("ground", outcome);
  EXPECT_LT(outcome.rms_to_reference, 0.02);
  EXPECT_LT(outcome.final_error, 0.01);
}

// A ground robot whose wheels lag 0.1 s, as the agent's model says, with its poses 50 ms late:
// carried over the latency as its wheels respond, the estimate tracks as well as without latency.
TEST(ControlClosedLoop, GroundRobotTracksWith50msOfPoseLatency) {
  const Scenario ground{.kind = fleet::RobotKind::ground,
                        .start = {0, 0, 0},
                        .goal = {1.5, -1, 0},
                        .velocity_lag = 0.1};
  Scenario late = ground;
  late.latency_periods = 5;
  Scenario uncompensated = late;
  uncompensated.compensate_latency = false;
  const Outcome on_time = fly(ground), compensated = fly(late), without = fly(uncompensated);
  record("ground_lagging_wheels", on_time);
  record("ground_latency_50ms", compensated);
  record("ground_latency_50ms_uncompensated", without);
  EXPECT_LT(compensated.rms_to_reference, 0.02);
  EXPECT_LT(compensated.rms_to_reference, 1.2 * on_time.rms_to_reference);
  EXPECT_LT(compensated.rms_to_reference, without.rms_to_reference);
  EXPECT_LT(compensated.final_error, 0.01);
}

TEST(ControlClosedLoop, YawIsRegulatedToTheReference) {
  const Outcome multirotor = fly({.start_yaw = 0.8});
  EXPECT_LT(std::abs(multirotor.final_yaw), 0.02);
  EXPECT_LT(multirotor.rms_to_reference, 0.02);
  const Outcome ground = fly(
      {.kind = fleet::RobotKind::ground, .start = {0, 0, 0}, .goal = {1, 1, 0}, .start_yaw = -2.5});
  EXPECT_LT(std::abs(ground.final_yaw), 0.02);
}

}  // namespace
}  // namespace lf::control
