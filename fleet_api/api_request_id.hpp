// The id of a request: a string or an integer chosen by the client, echoed in its reply.
// Implements the "id" of the envelope in docs/api.md (strings 1-128 bytes, int64 integers).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

namespace lf::api {

using RequestId = std::variant<std::int64_t, std::string>;

// The id as it goes on the wire: a JSON integer or string.
nlohmann::ordered_json to_json(const RequestId& id);

}  // namespace lf::api
