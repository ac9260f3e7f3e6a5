// What every fuzz target asserts of an error: it is one non-empty line, as docs/api.md and the
// file formats promise, and a broken promise stops the fuzzer like a crash does.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace lf::fuzz {

// Aborts (a libFuzzer crash, with the input saved) when `condition` is false.
inline void require(bool condition, std::string_view what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz: broken promise: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

// An error message must be one clear line.
inline void require_one_line(std::string_view message, std::string_view what) {
  require(!message.empty() && message.find('\n') == std::string_view::npos, what);
}

}  // namespace lf::fuzz
