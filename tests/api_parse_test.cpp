// parse_request: the contents of valid requests of every type, round trips through to_line, and
// every kind of malformed line with its code, field, message and echoed id.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "fleet_api/api_messages.hpp"

namespace lf::api {
namespace {

using nlohmann::json;

ParsedRequest parsed(const std::string& line) {
  ParseResult result = parse_request(line);
  if (const auto* error = std::get_if<ApiError>(&result)) {
    ADD_FAILURE() << line << "\n-> " << error->message;
    return {};
  }
  return std::get<ParsedRequest>(std::move(result));
}

template <class Type>
Type parsed_as(const std::string& line) {
  const ParsedRequest request = parsed(line);
  const Type* typed = std::get_if<Type>(&request.request);
  if (typed == nullptr) {
    ADD_FAILURE() << line << "\n-> parsed as " << request_type(request.request);
    return {};
  }
  return *typed;
}

ApiError error_of(const std::string& line) {
  ParseResult result = parse_request(line);
  if (std::holds_alternative<ParsedRequest>(result)) {
    ADD_FAILURE() << line << "\n-> parsed, expected an error";
    return {};
  }
  return std::get<ApiError>(std::move(result));
}

// ---- Valid requests ----

TEST(ApiParse, HelloWithTokenAndClient) {
  const ParsedRequest request = parsed(
      R"({"type": "hello", "id": 1, "protocol": 1, "client": "lfctl 0.1.0", "token": "secret"})");
  EXPECT_EQ(request.id, RequestId(std::int64_t{1}));
  EXPECT_EQ(request.token, "secret");
  const auto& hello = std::get<HelloRequest>(request.request);
  EXPECT_EQ(hello.protocol, 1);
  EXPECT_EQ(hello.client, "lfctl 0.1.0");
}

TEST(ApiParse, SetGoals) {
  const auto request = parsed_as<SetGoalsRequest>(
      R"({"type": "set_goals", "id": "g", "goals": [{"robot": "cf01", "position": [5.5, 5.5, 1]},
          {"robot": "rm_01.b-2", "position": [-2, 4e0, 0]}]})");
  ASSERT_EQ(request.goals.size(), 2u);
  EXPECT_EQ(request.goals[0].robot, "cf01");
  EXPECT_EQ(request.goals[0].position, Eigen::Vector3d(5.5, 5.5, 1));
  EXPECT_EQ(request.goals[1].robot, "rm_01.b-2");
  EXPECT_EQ(request.goals[1].position, Eigen::Vector3d(-2, 4, 0));
}

TEST(ApiParse, CancelGoalsByRobotsOrByIds) {
  const auto by_robot = parsed_as<CancelGoalsRequest>(
      R"({"type": "cancel_goals", "id": 1, "robots": ["cf01", "cf02"]})");
  EXPECT_EQ(by_robot.robots, (std::vector<std::string>{"cf01", "cf02"}));
  EXPECT_TRUE(by_robot.goal_ids.empty());
  const auto by_id =
      parsed_as<CancelGoalsRequest>(R"({"type": "cancel_goals", "id": 1, "goal_ids": [41, 42]})");
  EXPECT_EQ(by_id.goal_ids, (std::vector<std::int64_t>{41, 42}));
  EXPECT_TRUE(by_id.robots.empty());
}

TEST(ApiParse, ReportObstaclesOfEveryShape) {
  const auto request = parsed_as<ReportObstaclesRequest>(R"({"type": "report_obstacles", "id": 1,
      "obstacles": [
        {"id": "person1", "shape": {"type": "cylinder", "center": [0.5, 3], "radius": 0.25,
                                    "z": [0, 2]}, "velocity": [0.8, 0, 0], "ttl_ms": 2000},
        {"id": "crate", "shape": {"type": "box", "min": [4, 0, 0], "max": [4.2, 2, 2]}},
        {"id": "flat", "shape": {"type": "box", "min": [1, 1, 1], "max": [1, 2, 1]}},
        {"id": "balloon", "shape": {"type": "sphere", "center": [3, 3, 1.5], "radius": 0.3},
         "velocity": [0, 0, 0.1]}]})");
  ASSERT_EQ(request.obstacles.size(), 4u);
  const ObstacleReport& person = request.obstacles[0];
  EXPECT_EQ(person.id, "person1");
  const auto& cylinder = std::get<CylinderShape>(person.shape);
  EXPECT_EQ(cylinder.center, Eigen::Vector2d(0.5, 3));
  EXPECT_EQ(cylinder.radius, 0.25);
  EXPECT_EQ(cylinder.z_min, 0);
  EXPECT_EQ(cylinder.z_max, 2);
  EXPECT_EQ(person.velocity, Eigen::Vector3d(0.8, 0, 0));
  EXPECT_EQ(person.ttl_ms, 2000);
  const auto& box = std::get<BoxShape>(request.obstacles[1].shape);
  EXPECT_EQ(box.min, Eigen::Vector3d(4, 0, 0));
  EXPECT_EQ(box.max, Eigen::Vector3d(4.2, 2, 2));
  EXPECT_FALSE(request.obstacles[1].velocity);
  EXPECT_FALSE(request.obstacles[1].ttl_ms);
  const auto& sphere = std::get<SphereShape>(request.obstacles[3].shape);
  EXPECT_EQ(sphere.center, Eigen::Vector3d(3, 3, 1.5));
  EXPECT_EQ(sphere.radius, 0.3);
}

