#include "server/request_authorization.hpp"

#include <chrono>
#include <iostream>
#include <string>

#include "fleet_api/api_limits.hpp"
#include "storage/records.hpp"

namespace lf::server {

std::variant<api::Authorization, api::ApiError> authorize(const api::AccessControl& access,
                                                          TokenAttemptLimiter& limiter,
                                                          const api::ParsedRequest& request,
                                                          ClientConnection& connection,
                                                          std::string_view program) {
  const bool guess =
      access.requires_tokens() && request.token && request.token != connection.session_token();
  if (!guess) return access.authorize(request, connection.session_token());
  const auto refused = limiter.refused_for(connection.address(), connection.token_attempts());
  if (refused.count() > 0) {
    const auto seconds = (refused.count() + 999) / 1000;
    return api::ApiError{api::ErrorCode::rate_limited,
                         "token: too many failed token attempts on this connection or from " +
                             connection.address() + "; token checks resume in " +
                             std::to_string(seconds) + " s",
                         request.id, "token"};
  }
  auto authorized = access.authorize(request, connection.session_token());
  const auto* error = std::get_if<api::ApiError>(&authorized);
  const bool unknown = error != nullptr && error->code == api::ErrorCode::unauthorized;
  if (unknown && limiter.failed(connection.address(), connection.token_attempts())) {
    std::cerr << program << ": token checks for " << connection.peer() << " paused for "
              << std::chrono::duration<double>(limiter.limits().pause).count()
              << " s after too many unknown tokens\n";
  }
  return authorized;
}

std::optional<api::ApiError> protocol_error(const api::HelloRequest& hello) {
  if (hello.protocol == api::kProtocolVersion) return std::nullopt;
  return api::ApiError{api::ErrorCode::invalid_argument,
                       "protocol: unsupported version " + std::to_string(hello.protocol) +
                           " (this server speaks " + std::to_string(api::kProtocolVersion) + ")",
                       std::nullopt, "protocol"};
}

nlohmann::ordered_json open_session(std::string_view server, const api::ParsedRequest& request,
                                    const api::Authorization& authorization,
                                    ClientConnection& connection) {
  if (request.token) connection.set_session_token(request.token);
  return {{"server", server},
          {"version", "0.1.0"},
          {"protocol", api::kProtocolVersion},
          {"role", std::string(api::to_string(authorization.role))},
          {"time_ms", storage::unix_ms_now()}};
}

}  // namespace lf::server
