// Roles and tokens: the role every request type needs, the token file, and authorize() with
// unauthorized (no or unknown token) and forbidden (role too low).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "fleet_api/api_messages.hpp"

namespace lf::api {
namespace {

ParsedRequest request_of(const std::string& line) {
  ParseResult result = parse_request(line);
  if (const auto* error = std::get_if<ApiError>(&result)) {
    ADD_FAILURE() << error->message;
    return {};
  }
  return std::get<ParsedRequest>(std::move(result));
}

// One valid request line per type.
const std::map<std::string, std::string> kLines = {
    {"hello", R"({"type": "hello", "id": 1, "protocol": 1})"},
    {"get_state", R"({"type": "get_state", "id": 1})"},
    {"get_plan", R"({"type": "get_plan", "id": 1})"},
    {"get_map_slice", R"({"type": "get_map_slice", "id": 1, "z": 1})"},
    {"get_history", R"({"type": "get_history", "id": 1, "kind": "events"})"},
    {"subscribe", R"({"type": "subscribe", "id": 1, "streams": [{"stream": "plans"}]})"},
    {"unsubscribe", R"({"type": "unsubscribe", "id": 1, "streams": ["plans"]})"},
    {"set_goals",
     R"({"type": "set_goals", "id": 1, "goals": [{"robot": "a", "position": [0, 0, 0]}]})"},
    {"cancel_goals", R"({"type": "cancel_goals", "id": 1, "robots": ["a"]})"},
    {"report_obstacles",
     R"({"type": "report_obstacles", "id": 1, "obstacles": [{"id": "o", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}]})"},
    {"remove_obstacles", R"({"type": "remove_obstacles", "id": 1, "ids": ["o"]})"},
    {"set_planner", R"({"type": "set_planner", "id": 1, "rate_hz": 1})"},
    {"pause", R"({"type": "pause", "id": 1})"},
    {"resume", R"({"type": "resume", "id": 1})"},
    {"emergency_stop", R"({"type": "emergency_stop", "id": 1})"},
};

TEST(ApiRoles, EveryRequestTypeNeedsItsRole) {
  const std::map<std::string, Role> expected = {
      {"hello", Role::viewer},
      {"get_state", Role::viewer},
      {"get_plan", Role::viewer},
      {"get_map_slice", Role::viewer},
      {"get_history", Role::viewer},
      {"subscribe", Role::viewer},
      {"unsubscribe", Role::viewer},
      {"set_goals", Role::allocator},
      {"cancel_goals", Role::allocator},
      {"report_obstacles", Role::allocator},
      {"remove_obstacles", Role::allocator},
      {"set_planner", Role::operator_},
      {"pause", Role::operator_},
      {"resume", Role::operator_},
      {"emergency_stop", Role::operator_},
  };
  ASSERT_EQ(expected.size(), request_types().size());
  for (const std::string_view type : request_types()) {
    const std::string name(type);
    ASSERT_TRUE(kLines.contains(name)) << name;
    const ParsedRequest request = request_of(kLines.at(name));
    EXPECT_EQ(request_type(request.request), type);
    EXPECT_EQ(required_role(request.request), expected.at(name)) << name;
  }
}

TEST(ApiRoles, EachRoleMayDoWhatTheLowerOnesMay) {
  EXPECT_TRUE(role_allows(Role::viewer, Role::viewer));
  EXPECT_FALSE(role_allows(Role::viewer, Role::allocator));
  EXPECT_TRUE(role_allows(Role::allocator, Role::viewer));
  EXPECT_FALSE(role_allows(Role::allocator, Role::operator_));
  EXPECT_TRUE(role_allows(Role::operator_, Role::allocator));
  EXPECT_TRUE(role_allows(Role::operator_, Role::operator_));
}

TEST(ApiRoles, NamesBothWays) {
  for (const Role role : {Role::viewer, Role::allocator, Role::operator_}) {
    EXPECT_EQ(parse_role(to_string(role)), role);
  }
  EXPECT_EQ(to_string(Role::operator_), "operator");
  EXPECT_FALSE(parse_role("admin"));
  EXPECT_FALSE(parse_role("Operator"));
}

constexpr const char* kTokenFile = R"({"tokens": [
  {"name": "dashboard", "token": "viewer-token-0001", "role": "viewer"},
  {"name": "missiond", "token": "allocator-token-01", "role": "allocator"},
  {"name": "ops", "token": "operator-token-001", "role": "operator"}
]})";

