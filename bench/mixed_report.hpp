// The mixed-fleet table of lf-bench-planner: a fleet of large and small multirotors with ground
// robots below them (issue 32), beside a uniform fleet of the same count in the same arena, with
// the targets: at least 99 % solved within the limit, the median first solution at most 1.5 times
// the uniform fleet's, and the sum of costs over its lower bound.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_report.hpp"

namespace lf::bench {

struct MixedTarget {
  std::string mixed_suite;    // e.g. "mixed"
  std::string uniform_suite;  // the uniform fleet of the same count, e.g. "mixed-uniform"
  double min_success = 0.99;
  double max_time_ratio = 1.5;
};

// Empty when neither suite ran.
std::string mixed_markdown_table(const std::vector<SuiteSummary>& summaries,
                                 const std::vector<MixedTarget>& targets);

}  // namespace lf::bench
