// lf-sim's summary checked against its own ground-truth recording: a lock-step run of the real
// lf-sim, lf-agent and lf-play-plan (an lf-plan solution, four multirotors) with two random
// pedestrians. tracking.p50_m and p95_m match the percentiles of the tracking errors recomputed
// from the recorded trajectories and the plan; each pedestrian's closest approach to a robot
// matches the recorded positions; the envelope breaches agree with the smallest gaps, and the
// contacts with people with the breaches and their own events. Domain 224.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/fleet_files.hpp"
#include "tests/support/scratch_dir.hpp"
#include "world/plan_reference.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

constexpr int kDomain = 224;
constexpr double kT0 = 1.0;      // s, lf-play-plan --lockstep's default t0
constexpr double kDt = 0.2;      // s, the instance's step_duration
constexpr double kSettle = 1.0;  // s, lf-sim's default --settle-s
constexpr double kRadius = 0.2;  // m, agent radius

// Four multirotors at the corners of a 4 x 4 m square, each crossing to the opposite corner.
json crossing_instance() {
  return square_fleet(2);
}

Eigen::Vector3d point_of(const json& value) {
  return {value[0].get<double>(), value[1].get<double>(),
          value.size() > 2 ? value[2].get<double>() : 0.0};
}

// The plan's reference at t: through waypoint k at t0 + k dt, held before and after.
// The plan's curve at t: the quadratic B-spline of the waypoints (world/plan_reference.hpp),
// from rest, beginning half a step before t0 and resting at the last waypoint.
Eigen::Vector3d plan_at(const json& waypoints, double t) {
  std::vector<Eigen::Vector3d> points{point_of(waypoints.front())};
  for (const json& w : waypoints) points.push_back(point_of(w));
  points.push_back(point_of(waypoints.back()));
  const double pieces = static_cast<double>(points.size() - 2);
  const double along = std::clamp((t - kT0) / kDt + 0.5, 0.0, pieces - 1e-12);
  const auto k = static_cast<std::size_t>(std::floor(along));
  const world::ReferencePiece piece{points[k], points[k + 1], points[k + 2]};
  return piece.position(along - static_cast<double>(k));
}

double nearest_rank(std::vector<double> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::max<std::size_t>(rank, 1) - 1];
}

// Signed distance from p to a vertical cylinder's surface.
double cylinder_distance(const Eigen::Vector3d& p, const Eigen::Vector2d& axis, double radius,
                         double z_min, double z_max) {
  const double radial = (p.head<2>() - axis).norm() - radius;
  const double vertical = std::max(z_min - p.z(), p.z() - z_max);
  if (radial <= 0 && vertical <= 0) return std::max(radial, vertical);
  return std::hypot(std::max(radial, 0.0), std::max(vertical, 0.0));
}

class SummaryAgainstRecording : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

