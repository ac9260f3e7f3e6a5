#include "clients/missiond/mission_statistics.hpp"

#include <algorithm>
#include <numeric>

namespace lf::missions {

Distribution describe(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  d.median = values.size() % 2 == 1 ? values[middle] : (values[middle - 1] + values[middle]) / 2;
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  d.min = values.front();
  d.max = values.back();
  return d;
}

void MissionStatistics::note_reached(ReachedGoal goal) {
  ++counts_.reached;
  reached_.push_back(std::move(goal));
}

double MissionStatistics::goals_per_minute(Seconds now) const {
  const Seconds elapsed_s = elapsed(now);
  if (elapsed_s <= 0) return 0;
  return static_cast<double>(reached_.size()) * 60.0 / elapsed_s;
}

double MissionStatistics::recent_goals_per_minute(Seconds now) const {
  const Seconds span = std::min(window_s_, elapsed(now));
  if (span <= 0) return 0;
  const auto recent = std::count_if(reached_.begin(), reached_.end(), [&](const ReachedGoal& g) {
    return g.reached_s > now - span && g.reached_s <= now;
  });
  return static_cast<double>(recent) * 60.0 / span;
}

namespace {

template <class Field>
Distribution describe_field(const std::vector<ReachedGoal>& goals, Field field) {
  std::vector<double> values;
  values.reserve(goals.size());
  for (const ReachedGoal& goal : goals) values.push_back(field(goal));
  return describe(std::move(values));
}

}  // namespace

Distribution MissionStatistics::waits() const {
  return describe_field(reached_, [](const ReachedGoal& g) { return g.waited_s; });
}

Distribution MissionStatistics::distances() const {
  return describe_field(reached_, [](const ReachedGoal& g) { return g.distance_m; });
}

Distribution MissionStatistics::durations() const {
  return describe_field(reached_, [](const ReachedGoal& g) { return g.duration_s(); });
}

}  // namespace lf::missions
