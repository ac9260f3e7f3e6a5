// Writing requests back to their wire form, for clients and tests: the inverse of parse_request.
// Implements the request lines of docs/api.md; parse_request(to_line(r)) gives r back.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "fleet_api/api_requests.hpp"

namespace lf::api {

// {"type": ..., "id": ..., "token": ... (when given), then the request's fields}.
nlohmann::ordered_json to_json(const ParsedRequest& request);
// The same as one line of JSON, without the '\n'.
std::string to_line(const ParsedRequest& request);

}  // namespace lf::api
