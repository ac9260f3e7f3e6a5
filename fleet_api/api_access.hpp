// Who may make which request: the server's token table and the check run on every request.
// Implements "Authentication and roles" of docs/api.md (unauthorized vs forbidden).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_requests.hpp"
#include "fleet_api/api_roles.hpp"

namespace lf::api {

struct TokenEntry {
  std::string name;   // who holds it, for logs and history (never the token itself)
  std::string token;  // the secret, at least 16 bytes
  Role role = Role::viewer;
};

// A bad token file; the text starts with the field, e.g. "tokens[1].role: expected ...".
class TokenConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads {"tokens": [{"name": ..., "token": ..., "role": "viewer"|"allocator"|"operator"}, ...]};
// names and tokens unique. Throws TokenConfigError.
std::vector<TokenEntry> parse_token_config(std::string_view json_text);

// The grant a request runs with.
struct Authorization {
  Role role = Role::viewer;
  std::string name;  // the token's name; empty with open access
};

class AccessControl {
 public:
  // No token table: every client is an operator and tokens are ignored (loopback-only setups).
  static AccessControl open_access() { return AccessControl(); }
  // Every request needs a token of the table whose role allows it.
  explicit AccessControl(std::vector<TokenEntry> tokens);

  bool requires_tokens() const { return requires_tokens_; }

  // The entry of `token`, or nullptr. Compares against every entry in time independent of where
  // the token differs.
  const TokenEntry* find(std::string_view token) const;

  // The request's own token if it has one, else `session_token` (the token of the connection's
  // hello). Errors: unauthorized (no token, unknown token), forbidden (role too low); both
  // carry the request's id and name the field "token".
  std::variant<Authorization, ApiError> authorize(
      const ParsedRequest& request, const std::optional<std::string>& session_token) const;

 private:
  AccessControl() = default;

  bool requires_tokens_ = false;
  std::vector<TokenEntry> tokens_;
};

}  // namespace lf::api
