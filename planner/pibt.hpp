// PIBT (Okumura et al., "Priority Inheritance with Backtracking", AIJ 2022) in continuous space:
// the configuration generator of LaCAM. Agent-agent checks are exact swept-sphere distances,
// found through a spatial hash of the current positions.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/braking_tail.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/moving_obstacles.hpp"
#include "planner/spatial_grid.hpp"
#include "planner/step_dynamics.hpp"

namespace lf::planner {

class Pibt {
 public:
  // candidates(i) are agent i's valid successors from its current position, best first.
  using CandidateSource = std::function<const std::vector<Candidate>&(int)>;
  struct Constraint {
    int agent;
    Vec3 position;
  };

  // `moving` (may be empty) is checked for every move at the step given to generate(); the
  // agents' bodies and dynamics are the classes' (which must outlive this).
  // step_aside_first: PlannerOptions::step_aside_first. With limited dynamics, pairs are also
  // checked along the curves they fly (world/plan_reference.hpp), and an agent left to itself
  // brakes rather than stays.
  Pibt(const Workspace& workspace, const AgentClasses& classes, const MovingObstacles& moving,
       bool step_aside_first = false);

  // Fills `to` with a configuration reachable from `from` in one synchronous step without
  // agent-agent collisions, honouring the constraints. Agents are served in `order`. `previous`
  // is the configuration a step before `from` (needed with limited dynamics).
  // Returns false when the constraints cannot be met. `escapes` (may be null) gives more ways out
  // for an agent a moving obstacle is coming for, tried when its own candidates all lead into
  // danger or conflict.
  bool generate(
      const std::vector<Vec3>& from, const CandidateSource& candidates,
      const std::vector<int>& order, const std::vector<Constraint>& constraints, int step,
      std::vector<Vec3>& to,
      std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(),
      std::mt19937_64* perturbation = nullptr, const CandidateSource* escapes = nullptr,
      const std::vector<Vec3>* previous = nullptr);

 private:
  bool plan_agent(int agent);
  // Calls attempt(candidate) best first (perturbed in Monte-Carlo generation) until one says yes.
  template <class Attempt>
  bool first_in_order(const std::vector<Candidate>& candidates, Attempt&& attempt);
  bool try_candidate(int agent, const Vec3& target);
  bool make_room_for(int agent);
  bool conflicts_with_decided(int agent, const Vec3& target) const;
  // The agents' moves (to their targets) keep their bodies apart, along the flown curves too.
  // `a_braking` is a's braking motion, built on first need and kept by the caller for a's other
  // neighbours.
  bool moves_clear(int a, const Vec3& a_to, int b, const Vec3& b_to,
                   std::optional<BrakingMotion>& a_braking) const;
  // Where an undecided agent goes if nothing moves it: it stays, or brakes.
  Vec3 idle_target(int agent) const;
  // No moving obstacle reaches the agent stopping after its move to `target` (resting there, or
  // braking to rest first) before step `until`.
  bool stops_clear(int agent, const Vec3& target, int until) const;
  void decide(int agent, const Vec3& target);
  void undo_to(std::size_t mark);
  template <class Visit>
  void for_each_near(int agent, Visit&& visit) const;

  // A candidate should stay clear of moving obstacles this far ahead (steps, and seconds).
  static constexpr int kLookAheadSteps = 5;
  static constexpr double kLookAheadSeconds = 3.0;
  // A step counts as out of a moving obstacle's way when it leaves its line by this share of d.
  static constexpr double kSidewaysGain = 0.5;
  const AgentClasses& classes_;
  SpatialGrid grid_;  // of the current positions
  int agents_;
  const MovingObstacles& moving_;
  const int look_ahead_;  // steps
  const bool step_aside_first_;
  const bool limited_;
  int step_ = 0;

  // Per-call state; reused across calls to avoid allocations.
  const std::vector<Vec3>* from_ = nullptr;
  const std::vector<Vec3>* previous_ = nullptr;
  const CandidateSource* candidates_ = nullptr;
  const CandidateSource* escapes_ = nullptr;
  std::vector<Vec3>* to_ = nullptr;
  std::vector<bool> decided_;
  std::vector<int> decision_log_;
  std::size_t budget_ = 0;
  std::size_t calls_ = 0;
  std::chrono::steady_clock::time_point deadline_;
  // Monte-Carlo generation: candidates tried in a randomly perturbed order (null: best first).
  std::mt19937_64* perturbation_ = nullptr;
};

}  // namespace lf::planner
