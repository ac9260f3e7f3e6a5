// Per-instance benchmark records, their per-(suite, n) summaries and the Markdown table.
// Pure functions of the records, so the numbers in the table can be recomputed from the JSON.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/planner.hpp"

namespace lf::bench {

// `value` with `decimals` digits after the point, as printf("%.*f") writes it.
std::string format_fixed(double value, int decimals);

// One planner call on one generated instance.
struct InstanceRecord {
  std::string suite;
  int agents = 0;
  int index = 0;                    // 0..instances-1; also the planner seed
  std::uint64_t instance_seed = 0;  // generator seed, instance_seed(suite, agents, index)
  double limit_ms = 0;              // the planner's time limit, T of "success within T"
  std::string status;               // solved | timeout | invalid | generation_failed
  std::string message;              // planner message or generator error
  std::optional<bool> valid;        // validate_solution verdict; set only when solved
  std::string violations;           // validator summary when not valid
  double time_to_first_ms = 0;      // meaningful only when solved
  double elapsed_ms = 0;
  double preprocess_ms = 0;
  int sum_of_costs = 0;  // 0 unless solved
  int lower_bound = 0;   // sum_of_costs_lower_bound of the instance
  int makespan = 0;
  std::size_t high_level_nodes = 0;
  std::size_t low_level_nodes = 0;
  // Anytime runs only (PlannerOptions::anytime): the first solution's cost and every improvement,
  // and the number of refinement iterations.
  bool anytime = false;
  std::vector<planner::CostSample> cost_trace;
  int refine_iterations = 0;

  bool solved() const { return status == "solved"; }
  bool invalid_solution() const { return solved() && valid == false; }
  // A success is a valid solution found within the limit; a planner that overruns its deadline
  // and then reports a solution does not count.
  bool success() const { return solved() && valid == true && time_to_first_ms <= limit_ms; }
  // The trace must end at the cost of the returned paths, or the ratios over time are fiction.
  bool trace_mismatch() const {
    return anytime && solved() &&
           (cost_trace.empty() || cost_trace.back().sum_of_costs != sum_of_costs);
  }
};

// The median SoC/LB of an anytime group at one time since the call.
struct CheckpointRatio {
  double at_ms = 0;
  std::optional<double> median;
};

// How an anytime group's cost falls over time. An instance without a solution yet (or without a
// valid one within the limit at all) has SoC/LB +infinity, so the statistics always range over
// the same instances and never improve by dropping hard ones: a median is +inf once half or more
// are unsolved.
struct AnytimeSummary {
  std::optional<double> median_ratio_first;        // at each instance's first solution
  std::vector<CheckpointRatio> checkpoints;        // at anytime_checkpoints(limit_ms), in order
  std::optional<double> p95_ratio_at_limit;        // at the last checkpoint, the limit
  std::optional<double> median_refine_iterations;  // over successes
};

// Aggregates of all records sharing (suite, agents).
struct SuiteSummary {
  std::string suite;
  int agents = 0;
  double limit_ms = 0;
  int instances = 0;
  int successes = 0;
  int solved = 0;
  int invalid = 0;   // solved but rejected by validate_solution: a planner bug
  int rejected = 0;  // planner said "invalid" on an instance validate_instance accepts
  int generation_failures = 0;
  std::optional<double> median_time_to_first_ms;  // over solved records
  std::optional<double> p95_time_to_first_ms;     // over solved records (nearest rank)
  std::optional<double> median_cost_ratio;        // sum of costs / lower bound, over valid ones
  std::optional<double> median_preprocess_ms;     // over every planner call
  std::optional<AnytimeSummary> anytime;          // set for anytime groups only

  double success_rate() const { return instances > 0 ? double(successes) / instances : 0; }
};

// Median (mean of the middle two for even sizes); empty for no values.
std::optional<double> median(std::vector<double> values);
// Nearest-rank percentile, q in (0, 1]: the ceil(q * N)-th smallest value; empty for no values.
std::optional<double> percentile(std::vector<double> values, double q);

// Times at which anytime costs are reported: T/4, T/2 and T for the limit T.
std::vector<double> anytime_checkpoints(double limit_ms);
// The sum of costs in effect at_ms after the call: the last trace entry at or before it; empty
// when the first solution came later.
std::optional<int> cost_at(const std::vector<planner::CostSample>& trace, double at_ms);

// One summary per distinct (suite, agents), in order of first appearance.
std::vector<SuiteSummary> summarize(const std::vector<InstanceRecord>& records);

// Every summary: success, time to first, cost of the returned solution, validity.
std::string markdown_table(const std::vector<SuiteSummary>& summaries);
// The anytime summaries only: SoC/LB at the first solution and at each checkpoint, refinement
// iterations and validity; empty when there are none.
std::string anytime_markdown_table(const std::vector<SuiteSummary>& summaries);
// Loud lines for anything that indicates a bug (invalid solutions, rejected or ungenerated
// instances, cost traces that disagree with the paths), naming the instances; empty when all is
// well.
std::string problem_report(const std::vector<InstanceRecord>& records);

}  // namespace lf::bench