TEST(ApiParse, RemoveObstacles) {
  const auto request =
      parsed_as<RemoveObstaclesRequest>(R"({"type": "remove_obstacles", "id": 1, "ids": ["a"]})");
  EXPECT_EQ(request.ids, std::vector<std::string>{"a"});
}

TEST(ApiParse, GetStateAndGetPlanWithAndWithoutRobots) {
  EXPECT_TRUE(parsed_as<GetStateRequest>(R"({"type": "get_state", "id": 1})").robots.empty());
  EXPECT_EQ(
      parsed_as<GetPlanRequest>(R"({"type": "get_plan", "id": 1, "robots": ["cf01"]})").robots,
      std::vector<std::string>{"cf01"});
}

TEST(ApiParse, GetMapSliceNeedsAFiniteHeight) {
  EXPECT_EQ(parsed_as<GetMapSliceRequest>(R"({"type": "get_map_slice", "id": 1, "z": -0.5})").z,
            -0.5);
  for (const char* line :
       {R"({"type": "get_map_slice", "id": 1})", R"({"type": "get_map_slice", "id": 1, "z": "1"})",
        R"({"type": "get_map_slice", "id": 1, "z": 1, "y": 2})"}) {
    const ParseResult result = parse_request(line);
    ASSERT_TRUE(std::holds_alternative<ApiError>(result)) << line;
    EXPECT_EQ(std::get<ApiError>(result).code, ErrorCode::invalid_argument) << line;
  }
}

TEST(ApiParse, SubscribeFillsTheDefaultStateRate) {
  const auto request = parsed_as<SubscribeRequest>(R"({"type": "subscribe", "id": 1, "streams": [
          {"stream": "robot_states"}, {"stream": "plans", "robots": ["cf01"]},
          {"stream": "server_events"}]})");
  ASSERT_EQ(request.streams.size(), 3u);
  EXPECT_EQ(request.streams[0].stream, Stream::robot_states);
  EXPECT_EQ(request.streams[0].rate_hz, kDefaultStateRateHz);
  EXPECT_EQ(request.streams[1].stream, Stream::plans);
  EXPECT_EQ(request.streams[1].robots, std::vector<std::string>{"cf01"});
  EXPECT_FALSE(request.streams[1].rate_hz);
  EXPECT_EQ(request.streams[2].stream, Stream::server_events);
}

TEST(ApiParse, Unsubscribe) {
  const auto request = parsed_as<UnsubscribeRequest>(
      R"({"type": "unsubscribe", "id": 1, "streams": ["plans", "goal_events"]})");
  EXPECT_EQ(request.streams, (std::vector<Stream>{Stream::plans, Stream::goal_events}));
}

TEST(ApiParse, GetHistoryWithDefaultsAndWithEverything) {
  const auto minimal = parsed_as<GetHistoryRequest>(R"({"type": "get_history", "id": 1,
                                                        "kind": "events"})");
  EXPECT_EQ(minimal.kind, HistoryKind::events);
  EXPECT_EQ(minimal.limit, kDefaultHistoryLimit);
  EXPECT_FALSE(minimal.from_ms);
  EXPECT_FALSE(minimal.cursor);
  const auto full = parsed_as<GetHistoryRequest>(R"({"type": "get_history", "id": 1,
      "kind": "telemetry", "robots": ["cf01"], "from_ms": 1767225000000, "to_ms": 1767225000000,
      "limit": 1000, "cursor": "t:1:cf01"})");
  EXPECT_EQ(full.kind, HistoryKind::telemetry);
  EXPECT_EQ(full.robots, std::vector<std::string>{"cf01"});
  EXPECT_EQ(full.from_ms, 1767225000000);
  EXPECT_EQ(full.to_ms, 1767225000000);
  EXPECT_EQ(full.limit, 1000);
  EXPECT_EQ(full.cursor, "t:1:cf01");
}

