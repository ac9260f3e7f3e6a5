#include "fleet_api/api_line_splitter.hpp"

namespace lf::api {

std::vector<Frame> LineSplitter::feed(std::string_view bytes) {
  std::vector<Frame> frames;
  while (!bytes.empty()) {
    const std::size_t newline = bytes.find('\n');
    append_partial(bytes.substr(0, newline), frames);
    if (newline == std::string_view::npos) break;
    take_line_end(frames);
    bytes.remove_prefix(newline + 1);
  }
  return frames;
}

std::optional<Frame> LineSplitter::finish() {
  std::vector<Frame> frames;
  take_line_end(frames);
  if (frames.empty()) return std::nullopt;
  return std::move(frames.front());
}

// Adds bytes of the current line (no '\n' among them); past the limit, reports the line once and
// lets go of it.
void LineSplitter::append_partial(std::string_view bytes, std::vector<Frame>& frames) {
  if (skipping_) return;
  if (partial_.size() + bytes.size() <= limits_.max_bytes) {
    partial_.append(bytes);
    return;
  }
  frames.emplace_back(too_large());
  std::string().swap(partial_);  // frees the buffer, not just its contents
  skipping_ = true;
}

void LineSplitter::take_line_end(std::vector<Frame>& frames) {
  if (skipping_) {
    skipping_ = false;
    return;
  }
  std::string line;
  line.swap(partial_);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!line.empty()) frames.emplace_back(std::move(line));
}

ApiError LineSplitter::too_large() const {
  return ApiError{ErrorCode::too_large,
                  std::string("line is longer than ")
                      .append(std::to_string(limits_.max_bytes))
                      .append(" bytes; it is skipped up to its newline"),
                  std::nullopt,
                  {}};
}

}  // namespace lf::api
