// Parsers of get_state, get_plan, get_map_slice and get_history.
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api::detail {
namespace {

std::vector<std::string> optional_robots(const ObjectFields& fields) {
  const json* robots = fields.optional("robots");
  return robots == nullptr ? std::vector<std::string>{} : robot_id_list(*robots, "robots");
}

std::optional<std::int64_t> optional_unix_ms(const ObjectFields& fields, std::string_view key) {
  const json* value = fields.optional(key);
  if (value == nullptr) return std::nullopt;
  return unix_ms(*value, fields.path_of(key));
}

}  // namespace

GetStateRequest parse_get_state(const json& request) {
  return GetStateRequest{optional_robots(request_fields(request, {"robots"}))};
}

GetPlanRequest parse_get_plan(const json& request) {
  return GetPlanRequest{optional_robots(request_fields(request, {"robots"}))};
}

GetMapSliceRequest parse_get_map_slice(const json& request) {
  const ObjectFields fields = request_fields(request, {"z"});
  return GetMapSliceRequest{finite_number(fields.required("z"), fields.path_of("z"))};
}

GetHistoryRequest parse_get_history(const json& request) {
  const ObjectFields fields =
      request_fields(request, {"kind", "robots", "from_ms", "to_ms", "limit", "cursor"});
  GetHistoryRequest history;
  history.kind = enum_value<HistoryKind>(fields.required("kind"), "kind", parse_history_kind,
                                         history_kind_names());
  history.robots = optional_robots(fields);
  history.from_ms = optional_unix_ms(fields, "from_ms");
  history.to_ms = optional_unix_ms(fields, "to_ms");
  if (history.from_ms && history.to_ms && *history.to_ms < *history.from_ms) {
    fail("to_ms", "must not be less than from_ms");
  }
  const json* limit = fields.optional("limit");
  history.limit = limit == nullptr ? kDefaultHistoryLimit
                                   : integer_in_range(*limit, "limit", 1, kMaxHistoryLimit);
  if (const json* cursor = fields.optional("cursor")) {
    history.cursor = bounded_string(*cursor, "cursor", kMaxCursorLength);
  }
  return history;
}

}  // namespace lf::api::detail
