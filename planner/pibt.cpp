#include "planner/pibt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "planner/braking_tail.hpp"
#include "planner/geometry.hpp"

namespace lf::planner {

namespace {

// Two agents can only collide during a step (and the braking after it) if they start within
// the bodies' contact reach + (d_i + braking distance) + (d_j + braking distance).
double reach_of_a_step(const AgentClasses& classes) {
  double reach = 0;
  for (std::size_t i = 0; i < classes.agent_count(); ++i) {
    const StepDynamics& dynamics = classes.dynamics(i);
    reach =
        std::max(reach, dynamics.step_length + dynamics.stopping_distance(dynamics.step_length));
  }
  return classes.contact_reach() + 2 * reach;
}

}  // namespace

Pibt::Pibt(const Workspace& workspace, const AgentClasses& classes, const MovingObstacles& moving,
           bool step_aside_first)
    : classes_(classes),
      grid_(workspace, reach_of_a_step(classes)),
      agents_(static_cast<int>(classes.agent_count())),
      moving_(moving),
      look_ahead_(moving.look_ahead_steps(kLookAheadSteps, kLookAheadSeconds)),
      step_aside_first_(step_aside_first),
      limited_(classes.limited()),
      decided_(agents_, false) {}

template <class Visit>
void Pibt::for_each_near(int agent, Visit&& visit) const {
  grid_.for_each_near((*from_)[agent], [&](std::uint32_t other) {
    if (static_cast<int>(other) != agent) visit(static_cast<int>(other));
  });
}

bool Pibt::moves_clear(int a, const Vec3& a_to, int b, const Vec3& b_to,
                       std::optional<BrakingMotion>& a_braking) const {
  const Vec3& a_from = (*from_)[a];
  const Vec3& b_from = (*from_)[b];
  const RobotBody& a_body = classes_.body(a);
  const RobotBody& b_body = classes_.body(b);
  if (!moves_apart(a_body, a_from, a_to, b_body, b_from, b_to)) return false;
  if (previous_ == nullptr) return true;
  if (!a_braking) a_braking.emplace(classes_.dynamics(a), (*previous_)[a], a_from, a_to);
  return braking_motions_clear(a_body, *a_braking, b_body,
                               BrakingMotion(classes_.dynamics(b), (*previous_)[b], b_from, b_to),
                               kPairMargin, step_ == 0);
}

// Kinematic: resting at `target` from the next step. With inertia: braking to rest from the
// move to `target`, then resting there, as far as `until`.
bool Pibt::stops_clear(int agent, const Vec3& target, int until) const {
  if (previous_ == nullptr) return moving_.rest_clear(agent, target, step_ + 1, until);
  const BrakingMotion braking(classes_.dynamics(agent), (*previous_)[agent], (*from_)[agent],
                              target);
  int step = step_ + 1;
  for (int k = 2; k + 1 < braking.count() && step < until; ++k, ++step)
    if (!moving_.move_clear(agent, braking.at(k), braking.at(k + 1), step)) return false;
  return moving_.rest_clear(agent, braking.at(braking.count() - 1), step, until);
}

Vec3 Pibt::idle_target(int agent) const {
  if (previous_ == nullptr) return (*from_)[agent];
  return classes_.dynamics(agent).brake((*previous_)[agent], (*from_)[agent]);
}

bool Pibt::conflicts_with_decided(int agent, const Vec3& target) const {
  bool conflict = false;
  std::optional<BrakingMotion> braking;  // the agent's, built once for all its neighbours
  for_each_near(agent, [&](int other) {
    if (conflict || !decided_[other]) return;
    conflict = !moves_clear(agent, target, other, (*to_)[other], braking);
  });
  return conflict;
}

void Pibt::decide(int agent, const Vec3& target) {
  decided_[agent] = true;
  (*to_)[agent] = target;
  decision_log_.push_back(agent);
}

void Pibt::undo_to(std::size_t mark) {
  while (decision_log_.size() > mark) {
    decided_[decision_log_.back()] = false;
    decision_log_.pop_back();
  }
}

// Undecided agents that would be hit while they stay put inherit the agent's priority and must
// move; if any cannot, the agent's move is withdrawn with everything decided on its behalf.
bool Pibt::make_room_for(int agent) {
  const Vec3& target = (*to_)[agent];
  std::vector<int> blocked;
  std::optional<BrakingMotion> braking;  // the agent's, built once for all its neighbours
  for_each_near(agent, [&](int other) {
    if (decided_[other]) return;
    if (!moves_clear(agent, target, other, idle_target(other), braking)) blocked.push_back(other);
  });
  for (int other : blocked) {
    if (!decided_[other] && !plan_agent(other)) return false;
  }
  return true;
}

bool Pibt::try_candidate(int agent, const Vec3& target) {
  if (conflicts_with_decided(agent, target)) return false;
  if (!moving_.empty() && !moving_.move_clear(agent, (*from_)[agent], target, step_)) return false;
  const std::size_t mark = decision_log_.size();
  decide(agent, target);
  if (make_room_for(agent)) return true;
  undo_to(mark);
  return false;
}

// Best first; in Monte-Carlo generation each candidate swaps places with the next one with
// probability 1/3: runs differ where the choice matters little (near-ties), and stay close to
// PIBT's greedy order.
template <class Attempt>
bool Pibt::first_in_order(const std::vector<Candidate>& candidates, Attempt&& attempt) {
  if (perturbation_ == nullptr) {
    for (const Candidate& candidate : candidates) {
      if (attempt(candidate)) return true;
    }
    return false;
  }
  std::vector<const Candidate*> order;
  order.reserve(candidates.size());
  for (const Candidate& candidate : candidates) order.push_back(&candidate);
  std::uniform_int_distribution<int> third(0, 2);
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    if (third(*perturbation_) == 0) std::swap(order[i], order[i + 1]);
  }
  for (const Candidate* candidate : order) {
    if (attempt(*candidate)) return true;
  }
  return false;
}

