// Pedestrians for lf-sim: the pedestrian file's parsing and per-field errors, random pedestrians
// (deterministic, inside the workspace, segments clear of static obstacles, crossing the arena),
// the footprint geometry, each pedestrian's closest approach and the report_obstacles it becomes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_request_json.hpp"
#include "scenario/pedestrian_file.hpp"
#include "sim_fleet/fleet_simulator.hpp"
#include "sim_fleet/footprint_clearance.hpp"
#include "sim_fleet/obstacle_perception.hpp"
#include "sim_fleet/random_pedestrians.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::sim {
namespace {

using nlohmann::json;
using scenario::kPedestrianHeight;
using scenario::parse_pedestrians;
using scenario::read_pedestrians_file;

world::Workspace arena() {
  return {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2)};
}

json two_pedestrians() {
  return json::parse(R"({"pedestrians": [
    {"id": "alice", "shape": "cylinder", "radius": 0.3, "z": [0.0, 1.7],
     "waypoints": [[1, 1, 0], [5, 1]], "speed": 0.8},
    {"id": "drone.2", "shape": "sphere", "radius": 0.2, "waypoints": [[1, 3, 1], [5, 3, 1.5]],
     "speed": 1.5, "max_acceleration": 2.5}]})");
}

// The message of parse_pedestrians on `document`, or "" when it parses.
std::string error_of(const json& document, const world::Workspace& workspace = arena()) {
  try {
    parse_pedestrians(document, workspace);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(PedestrianFile, ReadsEveryField) {
  const std::vector<ScriptedObstacleSpec> pedestrians =
      parse_pedestrians(two_pedestrians(), arena());
  ASSERT_EQ(pedestrians.size(), 2u);
  const ScriptedObstacleSpec& alice = pedestrians[0];
  EXPECT_EQ(alice.id, "alice");
  EXPECT_EQ(alice.kind, MovingShapeKind::cylinder);
  EXPECT_DOUBLE_EQ(alice.radius, 0.3);
  EXPECT_DOUBLE_EQ(alice.z_min, 0.0);
  EXPECT_DOUBLE_EQ(alice.z_max, 1.7);
  ASSERT_EQ(alice.waypoints.size(), 2u);
  EXPECT_EQ(alice.waypoints[1], Eigen::Vector3d(5, 1, 0));  // [x, y]: a cylinder on the floor
  EXPECT_DOUBLE_EQ(alice.speed, 0.8);
  EXPECT_DOUBLE_EQ(alice.max_acceleration, 0.0);  // not given: turns at once, as scripted
  const ScriptedObstacleSpec& drone = pedestrians[1];
  EXPECT_EQ(drone.kind, MovingShapeKind::sphere);
  EXPECT_EQ(drone.waypoints[1], Eigen::Vector3d(5, 3, 1.5));
  EXPECT_DOUBLE_EQ(drone.speed, 1.5);
  EXPECT_DOUBLE_EQ(drone.max_acceleration, 2.5);
}

TEST(PedestrianFile, DefaultsAreAPersonOnTheFloor) {
  const world::Workspace raised{Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(6, 4, 2)};
  const auto pedestrians = parse_pedestrians(
      json::parse(R"({"pedestrians": [{"id": "p", "waypoints": [[1, 1, 0]], "speed": 0}]})"),
      raised);
  ASSERT_EQ(pedestrians.size(), 1u);
  EXPECT_EQ(pedestrians[0].kind, MovingShapeKind::cylinder);
  EXPECT_DOUBLE_EQ(pedestrians[0].radius, 0.25);
  EXPECT_DOUBLE_EQ(pedestrians[0].z_min, 0.5);
  EXPECT_DOUBLE_EQ(pedestrians[0].z_max, 0.5 + kPedestrianHeight);
  EXPECT_DOUBLE_EQ(pedestrians[0].speed, 0.0);  // standing still is allowed
}

struct BadField {
  std::string pointer;  // JSON pointer into two_pedestrians(), replaced by `value` (or removed)
  json value;
  std::string message;  // what the error starts with
};

class PedestrianFileErrors : public ::testing::TestWithParam<BadField> {};

TEST_P(PedestrianFileErrors, NameTheField) {
  const BadField& bad = GetParam();
  json document = two_pedestrians();
  if (bad.value.is_discarded()) {
    const json::json_pointer pointer(bad.pointer);
    document[pointer.parent_pointer()].erase(pointer.back());
  } else {
    document[json::json_pointer(bad.pointer)] = bad.value;
  }
  const std::string message = error_of(document);
  EXPECT_EQ(message.substr(0, bad.message.size()), bad.message) << message;
}

const json kRemove = json(json::value_t::discarded);

INSTANTIATE_TEST_SUITE_P(
    EveryField, PedestrianFileErrors,
    ::testing::Values(
        BadField{"/pedestrians/1/speed", -1,
                 "pedestrians[1].speed: expected a number from 0 to 10 m/s, got -1"},
        BadField{"/pedestrians/1/speed", "fast", "pedestrians[1].speed: expected a number"},
        BadField{"/pedestrians/0/speed", 10.5, "pedestrians[0].speed: expected a number"},
        BadField{"/pedestrians/0/speed", kRemove, "pedestrians[0].speed: missing"},
        BadField{"/pedestrians/0/id", kRemove, "pedestrians[0].id: missing"},
        BadField{"/pedestrians/0/id", "a b", "pedestrians[0].id: expected an obstacle id"},
        BadField{"/pedestrians/0/id", "", "pedestrians[0].id: expected an obstacle id"},
        BadField{"/pedestrians/0/id", std::string(65, 'x'),
                 "pedestrians[0].id: expected an obstacle id"},
        BadField{"/pedestrians/1/id", "alice", "pedestrians[1].id: \"alice\" repeats"},
        BadField{"/pedestrians/0/shape", "cone",
                 "pedestrians[0].shape: expected \"cylinder\" or \"sphere\", got \"cone\""},
        BadField{"/pedestrians/0/radius", 0, "pedestrians[0].radius: must be positive"},
        BadField{"/pedestrians/0/radius", -0.2, "pedestrians[0].radius: expected a number"},
        BadField{"/pedestrians/0/z", json::array({1.0}),
                 "pedestrians[0].z: expected [z_min, z_max]"},
        BadField{"/pedestrians/0/z", json::array({1.0, 0.5}),
                 "pedestrians[0].z[1]: must not be less than z[0]"},
        BadField{"/pedestrians/1/z", json::array({0.0, 1.0}),
                 "pedestrians[1].z: only for cylinders"},
        BadField{"/pedestrians/0/waypoints", json::array(),
                 "pedestrians[0].waypoints: expected 1 to"},
        BadField{"/pedestrians/0/waypoints", kRemove, "pedestrians[0].waypoints: missing"},
        BadField{"/pedestrians/0/waypoints/1", json::array({7, 1}),
                 "pedestrians[0].waypoints[1]: x = 7 is outside the workspace [0, 6]"},
        BadField{"/pedestrians/0/waypoints/0", json::array({1, -0.5, 0}),
                 "pedestrians[0].waypoints[0]: y = -0.5 is outside the workspace [0, 4]"},
        BadField{"/pedestrians/1/waypoints/0", json::array({1, 3, 2.5}),
                 "pedestrians[1].waypoints[0]: z = 2.5 is outside the workspace [0, 2]"},
        BadField{"/pedestrians/1/waypoints/0", json::array({1, 3}),
                 "pedestrians[1].waypoints[0]: expected [x, y, z]"},
        BadField{"/pedestrians/0/waypoints/0/1", "1",
                 "pedestrians[0].waypoints[0][1]: expected a finite number"},
        BadField{"/pedestrians/0/colour", "red",
                 "pedestrians[0].colour: unknown field (expected id, shape, radius, z, waypoints, "
                 "speed, max_acceleration)"},
        BadField{"/pedestrians/1/max_acceleration", -1,
                 "pedestrians[1].max_acceleration: expected a number from 0 to 20 m/s^2, got -1"},
        BadField{"/pedestrians/1/max_acceleration", "soft",
                 "pedestrians[1].max_acceleration: expected a number"},
        BadField{"/pedestrians/1", "bob", "pedestrians[1]: expected an object"},
        BadField{"/pedestrians", json::array(), "pedestrians: expected 1 to 10000 pedestrians"},
        BadField{"/pedestrians", kRemove, "pedestrians: missing"},
        BadField{"/people", json::array(), "people: unknown field (expected pedestrians)"}));

TEST(PedestrianFile, ASphereInAPlanarWorkspaceIsCheckedInXYOnly) {
  const world::Workspace floor{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 0)};
  EXPECT_EQ(error_of(two_pedestrians(), floor), "");
}

TEST(PedestrianFile, FileErrorsStartWithTheFileName) {
  const test::ScratchDir scratch;
  const std::filesystem::path& dir = scratch.path();
  const std::string good = (dir / "good.json").string(), broken = (dir / "broken.json").string(),
                    bad = (dir / "bad.json").string();
  std::ofstream(good) << two_pedestrians().dump();
  std::ofstream(broken) << "{\"pedestrians\": [";
  json wrong = two_pedestrians();
  wrong["pedestrians"][1]["speed"] = -1;
  std::ofstream(bad) << wrong.dump();
  const auto message_of = [](const std::string& path) -> std::string {
    try {
      read_pedestrians_file(path, arena());
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_EQ(read_pedestrians_file(good, arena()).size(), 2u);
  EXPECT_EQ(message_of(bad).rfind(bad + ": pedestrians[1].speed: ", 0), 0u) << message_of(bad);
  EXPECT_EQ(message_of(broken).rfind(broken + ": not valid JSON: ", 0), 0u) << message_of(broken);
  const std::string missing = (dir / "missing.json").string();
  EXPECT_EQ(message_of(missing), missing + ": cannot read");
}

// --- footprints ---

TEST(FootprintClearance, DiscsAndRectanglesInTheHeightBand) {
  const HeightBand person{0, 1.8};
  const world::Obstacle pole = world::CylinderObstacle{Eigen::Vector2d(2, 2), 0.5, 0, 2};
  EXPECT_DOUBLE_EQ(footprint_distance({0, 2}, {4, 2}, pole, person), 0.0);  // through it
  EXPECT_NEAR(footprint_distance({0, 3}, {4, 3}, pole, person), 0.5, 1e-12);
  EXPECT_NEAR(footprint_distance({0, 0}, {1, 0}, pole, person), std::hypot(1, 2) - 0.5, 1e-12);
  const world::Obstacle box = world::BoxObstacle{Eigen::Vector3d(1, 1, 0), {2, 3, 1}};
  EXPECT_DOUBLE_EQ(footprint_distance({0, 0}, {3, 4}, box, person), 0.0);  // diagonal through
  EXPECT_NEAR(footprint_distance({0, 5}, {5, 0}, box, person), 0.0,
              1e-12);  // x + y = 5 touches (2, 3)
  EXPECT_NEAR(footprint_distance({0, 6}, {6, 0}, box, person), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(footprint_distance({3, 0}, {3, 4}, box, person), 1.0, 1e-12);  // beside it
  EXPECT_NEAR(footprint_distance({4, 5}, {5, 6}, box, person), std::hypot(2, 2), 1e-12);  // corner
  const world::Obstacle lamp = world::SphereObstacle{Eigen::Vector3d(2, 2, 2.5), 0.5};
  EXPECT_TRUE(std::isinf(footprint_distance({0, 2}, {4, 2}, lamp, person)));  // overhead
  const world::Obstacle ball = world::SphereObstacle{Eigen::Vector3d(2, 2, 2.0), 0.5};
  EXPECT_DOUBLE_EQ(footprint_distance({0, 2}, {4, 2}, ball, person), 0.0);  // reaches 1.5 m down
  EXPECT_TRUE(std::isinf(footprint_clearance({0, 2}, {4, 2}, {}, person)));
  EXPECT_NEAR(footprint_clearance({0, 3}, {4, 3}, {pole, box, lamp}, person), 0.0, 1e-12);
}

// --- random pedestrians ---

scenario::Scenario cluttered_arena() {
  scenario::Scenario instance;
  instance.workspace = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(8, 6, 2)};
  instance.obstacles = {world::CylinderObstacle{Eigen::Vector2d(4, 3), 0.5, 0, 2},
                        world::CylinderObstacle{Eigen::Vector2d(2, 1.5), 0.3, 0, 2},
                        world::BoxObstacle{Eigen::Vector3d(5.5, 4, 0), {6.5, 5, 1}},
                        world::SphereObstacle{Eigen::Vector3d(2, 4.5, 1.0), 0.4}};
  instance.agent_radius = 0.2;
  instance.agents = {{"cf01", Eigen::Vector3d(0.5, 0.5, 1), Eigen::Vector3d(7.5, 5.5, 1)},
                     {"cf02", Eigen::Vector3d(7.5, 0.5, 1), Eigen::Vector3d(0.5, 5.5, 1)}};
  return instance;
}

RandomPedestrianParams params(std::size_t count, std::uint64_t seed) {
  RandomPedestrianParams params;
  params.count = count;
  params.seed = seed;
  return params;
}

TEST(RandomPedestrians, AreTheSameForASeedAndDifferForAnother) {
  const scenario::Scenario instance = cluttered_arena();
  const auto first = random_pedestrians(instance, params(6, 7));
  const auto again = random_pedestrians(instance, params(6, 7));
  const auto other = random_pedestrians(instance, params(6, 8));
  const auto fewer = random_pedestrians(instance, params(3, 7));
  ASSERT_EQ(first.size(), 6u);
  ASSERT_EQ(fewer.size(), 3u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].id, "ped" + std::to_string(i + 1));
    EXPECT_EQ(first[i].waypoints, again[i].waypoints) << i;
    EXPECT_NE(first[i].waypoints, other[i].waypoints) << i;
    if (i < fewer.size()) {
      EXPECT_EQ(first[i].waypoints, fewer[i].waypoints) << i;  // each its own stream
    }
  }
}

TEST(RandomPedestrians, CrossTheArenaInsideItClearOfStaticObstacles) {
  const scenario::Scenario instance = cluttered_arena();
  RandomPedestrianParams wanted = params(40, 1);
  wanted.speed = 1.1;
  wanted.radius = 0.3;
  const auto pedestrians = random_pedestrians(instance, wanted);
  ASSERT_EQ(pedestrians.size(), 40u);
  const HeightBand band{0, kPedestrianHeight};
  const Eigen::Vector2d min(0.3, 0.3), max(7.7, 5.7);  // the workspace less the radius
  for (const ScriptedObstacleSpec& pedestrian : pedestrians) {
    EXPECT_EQ(pedestrian.kind, MovingShapeKind::cylinder);
    EXPECT_DOUBLE_EQ(pedestrian.radius, 0.3);
    EXPECT_DOUBLE_EQ(pedestrian.speed, 1.1);
    EXPECT_DOUBLE_EQ(pedestrian.z_min, 0.0);
    EXPECT_DOUBLE_EQ(pedestrian.z_max, kPedestrianHeight);
    ASSERT_EQ(pedestrian.waypoints.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector2d a = pedestrian.waypoints[k].head<2>();
      const Eigen::Vector2d b = pedestrian.waypoints[(k + 1) % 4].head<2>();
      EXPECT_TRUE((a.array() >= min.array()).all() && (a.array() <= max.array()).all())
          << pedestrian.id << " waypoint " << k << ": " << a.transpose();
      EXPECT_GE(footprint_clearance(a, b, instance.obstacles, band), 0.3 + wanted.margin)
          << pedestrian.id << " segment " << k;
      // Each segment crosses from one side to the opposite: at least the arena less two bands.
      const Eigen::Vector2d step = (b - a).cwiseAbs();
      EXPECT_TRUE(step.x() >= 7.4 - 2 * 1.0 || step.y() >= 5.4 - 2 * 1.0)
          << pedestrian.id << " segment " << k << ": " << step.transpose();
    }
    for (const scenario::Scenario::Agent& agent : instance.agents) {
      EXPECT_GE((pedestrian.waypoints[0].head<2>() - agent.start.head<2>()).norm(),
                0.3 + 0.2 + wanted.start_gap)
          << pedestrian.id << " starts on " << agent.id;
    }
  }
}

TEST(RandomPedestrians, FailClearlyWhenNothingFits) {
  scenario::Scenario walled = cluttered_arena();
  walled.obstacles = {world::BoxObstacle{Eigen::Vector3d(3.9, 0, 0), {4.1, 6, 2}},
                      world::BoxObstacle{Eigen::Vector3d(0, 2.9, 0), {8, 3.1, 2}}};
  try {
    random_pedestrians(walled, params(2, 0));
    FAIL() << "a cross of walls leaves no crossing";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("ped1"), std::string::npos) << error.what();
  }
  scenario::Scenario corridor = cluttered_arena();
  corridor.workspace.max.y() = 0.4;
  EXPECT_THROW(random_pedestrians(corridor, params(1, 0)), std::invalid_argument);
  // A wall lower than the floor band's top blocks; a beam above head height does not.
  scenario::Scenario beam = walled;
  beam.obstacles = {world::BoxObstacle{Eigen::Vector3d(3.9, 0, 1.9), {4.1, 6, 2}},
                    world::BoxObstacle{Eigen::Vector3d(0, 2.9, 1.9), {8, 3.1, 2}}};
  EXPECT_EQ(random_pedestrians(beam, params(2, 0)).size(), 2u);
}