TEST(ApiTokens, ParsesTheTokenFile) {
  const std::vector<TokenEntry> tokens = parse_token_config(kTokenFile);
  ASSERT_EQ(tokens.size(), 3u);
  EXPECT_EQ(tokens[0].name, "dashboard");
  EXPECT_EQ(tokens[0].role, Role::viewer);
  EXPECT_EQ(tokens[2].token, "operator-token-001");
  EXPECT_EQ(tokens[2].role, Role::operator_);
}

void expect_config_error(const std::string& text, const std::string& message) {
  try {
    parse_token_config(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const TokenConfigError& error) {
    if (message.ends_with("...")) {
      EXPECT_TRUE(std::string(error.what()).starts_with(message.substr(0, message.size() - 3)))
          << error.what();
    } else {
      EXPECT_EQ(std::string(error.what()), message);
    }
  }
}

TEST(ApiTokens, RejectsBadTokenFiles) {
  expect_config_error(
      R"({"tokens": [{"name": "a", "token": "0123456789abcdef", "role": "admin"}]})",
      R"(tokens[0].role: expected viewer, allocator or operator, got string "admin")");
  expect_config_error(R"({"tokens": [{"name": "a", "token": "short", "role": "viewer"}]})",
                      "tokens[0].token: expected a string of 16 to 256 bytes");
  expect_config_error(R"({"tokens": [{"name": "a", "token": "0123456789abcdef", "role": "viewer"},
                                     {"name": "b", "token": "0123456789abcdef", "role": "viewer"}]})",
                      "tokens[1].token: same token as tokens[0]");
  expect_config_error(R"({"tokens": [{"name": "a", "token": "0123456789abcdef", "role": "viewer"},
                                     {"name": "a", "token": "0123456789abcdeg", "role": "viewer"}]})",
                      R"(tokens[1].name: "a" is already named by tokens[0])");
  expect_config_error(
      R"({"tokens": [{"name": "a", "token": "0123456789abcdef", "role": "viewer", "x": 1}]})",
      "tokens[0].x: unknown field (expected name, token, role)");
  expect_config_error(R"({"tokens": )", "line is not valid JSON: ...");
  // A key with a newline in it (found by fuzzing) is shown escaped: the error stays one line.
  expect_config_error(
      R"({"tokens": [{"name": "a", "token": "0123456789abcdef", "role": "viewer", "to\nken": 1}]})",
      R"(tokens[0]."to\nken": unknown field (expected name, token, role))");
}

// A token file's errors go to lf-server's stderr and logs: they must not quote a token.
TEST(ApiTokens, TokenFileErrorsQuoteNoToken) {
  const std::string secret = "ops-secret-3a7c9e1b5d2f4a80";
  expect_config_error(R"({"tokens": [{"name": "a", "token": ")" + secret,
                      "line is not valid JSON: parse error at line 1, column 64: syntax error "
                      "while parsing value - invalid string: missing closing quote");
  expect_config_error(R"({"tokens": [{"name": "a", "token": ")" + secret + R"(\x"}]})",
                      "line is not valid JSON: parse error at line 1, column 65: syntax error "
                      "while parsing value - invalid string: forbidden character after backslash");
  expect_config_error(R"({"tokens": [")" + secret + R"("]})",
                      "tokens[0]: expected an object, got a string");
  expect_config_error(R"({"tokens": ")" + secret + R"("})",
                      "tokens: expected an array, got a string");
  expect_config_error(R"(")" + secret + R"(")", "expected an object, got a string");
}

