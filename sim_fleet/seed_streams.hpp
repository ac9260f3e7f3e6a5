// Independent random streams from one seed: std::seed_seq mixes (seed, stream) into each stream's
// seed, so adding a robot or drawing more in one stream leaves the others' numbers unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <random>

namespace lf::sim {

enum class SeedStream : std::uint64_t {
  motion_capture = 1,
  shared_wind = 2,
  obstacle_reports = 3,  // the position noise of lf-sim's report_obstacles
  robot_wind = 1000,
  random_pedestrians = 1000000,  // + i for pedestrian i (robot_wind + i stays below it)
  pose_loss = 2000000,           // + i for robot i: lf-sim's --pose-loss (pedestrians stay below)
};

inline std::uint64_t stream_seed(std::uint64_t seed, SeedStream stream, std::uint64_t index = 0) {
  const std::uint64_t id = static_cast<std::uint64_t>(stream) + index;
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(id >> 32)};
  std::array<std::uint32_t, 2> words{};
  sequence.generate(words.begin(), words.end());
  return (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
}

}  // namespace lf::sim