// --- in the simulator: closest approach per pedestrian ---

TEST(PedestrianApproach, IsKeptPerPedestrianWithRobotAndTime) {
  scenario::Scenario instance;
  instance.workspace = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 6, 0)};
  instance.agent_radius = 0.2;
  instance.agents = {{"rm01", Eigen::Vector3d(3, 3, 0), Eigen::Vector3d(3, 3, 0)},
                     {"rm02", Eigen::Vector3d(5.5, 5.5, 0), Eigen::Vector3d(5.5, 5.5, 0)}};
  FleetConfig config = fleet_config_for(instance);
  ScriptedObstacleSpec walker;  // passes rm01 1 m away (gap 1 - 0.25 - 0.2) at t = 2 s
  walker.id = "walker";
  walker.waypoints = {Eigen::Vector3d(1, 4, 0), Eigen::Vector3d(5, 4, 0)};
  walker.speed = 1.0;
  ScriptedObstacleSpec idle = walker;  // stands 2 m below rm02
  idle.id = "idle";
  idle.waypoints = {Eigen::Vector3d(5.5, 3.5, 0)};
  config.scripted_obstacles = {walker, idle};
  FleetSimulator simulator(config);
  simulator.advance(fleet::nanoseconds(3.0));
  const auto& approaches = simulator.monitor().moving_approaches();
  ASSERT_EQ(approaches.size(), 2u);
  EXPECT_NEAR(approaches[0].min_gap, 1 - 0.25 - 0.2, 1e-6);
  EXPECT_EQ(approaches[0].robot, "rm01");
  EXPECT_NEAR(fleet::seconds(approaches[0].at), 2.0, 2e-3);
  EXPECT_NEAR(approaches[1].min_gap, 2 - 0.25 - 0.2, 1e-6);
  EXPECT_EQ(approaches[1].robot, "rm02");
}

