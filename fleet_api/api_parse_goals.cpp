// Parsers of set_goals and cancel_goals.
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api::detail {
namespace {

GoalEntry parse_goal(const json& value, const std::string& where) {
  const ObjectFields fields(value, where, {"robot", "position"});
  GoalEntry goal;
  goal.robot = robot_id(fields.required("robot"), fields.path_of("robot"));
  goal.position = vector3(fields.required("position"), fields.path_of("position"));
  return goal;
}

std::vector<std::int64_t> goal_id_list(const json& value, const std::string& where) {
  const json& array = bounded_list(value, where);
  std::vector<std::int64_t> ids;
  ids.reserve(array.size());
  UniqueNames unique(where);
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = element(where, i);
    ids.push_back(goal_id(array[i], at));
    unique.add(ids.back(), i, at);
  }
  return ids;
}

}  // namespace

SetGoalsRequest parse_set_goals(const json& request) {
  const ObjectFields fields = request_fields(request, {"goals"});
  const json& goals = bounded_list(fields.required("goals"), "goals");
  SetGoalsRequest set_goals;
  set_goals.goals.reserve(goals.size());
  UniqueNames robots("goals");
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const std::string at = element("goals", i);
    const GoalEntry& goal = set_goals.goals.emplace_back(parse_goal(goals[i], at));
    robots.add(goal.robot, i, member(at, "robot"));
  }
  return set_goals;
}

CancelGoalsRequest parse_cancel_goals(const json& request) {
  const ObjectFields fields = request_fields(request, {"robots", "goal_ids"});
  const json* robots = fields.optional("robots");
  const json* goal_ids = fields.optional("goal_ids");
  if (robots == nullptr && goal_ids == nullptr) {
    fail("robots", "missing required field (give robots or goal_ids)");
  }
  if (robots != nullptr && goal_ids != nullptr) {
    fail("goal_ids", "give robots or goal_ids, not both");
  }
  CancelGoalsRequest cancel;
  if (robots != nullptr) cancel.robots = robot_id_list(*robots, "robots");
  if (goal_ids != nullptr) cancel.goal_ids = goal_id_list(*goal_ids, "goal_ids");
  return cancel;
}

}  // namespace lf::api::detail