TEST(ApiParse, SetPlannerTakesAnySubset) {
  const auto rate =
      parsed_as<SetPlannerRequest>(R"({"type": "set_planner", "id": 1, "rate_hz": 5})");
  EXPECT_EQ(rate.rate_hz, 5.0);
  EXPECT_FALSE(rate.trigger);
  const auto all = parsed_as<SetPlannerRequest>(R"({"type": "set_planner", "id": 1,
      "rate_hz": 0.1, "trigger": "event", "goal_mode": "synchronous", "time_limit_ms": 0})");
  EXPECT_EQ(all.trigger, PlannerTrigger::event);
  EXPECT_EQ(all.goal_mode, GoalMode::synchronous);
  EXPECT_EQ(all.time_limit_ms, 0);
  EXPECT_FALSE(all.commit_ahead_s);
  const auto loop = parsed_as<SetPlannerRequest>(R"({"type": "set_planner", "id": 1,
      "commit_ahead_s": 0.5, "robot_margin": 0})");
  EXPECT_EQ(loop.commit_ahead_s, 0.5);
  EXPECT_EQ(loop.robot_margin, 0.0);
  EXPECT_FALSE(loop.rate_hz);
  const auto one_shot =
      parsed_as<SetPlannerRequest>(R"({"type": "set_planner", "id": 1, "trigger": "one_shot"})");
  EXPECT_EQ(one_shot.trigger, PlannerTrigger::one_shot);
}

TEST(ApiParse, PauseResumeAndEmergencyStop) {
  parsed_as<PauseRequest>(R"({"type": "pause", "id": 1})");
  parsed_as<ResumeRequest>(R"({"type": "resume", "id": 1})");
  EXPECT_EQ(parsed_as<EmergencyStopRequest>(R"({"type": "emergency_stop", "id": 1})").mode,
            StopMode::hold);
  EXPECT_EQ(
      parsed_as<EmergencyStopRequest>(R"({"type": "emergency_stop", "id": 1, "mode": "land"})")
          .mode,
      StopMode::land);
}

TEST(ApiParse, IdsAreEchoedExactly) {
  EXPECT_EQ(parsed(R"({"type": "pause", "id": -7})").id, RequestId(std::int64_t{-7}));
  EXPECT_EQ(parsed(R"({"type": "pause", "id": 9223372036854775807})").id,
            RequestId(std::numeric_limits<std::int64_t>::max()));
  EXPECT_EQ(parsed(R"({"type": "pause", "id": -9223372036854775808})").id,
            RequestId(std::numeric_limits<std::int64_t>::min()));
  EXPECT_EQ(parsed(R"({"type": "pause", "id": "x\n\u00fc \"q\""})").id,
            RequestId(std::string("x\n\xc3\xbc \"q\"")));
  EXPECT_EQ(parsed(R"({"type": "pause", "id": ")" + std::string(128, 'a') + R"("})").id,
            RequestId(std::string(128, 'a')));
}

TEST(ApiParse, TheLongestListsAndIdsStillParse) {
  std::string goals;
  for (int i = 0; i < 10000; ++i) {
    if (i > 0) goals += ",";
    goals += R"({"robot": "r)" + std::to_string(i) + R"(", "position": [1, 2, 3]})";
  }
  const auto request =
      parsed_as<SetGoalsRequest>(R"({"type": "set_goals", "id": 1, "goals": [)" + goals + "]}");
  EXPECT_EQ(request.goals.size(), 10000u);
  const std::string longest(32, 'r');
  EXPECT_EQ(parsed_as<GetStateRequest>(R"({"type": "get_state", "id": 1, "robots": [")" + longest +
                                       R"("]})")
                .robots[0],
            longest);
}

// Every request type, written back with to_line and read again, is the same request.
TEST(ApiParse, EveryRequestTypeSurvivesARoundTrip) {
  const std::vector<std::string> lines = {
      R"({"type": "hello", "id": 1, "protocol": 1, "client": "c", "token": "t"})",
      R"({"type": "set_goals", "id": "two", "goals": [{"robot": "a", "position": [0.1, 1e-300, 3]}]})",
      R"({"type": "cancel_goals", "id": 3, "robots": ["a"]})",
      R"({"type": "cancel_goals", "id": 3, "goal_ids": [9223372036854775807]})",
      R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "s", "shape": {"type": "sphere", "center": [1, 2, 3], "radius": 0.1}, "velocity": [1, 2, 3], "ttl_ms": 1}, {"id": "c", "shape": {"type": "cylinder", "center": [1, 2], "radius": 1, "z": [0, 1]}}, {"id": "b", "shape": {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]}}]})",
      R"({"type": "remove_obstacles", "id": 5, "ids": ["s", "c"]})",
      R"({"type": "get_state", "id": 6, "robots": ["a"]})",
      R"({"type": "get_plan", "id": 7})",
      R"({"type": "get_map_slice", "id": 7, "z": 1.25})",
      R"({"type": "subscribe", "id": 8, "streams": [{"stream": "robot_states", "rate_hz": 0.1, "robots": ["a"]}, {"stream": "goal_events", "robots": ["a"]}, {"stream": "obstacle_changes"}]})",
      R"({"type": "unsubscribe", "id": 9, "streams": ["robot_states"]})",
      R"({"type": "get_history", "id": 10, "kind": "plans", "from_ms": 0, "to_ms": 5, "limit": 3, "cursor": "x"})",
      R"({"type": "set_planner", "id": 11, "rate_hz": 2.5, "trigger": "periodic", "goal_mode": "asynchronous", "time_limit_ms": 60000, "commit_ahead_s": 0.2, "robot_margin": 0.05})",
      R"({"type": "pause", "id": 12})",
      R"({"type": "resume", "id": 13})",
      R"({"type": "emergency_stop", "id": 14, "mode": "land"})",
  };
  std::set<std::string> types;
  for (const std::string& line : lines) {
    const ParsedRequest request = parsed(line);
    const std::string written = to_line(request);
    EXPECT_EQ(written.find('\n'), std::string::npos);
    EXPECT_EQ(parsed(written), request) << line << "\n-> " << written;
    types.insert(std::string(request_type(request.request)));
  }
  EXPECT_EQ(types.size(), request_types().size());
}

