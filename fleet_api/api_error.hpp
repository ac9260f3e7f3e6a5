// The errors of the TCP API: codes, their wire names, and the error of one request.
// Implements the "error" object of replies in docs/api.md ({"code", "message", "field"}).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fleet_api/api_request_id.hpp"

namespace lf::api {

enum class ErrorCode {
  invalid_argument,  // malformed line or field, or a value the server cannot use
  unknown_robot,     // a robot id the fleet does not have
  unauthorized,      // no token, or a token the server does not know
  forbidden,         // a known token whose role may not make this request
  rate_limited,      // too many requests; retry later
  conflict,          // valid, but not in the current state (e.g. set_goals during emergency stop)
  not_found,         // a goal id, obstacle id or history cursor that does not exist
  too_large,         // a line over 1 MiB or a list over its maximum length
  internal,          // a server fault; the request may or may not have taken effect
};

std::string_view to_string(ErrorCode code);
std::optional<ErrorCode> parse_error_code(std::string_view name);

// What went wrong with one request. `message` starts with `field` when there is one
// ("goals[2].position[1]: expected a finite number, got string \"x\""); `id` is the request's id
// when it could be read, and the reply then carries it.
struct ApiError {
  ErrorCode code = ErrorCode::internal;
  std::string message;
  std::optional<RequestId> id;
  std::string field;  // JSON path of the offending field, empty when none

  bool operator==(const ApiError&) const = default;
};

}  // namespace lf::api
