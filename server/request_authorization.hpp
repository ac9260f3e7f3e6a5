// Who may make a request (docs/api.md, "Authentication and roles"), with token guessing bounded,
// and what every server's hello shares: the protocol check and the session's token. One home for
// lf-server and lf-history-server.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <variant>

#include "fleet_api/api_access.hpp"
#include "fleet_api/api_error.hpp"
#include "fleet_api/api_requests.hpp"
#include "server/client_connection.hpp"
#include "server/token_attempt_limiter.hpp"

namespace lf::server {

// access.authorize(), except that a request's own token, unless it is the one the connection's
// hello proved, is a guess: it counts when wrong, and guesses wait out a pause after too many
// (logged on stderr as `program`).
std::variant<api::Authorization, api::ApiError> authorize(const api::AccessControl& access,
                                                          TokenAttemptLimiter& limiter,
                                                          const api::ParsedRequest& request,
                                                          ClientConnection& connection,
                                                          std::string_view program);

// invalid_argument when the client speaks another protocol version than this server's.
std::optional<api::ApiError> protocol_error(const api::HelloRequest& hello);

// Opens the session: the hello's token proves later requests on the connection. Returns the
// fields every hello reply starts with (server, version, protocol, role, time_ms).
nlohmann::ordered_json open_session(std::string_view server, const api::ParsedRequest& request,
                                    const api::Authorization& authorization,
                                    ClientConnection& connection);

}  // namespace lf::server