// ---- Malformed lines ----

struct Malformed {
  const char* what;
  std::string line;
  ErrorCode code;
  std::string field;
  std::string message;  // the whole message, or its start when it ends with "..."
  json id;              // null when the id cannot be read
};

void PrintTo(const Malformed& c, std::ostream* os) {
  *os << c.what;
}

class ApiParseMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(ApiParseMalformed, GivesItsCodeFieldMessageAndId) {
  const Malformed& c = GetParam();
  const ApiError error = error_of(c.line);
  EXPECT_EQ(error.code, c.code) << to_string(error.code) << ": " << error.message;
  EXPECT_EQ(error.field, c.field) << error.message;
  if (c.message.ends_with("...")) {
    EXPECT_TRUE(error.message.starts_with(c.message.substr(0, c.message.size() - 3)))
        << error.message;
  } else {
    EXPECT_EQ(error.message, c.message);
  }
  if (!c.field.empty()) {
    EXPECT_TRUE(error.message.starts_with(c.field + ": ")) << error.message;
  }
  const json reply = json::parse(error_reply(error));
  EXPECT_EQ(reply["id"], c.id);
  EXPECT_EQ(reply["ok"], false);
  EXPECT_EQ(reply["error"]["code"], to_string(c.code));
}

const ErrorCode kInvalid = ErrorCode::invalid_argument;
const ErrorCode kTooLarge = ErrorCode::too_large;

std::string many_goals(int count) {
  std::string goals;
  for (int i = 0; i < count; ++i) {
    if (i > 0) goals += ",";
    goals += R"({"robot": "r)" + std::to_string(i) + R"(", "position": [1, 2, 3]})";
  }
  return R"({"type": "set_goals", "id": 5, "goals": [)" + goals + "]}";
}

std::string deep_line(int depth) {
  return R"({"type": "get_state", "id": 1, "robots": )" + std::string(depth, '[') +
         std::string(depth, ']') + "}";
}

const Malformed kSyntaxCases[] = {
    {"bad JSON", R"({"type": "get_state", "id": 1,)", kInvalid, "", "line is not valid JSON: ...",
     nullptr},
    {"empty line", "", kInvalid, "", "line is not valid JSON: ...", nullptr},
    {"trailing garbage", R"({"type": "pause", "id": 1} x)", kInvalid, "",
     "line is not valid JSON: ...", nullptr},
    {"invalid UTF-8", "{\"type\": \"pause\", \"id\": \"\xff\"}", kInvalid, "",
     "line is not valid JSON: ...", nullptr},
    {"not an object", "[1, 2]", kInvalid, "", "line is not a JSON object (got an array)", nullptr},
    {"a string", R"("hello")", kInvalid, "", R"(line is not a JSON object (got string "hello"))",
     nullptr},
    {"duplicate key", R"({"type": "pause", "id": 1, "id": 2})", kInvalid, "id", "id: duplicate key",
     nullptr},
    {"nested duplicate key",
     R"({"type": "report_obstacles", "id": 1, "obstacles": [{"id": "a", "shape": {"type": "sphere", "radius": 1, "radius": 2}}]})",
     kInvalid, "obstacles[0].shape.radius", "obstacles[0].shape.radius: duplicate key", nullptr},
    {"too deep", deep_line(40), kInvalid,
     "robots[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]["
     "0][0][0]",
     "robots[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]["
     "0][0][0]: nested deeper than 32 levels",
     nullptr},
};

