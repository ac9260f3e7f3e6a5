#include "bench/feasibility_report.hpp"

#include <map>
#include <sstream>
#include <tuple>

namespace lf::bench {
namespace {

using Key = std::tuple<std::string, int, int>;  // suite, agents, index

struct Side {
  int instances = 0;
  int successes = 0;
  std::vector<double> first_ms;
  std::vector<double> ratios;
};

std::string cell(const std::optional<double>& value, int decimals) {
  return value ? format_fixed(*value, decimals) : "-";
}

}  // namespace

std::string feasibility_markdown_table(const std::vector<InstanceRecord>& records,
                                       const std::vector<FeasibilityPair>& pairs) {
  std::map<Key, const InstanceRecord*> by_key;
  for (const InstanceRecord& record : records)
    by_key[{record.suite, record.agents, record.index}] = &record;
  std::ostringstream out;
  out << "| robots | a_max m/s^2 | n | success flyable | success kinematic | median t_first ms "
         "flyable | kinematic | median makespan flyable / kinematic | target | median SoC/LB "
         "flyable | kinematic |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const FeasibilityPair& pair : pairs) {
    std::map<int, std::pair<Side, Side>> rows;
    std::map<int, std::vector<double>> makespan_ratios;
    for (const auto& [key, record] : by_key) {
      if (std::get<0>(key) != pair.flyable) continue;
      const auto twin = by_key.find({pair.kinematic, record->agents, record->index});
      if (twin == by_key.end()) continue;
      auto& [flyable, kinematic] = rows[record->agents];
      const auto count = [](Side& side, const InstanceRecord& r) {
        ++side.instances;
        side.successes += r.success();
        if (r.solved()) side.first_ms.push_back(r.time_to_first_ms);
        if (r.success() && r.lower_bound > 0)
          side.ratios.push_back(double(r.sum_of_costs) / r.lower_bound);
      };
      count(flyable, *record);
      count(kinematic, *twin->second);
      if (record->success() && twin->second->success() && twin->second->makespan > 0)
        makespan_ratios[record->agents].push_back(double(record->makespan) /
                                                  twin->second->makespan);
    }
    for (auto& [agents, sides] : rows) {
      const auto& [flyable, kinematic] = sides;
      const auto ratio = median(makespan_ratios[agents]);
      const bool judged = pair.makespan_target > 0 && agents == pair.target_agents;
      std::string verdict = "-";
      if (judged)
        verdict = "<= " + format_fixed(pair.makespan_target, 2) +
                  (ratio && *ratio <= pair.makespan_target ? " met" : " **missed**");
      out << "| " << (pair.flyable.find("planar") == 0 ? "ground" : "multirotor") << " | "
          << format_fixed(pair.max_acceleration, 1) << " | " << agents << " | " << flyable.successes
          << "/" << flyable.instances << " | " << kinematic.successes << "/" << kinematic.instances
          << " | " << cell(median(flyable.first_ms), 1) << " | "
          << cell(median(kinematic.first_ms), 1) << " | " << cell(ratio, 3) << " | " << verdict
          << " | " << cell(median(flyable.ratios), 3) << " | " << cell(median(kinematic.ratios), 3)
          << " |\n";
    }
  }
  return out.str();
}

}  // namespace lf::bench
