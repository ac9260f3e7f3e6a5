// Each agent's successors (and cost-to-go estimate) by exact position, computed once per planner
// run: LaCAM, PIBT and the refiners revisit the same positions many times.
#pragma once

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/steered_successors.hpp"

namespace lf::planner {

class SuccessorCache {
 public:
  // Each agent's primitives, dynamics and field are its class's (`classes` must outlive this).
  SuccessorCache(const AgentClasses& classes, std::vector<CostToGo>& costs_to_go)
      : classes_(classes),
        costs_to_go_(costs_to_go),
        cache_(costs_to_go.size()),
        escapes_(costs_to_go.size()),
        steered_(costs_to_go.size()),
        steered_escapes_(costs_to_go.size()) {}

  const StepDynamics& dynamics(int agent) const { return classes_.dynamics(agent); }
  // Some agent's acceleration is limited: plans carry the step before in their states.
  bool limited() const { return classes_.limited(); }
  const AgentClasses& classes() const { return classes_; }
  // Successors of `here` for an agent that arrived from `previous`, within the acceleration bound
  // (steered_successors.hpp), best first: the kinematic ones when the dynamics are unlimited.
  const std::vector<Candidate>& successors(int agent, const Vec3& previous, const Vec3& here);
  const std::vector<Candidate>& escapes(int agent, const Vec3& previous, const Vec3& here);
  template <typename Predicate>
  bool any_step(int agent, const Vec3& previous, const Vec3& here, const Predicate& ok) {
    if (!limited()) return any_step(agent, here, ok);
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

  const AgentClasses& classes_;
  std::vector<CostToGo>& costs_to_go_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> cache_;
  std::vector<std::unordered_map<Vec3, std::vector<Candidate>, PositionHash>> escapes_;
  std::vector<SteeredMap> steered_;
  std::vector<SteeredMap> steered_escapes_;
};

}  // namespace lf::planner
