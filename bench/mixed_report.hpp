// The mixed-fleet table of lf-bench-planner: a fleet of large and small multirotors with ground
// robots below them (issue 32), beside a uniform fleet of the same count in the same arena, with
// the targets: at least 99 % solved within the limit, the median first solution at most 1.5 times
// the uniform fleet's, and the sum of costs over its lower bound.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_report.hpp"
#include "scenario/arena_generator.hpp"

namespace lf::bench {

struct MixedTarget {
  std::string mixed_suite;    // e.g. "mixed"
  std::string uniform_suite;  // the uniform fleet of the same count, e.g. "mixed-uniform"
  double min_success = 0.99;
  double max_time_ratio = 1.5;
};

// Issue 32's mixed fleet in `arena`: 8 large multirotors (r 0.3 m, 0.7 m/s), 24 small ones
// (r 0.1 m, 1.2 m/s) and 8 ground robots (r 0.25 m, 0.5 m/s, 0.4 m tall) below them.
scenario::ArenaSpec mixed_arena(scenario::ArenaSpec arena);

// The paragraph above the table: the fleets and the baseline.
std::string mixed_heading();

// Empty when neither suite ran.
std::string mixed_markdown_table(const std::vector<SuiteSummary>& summaries,
                                 const std::vector<MixedTarget>& targets);

}  // namespace lf::bench