const Malformed kEnvelopeCases[] = {
    {"missing id", R"({"type": "pause"})", kInvalid, "id", "id: missing required field", nullptr},
    {"float id", R"({"type": "pause", "id": 1.0})", kInvalid, "id",
     "id: expected a string of 1 to 128 bytes or a 64-bit integer, got 1.0", nullptr},
    {"bool id", R"({"type": "pause", "id": true})", kInvalid, "id", "id: expected ...", nullptr},
    {"null id", R"({"type": "pause", "id": null})", kInvalid, "id", "id: expected ...", nullptr},
    {"empty id", R"({"type": "pause", "id": ""})", kInvalid, "id", "id: expected ...", nullptr},
    {"long id", R"({"type": "pause", "id": ")" + std::string(129, 'a') + R"("})", kInvalid, "id",
     "id: expected ...", nullptr},
    {"id beyond int64", R"({"type": "pause", "id": 9223372036854775808})", kInvalid, "id",
     "id: expected ...", nullptr},
    {"missing type", R"({"id": "abc"})", kInvalid, "type",
     "type: missing required field (expected one of hello, set_goals, cancel_goals, "
     "report_obstacles, remove_obstacles, get_state, get_plan, get_map_slice, subscribe, "
     "unsubscribe, "
     "get_history, set_planner, pause, resume, emergency_stop)",
     "abc"},
    {"unknown type", R"({"type": "fly", "id": 3})", kInvalid, "type",
     "type: unknown request type \"fly\" (expected one of hello, set_goals, ...", 3},
    {"type not a string", R"({"type": 5, "id": 3})", kInvalid, "type",
     "type: expected a string, got 5", 3},
    {"token not a string", R"({"type": "pause", "id": 3, "token": 12345})", kInvalid, "token",
     "token: expected a string", 3},
    {"token too long", R"({"type": "pause", "id": 3, "token": ")" + std::string(257, 't') + R"("})",
     kInvalid, "token", "token: expected 1 to 256 bytes, got 257", 3},
    {"unknown top-level field", R"({"type": "pause", "id": 3, "force": true})", kInvalid, "force",
     "force: unknown field (expected type, id, token)", 3},
    {"protocol mismatch", R"({"type": "hello", "id": 3, "protocol": 2})", kInvalid, "protocol",
     "protocol: unsupported version 2 (this server speaks 1)", 3},
    {"protocol missing", R"({"type": "hello", "id": 3})", kInvalid, "protocol",
     "protocol: missing required field", 3},
    {"client too long",
     R"({"type": "hello", "id": 3, "protocol": 1, "client": ")" + std::string(65, 'c') + R"("})",
     kInvalid, "client", "client: expected 1 to 64 bytes, got 65", 3},
};

