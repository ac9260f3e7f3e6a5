// Splits a connection's incoming bytes into request lines, with a bounded buffer.
// Implements the framing rule of docs/api.md: one line per request, at most 1 MiB a line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_limits.hpp"

namespace lf::api {

struct LineLimits {
  std::size_t max_bytes = kMaxLineBytes;  // bytes before the line's '\n' (a '\r' counts)
};

// A complete line (without "\n" or "\r\n"), or the too_large error of a line over the limit.
using Frame = std::variant<std::string, ApiError>;

// Feed it the bytes as they arrive, in chunks of any size. It keeps at most max_bytes bytes of the
// current line: a longer line yields one too_large error as soon as it passes the limit, and
// its remaining bytes are skipped up to its '\n'; the next line is read normally. Blank lines
// (empty or only "\r") are skipped.
class LineSplitter {
 public:
  explicit LineSplitter(LineLimits limits = {}) : limits_(limits) {}

  // The frames completed by `bytes`, in order.
  std::vector<Frame> feed(std::string_view bytes);
  // At the end of the stream: the last line if it had no '\n' (nothing if it was oversized or
  // empty). Resets the splitter.
  std::optional<Frame> finish();

  // Bytes of the current, incomplete line held (0 while skipping an oversized one).
  std::size_t buffered_bytes() const { return partial_.size(); }
  const LineLimits& limits() const { return limits_; }

 private:
  void take_line_end(std::vector<Frame>& frames);
  void append_partial(std::string_view bytes, std::vector<Frame>& frames);
  ApiError too_large() const;

  LineLimits limits_;
  std::string partial_;    // the current line so far
  bool skipping_ = false;  // the current line passed the limit: drop it up to its '\n'
};

}  // namespace lf::api
