// Malformed inputs are refused before they reach the queue, with an error naming the field:
// unknown enum names, non-finite numbers, impossible shapes, empty ids, ids out of range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "storage/mission_store.hpp"
#include "storage/obstacle_shape_json.hpp"
#include "storage/record_validation.hpp"
#include "storage/storage_error.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::storage {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The field named by the InvalidRecord that `action` throws, or "" when it does not throw.
template <typename Action>
std::string refused_field(Action action) {
  try {
    action();
  } catch (const InvalidRecord& error) {
    EXPECT_NE(std::string(error.what()).find(error.field()), std::string::npos) << error.what();
    return error.field();
  }
  return "";
}

GoalRecord valid_goal() {
  return {.goal_id = "g", .robot = "cf01", .created_ms = 1, .updated_ms = 2};
}

TEST(StorageValidation, UnknownEnumNamesAreRefusedByField) {
  EXPECT_EQ(refused_field([] { parse_goal_state("done"); }), "goal.state");
  EXPECT_EQ(refused_field([] { parse_plan_status("ok"); }), "plan.status");
  EXPECT_EQ(refused_field([] { parse_event_kind("boom"); }), "event.kind");
  EXPECT_EQ(refused_field([] { parse_agent_status("flying"); }), "telemetry.status");
  EXPECT_EQ(refused_field([] { parse_goal_state("Queued", "request.goals[2].state"); }),
            "request.goals[2].state");
  try {
    parse_goal_state("done");
  } catch (const InvalidRecord& error) {
    EXPECT_NE(std::string(error.what()).find("'done'"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("queued, active, reached, cancelled, failed"),
              std::string::npos);
  }
  for (const GoalState state : {GoalState::queued, GoalState::active, GoalState::reached,
                                GoalState::cancelled, GoalState::failed}) {
    EXPECT_EQ(parse_goal_state(to_string(state)), state);
  }
}

TEST(StorageValidation, NonFiniteNumbersAreRefusedByField) {
  GoalRecord goal = valid_goal();
  goal.position.y() = kNaN;
  EXPECT_EQ(refused_field([&] { validate(goal); }), "goal.position.y");

  TelemetryRecord telemetry{.robot = "cf01", .time_ms = 5};
  telemetry.velocity.z() = kInf;
  EXPECT_EQ(refused_field([&] { validate(telemetry); }), "telemetry.velocity.z");
  telemetry.velocity.z() = 0;
  telemetry.tracking_error = -kInf;
  EXPECT_EQ(refused_field([&] { validate(telemetry); }), "telemetry.tracking_error");

  PlanRecord plan{.plan_id = 1, .time_ms = 1, .solve_time_ms = kNaN};
  EXPECT_EQ(refused_field([&] { validate(plan); }), "plan.solve_time_ms");
  plan.solve_time_ms = 1;
  plan.cost = kInf;
  EXPECT_EQ(refused_field([&] { validate(plan); }), "plan.cost");

  EventRecord event{.time_ms = 1, .detail = {{"distance", {1.0, kNaN}}}};
  EXPECT_EQ(refused_field([&] { validate(event); }), "event.detail.distance[1]");

  ObstacleRecord obstacle{.obstacle_id = "o", .shape = SphereShape{.radius = 1}};
  obstacle.velocity = Eigen::Vector3d(0, kNaN, 0);
  EXPECT_EQ(refused_field([&] { validate(obstacle); }), "obstacle.velocity.y");
}

TEST(StorageValidation, ImpossibleValuesAreRefusedByField) {
  GoalRecord goal = valid_goal();
  goal.goal_id = "";
  EXPECT_EQ(refused_field([&] { validate(goal); }), "goal.goal_id");
  goal = valid_goal();
  goal.updated_ms = 0;
  EXPECT_EQ(refused_field([&] { validate(goal); }), "goal.updated_ms");
  goal = valid_goal();
  goal.created_ms = -5;
  EXPECT_EQ(refused_field([&] { validate(goal); }), "goal.created_ms");

  PlanRecord plan{.plan_id = std::numeric_limits<std::uint64_t>::max()};
  EXPECT_EQ(refused_field([&] { validate(plan); }), "plan.plan_id");

  EXPECT_EQ(refused_field([] { validate(ObstacleShape(SphereShape{.radius = -1})); }),
            "obstacle.shape.radius");
  EXPECT_EQ(refused_field([] {
              validate(ObstacleShape(CylinderShape{.radius = 1, .z_min = 2, .z_max = 1}));
            }),
            "obstacle.shape.z_max");
  EXPECT_EQ(refused_field([] {
              validate(ObstacleShape(BoxShape{.min = {0, 0, 0}, .max = {1, -1, 1}}));
            }),
            "obstacle.shape.max");
  EXPECT_EQ(refused_field([] { validate(ObstacleRemoval{.obstacle_id = ""}); }),
            "obstacle.obstacle_id");
  EXPECT_EQ(refused_field([] { validate(TelemetryRecord{.robot = ""}); }), "telemetry.robot");
}

TEST(StorageValidation, ShapeParametersFromJsonNameTheBadMember) {
  using nlohmann::json;
  EXPECT_EQ(refused_field([] { shape_from_parameters("cone", json::object()); }),
            "obstacle.shape.kind");
  EXPECT_EQ(refused_field([] {
              shape_from_parameters("sphere", json{{"center", {0, 0, 0}}});
            }),
            "obstacle.shape.radius");
  EXPECT_EQ(refused_field([] {
              shape_from_parameters("sphere", json{{"center", {0, 0}}, {"radius", 1}});
            }),
            "obstacle.shape.center");
  EXPECT_EQ(refused_field([] {
              shape_from_parameters("box", json{{"min", {0, 0, 0}}, {"max", {1, "a", 1}}},
                                    "request.obstacle");
            }),
            "request.obstacle.max");
  const ObstacleShape cylinder = shape_from_parameters(
      "cylinder", json{{"center", {1, 2}}, {"radius", 0.5}, {"z_min", 0}, {"z_max", 2}});
  EXPECT_EQ(shape_parameters(cylinder),
            (json{{"center", {1.0, 2.0}}, {"radius", 0.5}, {"z_min", 0.0}, {"z_max", 2.0}}));
}

TEST(StorageValidation, TheStoreRefusesBeforeQueueing) {
  test::ScratchDir dir;
  MissionStore store({.path = dir.file("fleet.db")});
  GoalRecord goal = valid_goal();
  goal.position.x() = kInf;
  EXPECT_THROW(store.save_goal(goal), InvalidRecord);
  TelemetryRecord telemetry{.robot = "cf01", .time_ms = 1};
  telemetry.position.x() = kNaN;
  EXPECT_THROW(store.save_telemetry(telemetry), InvalidRecord);
  store.flush();
  const WriterStats stats = store.writer_stats();
  EXPECT_EQ(stats.accepted, 0u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_EQ(stats.failed, 0u);
}

}  // namespace
}  // namespace lf::storage
