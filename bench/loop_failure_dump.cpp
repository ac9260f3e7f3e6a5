#include "bench/loop_failure_dump.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "planner/io/instance_json.hpp"
#include "planner/validator/validator.hpp"

namespace lf::bench {
namespace {

nlohmann::json paths_json(const planner::Instance& instance,
                          const std::vector<planner::Path>& paths) {
  nlohmann::json json = nlohmann::json::array();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    nlohmann::json points = nlohmann::json::array();
    for (const planner::Vec3& p : paths[i]) points.push_back({p.x(), p.y(), p.z()});
    const std::string id = i < instance.agents.size() ? instance.agents[i].id : std::to_string(i);
    json.push_back({{"id", id}, {"path", std::move(points)}});
  }
  return json;
}

std::string violations_of(const planner::ReplanRequest& request,
                          const planner::ReplanResult& result) {
  const bool partial = result.plan.status == planner::PlanStatus::partial;
  if (result.plan.status != planner::PlanStatus::solved && !partial) return {};
  return planner::validate_solution(
             planner::planned_instance(request, result), result.plan.paths,
             partial ? planner::SolutionScope::prefix : planner::SolutionScope::complete)
      .summary();
}

// The request's instance with the planner's start repairs applied: what the search started from
// (lf-plan refuses starts that need repair).
planner::Instance repaired_instance(const planner::ReplanRequest& request,
                                    const planner::ReplanResult& result) {
  planner::Instance repaired = request.instance;
  for (const planner::Displacement& move : result.repairs)
    repaired.agents[static_cast<std::size_t>(move.agent)].start = move.to;
  return repaired;
}

}  // namespace

FailureDump::FailureDump(std::filesystem::path directory, std::string run_name, int max_replans)
    : directory_(std::move(directory)), run_name_(std::move(run_name)), max_replans_(max_replans) {}

void FailureDump::replanned(int cycle, const planner::ReplanRequest& request,
                            const planner::ReplanResult& result, const CycleSample& sample) {
  const bool solved = result.plan.status == planner::PlanStatus::solved;
  if ((solved && sample.dispatched) || failed_) return;
  const std::string kind = solved ? "invalid-plan" : planner::to_string(result.plan.status);
  if (written_[kind] >= max_replans_) return;
  const std::string stem = run_name_ + "_cycle" + std::to_string(cycle);
  const nlohmann::json replan = {{"cycle", cycle},
                                 {"seed", request.options.seed},
                                 {"time_limit_ms", request.options.time_limit.count()},
                                 {"anytime", request.options.anytime},
                                 {"reuse_threshold", request.reuse_threshold},
                                 {"max_repair", request.max_repair},
                                 {"status", planner::to_string(result.plan.status)},
                                 {"message", result.plan.message},
                                 {"elapsed_ms", result.plan.elapsed_ms},
                                 {"replan_wall_ms", sample.replan_ms},
                                 {"reused", result.reused},
                                 {"repaired_robots", result.repairs.size()},
                                 {"violations", violations_of(request, result)},
                                 {"previous", paths_json(request.instance, request.previous)},
                                 {"paths", paths_json(request.instance, result.plan.paths)}};
  try {
    planner::write_instance_file(request.instance, directory_ / (stem + "_instance.json"));
    if (!result.repairs.empty())
      planner::write_instance_file(repaired_instance(request, result),
                                   directory_ / (stem + "_repaired.json"));
    planner::write_text_file(directory_ / (stem + "_replan.json"), replan.dump(1) + "\n");
    ++written_[kind];
  } catch (const std::exception& error) {
    std::cerr << "lf-bench-loop: --dump-failures: " << error.what() << "\n";
    failed_ = true;  // one complaint is enough
  }
}

}  // namespace lf::bench