// --- what the server is told ---

TEST(ObstaclePerception, ReportsShapesVelocitiesAndTtlTheServerAccepts) {
  ScriptedObstacleSpec person;
  person.id = "person";
  person.radius = 0.3;
  person.z_min = 0;
  person.z_max = 1.7;
  person.waypoints = {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(4, 5, 0)};
  person.speed = 1.0;
  ScriptedObstacleSpec ball = person;
  ball.id = "ball";
  ball.kind = MovingShapeKind::sphere;
  ball.waypoints = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 3)};
  const std::vector<MovingObstacleSighting> now = {ScriptedObstacle(person).sighting_at(2.5),
                                                   ScriptedObstacle(ball).sighting_at(0.5)};
  ObstaclePerception perception({.ttl_ms = 750, .position_noise_m = 0, .seed = 1});
  const api::ReportObstaclesRequest report = perception.report(now);
  ASSERT_EQ(report.obstacles.size(), 2u);
  const auto& walking = report.obstacles[0];
  EXPECT_EQ(walking.id, "person");
  const auto& cylinder = std::get<api::CylinderShape>(walking.shape);
  EXPECT_TRUE(cylinder.center.isApprox(Eigen::Vector2d(1 + 0.6 * 2.5, 1 + 0.8 * 2.5)));
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.3);
  EXPECT_DOUBLE_EQ(cylinder.z_max, 1.7);
  EXPECT_TRUE(walking.velocity->isApprox(Eigen::Vector3d(0.6, 0.8, 0)));
  EXPECT_EQ(walking.ttl_ms, 750);
  const auto& sphere = std::get<api::SphereShape>(report.obstacles[1].shape);
  EXPECT_TRUE(sphere.center.isApprox(Eigen::Vector3d(1, 1, 1.5)));
  EXPECT_TRUE(report.obstacles[1].velocity->isApprox(Eigen::Vector3d(0, 0, 1)));
  // The server's own parser reads it back unchanged.
  const api::ParsedRequest request{7, std::nullopt, report};
  const api::ParseResult parsed = api::parse_request(api::to_line(request));
  ASSERT_TRUE(std::holds_alternative<api::ParsedRequest>(parsed)) << api::to_line(request);
  EXPECT_EQ(std::get<api::ParsedRequest>(parsed), request);
}

