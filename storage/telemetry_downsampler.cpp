#include "storage/telemetry_downsampler.hpp"

namespace lf::storage {

bool TelemetryDownsampler::due(const std::string& robot, TimeMs time_ms) const {
  if (period_ms_ <= 0) return true;
  const auto last = last_kept_.find(robot);
  if (last == last_kept_.end()) return true;
  return time_ms >= last->second + period_ms_ || time_ms <= last->second - period_ms_;
}

bool TelemetryDownsampler::keep(const std::string& robot, TimeMs time_ms) {
  if (!due(robot, time_ms)) return false;
  mark(robot, time_ms);
  return true;
}

}  // namespace lf::storage
