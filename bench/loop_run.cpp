#include "bench/loop_run.hpp"

#include "bench/markdown_table.hpp"

namespace lf::bench {

const char* mode_name(LoopMode mode) {
  switch (mode) {
    case LoopMode::full:
      return "full";
    case LoopMode::no_reuse:
      return "no-reuse";
    case LoopMode::no_refine:
      return "no-refine";
  }
  return "unknown";
}

std::string run_label(const LoopConfig& config) {
  return std::string(mode_name(config.mode)) + " n=" + std::to_string(config.robots) + " @ " +
         shortest_number(config.rate_hz) + " Hz";
}

std::optional<LoopMode> parse_mode(std::string_view name) {
  for (const LoopMode mode : {LoopMode::full, LoopMode::no_reuse, LoopMode::no_refine})
    if (name == mode_name(mode)) return mode;
  return std::nullopt;
}

}  // namespace lf::bench