const Malformed kNumberCases[] = {
    {"string in a position",
     R"({"type": "set_goals", "id": 2, "goals": [{"robot": "a", "position": [1, 2, 3]}, {"robot": "b", "position": [0.5, "x", 1]}]})",
     kInvalid, "goals[1].position[1]",
     R"(goals[1].position[1]: expected a finite number, got string "x")", 2},
    {"overflowing number",
     R"({"type": "set_goals", "id": "m", "goals": [{"robot": "a", "position": [1e999, 5, 1]}]})",
     kInvalid, "goals[0].position[0]",
     "goals[0].position[0]: expected a finite number, got 1e999 (too large for a double)", "m"},
    {"overflowing number before the id",
     R"({"type": "set_goals", "goals": [{"robot": "a", "position": [1, -1e999, 1]}], "id": 7})",
     kInvalid, "goals[0].position[1]",
     "goals[0].position[1]: expected a finite number, got -1e999 (too large for a double)", 7},
    {"overflowing id", R"({"type": "pause", "id": 1e999})", kInvalid, "id",
     "id: expected a finite number, got 1e999 (too large for a double)", nullptr},
    {"null in a position",
     R"({"type": "set_goals", "id": 2, "goals": [{"robot": "a", "position": [1, null, 1]}]})",
     kInvalid, "goals[0].position[1]", "goals[0].position[1]: expected a finite number, got null",
     2},
    {"bool as a number",
     R"({"type": "set_goals", "id": 2, "goals": [{"robot": "a", "position": [true, 1, 1]}]})",
     kInvalid, "goals[0].position[0]", "goals[0].position[0]: expected a finite number, got true",
     2},
    {"short position",
     R"({"type": "set_goals", "id": 2, "goals": [{"robot": "a", "position": [1, 1]}]})", kInvalid,
     "goals[0].position", "goals[0].position: expected an array of 3 numbers, got 2 entries", 2},
    {"position not an array",
     R"({"type": "set_goals", "id": 2, "goals": [{"robot": "a", "position": {"x": 1}}]})", kInvalid,
     "goals[0].position", "goals[0].position: expected an array of 3 numbers, got an object", 2},
    {"negative radius",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "p", "shape": {"type": "sphere", "center": [1, 2, 1], "radius": -0.3}}]})",
     kInvalid, "obstacles[0].shape.radius", "obstacles[0].shape.radius: must be positive, got -0.3",
     4},
    {"zero cylinder radius",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "p", "shape": {"type": "cylinder", "center": [1, 2], "radius": 0, "z": [0, 1]}}]})",
     kInvalid, "obstacles[0].shape.radius", "obstacles[0].shape.radius: must be positive, got 0",
     4},
    {"cylinder z reversed",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "p", "shape": {"type": "cylinder", "center": [1, 2], "radius": 1, "z": [2, 1]}}]})",
     kInvalid, "obstacles[0].shape.z[1]", "obstacles[0].shape.z[1]: must not be less than z[0]", 4},
    {"box min above max",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "b", "shape": {"type": "box", "min": [0, 0, 3], "max": [1, 1, 2]}}]})",
     kInvalid, "obstacles[0].shape.max[2]",
     "obstacles[0].shape.max[2]: must not be less than min[2]", 4},
    {"ttl as a float",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "b", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}, "ttl_ms": 2.0}]})",
     kInvalid, "obstacles[0].ttl_ms", "obstacles[0].ttl_ms: expected an integer, got 2.0", 4},
    {"ttl zero",
     R"({"type": "report_obstacles", "id": 4, "obstacles": [{"id": "b", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}, "ttl_ms": 0}]})",
     kInvalid, "obstacles[0].ttl_ms", "obstacles[0].ttl_ms: must be in [1, 86400000], got 0", 4},
    {"state rate too high",
     R"({"type": "subscribe", "id": 6, "streams": [{"stream": "robot_states", "rate_hz": 1000}]})",
     kInvalid, "streams[0].rate_hz", "streams[0].rate_hz: must be in [0.1, 100.0], got 1000", 6},
    {"planner rate zero", R"({"type": "set_planner", "id": 7, "rate_hz": 0})", kInvalid, "rate_hz",
     "rate_hz: must be in [0.1, 50.0], got 0", 7},
    {"planner time limit too long", R"({"type": "set_planner", "id": 7, "time_limit_ms": 60001})",
     kInvalid, "time_limit_ms", "time_limit_ms: must be in [0, 60000], got 60001", 7},
    {"history limit too large",
     R"({"type": "get_history", "id": 9, "kind": "events", "limit": 1001})", kInvalid, "limit",
     "limit: must be in [1, 1000], got 1001", 9},
    {"negative time", R"({"type": "get_history", "id": 9, "kind": "events", "from_ms": -1})",
     kInvalid, "from_ms", "from_ms: must be in [0, 9223372036854775807], got -1", 9},
    {"to before from",
     R"({"type": "get_history", "id": 9, "kind": "goals", "from_ms": 5, "to_ms": 4})", kInvalid,
     "to_ms", "to_ms: must not be less than from_ms", 9},
    {"goal id zero", R"({"type": "cancel_goals", "id": 8, "goal_ids": [0]})", kInvalid,
     "goal_ids[0]", "goal_ids[0]: must be in [1, 9223372036854775807], got 0", 8},
};

