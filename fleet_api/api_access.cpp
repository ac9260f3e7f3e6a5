#include "fleet_api/api_access.hpp"

#include <algorithm>

#include "fleet_api/api_fields.hpp"
#include "fleet_api/api_json_line.hpp"
#include "fleet_api/api_limits.hpp"

namespace lf::api {
namespace {

using detail::json;
using detail::ObjectFields;

// Equal strings, in time that depends on the lengths only.
bool constant_time_equal(std::string_view a, std::string_view b) {
  unsigned difference = a.size() == b.size() ? 0U : 1U;
  const std::size_t length = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < length; ++i) {
    const auto byte_a = static_cast<unsigned char>(i < a.size() ? a[i] : 0);
    const auto byte_b = static_cast<unsigned char>(i < b.size() ? b[i] : 0);
    difference |= static_cast<unsigned>(byte_a ^ byte_b);
  }
  return difference == 0;
}

// `value` must be an object; a string is not quoted in the error, for it may be a token.
void require_object(const json& value, const std::string& where) {
  if (value.is_object()) return;
  detail::fail(where, std::string("expected an object, got ")
                          .append(value.is_string() ? "a string" : detail::describe(value)));
}

TokenEntry parse_token_entry(const json& value, const std::string& where) {
  require_object(value, where);
  const ObjectFields fields(value, where, {"name", "token", "role"});
  TokenEntry entry;
  entry.name =
      detail::bounded_string(fields.required("name"), fields.path_of("name"), kMaxClientNameLength);
  const json& token = fields.required("token");
  if (!token.is_string() ||
      token.get_ref<const std::string&>().size() < kMinConfiguredTokenLength ||
      token.get_ref<const std::string&>().size() > kMaxTokenLength) {
    detail::fail(fields.path_of("token"), std::string("expected a string of ")
                                              .append(std::to_string(kMinConfiguredTokenLength))
                                              .append(" to ")
                                              .append(std::to_string(kMaxTokenLength))
                                              .append(" bytes"));
  }
  entry.token = token.get<std::string>();
  entry.role = detail::enum_value<Role>(fields.required("role"), fields.path_of("role"), parse_role,
                                        "viewer, allocator or operator");
  return entry;
}

std::vector<TokenEntry> parse_token_document(const json& document) {
  require_object(document, "");
  const ObjectFields fields(document, "", {"tokens"});
  const json& array = fields.required("tokens");
  if (!array.is_array()) {
    detail::fail("tokens", std::string("expected an array, got ")
                               .append(array.is_string() ? "a string" : detail::describe(array)));
  }
  std::vector<TokenEntry> tokens;
  detail::UniqueNames names("tokens");
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string at = detail::element("tokens", i);
    tokens.push_back(parse_token_entry(array[i], at));
    names.add(tokens.back().name, i, detail::member(at, "name"));
    for (std::size_t j = 0; j < i; ++j) {
      if (tokens[j].token == tokens.back().token) {
        detail::fail(detail::member(at, "token"),
                     std::string("same token as ").append(detail::element("tokens", j)));
      }
    }
  }
  return tokens;
}

ApiError access_error(ErrorCode code, const ParsedRequest& request, const std::string& problem) {
  return ApiError{code, std::string("token: ").append(problem), request.id, "token"};
}

}  // namespace

std::vector<TokenEntry> parse_token_config(std::string_view json_text) {
  const detail::JsonLine read = detail::read_json_line(json_text);
  if (read.syntax) throw TokenConfigError(read.syntax->message);
  if (read.overflow) throw TokenConfigError(read.overflow->message);
  try {
    return parse_token_document(*read.document);
  } catch (const detail::FieldError& error) {
    throw TokenConfigError(error.what());
  }
}

AccessControl::AccessControl(std::vector<TokenEntry> tokens)
    : requires_tokens_(true), tokens_(std::move(tokens)) {}

const TokenEntry* AccessControl::find(std::string_view token) const {
  const TokenEntry* found = nullptr;
  for (const TokenEntry& entry : tokens_) {
    if (constant_time_equal(entry.token, token) && found == nullptr) found = &entry;
  }
  return found;
}

std::variant<Authorization, ApiError> AccessControl::authorize(
    const ParsedRequest& request, const std::optional<std::string>& session_token) const {
  if (!requires_tokens_) return Authorization{Role::operator_, {}};
  const std::optional<std::string>& token = request.token ? request.token : session_token;
  if (!token) {
    return access_error(ErrorCode::unauthorized, request,
                        "missing (this server requires a token: give it in hello or the request)");
  }
  const TokenEntry* entry = find(*token);
  if (entry == nullptr) return access_error(ErrorCode::unauthorized, request, "not recognised");
  const Role required = required_role(request.request);
  if (!role_allows(entry->role, required)) {
    return access_error(ErrorCode::forbidden, request,
                        std::string("role ")
                            .append(to_string(entry->role))
                            .append(" may not ")
                            .append(request_type(request.request))
                            .append(" (needs ")
                            .append(to_string(required))
                            .append(")"));
  }
  return Authorization{entry->role, entry->name};
}

}  // namespace lf::api
