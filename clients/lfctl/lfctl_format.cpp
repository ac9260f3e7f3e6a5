// lfctl's text views of the server's results: the status table, goal and obstacle summaries,
// history pages and the planner's settings.
#include "clients/lfctl/lfctl_format.hpp"

#include <iomanip>
#include <sstream>

#include "clients/lfctl/lfctl_table.hpp"

namespace lf::lfctl {
namespace {

using nlohmann::json;

// A value as a cell: strings bare, numbers with 2 decimals, points "(x, y, z)", null "-".
std::string cell(const json& value) {
  if (value.is_null()) return "-";
  if (value.is_string()) return value.get<std::string>().empty() ? "-" : value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(2) << value.get<double>();
    return out.str();
  }
  if (value.is_array()) {
    std::string text = "(";
    for (std::size_t i = 0; i < value.size(); ++i)
      text.append(i ? ", " : "").append(cell(value[i]));
    return text.append(")");
  }
  return value.dump();
}

const json& field(const json& object, const char* key) {
  static const json null_value;
  if (!object.is_object()) return null_value;
  const auto found = object.find(key);
  return found == object.end() ? null_value : *found;
}

std::string with_unit(const json& value, const char* unit) {
  return value.is_null() ? "-" : cell(value).append(unit);
}

std::string goal_cell(const json& goal) {
  if (goal.is_null()) return "-";
  return std::string("#").append(cell(field(goal, "goal_id"))) + " " +
         cell(field(goal, "position")) + " " + cell(field(goal, "state"));
}

// Robots the last plan keeps off their goals because a person will cross them.
std::string waiting_line(const json& refuges) {
  if (!refuges.is_array() || refuges.empty()) return "";
  std::string robots;
  for (const json& robot : refuges) robots.append(robots.empty() ? "" : ", ").append(cell(robot));
  return "\nwaiting off their goals for a person to pass: " + robots;
}

// A degraded planner (docs/api.md, get_state) says why on a line of its own.
std::string health_line(const json& planner) {
  if (field(planner, "health") != "degraded") return "";
  const json& stats = field(planner, "statistics");
  return "\ndegraded: " + cell(field(stats, "failed_in_a_row")) +
         " replans in a row failed: " + cell(field(stats, "last_message"));
}

std::string planner_line(const json& planner) {
  const json& stats = field(planner, "statistics");
  return std::string("planner: ").append(cell(field(planner, "state"))) + ", rate " +
         with_unit(field(planner, "rate_hz"), " Hz") + " (achieved " +
         with_unit(field(stats, "achieved_rate_hz"), " Hz") + "), replans " +
         cell(field(stats, "replans")) + ", last " + cell(field(stats, "last_status")) +
         waiting_line(field(stats, "refuges")) + health_line(planner) + "\n";
}

std::string format_status(const json& state) {
  // Each robot's own radius beside its kind: a mixed fleet's differ.
  Table table({"robot", "kind", "radius", "status", "lost", "position", "goal", "tracking error",
               "plan age"});
  for (const json& robot : field(state, "robots"))
    table.add_row({cell(field(robot, "robot")), cell(field(robot, "kind")),
                   with_unit(field(robot, "radius"), " m"), cell(field(robot, "status")),
                   cell(field(robot, "lost")), cell(field(robot, "position")),
                   goal_cell(field(robot, "goal")), with_unit(field(robot, "tracking_error"), " m"),
                   with_unit(field(robot, "plan_age_ms"), " ms")});
  return table.render() + planner_line(field(state, "planner")) +
         "obstacles: " + std::to_string(field(state, "obstacles").size()) + "\n";
}

std::string shape_cell(const json& shape) {
  std::string text = cell(field(shape, "type"));
  for (const char* key : {"center", "radius", "z", "min", "max"})
    if (!field(shape, key).is_null())
      text.append(" ").append(key).append(" ").append(cell(field(shape, key)));
  return text;
}

std::string format_obstacles(const json& state) {
  Table table({"id", "shape", "velocity", "expires_ms", "updated_ms"});
  for (const json& obstacle : field(state, "obstacles"))
    table.add_row({cell(field(obstacle, "id")), shape_cell(field(obstacle, "shape")),
                   cell(field(obstacle, "velocity")), cell(field(obstacle, "expires_ms")),
                   cell(field(obstacle, "updated_ms"))});
  return table.render();
}

// Rows of objects as a table of `columns` (empty: the first row's keys).
std::string format_rows(const json& rows, std::vector<std::string> columns = {}) {
  if (!rows.is_array() || rows.empty()) return "(none)\n";
  if (columns.empty())
    for (const auto& item : rows.front().items()) columns.push_back(item.key());
  const std::vector<std::string>& header = columns;
  Table table(header);
  for (const json& row : rows) {
    std::vector<std::string> cells;
    for (const std::string& key : header) cells.push_back(cell(field(row, key.c_str())));
    table.add_row(cells);
  }
  return table.render();
}

// The columns of history items by kind, in the order of docs/api.md.
std::vector<std::string> history_columns(const json& kind) {
  if (kind == "goals")
    return {"goal_id", "robot", "position", "state", "created_ms", "updated_ms", "reason"};
  if (kind == "plans")
    return {"plan_id", "time_ms", "status", "solve_ms", "cost", "robots", "reused", "message"};
  if (kind == "events") return {"time_ms", "kind", "robot", "subject", "message", "detail"};
  if (kind == "telemetry")
    return {"robot", "time_ms", "position", "velocity", "status", "tracking_error", "plan_id"};
  return {};
}

std::string format_history(const json& page) {
  std::string text = format_rows(field(page, "items"), history_columns(field(page, "kind")));
  const json& cursor = field(page, "next_cursor");
  if (!cursor.is_null()) text.append("next cursor: ").append(cell(cursor)).append("\n");
  return text;
}

std::string format_settings(const json& settings) {
  std::string text;
  for (const auto& item : settings.items())
    if (!item.value().is_object())
      text.append(item.key()).append(": ").append(cell(item.value())).append("\n");
  return text;
}

std::string format_planner(const json& state) {
  const json& planner = field(state, "planner");
  return planner_line(planner) + format_settings(planner) +
         format_settings(field(planner, "statistics"));
}

std::string format_removed(const json& result) {
  return std::string("removed: ").append(cell(field(result, "removed"))) +
         "\nunknown: " + cell(field(result, "unknown")) + "\n";
}

}  // namespace

std::string format_result(View view, const json& result) {
  switch (view) {
    case View::status:
      return format_status(result);
    case View::goals_set:
      return format_rows(field(result, "goals"), {"robot", "goal_id", "state"});
    case View::cancelled:
      return format_rows(field(result, "cancelled"), {"robot", "goal_id"});
    case View::obstacles_added:
      return format_rows(field(result, "obstacles"), {"id", "created", "expires_ms"});
    case View::obstacles_removed:
      return format_removed(result);
    case View::obstacle_list:
      return format_obstacles(result);
    case View::history:
      return format_history(result);
    case View::planner:
      return format_planner(result);
    case View::planner_set:
    case View::planner_state:
    case View::estop:
      return format_settings(result);
  }
  return result.dump(2) + "\n";
}

}  // namespace lf::lfctl
