// What flyable plans cost (issue 27): the same instances planned with the acceleration bound
// and without it (kinematic steps), compared per agent count on success, time to first solution,
// makespan and sum of costs over the lower bound. A pure function of the benchmark's records.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_report.hpp"

namespace lf::bench {

struct FeasibilityPair {
  std::string flyable;    // suite planned with max_acceleration
  std::string kinematic;  // the suite of the same instances without it
  double max_acceleration = 0;
  double makespan_target = 0;  // most flyable / kinematic makespan allowed (median), 0: none
  int target_agents = 0;       // the agent count the target is for
};

// One row per (pair, n): successes of both, median time to first of both, the median over
// instances both solved of flyable makespan / kinematic makespan, and both median SoC/LB.
std::string feasibility_markdown_table(const std::vector<InstanceRecord>& records,
                                       const std::vector<FeasibilityPair>& pairs);

}  // namespace lf::bench
