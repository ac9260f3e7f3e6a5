#include "fleet_api/api_reply.hpp"

#include "fleet_api/api_json_values.hpp"

namespace lf::api {

using nlohmann::ordered_json;

std::string ok_reply(const RequestId& id, const ordered_json& result) {
  return dump_line(ordered_json{{"id", to_json(id)}, {"ok", true}, {"result", result}});
}

std::string ok_reply_text(const RequestId& id, std::string_view result_json) {
  std::string line = "{\"id\":";
  line.append(dump_line(to_json(id))).append(",\"ok\":true,\"result\":");
  line.append(result_json).append("}");
  return line;
}

std::string error_reply(const ApiError& error) {
  ordered_json details{{"code", to_string(error.code)}, {"message", error.message}};
  if (!error.field.empty()) details["field"] = error.field;
  const ordered_json id = error.id ? to_json(*error.id) : ordered_json(nullptr);
  return dump_line(ordered_json{{"id", id}, {"ok", false}, {"error", std::move(details)}});
}

std::string error_reply(const RequestId& id, ErrorCode code, const std::string& message) {
  return error_reply(ApiError{code, message, id, {}});
}

std::string event_line(Stream stream, std::uint64_t seq, const ordered_json& data) {
  return dump_line(
      ordered_json{{"type", "event"}, {"stream", to_string(stream)}, {"seq", seq}, {"data", data}});
}

std::string dropped_line(Stream stream, std::uint64_t seq, std::uint64_t count) {
  return dump_line(ordered_json{
      {"type", "dropped"}, {"stream", to_string(stream)}, {"seq", seq}, {"count", count}});
}

}  // namespace lf::api
