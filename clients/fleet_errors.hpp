// The two failures of FleetClient's calls: the server refused the request, or it could not be
// reached. Implements the client side of docs/api.md "Errors" (code, field, message as sent).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "fleet_api/api_error.hpp"

namespace lf::clients {

// An error reply: the request reached the server and was refused. what() is the server's message.
class ApiFailure : public std::runtime_error {
 public:
  ApiFailure(std::string code, std::string field, std::string message)
      : std::runtime_error(message),
        code_(std::move(code)),
        field_(std::move(field)),
        message_(std::move(message)) {}

  // The wire code ("unknown_robot", "forbidden", ...): see docs/api.md "Errors".
  const std::string& code() const { return code_; }
  // The JSON path of the offending field ("goals[0].robot"); empty when the error names none.
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }
  // The code as an enum; nullopt for a code this client does not know.
  std::optional<api::ErrorCode> error_code() const { return api::parse_error_code(code_); }

 private:
  std::string code_;
  std::string field_;
  std::string message_;
};

// No reply: the server is not reachable, the connection dropped, or the reply timed out. A request
// that fails this way may or may not have taken effect. what() says what to check.
class ConnectionLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lf::clients
