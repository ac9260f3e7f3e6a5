// What one planner run builds before it searches: per class of agents the clearance field and the
// roadmap, per agent the motion primitives and the cost-to-go. Shared by plan() and replan().
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/planner.hpp"
#include "planner/successor_cache.hpp"

namespace lf::planner {

using Clock = std::chrono::steady_clock;

inline double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct PlanningContext {
  // Builds what depends on the workspace and obstacles only; the instance must outlive this, and
  // its starts may still change (repair, reuse) until prepare_agents().
  PlanningContext(const Instance& instance, const PlannerOptions& options);
  PlanningContext(const PlanningContext&) = delete;
  PlanningContext& operator=(const PlanningContext&) = delete;

  // Cost-to-go for every agent's goal; the reason, naming the agent, when one cannot reach it.
  std::optional<std::string> prepare_agents(Clock::time_point deadline);

  const Instance& instance;
  AgentClasses classes;
  std::vector<CostToGo> costs_to_go;
  std::optional<SuccessorCache> successors;  // once the agents are prepared
};

// Problems the search cannot get past, named by field or agent (the validator checks files the
// same way, independently; library callers such as the server rely on these).
std::optional<std::string> check_parameters(const Instance& instance);
std::optional<std::string> check_positions(const Instance& instance, const AgentClasses& classes);

// LaCAM from the instance's starts, then refinement when options.anytime; fills `result`. Gives
// up at `stalled` if the search has found no configuration beyond the starts by then (returns
// true then), and at `search_until` if it has found no solution by then (refinement still runs
// to the deadline).
bool search_and_refine(PlanningContext& context, const PlannerOptions& options,
                       Clock::time_point start, Clock::time_point deadline, PlanResult& result,
                       Clock::time_point stalled = Clock::time_point::max(),
                       Clock::time_point search_until = Clock::time_point::max());
// Refinement of result.paths (already a solution) when options.anytime; records the cost trace.
void refine_until_deadline(PlanningContext& context, const PlannerOptions& options,
                           Clock::time_point start, Clock::time_point deadline, PlanResult& result);

}  // namespace lf::planner
