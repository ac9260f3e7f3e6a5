// Each agent's successors (and cost-to-go estimate) by exact position, computed once per planner
// run: LaCAM, PIBT and the refiners revisit the same positions many times.
#pragma once

#include <unordered_map>
#include <vector>

#include "planner/motion_primitives.hpp"

namespace lf::planner {

class SuccessorCache {
 public:
  SuccessorCache(const MotionPrimitives& primitives, std::vector<CostToGo>& costs_to_go)
      : primitives_(primitives),
        costs_to_go_(costs_to_go),
        cache_(costs_to_go.size()),
        escapes_(costs_to_go.size()) {}

  // Valid successors of p for the agent, best first (stay included). The reference stays valid
  // for the cache's lifetime.
  const std::vector<Candidate>& successors(int agent, const Vec3& p);
  // Last-resort ways out of p (MotionPrimitives::escapes), computed on first use.
  const std::vector<Candidate>& escapes(int agent, const Vec3& p);
  // The agent's estimated remaining distance from p (infinite where the roadmap sees no way).
  double estimate(int agent, const Vec3& p);
  const Vec3& goal(int agent) const { return costs_to_go_[agent].goal(); }

 private:
  struct PositionHash {
    std::size_t operator()(const Vec3& p) const;
  };

  const MotionPrimitives& primitives_;
  std::vector<CostToGo>& costs_to_go_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> cache_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> escapes_;
};

}  // namespace lf::planner
