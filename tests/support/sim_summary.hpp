// End-to-end tests' wait for an lf-sim run: its exit and the summary it wrote.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "tests/support/child_process.hpp"

namespace lf::test {

// Waits for lf-sim to finish within `timeout` and returns its summary from `summary_file` (an
// empty object when it failed, which the test records).
inline nlohmann::json finish_sim(ChildProcess& sim, const std::filesystem::path& summary_file,
                                 std::chrono::milliseconds timeout) {
  const std::optional<int> exit_code = sim.wait_exit(timeout);
  EXPECT_EQ(exit_code, std::optional<int>(0)) << sim.log();
  if (exit_code != 0) return nlohmann::json::object();
  return nlohmann::json::parse(read_file(summary_file));
}

}  // namespace lf::test
