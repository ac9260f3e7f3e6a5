#include "sim_fleet/tools/solution_plans.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fleet_api/lf_fleet.h"

namespace lf::sim {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument(what);
}

std::string path_name(std::size_t i, const std::string& id) {
  return std::string("paths[").append(std::to_string(i)).append("] (").append(id).append(")");
}

const scenario::Scenario::Agent& agent_of(const scenario::Scenario& instance, std::size_t i,
                                          const std::string& id) {
  const auto agent = std::find_if(instance.agents.begin(), instance.agents.end(),
                                  [&](const scenario::Scenario::Agent& a) { return a.id == id; });
  if (agent == instance.agents.end())
    fail(path_name(i, id).append(": not an agent of the instance"));
  return *agent;
}

void check_path(const scenario::Scenario& instance, std::size_t i, const std::string& id,
                const planner::Path& path) {
  const scenario::Scenario::Agent& agent = agent_of(instance, i, id);
  if (path.empty()) fail(path_name(i, id).append(": empty path"));
  if (path.size() > lf_dds_PLAN_MAX_WAYPOINTS) {
    fail(path_name(i, id)
             .append(": ")
             .append(std::to_string(path.size()))
             .append(" points, more than a plan carries (")
             .append(std::to_string(lf_dds_PLAN_MAX_WAYPOINTS))
             .append(")"));
  }
  const double offset = (path.front() - agent.start).norm();
  if (offset > instance.target_radius) {
    std::ostringstream message;
    message << path_name(i, id) << ": starts " << offset
            << " m from the instance's start, more than target_radius " << instance.target_radius
            << " (a solution of another instance?)";
    fail(message.str());
  }
}

}  // namespace

std::vector<fleet::PlanMessage> plans_from_solution(const scenario::Scenario& instance,
                                                    const planner::Solution& solution,
                                                    const PlanTiming& timing) {
  if (!solution.solved) fail("the solution is unsolved: no paths to play");
  if (!(timing.dt > 0)) fail("dt must be positive");
  std::set<std::string> seen;
  std::vector<fleet::PlanMessage> plans;
  for (std::size_t i = 0; i < solution.paths.size(); ++i) {
    const std::string& id = i < solution.ids.size() ? solution.ids[i] : std::string();
    if (!seen.insert(id).second) fail(path_name(i, id).append(": repeated robot"));
    check_path(instance, i, id, solution.paths[i]);
    plans.push_back({id, timing.plan_id, timing.t0, timing.dt, solution.paths[i]});
  }
  if (plans.empty()) fail("the solution has no paths");
  return plans;
}

}  // namespace lf::sim
