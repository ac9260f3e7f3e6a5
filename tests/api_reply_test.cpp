// Reply and stream line builders: one line each, ids echoed exactly, error objects with their
// field, events and dropped notices; and the names of codes and streams both ways.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "fleet_api/api_messages.hpp"

namespace lf::api {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

TEST(ApiReply, OkReplyEchoesTheId) {
  EXPECT_EQ(ok_reply(RequestId(std::int64_t{7}), ordered_json{{"goals", ordered_json::array()}}),
            R"({"id":7,"ok":true,"result":{"goals":[]}})");
  EXPECT_EQ(ok_reply(RequestId(std::string("a\nb")), ordered_json::object()),
            R"({"id":"a\nb","ok":true,"result":{}})");
  const std::int64_t largest = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(
      json::parse(ok_reply(RequestId(largest), ordered_json::object()))["id"].get<std::int64_t>(),
      largest);
}

TEST(ApiReply, AcceptsAPlainJsonResult) {
  const json result = {{"b", 1}, {"a", 2}};
  EXPECT_EQ(ok_reply(RequestId(std::int64_t{1}), result),
            R"({"id":1,"ok":true,"result":{"a":2,"b":1}})");
}

TEST(ApiReply, ErrorReplyCarriesCodeMessageFieldAndId) {
  const ApiError error{ErrorCode::unknown_robot, "goals[0].robot: no robot \"cf09\" in the fleet",
                       RequestId(std::string("m-1")), "goals[0].robot"};
  EXPECT_EQ(
      error_reply(error),
      R"({"id":"m-1","ok":false,"error":{"code":"unknown_robot","message":"goals[0].robot: no robot \"cf09\" in the fleet","field":"goals[0].robot"}})");
  EXPECT_EQ(
      error_reply(RequestId(std::int64_t{3}), ErrorCode::conflict, "the planner is running"),
      R"({"id":3,"ok":false,"error":{"code":"conflict","message":"the planner is running"}})");
  EXPECT_EQ(error_reply(ApiError{ErrorCode::internal, "x", std::nullopt, {}}),
            R"({"id":null,"ok":false,"error":{"code":"internal","message":"x"}})");
}

TEST(ApiReply, LinesHaveNoNewlineEvenWithNewlinesOrBadUtf8Inside) {
  const std::string reply =
      error_reply(ApiError{ErrorCode::internal, "two\nlines \xff\xfe", std::nullopt, {}});
  EXPECT_EQ(reply.find('\n'), std::string::npos);
  const json parsed = json::parse(reply);  // valid UTF-8: bad bytes became U+FFFD
  EXPECT_EQ(parsed["error"]["message"], "two\nlines \xef\xbf\xbd\xef\xbf\xbd");
}

TEST(ApiReply, EventAndDroppedLines) {
  EXPECT_EQ(
      event_line(Stream::goal_events, 12, ordered_json{{"goal_id", 41}, {"to", "reached"}}),
      R"({"type":"event","stream":"goal_events","seq":12,"data":{"goal_id":41,"to":"reached"}})");
  EXPECT_EQ(dropped_line(Stream::server_events, 13, 40),
            R"({"type":"dropped","stream":"server_events","seq":13,"count":40})");
}

TEST(ApiReply, EveryErrorCodeHasAWireName) {
  const std::vector<std::pair<ErrorCode, std::string>> names = {
      {ErrorCode::invalid_argument, "invalid_argument"},
      {ErrorCode::unknown_robot, "unknown_robot"},
      {ErrorCode::unauthorized, "unauthorized"},
      {ErrorCode::forbidden, "forbidden"},
      {ErrorCode::rate_limited, "rate_limited"},
      {ErrorCode::conflict, "conflict"},
      {ErrorCode::not_found, "not_found"},
      {ErrorCode::too_large, "too_large"},
      {ErrorCode::internal, "internal"}};
  for (const auto& [code, name] : names) {
    EXPECT_EQ(to_string(code), name);
    EXPECT_EQ(parse_error_code(name), code);
  }
  EXPECT_FALSE(parse_error_code("bad_request"));
}

TEST(ApiStreams, NamesAndBackpressure) {
  for (const Stream stream : kAllStreams) EXPECT_EQ(parse_stream(to_string(stream)), stream);
  EXPECT_FALSE(parse_stream("telemetry"));
  EXPECT_EQ(backpressure_of(Stream::plans), Backpressure::keep_latest);
  EXPECT_EQ(backpressure_of(Stream::robot_states), Backpressure::keep_latest_per_robot);
  EXPECT_EQ(backpressure_of(Stream::goal_events), Backpressure::bounded_queue);
  EXPECT_EQ(backpressure_of(Stream::obstacle_changes), Backpressure::bounded_queue);
  EXPECT_EQ(backpressure_of(Stream::server_events), Backpressure::bounded_queue);
  EXPECT_TRUE(takes_rate(Stream::robot_states));
  EXPECT_FALSE(takes_rate(Stream::plans));
  EXPECT_TRUE(takes_robot_filter(Stream::goal_events));
  EXPECT_FALSE(takes_robot_filter(Stream::obstacle_changes));
}

TEST(ApiJsonValues, ShapesAsOnTheWire) {
  EXPECT_EQ(to_json(ObstacleShape(SphereShape{Eigen::Vector3d(1, 2, 3), 0.5})).dump(),
            R"({"type":"sphere","center":[1.0,2.0,3.0],"radius":0.5})");
  EXPECT_EQ(to_json(ObstacleShape(CylinderShape{Eigen::Vector2d(1, 2), 0.25, 0, 2})).dump(),
            R"({"type":"cylinder","center":[1.0,2.0],"radius":0.25,"z":[0.0,2.0]})");
  EXPECT_EQ(
      to_json(ObstacleShape(BoxShape{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)})).dump(),
      R"({"type":"box","min":[0.0,0.0,0.0],"max":[1.0,1.0,1.0]})");
}

}  // namespace
}  // namespace lf::api
