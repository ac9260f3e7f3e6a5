// The planner's entry point: continuous-space LaCAM with PIBT as the configuration generator.
// Implements LF's section "LaCAM in Continuous Spaces" (Shankar, Okumura, Prorok).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

class WorkerPool;

enum class PlanStatus {
  solved,   // paths satisfy every constraint of the problem definition
  timeout,  // no solution before the deadline
  // No solution before the deadline, but paths hold a collision-free prefix towards the goals
  // (with PlannerOptions::partial_on_timeout): something safe to follow until the next replan.
  partial,
  invalid,  // the instance cannot be solved as given (message says why, naming the agent)
};

// "solved", "timeout" or "invalid": the status as reports and files spell it.
constexpr const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::timeout:
      return "timeout";
    case PlanStatus::partial:
      return "partial";
    case PlanStatus::invalid:
      return "invalid";
  }
  return "unknown";
}

struct PlannerOptions {
  std::uint64_t seed = 0;
  std::chrono::milliseconds time_limit{1000};
  // Lattice spacing of the coarse roadmap in metres; 0 picks one from the instance.
  double roadmap_spacing = 0;
  // Keep improving the first solution until the time limit (large neighbourhood search and
  // smoothing) instead of returning it at once.
  bool anytime = false;
  // With anytime: stop refining after this many iterations (0: only the deadline stops it). A
  // fixed count makes anytime runs reproducible for a seed whatever the machine's speed.
  int max_refine_iterations = 0;
  // With anytime: the share of the refinement time spent searching again (branch and bound over
  // LaCAM with Monte-Carlo successors, pruned by the best cost so far) before large neighbourhood
  // search and smoothing take the rest. Not used when max_refine_iterations is set (it would make
  // runs depend on the machine's speed).
  double search_share = 0;
  int monte_carlo_samples = 4;  // PIBT runs per expansion in those searches
  // With anytime: refine on these threads too (created once by the caller, shared by calls; each
  // call uses it one batch at a time). Null: single-threaded and deterministic.
  WorkerPool* pool = nullptr;
  // When the search times out, return the most promising collision-free prefix it reached as
  // PlanStatus::partial instead of nothing (a feedback loop would rather move than freeze).
  bool partial_on_timeout = false;
  // Of an agent's steps that a moving obstacle reaches within PIBT's look-ahead anyway, try those
  // that leave the line of one walking at it first and those towards it last (Pibt, "deferred").
  // lf-server's default for planar fleets (ground robots), not for multirotors, whose goals it
  // cost more than it kept them clear (docs/planner.md, "Stepping out of the way").
  bool step_aside_first = false;
};

struct CostSample {
  double elapsed_ms;
  int sum_of_costs;
};

struct PlanResult {
  PlanStatus status = PlanStatus::timeout;
  std::string message;          // why it is not solved (invalid, timeout, partial); empty if solved
  std::vector<Path> paths;      // one per agent, in instance order, all of one length
  double time_to_first_ms = 0;  // from the call to the first solution (preprocessing included)
  double elapsed_ms = 0;        // the whole call
  double preprocess_ms = 0;     // clearance field, roadmap and cost-to-go
  std::size_t high_level_nodes = 0;
  std::size_t low_level_nodes = 0;
  int initial_sum_of_costs = 0;  // of the first solution
  int refine_iterations = 0;
  int search_restarts = 0;             // branch-and-bound searches run while refining
  std::vector<CostSample> cost_trace;  // the first solution, then every improvement
};

// Re-entrant: each call owns all of its state, so calls may run concurrently; deterministic for
// a given seed (up to where the deadline cuts the search).
PlanResult plan(const Instance& instance, const PlannerOptions& options);

}  // namespace lf::planner
