// Reading one line of the TCP API into a request, or into the error its reply must carry.
// Implements the envelope and validation rules of docs/api.md ("Envelope", "Validation").
#pragma once

#include <string_view>
#include <variant>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_requests.hpp"

namespace lf::api {

using ParseResult = std::variant<ParsedRequest, ApiError>;

// Parses and validates one line (without its '\n'). Never throws for bad input: a malformed line
// gives an ApiError (invalid_argument or too_large) whose message starts with the field path and
// whose id is the request's id when the line had a readable one.
ParseResult parse_request(std::string_view line);

}  // namespace lf::api
