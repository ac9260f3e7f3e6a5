// Telemetry arrives at the control rate; history keeps at most one sample per robot per period.
// Implements the per-robot decision, split in due() and mark() so a refused sample is not "kept".
#pragma once

#include <string>
#include <unordered_map>

#include "storage/records.hpp"

namespace lf::storage {

// Not thread-safe: one owner (MissionStore guards it with its own mutex).
class TelemetryDownsampler {
 public:
  // period_ms <= 0 keeps every sample.
  explicit TelemetryDownsampler(TimeMs period_ms) : period_ms_(period_ms) {}

  // True when the robot has no kept sample yet, or time_ms is at least one period after the last
  // kept one. A clock that jumps back by a period or more (a simulator restart) starts over.
  bool due(const std::string& robot, TimeMs time_ms) const;
  // Records that the robot's sample at time_ms was kept.
  void mark(const std::string& robot, TimeMs time_ms) { last_kept_[robot] = time_ms; }
  // due(), then mark() when due.
  bool keep(const std::string& robot, TimeMs time_ms);

  TimeMs period_ms() const { return period_ms_; }

 private:
  TimeMs period_ms_;
  std::unordered_map<std::string, TimeMs> last_kept_;
};

}  // namespace lf::storage
