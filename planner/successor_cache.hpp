// Each agent's successors (and cost-to-go estimate) by exact position, computed once per planner
// run: LaCAM, PIBT and the refiners revisit the same positions many times.
#pragma once

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "planner/motion_primitives.hpp"
#include "planner/steered_successors.hpp"

namespace lf::planner {

class SuccessorCache {
 public:
  // With limited `dynamics`, `field` (which must outlive the cache) checks the steered steps.
  SuccessorCache(const MotionPrimitives& primitives, std::vector<CostToGo>& costs_to_go,
                 StepDynamics dynamics = {}, const ClearanceField* field = nullptr)
      : primitives_(primitives),
        costs_to_go_(costs_to_go),
        dynamics_(dynamics),
        field_(field),
        cache_(costs_to_go.size()),
        escapes_(costs_to_go.size()),
        steered_(costs_to_go.size()),
        steered_escapes_(costs_to_go.size()) {}

  const StepDynamics& dynamics() const { return dynamics_; }
  // Successors of `here` for an agent that arrived from `previous`, within the acceleration bound
  // (steered_successors.hpp), best first: the kinematic ones when the dynamics are unlimited.
  const std::vector<Candidate>& successors(int agent, const Vec3& previous, const Vec3& here);
  const std::vector<Candidate>& escapes(int agent, const Vec3& previous, const Vec3& here);
  template <typename Predicate>
  bool any_step(int agent, const Vec3& previous, const Vec3& here, const Predicate& ok) {
    if (!dynamics_.limited()) return any_step(agent, here, ok);
    const auto& own = successors(agent, previous, here);
    if (std::any_of(own.begin(), own.end(), ok)) return true;
    const auto& ways_out = escapes(agent, previous, here);
    return std::any_of(ways_out.begin(), ways_out.end(), ok);
  }

  // Valid successors of p for the agent, best first (stay included). The reference stays valid
  // for the cache's lifetime.
  const std::vector<Candidate>& successors(int agent, const Vec3& p);
  // Last-resort ways out of p (MotionPrimitives::escapes), computed on first use.
  const std::vector<Candidate>& escapes(int agent, const Vec3& p);
  // Some step out of p (a successor, staying included, or an escape) satisfies `ok`.
  template <typename Predicate>
  bool any_step(int agent, const Vec3& p, const Predicate& ok) {
    const auto& own = successors(agent, p);
    if (std::any_of(own.begin(), own.end(), ok)) return true;
    const auto& ways_out = escapes(agent, p);
    return std::any_of(ways_out.begin(), ways_out.end(), ok);
  }
  // The agent's estimated remaining distance from p (infinite where the roadmap sees no way).
  double estimate(int agent, const Vec3& p);
  const Vec3& goal(int agent) const { return costs_to_go_[agent].goal(); }

 private:
  struct PositionHash {
    std::size_t operator()(const Vec3& p) const;
  };
  struct Motion {
    Vec3 previous;
    Vec3 here;
    bool operator==(const Motion&) const = default;
  };
  struct MotionHash {
    std::size_t operator()(const Motion& m) const;
  };
  using SteeredMap = std::unordered_map<Motion, std::vector<Candidate>, MotionHash>;
  const std::vector<Candidate>& steered(SteeredMap& cache, const std::vector<Candidate>& aims,
                                        int agent, const Vec3& previous, const Vec3& here);

  const MotionPrimitives& primitives_;
  std::vector<CostToGo>& costs_to_go_;
  StepDynamics dynamics_;
  const ClearanceField* field_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> cache_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> escapes_;
  std::vector<SteeredMap> steered_;
  std::vector<SteeredMap> steered_escapes_;
};

}  // namespace lf::planner
