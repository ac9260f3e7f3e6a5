// Files for reproducing the closed loop's failed and invalid replans outside it: the request's
// instance as lf-plan reads it, and the whole request and answer (previous plan, options, paths).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "bench/closed_loop.hpp"

namespace lf::bench {

class FailureDump : public LoopObserver {
 public:
  // Writes at most `max_replans` replans of each kind (timeout, invalid status, invalid plan) into
  // `directory`, names starting with `run_name`.
  FailureDump(std::filesystem::path directory, std::string run_name, int max_replans = 10);

  // For a replan that failed or returned an invalid plan: <run>_cycle<k>_instance.json (the
  // request's instance: executed positions as starts, goals, pedestrians now) and
  // <run>_cycle<k>_replan.json (options, reuse threshold, status, message, "previous" and
  // "paths" in lf-plan's paths format, validator violations) and, when the planner repaired
  // starts, <run>_cycle<k>_repaired.json (the instance with the repairs applied).
  void replanned(int cycle, const planner::ReplanRequest& request,
                 const planner::ReplanResult& result, const CycleSample& sample) override;

 private:
  std::filesystem::path directory_;
  std::string run_name_;
  int max_replans_;
  std::map<std::string, int> written_;  // per kind
  bool failed_ = false;                 // writing failed once: stop trying
};

}  // namespace lf::bench