class ApiAccess : public ::testing::Test {
 protected:
  AccessControl access{parse_token_config(kTokenFile)};

  std::variant<Authorization, ApiError> authorize(const std::string& type,
                                                  const std::optional<std::string>& token,
                                                  const std::optional<std::string>& session = {}) {
    ParsedRequest request = request_of(kLines.at(type));
    request.token = token;
    return access.authorize(request, session);
  }
};

TEST_F(ApiAccess, OpenAccessMakesEveryoneAnOperator) {
  const AccessControl open = AccessControl::open_access();
  EXPECT_FALSE(open.requires_tokens());
  for (const auto& [type, line] : kLines) {
    const auto grant = open.authorize(request_of(line), std::nullopt);
    ASSERT_TRUE(std::holds_alternative<Authorization>(grant)) << type;
    EXPECT_EQ(std::get<Authorization>(grant).role, Role::operator_);
  }
}

TEST_F(ApiAccess, EveryRoleAgainstEveryRequest) {
  const std::map<Role, std::string> token_of = {{Role::viewer, "viewer-token-0001"},
                                                {Role::allocator, "allocator-token-01"},
                                                {Role::operator_, "operator-token-001"}};
  for (const auto& [type, line] : kLines) {
    const Role needed = required_role(request_of(line).request);
    for (const auto& [role, token] : token_of) {
      const auto grant = authorize(type, token);
      if (role_allows(role, needed)) {
        ASSERT_TRUE(std::holds_alternative<Authorization>(grant)) << type << " " << to_string(role);
        EXPECT_EQ(std::get<Authorization>(grant).role, role);
      } else {
        ASSERT_TRUE(std::holds_alternative<ApiError>(grant)) << type << " " << to_string(role);
        EXPECT_EQ(std::get<ApiError>(grant).code, ErrorCode::forbidden);
      }
    }
  }
}

TEST_F(ApiAccess, ForbiddenNamesTheRoles) {
  const ApiError error = std::get<ApiError>(authorize("set_goals", "viewer-token-0001"));
  EXPECT_EQ(error.code, ErrorCode::forbidden);
  EXPECT_EQ(error.field, "token");
  EXPECT_EQ(error.message, "token: role viewer may not set_goals (needs allocator)");
  EXPECT_EQ(error.id, RequestId(std::int64_t{1}));
}

TEST_F(ApiAccess, MissingOrUnknownTokenIsUnauthorized) {
  const ApiError missing = std::get<ApiError>(authorize("get_state", std::nullopt));
  EXPECT_EQ(missing.code, ErrorCode::unauthorized);
  EXPECT_EQ(missing.id, RequestId(std::int64_t{1}));
  const ApiError unknown = std::get<ApiError>(authorize("get_state", "operator-token-002"));
  EXPECT_EQ(unknown.code, ErrorCode::unauthorized);
  EXPECT_EQ(unknown.message, "token: not recognised");
  // A prefix of a valid token is not that token.
  EXPECT_EQ(std::get<ApiError>(authorize("get_state", "operator-token-00")).code,
            ErrorCode::unauthorized);
}

TEST_F(ApiAccess, SessionTokenAppliesUnlessTheRequestHasItsOwn) {
  const auto by_session = authorize("pause", std::nullopt, "operator-token-001");
  ASSERT_TRUE(std::holds_alternative<Authorization>(by_session));
  EXPECT_EQ(std::get<Authorization>(by_session).name, "ops");
  // The request's own token wins, even when it is weaker.
  EXPECT_EQ(std::get<ApiError>(authorize("pause", "viewer-token-0001", "operator-token-001")).code,
            ErrorCode::forbidden);
}

TEST_F(ApiAccess, FindsEntriesByExactToken) {
  EXPECT_EQ(access.find("missiond"), nullptr);  // names are not tokens
  ASSERT_NE(access.find("allocator-token-01"), nullptr);
  EXPECT_EQ(access.find("allocator-token-01")->name, "missiond");
  EXPECT_EQ(access.find(""), nullptr);
}

}  // namespace
}  // namespace lf::api
