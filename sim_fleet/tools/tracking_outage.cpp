#include "sim_fleet/tools/tracking_outage.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace lf::sim {
namespace {

[[noreturn]] void fail(const std::string& text, const std::string& why) {
  throw std::invalid_argument(std::string("'").append(text).append("': ").append(why));
}

fleet::TimeNs seconds_field(const std::string& text, const std::string& field) {
  double value = 0;
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, value);
  if (field.empty() || error != std::errc() || stop != end || !std::isfinite(value) || value < 0 ||
      value > 1e6) {
    fail(text, std::string("expected seconds >= 0, got '").append(field).append("'"));
  }
  return fleet::nanoseconds(value);
}

}  // namespace

TrackingOutage parse_tracking_outage(const std::string& text) {
  const auto first = text.find(':');
  if (first == std::string::npos || first == 0) fail(text, "expected ROBOT:FROM_S[:UNTIL_S]");
  const auto second = text.find(':', first + 1);
  TrackingOutage outage;
  outage.robot = text.substr(0, first);
  outage.from = seconds_field(text, text.substr(first + 1, second - first - 1));
  if (second != std::string::npos) {
    outage.until = seconds_field(text, text.substr(second + 1));
    if (*outage.until <= outage.from) fail(text, "UNTIL_S must be after FROM_S");
  }
  return outage;
}

OutageSchedule::OutageSchedule(std::vector<TrackingOutage> outages, const FleetSimulator& simulator)
    : outages_(std::move(outages)),
      start_(simulator.config().start_time),
      lost_(outages_.size(), false) {
  for (const TrackingOutage& outage : outages_) {
    if (!simulator.true_state(outage.robot)) {
      throw std::invalid_argument(
          std::string("robot '").append(outage.robot).append("' is not in the fleet"));
    }
  }
}

void OutageSchedule::apply(FleetSimulator& simulator) {
  const fleet::TimeNs elapsed = simulator.now() - start_;
  for (std::size_t i = 0; i < outages_.size(); ++i) {
    const TrackingOutage& outage = outages_[i];
    const bool lost = elapsed >= outage.from && (!outage.until || elapsed < *outage.until);
    if (lost == lost_[i]) continue;
    lost_[i] = lost;
    simulator.set_tracked(outage.robot, !lost);
  }
}

}  // namespace lf::sim
