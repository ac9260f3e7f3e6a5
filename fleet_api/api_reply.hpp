// The lines the server sends: replies to requests and the events of subscribed streams.
// Implements the reply and event formats of docs/api.md; each builder returns one line, no '\n'.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_request_id.hpp"
#include "fleet_api/api_streams.hpp"

namespace lf::api {

// {"id": id, "ok": true, "result": result}
std::string ok_reply(const RequestId& id, const nlohmann::ordered_json& result);
// The same with the result already serialized (compact JSON, as dump_line writes it): for a
// result shared by many replies.
std::string ok_reply_text(const RequestId& id, std::string_view result_json);
// {"id": error.id or null, "ok": false, "error": {"code", "message", "field" (when known)}}
std::string error_reply(const ApiError& error);
// The same with the id of the request it answers (for errors found after parsing).
std::string error_reply(const RequestId& id, ErrorCode code, const std::string& message);

// {"type": "event", "stream": stream, "seq": seq, "data": data}; seq counts the lines of that
// stream on the connection, from 1.
std::string event_line(Stream stream, std::uint64_t seq, const nlohmann::ordered_json& data);
// {"type": "dropped", "stream": stream, "seq": seq, "count": count}: `count` events of a
// bounded_queue stream were discarded before this line because the subscriber read too slowly.
std::string dropped_line(Stream stream, std::uint64_t seq, std::uint64_t count);

}  // namespace lf::api
