// docs/api.md against lf_api_messages: every example line of its jsonl blocks is checked, so the
// documentation cannot drift from the parser (see the rules at the top of docs/api.md).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fleet_api/api_messages.hpp"

namespace lf::api {
namespace {

using nlohmann::json;

struct ExampleLine {
  std::string text;
  int line_number = 0;  // in docs/api.md
  int block = 0;        // index of its jsonl block
};

std::vector<ExampleLine> read_example_lines() {
  std::ifstream file(std::string(LF_SOURCE_DIR) + "/docs/api.md");
  EXPECT_TRUE(file.is_open()) << "cannot open docs/api.md";
  std::vector<ExampleLine> lines;
  std::string text;
  bool in_block = false;
  int number = 0;
  int block = 0;
  while (std::getline(file, text)) {
    ++number;
    if (!in_block && text == "```jsonl") {
      in_block = true;
      ++block;
    } else if (in_block && text == "```") {
      in_block = false;
    } else if (in_block && !text.empty()) {
      lines.push_back({text, number, block});
    }
  }
  EXPECT_FALSE(in_block) << "docs/api.md ends inside a jsonl block";
  return lines;
}

enum class LineKind { request, reply, stream };

// Replies have "ok"; stream lines are "event" or "dropped"; everything else is a request (also
// the malformed ones, which may not even be JSON).
LineKind kind_of(const std::string& text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_object() && message.contains("ok")) return LineKind::reply;
  if (message.is_object() &&
      (message.value("type", "") == "event" || message.value("type", "") == "dropped")) {
    return LineKind::stream;
  }
  return LineKind::request;
}

std::string where(const ExampleLine& line) {
  return std::string("docs/api.md:").append(std::to_string(line.line_number));
}

json id_json(const std::optional<RequestId>& id) {
  return id ? json::parse(to_json(*id).dump()) : json(nullptr);
}

void check_reply_shape(const json& reply, const ExampleLine& line) {
  ASSERT_TRUE(reply.contains("id")) << where(line);
  ASSERT_TRUE(reply["ok"].is_boolean()) << where(line);
  if (reply["ok"].get<bool>()) {
    EXPECT_EQ(reply.size(), 3u) << where(line) << ": expected id, ok, result";
    EXPECT_TRUE(reply["result"].is_object()) << where(line);
    return;
  }
  EXPECT_EQ(reply.size(), 3u) << where(line) << ": expected id, ok, error";
  const json& error = reply["error"];
  ASSERT_TRUE(error.is_object()) << where(line);
  ASSERT_TRUE(error["code"].is_string()) << where(line);
  EXPECT_TRUE(parse_error_code(error["code"].get<std::string>())) << where(line);
  EXPECT_TRUE(error["message"].is_string()) << where(line);
  for (const auto& [key, unused] : error.items()) {
    EXPECT_TRUE(key == "code" || key == "message" || key == "field") << where(line) << ": " << key;
  }
  if (error.contains("field")) {
    EXPECT_TRUE(
        error["message"].get<std::string>().starts_with(error["field"].get<std::string>() + ": "))
        << where(line) << ": the message must start with the field";
  }
}

// The parser must give exactly the documented error.
void check_parser_error(const ParseResult& parsed, const json& reply, const ExampleLine& line) {
  const ApiError* error = std::get_if<ApiError>(&parsed);
  ASSERT_NE(error, nullptr) << where(line) << ": the request parses, but the reply is an error";
  EXPECT_EQ(json::parse(error_reply(*error)), reply) << where(line);
}

// The request must parse, and survive a round trip through to_line.
void check_parses(const ParseResult& parsed, const json& reply, const ExampleLine& request) {
  const ParsedRequest* ok = std::get_if<ParsedRequest>(&parsed);
  ASSERT_NE(ok, nullptr) << where(request) << ": " << std::get<ApiError>(parsed).message;
  EXPECT_EQ(id_json(ok->id), reply["id"]) << where(request) << ": the reply must echo the id";
  const ParseResult again = parse_request(to_line(*ok));
  ASSERT_TRUE(std::holds_alternative<ParsedRequest>(again)) << where(request);
  EXPECT_EQ(std::get<ParsedRequest>(again), *ok) << where(request) << ": round trip";
}

void check_exchange(const ExampleLine& request, const ExampleLine& reply_line) {
  const json reply = json::parse(reply_line.text);
  check_reply_shape(reply, reply_line);
  const ParseResult parsed = parse_request(request.text);
  const bool parser_error =
      !reply["ok"].get<bool>() &&
      (reply["error"]["code"] == "invalid_argument" || reply["error"]["code"] == "too_large");
  if (parser_error) {
    check_parser_error(parsed, reply, request);
  } else {
    check_parses(parsed, reply, request);
  }
}

void check_stream_line(const ExampleLine& line, std::map<std::string, std::uint64_t>& last_seq) {
  const json message = json::parse(line.text);
  const std::optional<Stream> stream = parse_stream(message.value("stream", ""));
  ASSERT_TRUE(stream) << where(line) << ": unknown stream";
  ASSERT_TRUE(message["seq"].is_number_unsigned()) << where(line);
  const auto seq = message["seq"].get<std::uint64_t>();
  EXPECT_EQ(seq, last_seq[message["stream"]] + 1) << where(line) << ": seq must count from 1";
  last_seq[message["stream"]] = seq;
  const std::string built =
      message["type"] == "event"
          ? event_line(*stream, seq, nlohmann::ordered_json::parse(message["data"].dump()))
          : dropped_line(*stream, seq, message["count"].get<std::uint64_t>());
  EXPECT_EQ(json::parse(built), message) << where(line);
  if (message["type"] == "event") {
    EXPECT_TRUE(message["data"].is_object()) << where(line);
  }
}

TEST(ApiDocs, EveryExampleLineHoldsAndRepliesEchoTheirRequest) {
  const std::vector<ExampleLine> lines = read_example_lines();
  ASSERT_GT(lines.size(), 50u);
  const ExampleLine* request = nullptr;
  std::map<std::string, std::uint64_t> last_seq;
  int block = 0;
  for (const ExampleLine& line : lines) {
    if (line.block != block) {
      block = line.block;
      request = nullptr;
      last_seq.clear();
    }
    switch (kind_of(line.text)) {
      case LineKind::request:
        request = &line;
        break;
      case LineKind::reply:
        ASSERT_NE(request, nullptr) << where(line) << ": a reply must follow its request";
        check_exchange(*request, line);
        break;
      case LineKind::stream:
        check_stream_line(line, last_seq);
        break;
    }
  }
}

TEST(ApiDocs, EveryRequestTypeHasAnExampleThatParses) {
  std::set<std::string> documented;
  for (const ExampleLine& line : read_example_lines()) {
    const ParseResult parsed = parse_request(line.text);
    if (const auto* ok = std::get_if<ParsedRequest>(&parsed)) {
      documented.insert(std::string(request_type(ok->request)));
    }
  }
  for (const std::string_view type : request_types()) {
    EXPECT_TRUE(documented.contains(std::string(type))) << type << " has no valid example";
  }
}

TEST(ApiDocs, EveryStreamHasAnEventExample) {
  std::set<std::string> documented;
  for (const ExampleLine& line : read_example_lines()) {
    if (kind_of(line.text) != LineKind::stream) continue;
    const json message = json::parse(line.text);
    if (message["type"] == "event") documented.insert(message["stream"].get<std::string>());
  }
  for (const Stream stream : kAllStreams) {
    EXPECT_TRUE(documented.contains(std::string(to_string(stream)))) << to_string(stream);
  }
}

TEST(ApiDocs, EveryErrorCodeAndRoleIsDocumented) {
  std::ifstream file(std::string(LF_SOURCE_DIR) + "/docs/api.md");
  std::stringstream text;
  text << file.rdbuf();
  const std::string doc = text.str();
  for (int code = 0; code <= static_cast<int>(ErrorCode::internal); ++code) {
    const std::string row =
        std::string("| `").append(to_string(static_cast<ErrorCode>(code))).append("` |");
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
  for (const Role role : {Role::viewer, Role::allocator, Role::operator_}) {
    const std::string row = std::string("| `").append(to_string(role)).append("` |");
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
}

}  // namespace
}  // namespace lf::api