TEST(ObstaclePerception, PositionNoiseIsGaussianAndSeeded) {
  ScriptedObstacleSpec person;
  person.id = "person";
  person.waypoints = {Eigen::Vector3d(2, 3, 0)};
  const std::vector<MovingObstacleSighting> now = {ScriptedObstacle(person).sighting_at(0)};
  ObstaclePerception noisy({.ttl_ms = 1000, .position_noise_m = 0.05, .seed = 3});
  ObstaclePerception same({.ttl_ms = 1000, .position_noise_m = 0.05, .seed = 3});
  double sum = 0, sum_squares = 0;
  constexpr int kReports = 4000;
  for (int i = 0; i < kReports; ++i) {
    const auto centre = std::get<api::CylinderShape>(noisy.report(now).obstacles[0].shape).center;
    EXPECT_EQ(centre, std::get<api::CylinderShape>(same.report(now).obstacles[0].shape).center);
    sum += centre.x() - 2;
    sum_squares += (centre.x() - 2) * (centre.x() - 2);
  }
  EXPECT_NEAR(sum / kReports, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum_squares / kReports), 0.05, 0.003);
  EXPECT_THROW(ObstaclePerception({.ttl_ms = 0}), std::invalid_argument);
  EXPECT_THROW(ObstaclePerception({.ttl_ms = 10, .position_noise_m = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace lf::sim