const Malformed kStructureCases[] = {
    {"oversized list", many_goals(10001), kTooLarge, "goals",
     "goals: at most 10000 entries, got 10001", 5},
    {"empty list", R"({"type": "remove_obstacles", "id": 5, "ids": []})", kInvalid, "ids",
     "ids: expected at least one entry, got an empty array", 5},
    {"list not an array", R"({"type": "remove_obstacles", "id": 5, "ids": "a"})", kInvalid, "ids",
     R"(ids: expected an array, got string "a")", 5},
    {"robot id with a space", R"({"type": "get_state", "id": 6, "robots": ["cf 01"]})", kInvalid,
     "robots[0]",
     R"(robots[0]: expected a robot id (1 to 32 characters of A-Z a-z 0-9 _ . -), got string "cf 01")",
     6},
    {"robot id too long",
     R"({"type": "get_state", "id": 6, "robots": [")" + std::string(33, 'r') + R"("]})", kInvalid,
     "robots[0]", "robots[0]: expected a robot id ...", 6},
    {"empty robot id", R"({"type": "get_plan", "id": 6, "robots": [""]})", kInvalid, "robots[0]",
     "robots[0]: expected a robot id ...", 6},
    {"robot id not a string",
     R"({"type": "set_goals", "id": 6, "goals": [{"robot": 17, "position": [1, 2, 3]}]})", kInvalid,
     "goals[0].robot",
     "goals[0].robot: expected a robot id (1 to 32 characters of A-Z "
     "a-z 0-9 _ . -), got 17",
     6},
    {"repeated robot",
     R"({"type": "set_goals", "id": 6, "goals": [{"robot": "a", "position": [1, 2, 3]}, {"robot": "a", "position": [1, 2, 3]}]})",
     kInvalid, "goals[1].robot", R"(goals[1].robot: "a" is already named by goals[0])", 6},
    {"missing position", R"({"type": "set_goals", "id": 6, "goals": [{"robot": "a"}]})", kInvalid,
     "goals[0].position", "goals[0].position: missing required field", 6},
    {"unknown field in a goal",
     R"({"type": "set_goals", "id": 6, "goals": [{"robot": "a", "position": [1, 2, 3], "yaw": 0}]})",
     kInvalid, "goals[0].yaw", "goals[0].yaw: unknown field (expected robot, position)", 6},
    {"unknown field in a shape",
     R"({"type": "report_obstacles", "id": 6, "obstacles": [{"id": "s", "shape": {"type": "sphere", "center": [1, 2, 3], "radius": 1, "colour": "red"}}]})",
     kInvalid, "obstacles[0].shape.colour",
     "obstacles[0].shape.colour: unknown field (expected type, center, radius)", 6},
    {"a field of another shape",
     R"({"type": "report_obstacles", "id": 6, "obstacles": [{"id": "s", "shape": {"type": "sphere", "center": [1, 2, 3], "radius": 1, "z": [0, 1]}}]})",
     kInvalid, "obstacles[0].shape.z",
     "obstacles[0].shape.z: unknown field (expected type, center, radius)", 6},
    {"unknown shape",
     R"({"type": "report_obstacles", "id": 6, "obstacles": [{"id": "s", "shape": {"type": "cone"}}]})",
     kInvalid, "obstacles[0].shape.type",
     R"(obstacles[0].shape.type: expected sphere, cylinder or box, got string "cone")", 6},
    {"moving box",
     R"({"type": "report_obstacles", "id": 6, "obstacles": [{"id": "b", "shape": {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]}, "velocity": [1, 0, 0]}]})",
     kInvalid, "obstacles[0].velocity",
     "obstacles[0].velocity: a box cannot move (moving obstacles are spheres or cylinders)", 6},
    {"repeated obstacle id",
     R"({"type": "report_obstacles", "id": 6, "obstacles": [{"id": "s", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}, {"id": "s", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}]})",
     kInvalid, "obstacles[1].id", R"(obstacles[1].id: "s" is already named by obstacles[0])", 6},
    {"obstacle id too long",
     R"({"type": "remove_obstacles", "id": 6, "ids": [")" + std::string(65, 'o') + R"("]})",
     kInvalid, "ids[0]", "ids[0]: expected an id (1 to 64 characters of A-Z a-z 0-9 _ . -), ...",
     6},
    {"cancel with neither list", R"({"type": "cancel_goals", "id": 8})", kInvalid, "robots",
     "robots: missing required field (give robots or goal_ids)", 8},
    {"cancel with both lists",
     R"({"type": "cancel_goals", "id": 8, "robots": ["a"], "goal_ids": [1]})", kInvalid, "goal_ids",
     "goal_ids: give robots or goal_ids, not both", 8},
    {"repeated goal id", R"({"type": "cancel_goals", "id": 8, "goal_ids": [4, 4]})", kInvalid,
     "goal_ids[1]", "goal_ids[1]: 4 is already named by goal_ids[0]", 8},
    {"stream option it does not take",
     R"({"type": "subscribe", "id": 6, "streams": [{"stream": "server_events", "robots": ["a"]}]})",
     kInvalid, "streams[0].robots", "streams[0].robots: unknown field (expected stream)", 6},
    {"repeated stream",
     R"({"type": "subscribe", "id": 6, "streams": [{"stream": "plans"}, {"stream": "plans"}]})",
     kInvalid, "streams[1].stream", R"(streams[1].stream: "plans" is already named by streams[0])",
     6},
    {"unknown stream", R"({"type": "unsubscribe", "id": 6, "streams": ["logs"]})", kInvalid,
     "streams[0]",
     R"(streams[0]: expected plans, robot_states, goal_events, obstacle_changes or server_events, got string "logs")",
     6},
    {"subscription not an object", R"({"type": "subscribe", "id": 6, "streams": ["plans"]})",
     kInvalid, "streams[0]", R"(streams[0]: expected an object, got string "plans")", 6},
    {"unknown history kind", R"({"type": "get_history", "id": 9, "kind": "logs"})", kInvalid,
     "kind", R"(kind: expected goals, plans, events or telemetry, got string "logs")", 9},
    {"long cursor",
     R"({"type": "get_history", "id": 9, "kind": "goals", "cursor": ")" + std::string(257, 'c') +
         R"("})",
     kInvalid, "cursor", "cursor: expected 1 to 256 bytes, got 257", 9},
    {"empty set_planner", R"({"type": "set_planner", "id": 7})", kInvalid, "rate_hz",
     "rate_hz: missing required field (give at least one of rate_hz, trigger, goal_mode, "
     "time_limit_ms, commit_ahead_s, robot_margin)",
     7},
    // The reflex between replans is gone (issue 26): a client still switching it is told so.
    {"evasion, removed", R"({"type": "set_planner", "id": 7, "evasion": false, "rate_hz": 5})",
     kInvalid, "evasion",
     "evasion: unknown field (expected type, id, token, rate_hz, trigger, goal_mode, "
     "time_limit_ms, commit_ahead_s, robot_margin)",
     7},
    {"commit ahead too long", R"({"type": "set_planner", "id": 7, "commit_ahead_s": 3})", kInvalid,
     "commit_ahead_s", "commit_ahead_s: must be in [0.0, 2.0], got 3", 7},
    {"negative robot margin", R"({"type": "set_planner", "id": 7, "robot_margin": -0.1})", kInvalid,
     "robot_margin", "robot_margin: must be in [0.0, 1.0], got -0.1", 7},
    {"unknown trigger", R"({"type": "set_planner", "id": 7, "trigger": "sometimes"})", kInvalid,
     "trigger", R"(trigger: expected periodic, event or one_shot, got string "sometimes")", 7},
    {"fields on pause", R"({"type": "pause", "id": 7, "mode": "hold"})", kInvalid, "mode",
     "mode: unknown field (expected type, id, token)", 7},
    {"unknown stop mode", R"({"type": "emergency_stop", "id": 7, "mode": "crash"})", kInvalid,
     "mode", R"(mode: expected hold or land, got string "crash")", 7},
};

