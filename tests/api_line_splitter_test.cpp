// LineSplitter: lines across chunk boundaries, CRLF, blank lines, and oversized lines reported
// once as too_large without unbounded buffering, after which the next line still parses.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fleet_api/api_messages.hpp"

namespace lf::api {
namespace {

std::vector<std::string> lines_of(const std::vector<Frame>& frames) {
  std::vector<std::string> lines;
  for (const Frame& frame : frames) {
    if (const auto* line = std::get_if<std::string>(&frame)) lines.push_back(*line);
  }
  return lines;
}

std::size_t errors_in(const std::vector<Frame>& frames) {
  std::size_t count = 0;
  for (const Frame& frame : frames) count += std::holds_alternative<ApiError>(frame) ? 1 : 0;
  return count;
}

TEST(ApiLineSplitter, SplitsLinesAcrossChunks) {
  LineSplitter splitter;
  EXPECT_TRUE(splitter.feed(R"({"a")").empty());
  EXPECT_EQ(splitter.buffered_bytes(), 4u);
  const std::vector<Frame> frames = splitter.feed(": 1}\n{\"b\": 2}\n{\"c\"");
  EXPECT_EQ(lines_of(frames), (std::vector<std::string>{R"({"a": 1})", R"({"b": 2})"}));
  EXPECT_EQ(lines_of(splitter.feed(": 3}\n")), std::vector<std::string>{R"({"c": 3})"});
  EXPECT_EQ(splitter.buffered_bytes(), 0u);
}

TEST(ApiLineSplitter, ByteByByteGivesTheSameLines) {
  const std::string stream = "one\r\ntwo\n\n\r\nthree\n";
  LineSplitter splitter;
  std::vector<std::string> lines;
  for (const char byte : stream) {
    for (const std::string& line : lines_of(splitter.feed(std::string(1, byte)))) {
      lines.push_back(line);
    }
  }
  EXPECT_EQ(lines, (std::vector<std::string>{"one", "two", "three"}));
}

TEST(ApiLineSplitter, StripsCarriageReturnAndSkipsBlankLines) {
  LineSplitter splitter;
  EXPECT_EQ(lines_of(splitter.feed("a\r\n\n\r\n  b\n")), (std::vector<std::string>{"a", "  b"}));
}

TEST(ApiLineSplitter, FinishReturnsAnUnterminatedLastLine) {
  LineSplitter splitter;
  EXPECT_TRUE(splitter.feed("tail").empty());
  const std::optional<Frame> last = splitter.finish();
  ASSERT_TRUE(last);
  EXPECT_EQ(std::get<std::string>(*last), "tail");
  EXPECT_FALSE(splitter.finish());
}

TEST(ApiLineSplitter, ALineOfExactlyTheLimitIsKept) {
  LineSplitter splitter(LineLimits{.max_bytes = 8});
  EXPECT_EQ(lines_of(splitter.feed("12345678\n")), std::vector<std::string>{"12345678"});
  const std::vector<Frame> frames = splitter.feed("123456789\n");
  EXPECT_EQ(errors_in(frames), 1u);
  EXPECT_TRUE(lines_of(frames).empty());
}

// The 1 MiB rule: a line of 1 MiB + 1 bytes is too_large, reported once and as soon as it passes
// the limit; its tail is skipped without being held, and the next request parses.
TEST(ApiLineSplitter, OversizedLineIsTooLargeThenTheNextLineParses) {
  LineSplitter splitter;
  ASSERT_EQ(splitter.limits().max_bytes, std::size_t{1} << 20);
  const std::string head(kMaxLineBytes, 'x');
  EXPECT_TRUE(splitter.feed(head).empty());  // exactly at the limit: still a line
  EXPECT_EQ(splitter.buffered_bytes(), kMaxLineBytes);

  const std::vector<Frame> over = splitter.feed("x");  // byte 1 MiB + 1
  ASSERT_EQ(over.size(), 1u);
  const ApiError& error = std::get<ApiError>(over[0]);
  EXPECT_EQ(error.code, ErrorCode::too_large);
  EXPECT_FALSE(error.id);
  EXPECT_EQ(error.message, "line is longer than 1048576 bytes; it is skipped up to its newline");
  EXPECT_EQ(splitter.buffered_bytes(), 0u);

  // More of the same line: skipped, nothing held, no second error.
  for (int i = 0; i < 8; ++i) {
    EXPECT_TRUE(splitter.feed(std::string(1 << 20, 'y')).empty());
    EXPECT_EQ(splitter.buffered_bytes(), 0u);
  }
  const std::vector<Frame> next = splitter.feed("yyy\n{\"type\": \"pause\", \"id\": 2}\n");
  ASSERT_EQ(next.size(), 1u);
  const ParseResult parsed = parse_request(std::get<std::string>(next[0]));
  ASSERT_TRUE(std::holds_alternative<ParsedRequest>(parsed));
  EXPECT_EQ(std::get<ParsedRequest>(parsed).id, RequestId(std::int64_t{2}));
}

TEST(ApiLineSplitter, OversizedLineInOneChunkWithItsNewline) {
  LineSplitter splitter;
  const std::string chunk =
      std::string(kMaxLineBytes + 1, 'x') + "\n{\"type\": \"resume\", \"id\": \"r\"}\n";
  const std::vector<Frame> frames = splitter.feed(chunk);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(std::get<ApiError>(frames[0]).code, ErrorCode::too_large);
  EXPECT_TRUE(
      std::holds_alternative<ParsedRequest>(parse_request(std::get<std::string>(frames[1]))));
  const std::string reply = error_reply(std::get<ApiError>(frames[0]));
  EXPECT_EQ(
      reply,
      R"({"id":null,"ok":false,"error":{"code":"too_large","message":"line is longer than 1048576 bytes; it is skipped up to its newline"}})");
}

TEST(ApiLineSplitter, OversizedUnterminatedLineGivesNothingAtTheEnd) {
  LineSplitter splitter(LineLimits{.max_bytes = 4});
  EXPECT_EQ(errors_in(splitter.feed("123456")), 1u);
  EXPECT_FALSE(splitter.finish());
  EXPECT_EQ(lines_of(splitter.feed("ok\n")), std::vector<std::string>{"ok"});
}

}  // namespace
}  // namespace lf::api
