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

const char* executor_name(LoopExecutor executor) {
  return executor == LoopExecutor::filtered ? "filtered" : "kinematic";
}

std::optional<LoopExecutor> parse_executor(std::string_view name) {
  for (const LoopExecutor executor : {LoopExecutor::kinematic, LoopExecutor::filtered})
    if (name == executor_name(executor)) return executor;
  return std::nullopt;
}

std::string run_label(const LoopConfig& config) {
  return std::string(mode_name(config.mode)) + " n=" + std::to_string(config.robots) + " @ " +
         shortest_number(config.rate_hz) + " Hz" +
         (config.executor == LoopExecutor::filtered ? ", filtered" : "");
}

std::optional<LoopMode> parse_mode(std::string_view name) {
  for (const LoopMode mode : {LoopMode::full, LoopMode::no_reuse, LoopMode::no_refine})
    if (name == mode_name(mode)) return mode;
  return std::nullopt;
}

}  // namespace lf::bench