TEST_F(SummaryAgainstRecording, PercentilesAndPedestrianApproachesMatchTheGroundTruth) {
  std::ofstream(path("instance.json")) << crossing_instance().dump(2);
  ChildProcess planner({LF_PLAN_BINARY, path("instance.json"), "-o", path("solution.json")},
                       path("lf-plan.log"));
  ASSERT_EQ(planner.wait_exit(30s), std::optional<int>(0)) << planner.log();
  const std::string domain = std::to_string(kDomain);
  ChildProcess sim({LF_SIM_BINARY,
                    path("instance.json"),
                    "--domain",
                    domain,
                    "--lockstep",
                    "--wait-for-plans",
                    "--end-after-plans-s",
                    "1",
                    "--duration-s",
                    "60",
                    "--startup-timeout-s",
                    "20",
                    "--random-pedestrians",
                    "2",
                    "--seed",
                    "5",
                    "--record",
                    path("recording.json"),
                    "--record-period-ms",
                    "10",
                    "--summary-out",
                    path("summary.json")},
                   path("lf-sim.log"));
  ChildProcess agent(
      {LF_AGENT_BINARY, "--fleet", path("instance.json"), "--domain", domain, "--lockstep"},
      path("lf-agent.log"));
  ChildProcess player({LF_PLAY_PLAN_BINARY, path("instance.json"), path("solution.json"),
                       "--domain", domain, "--lockstep"},
                      path("lf-play-plan.log"));
  ASSERT_TRUE(sim.started() && agent.started() && player.started());
  ASSERT_EQ(sim.wait_exit(45s), std::optional<int>(0)) << sim.log();
  EXPECT_EQ(agent.stop(), std::optional<int>(0)) << agent.log();
  EXPECT_EQ(player.stop(), std::optional<int>(0)) << player.log();
  const json summary = json::parse(read_file(path("summary.json")));
  const json recording = json::parse(read_file(path("recording.json")));
  const json solution = json::parse(read_file(path("solution.json")));

  // Tracking errors from the recording, in each robot's window [t0, last waypoint + settle].
  std::vector<double> errors;
  const json& times = recording["times_ms"];
  for (std::size_t robot = 0; robot < 4; ++robot) {
    const json& plan = solution["paths"][robot]["path"];
    const json& flown = recording["paths"][robot]["path"];
    ASSERT_EQ(recording["paths"][robot]["id"], solution["paths"][robot]["id"]);
    const double window_end = kT0 + kDt * static_cast<double>(plan.size() - 1) + kSettle;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k].get<double>() / 1e3;
      if (t < kT0 || t > window_end) continue;
      errors.push_back((point_of(flown[k]) - plan_at(plan, t)).norm());
    }
  }
  ASSERT_GT(errors.size(), 1000u);
  const json& tracking = summary["tracking"];
  const double p50 = tracking["p50_m"], p95 = tracking["p95_m"], max = tracking["max_m"];
  RecordProperty("p50_mm", std::to_string(1e3 * p50));
  RecordProperty("p95_mm", std::to_string(1e3 * p95));
  EXPECT_GT(p50, 0.0);
  EXPECT_LE(p50, p95);
  EXPECT_LE(p95, max);
  // The recording samples every 10 ms what the monitor samples at each 100 Hz tick: nearly the
  // same set, so the percentiles agree to a few percent.
  EXPECT_NEAR(p50, nearest_rank(errors, 0.5), 0.05 * p50 + 2e-4);
  EXPECT_NEAR(p95, nearest_rank(errors, 0.95), 0.05 * p95 + 2e-4);

  // Each pedestrian's closest approach (every 1 ms) against the recorded positions (every 10 ms).
  const json& pedestrians = summary["pedestrians"];
  ASSERT_EQ(pedestrians.size(), 2u) << summary.dump();
  double fleet_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 2; ++i) {
    const json& walker = recording["scripted_obstacles"][i];
    ASSERT_EQ(walker["id"], pedestrians[i]["id"]);
    EXPECT_EQ(walker["id"], "ped" + std::to_string(i + 1));
    double recorded_min = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Eigen::Vector2d axis = point_of(walker["positions"][k]).head<2>();
      for (std::size_t robot = 0; robot < 4; ++robot) {
        const Eigen::Vector3d p = point_of(recording["paths"][robot]["path"][k]);
        recorded_min = std::min(
            recorded_min,
            cylinder_distance(p, axis, walker["radius"], walker["z"][0], walker["z"][1]) - kRadius);
      }
    }
    const double gap = pedestrians[i]["min_robot_gap_m"];
    EXPECT_LE(gap, recorded_min + 1e-5) << pedestrians[i].dump();
    EXPECT_GE(gap, recorded_min - 0.02) << pedestrians[i].dump();  // 5 ms at under 4 m/s apart
    EXPECT_TRUE(pedestrians[i]["closest_robot"].is_string()) << pedestrians[i].dump();
    EXPECT_DOUBLE_EQ(pedestrians[i]["speed_mps"].get<double>(), 0.8);
    fleet_min = std::min(fleet_min, gap);
  }
  EXPECT_DOUBLE_EQ(summary["min_pedestrian_gap_m"].get<double>(), fleet_min);

  // Envelope breaches beside the collisions: some exactly when a smallest gap is below 0, and at
  // least as many as the collisions of their kind (each collision is inside a breach).
  const json& breaches = summary["envelope_breaches"];
  const json& collisions = summary["collisions"]["summary"];
  const auto expect_breaches = [&](const char* kind, const char* gap, const char* collided) {
    const int count = breaches[kind].get<int>();
    EXPECT_EQ(count > 0, summary[gap].get<double>() < 0) << kind << " " << summary.dump();
    EXPECT_GE(count, collisions[collided].get<int>()) << kind;
  };
  expect_breaches("robot_robot", "min_robot_gap_m", "robot_robot_collisions");
  expect_breaches("robot_pedestrian", "min_pedestrian_gap_m", "robot_moving_collisions");
  EXPECT_EQ(breaches["robot_obstacle"], 0);  // no static obstacles
  EXPECT_EQ(breaches["total"].get<int>(),
            breaches["robot_robot"].get<int>() + breaches["robot_pedestrian"].get<int>());
  EXPECT_EQ(collisions["robot_robot_breaches"], breaches["robot_robot"]);

  // Contacts with people: the robot-pedestrian breaches again, each judged by fault at its onset.
  // A collision with a person (centre within r - 0.05 of it) lies inside a contact (within r), but
  // one contact may hold several collisions: collisions imply contacts, not fewer of them.
  const json& contacts = summary["pedestrian_contacts"];
  ASSERT_TRUE(contacts["contacts"].is_number_integer()) << summary.dump();
  ASSERT_TRUE(contacts["at_fault"].is_number_integer()) << summary.dump();
  const int contact_count = contacts["contacts"].get<int>();
  const int at_fault = contacts["at_fault"].get<int>();
  EXPECT_EQ(contact_count, breaches["robot_pedestrian"].get<int>());
  EXPECT_GE(at_fault, 0);
  EXPECT_LE(at_fault, contact_count);
  if (collisions["robot_moving_collisions"].get<int>() > 0) {
    EXPECT_GT(contact_count, 0);
  }
  EXPECT_DOUBLE_EQ(contacts["at_fault_approach_speed_mps"].get<double>(), 0.1);
  EXPECT_EQ(collisions["robot_moving_contacts"], contacts["contacts"]);
  EXPECT_EQ(collisions["robot_moving_at_fault_contacts"], contacts["at_fault"]);
  // One event per contact, at fault exactly when its approach speed is above the threshold.
  const json& contact_events = summary["collisions"]["contacts"];
  ASSERT_EQ(contact_events.size(), static_cast<std::size_t>(contact_count));
  int events_at_fault = 0;
  for (const json& event : contact_events) {
    const bool fault = event["at_fault"].get<bool>();
    events_at_fault += fault ? 1 : 0;
    EXPECT_EQ(fault, event["approach_speed"].get<double>() > 0.1) << event.dump();
    EXPECT_TRUE(event["robot"].is_string() && event["other"].is_string()) << event.dump();
  }
  EXPECT_EQ(events_at_fault, at_fault);
  RecordProperty("pedestrian_contacts", std::to_string(contact_count));
  RecordProperty("at_fault_contacts", std::to_string(at_fault));
}

}  // namespace
}  // namespace lf::test