INSTANTIATE_TEST_SUITE_P(Syntax, ApiParseMalformed, ::testing::ValuesIn(kSyntaxCases));
INSTANTIATE_TEST_SUITE_P(Envelope, ApiParseMalformed, ::testing::ValuesIn(kEnvelopeCases));
INSTANTIATE_TEST_SUITE_P(Numbers, ApiParseMalformed, ::testing::ValuesIn(kNumberCases));
INSTANTIATE_TEST_SUITE_P(Structure, ApiParseMalformed, ::testing::ValuesIn(kStructureCases));

TEST(ApiParse, LongStringsAreCutInMessagesWithoutBreakingUtf8) {
  std::string robot;
  for (int i = 0; i < 30; ++i) robot += "\xc3\xbc";  // u-umlaut, two bytes each
  const ApiError error =
      error_of(R"({"type": "get_state", "id": 1, "robots": [")" + robot + R"("]})");
  EXPECT_LT(error.message.size(), 200u);
  EXPECT_TRUE(error.message.ends_with("\"...")) << error.message;
  json reply;
  EXPECT_NO_THROW(reply = json::parse(error_reply(error)));  // valid UTF-8 throughout
  EXPECT_EQ(reply["error"]["message"], error.message);
}

TEST(ApiParse, TokensAreNeverEchoed) {
  const std::string secret(300, 's');
  const ApiError error = error_of(R"({"type": "pause", "id": 1, "token": ")" + secret + R"("})");
  EXPECT_EQ(error.message.find("sss"), std::string::npos);
}

// nlohmann's syntax errors quote the token being read ("last read: '...'"): issue 25, part 2.
TEST(ApiParse, SyntaxErrorsNameThePositionButQuoteNoInput) {
  const std::string secret = "bar-operator-3a7c9e1b5d2f4a80";
  const ApiError unterminated = error_of(R"({"type":"get_state","id":1,"token":")" + secret);
  EXPECT_EQ(unterminated.message,
            "line is not valid JSON: parse error at line 1, column 66: syntax error while parsing "
            "value - invalid string: missing closing quote");
  const std::string start = R"({"type": "pause", "id": 1, "token": )";
  const std::vector<std::string> lines = {
      start + "\"" + secret + "\x01\"}",                        // a control character
      start + "\"" + secret + "\xff\"}",                        // not UTF-8
      start + "\"" + secret + "\\q\"}",                         // a bad escape
      start + secret + "}",                                     // not a string
      R"({"type": "pause", "id": 1, ")" + secret + R"(" 1})"};  // a key without its colon
  for (const std::string& line : lines) {
    const ApiError error = error_of(line);
    EXPECT_TRUE(error.message.starts_with("line is not valid JSON: parse error at line 1, column "))
        << error.message;
    EXPECT_EQ(error.message.find("bar-operator"), std::string::npos) << error.message;
    EXPECT_EQ(error.message.find("last read"), std::string::npos) << error.message;
  }
}

}  // namespace
}  // namespace lf::api
