#include "fleet_api/history_page.hpp"

#include <string>

namespace lf::api {
namespace {

using nlohmann::ordered_json;

ordered_json vector_json(const Eigen::Vector3d& v) {
  return ordered_json::array({v.x(), v.y(), v.z()});
}

template <class Record, class ToJson>
ordered_json page_json(const char* kind, const storage::Page<Record>& page, ToJson&& to_json) {
  ordered_json items = ordered_json::array();
  for (const auto& item : page.items) items.push_back(to_json(item));
  return {
      {"kind", kind},
      {"items", std::move(items)},
      {"next_cursor", page.next_cursor.empty() ? ordered_json() : ordered_json(page.next_cursor)}};
}

ordered_json goal_item(const storage::GoalHistoryItem& item) {
  const storage::GoalRecord& g = item.goal;
  return ordered_json{{"goal_id", std::stoll(g.goal_id)},
                      {"robot", g.robot},
                      {"position", vector_json(g.position)},
                      {"state", fleet::to_string(g.state)},
                      {"created_ms", g.created_ms},
                      {"started_ms", item.started_ms ? ordered_json(*item.started_ms) : nullptr},
                      {"updated_ms", g.updated_ms},
                      {"reason", g.reason}};
}

ordered_json plan_item(const storage::PlanRecord& p) {
  return ordered_json{{"plan_id", p.plan_id},
                      {"time_ms", p.time_ms},
                      {"status", storage::to_string(p.status)},
                      {"solve_ms", p.solve_time_ms},
                      {"cost", p.cost ? ordered_json(*p.cost) : ordered_json()},
                      {"robots", p.robots},
                      {"reused", p.reused},
                      {"message", p.message}};
}

ordered_json event_item(const storage::EventRecord& e) {
  return ordered_json{{"time_ms", e.time_ms}, {"kind", storage::to_string(e.kind)},
                      {"robot", e.robot},     {"subject", e.subject},
                      {"message", e.message}, {"detail", ordered_json::parse(e.detail.dump())}};
}

ordered_json telemetry_item(const storage::TelemetryRecord& t) {
  return ordered_json{{"robot", t.robot},
                      {"time_ms", t.time_ms},
                      {"position", vector_json(t.position)},
                      {"velocity", vector_json(t.velocity)},
                      {"status", fleet::to_string(t.status)},
                      {"tracking_error", t.tracking_error},
                      {"plan_id", t.plan_id}};
}

}  // namespace

std::variant<ordered_json, ApiError> history_page(storage::HistoryReader& history,
                                                  const GetHistoryRequest& request) {
  storage::HistoryFilter filter;
  filter.robots = request.robots;
  filter.from_ms = request.from_ms;
  filter.to_ms = request.to_ms;
  if (request.limit > 0) filter.limit = static_cast<int>(request.limit);
  filter.cursor = request.cursor.value_or("");
  try {
    switch (request.kind) {
      case HistoryKind::goals:
        return page_json("goals", history.goal_history(filter), goal_item);
      case HistoryKind::plans:
        return page_json("plans", history.plans(filter), plan_item);
      case HistoryKind::events:
        return page_json("events", history.events(filter), event_item);
      case HistoryKind::telemetry:
        return page_json("telemetry", history.telemetry(filter), telemetry_item);
    }
  } catch (const std::invalid_argument& error) {  // a cursor that is not one of ours
    return ApiError{ErrorCode::not_found, std::string("cursor: ") + error.what(), std::nullopt,
                    "cursor"};
  }
  return ApiError{ErrorCode::internal, "get_history: unknown kind", std::nullopt, {}};
}

}  // namespace lf::api