bool Pibt::plan_agent(int agent) {
  if (budget_ == 0) return false;  // bounds the backtracking in dense crowds
  --budget_;
  // A generation in a crowd near moving obstacles can take milliseconds: keep to the deadline.
  if (++calls_ % 64 == 0 && std::chrono::steady_clock::now() >= deadline_) {
    budget_ = 0;
    return false;
  }
  const auto& candidates = (*candidates_)(agent);
  const auto move = [&](const Candidate& candidate) {
    return try_candidate(agent, candidate.position);
  };
  if (moving_.empty()) return first_in_order(candidates, move);
  // Positions a moving obstacle reaches within the look-ahead go last: an agent that waits for the
  // obstacle to arrive before stepping aside may find no step left. An agent the obstacle is
  // coming for gets more ways out (the primitives follow the descent to its goal and may all
  // lead into the obstacle's path) before the deferred ones.
  // With step_aside_first, of the deferred ones, steps out of the way of an obstacle walking at
  // the agent come first and steps towards it last (MovingObstacles::approach), each group in
  // the candidates' order. Without, all in the candidates' order (what each costs and saves:
  // docs/planner.md, "Stepping out of the way").
  std::array<std::vector<const Candidate*>, 3> later;
  const int until = step_ + 1 + look_ahead_;
  const Vec3& here = (*from_)[agent];
  std::optional<std::vector<int>> walkers;  // walking_at here: found once, at the first deferral
  const auto clear_first = [&](const Candidate& candidate) {
    if (stops_clear(agent, candidate.position, until)) return move(candidate);
    auto approach = MovingObstacles::Approach::unaffected;
    if (step_aside_first_) {
      if (!walkers) walkers = moving_.walking_at(agent, here, step_, until);
      approach = moving_.approach(*walkers, here, candidate.position, step_,
                                  kSidewaysGain * classes_.dynamics(agent).step_length);
    }
    later[static_cast<std::size_t>(approach)].push_back(&candidate);
    return false;
  };
  if (first_in_order(candidates, clear_first)) return true;
  if (escapes_ != nullptr && !moving_.rest_clear(agent, here, step_, until) &&
      first_in_order((*escapes_)(agent), clear_first))
    return true;
  for (const auto& deferred : later)
    for (const Candidate* candidate : deferred)
      if (move(*candidate)) return true;
  return false;
}

bool Pibt::generate(const std::vector<Vec3>& from, const CandidateSource& candidates,
                    const std::vector<int>& order, const std::vector<Constraint>& constraints,
                    int step, std::vector<Vec3>& to, std::chrono::steady_clock::time_point deadline,
                    std::mt19937_64* perturbation, const CandidateSource* escapes,
                    const std::vector<Vec3>* previous) {
  perturbation_ = perturbation;
  previous_ = limited_ ? previous : nullptr;
  escapes_ = escapes;
  from_ = &from;
  step_ = step;
  deadline_ = deadline;
  candidates_ = &candidates;
  to_ = &to;
  to.resize(agents_);
  std::fill(decided_.begin(), decided_.end(), false);
  decision_log_.clear();
  budget_ = 16 * static_cast<std::size_t>(agents_) + 64;
  grid_.build(from);

  for (const auto& constraint : constraints) {
    if (conflicts_with_decided(constraint.agent, constraint.position)) return false;
    if (!moving_.empty() &&
        !moving_.move_clear(constraint.agent, from[constraint.agent], constraint.position, step)) {
      return false;
    }
    decide(constraint.agent, constraint.position);
  }
  for (const auto& constraint : constraints) {
    if (!make_room_for(constraint.agent)) return false;
  }
  for (int agent : order) {
    if (!decided_[agent] && !plan_agent(agent)) return false;
  }
  return true;
}

}  // namespace lf::planner
