// lfctl's offline history: `lfctl history KIND --db FILE` reads a mission database directly and
// read-only with lf_storage, checked and answered exactly like lf-server's get_history.
#include "clients/lfctl/lfctl_history_store.hpp"

#include <algorithm>
#include <variant>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_requests.hpp"
#include "storage/database.hpp"
#include "storage/history_queries.hpp"
#include "storage/storage_error.hpp"

namespace lf::lfctl {
namespace {

using nlohmann::json;

json point(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json goal_item(const storage::GoalRecord& g) {
  return {{"goal_id", std::stoll(g.goal_id)},
          {"robot", g.robot},
          {"position", point(g.position)},
          {"state", fleet::to_string(g.state)},
          {"created_ms", g.created_ms},
          {"updated_ms", g.updated_ms},
          {"reason", g.reason}};
}

json plan_item(const storage::PlanRecord& p) {
  return {{"plan_id", p.plan_id},
          {"time_ms", p.time_ms},
          {"status", storage::to_string(p.status)},
          {"solve_ms", p.solve_time_ms},
          {"cost", p.cost ? json(*p.cost) : json()},
          {"robots", p.robots},
          {"reused", p.reused},
          {"message", p.message}};
}

json event_item(const storage::EventRecord& e) {
  return {{"time_ms", e.time_ms}, {"kind", storage::to_string(e.kind)},
          {"robot", e.robot},     {"subject", e.subject},
          {"message", e.message}, {"detail", e.detail}};
}

json telemetry_item(const storage::TelemetryRecord& t) {
  return {{"robot", t.robot},
          {"time_ms", t.time_ms},
          {"position", point(t.position)},
          {"velocity", point(t.velocity)},
          {"status", fleet::to_string(t.status)},
          {"tracking_error", t.tracking_error},
          {"plan_id", t.plan_id}};
}

// One page as the server builds it.
template <class Record, class ToJson>
json page_json(const char* kind, const storage::Page<Record>& page, ToJson&& to_json) {
  json items = json::array();
  for (const Record& record : page.items) items.push_back(to_json(record));
  return {{"kind", kind},
          {"items", std::move(items)},
          {"next_cursor", page.next_cursor.empty() ? json() : json(page.next_cursor)}};
}

api::GetHistoryRequest parsed_request(const json& request) {
  json line = request;
  line["id"] = 1;
  api::ParseResult parsed = api::parse_request(line.dump());
  if (const auto* error = std::get_if<api::ApiError>(&parsed))
    throw HistoryRequestError(std::string(api::to_string(error->code)), error->message);
  const auto* history =
      std::get_if<api::GetHistoryRequest>(&std::get<api::ParsedRequest>(parsed).request);
  if (!history) throw HistoryRequestError("invalid_argument", "type: expected get_history");
  return *history;
}

// lfctl's parser has checked that the file is there; create = false keeps it from being made.
storage::Database open_read_only(const std::string& db_file) {
  try {
    storage::Database database(db_file, {.query_only = true, .create = false});
    // Closing the last connection would checkpoint the write-ahead log into the file: not ours.
    sqlite3_db_config(database.handle(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    if (database.pragma_int("user_version") == 0)
      throw HistoryFileError(std::string("--db: '").append(db_file).append(
          "' is not a mission history (no LF schema)"));
    return database;
  } catch (const storage::StorageError& error) {
    throw HistoryFileError(std::string("--db: ").append(error.what()));
  }
}

}  // namespace

json read_history_page(const std::string& db_file, const json& request) {
  const api::GetHistoryRequest history = parsed_request(request);
  storage::Database database = open_read_only(db_file);
  storage::HistoryFilter filter;
  filter.robots = history.robots;
  filter.from_ms = history.from_ms;
  filter.to_ms = history.to_ms;
  if (history.limit > 0) filter.limit = static_cast<int>(history.limit);
  filter.cursor = history.cursor.value_or("");
  try {
    switch (history.kind) {
      case api::HistoryKind::goals:
        return page_json("goals", storage::query_goals(database, filter), goal_item);
      case api::HistoryKind::plans:
        return page_json("plans", storage::query_plans(database, filter), plan_item);
      case api::HistoryKind::events:
        return page_json("events", storage::query_events(database, filter), event_item);
      case api::HistoryKind::telemetry:
        return page_json("telemetry", storage::query_telemetry(database, filter), telemetry_item);
    }
  } catch (const std::invalid_argument& error) {  // a cursor that is not one of this query's
    throw HistoryRequestError("not_found", std::string("cursor: ").append(error.what()));
  } catch (const storage::StorageError& error) {
    throw HistoryFileError(std::string("--db: ").append(error.what()));
  }
  throw HistoryRequestError("invalid_argument", "kind: unknown");
}

}  // namespace lf::lfctl
