// Passive safety between agents with inertia: after a move, each agent can brake to a standstill
// at its acceleration bound, and a pair's moves are accepted only if those braking motions keep
// them apart as well. Then braking everywhere is always a way on, as staying is for kinematic
// PIBT. Maths: the inevitable-collision-state test of Fraichard and Asama (Advanced Robotics
// 2004), for a pair braking along their velocities.
#pragma once

#include <array>

#include "planner/step_dynamics.hpp"
#include "world/plan_reference.hpp"
#include "world/robot_body.hpp"

namespace lf::planner {

using world::pieces_clear;
using world::ReferencePiece;

// An agent's positions from a step before its move to where braking brings it to rest:
// [previous, from, to, braked..., rest].
class BrakingMotion {
 public:
  static constexpr int kMaxPoints = 16;

  BrakingMotion(const StepDynamics& dynamics, const Vec3& previous, const Vec3& from,
                const Vec3& to) {
    points_[0] = previous;
    points_[1] = from;
    points_[2] = to;
    count_ = 3;
    while (count_ < kMaxPoints && !dynamics.stoppable(points_[count_ - 2], points_[count_ - 1])) {
      points_[count_] = dynamics.brake(points_[count_ - 2], points_[count_ - 1]);
      ++count_;
    }
  }
  // The position at index k (0 is `previous`), resting at the last one beyond it.
  const Vec3& at(int k) const { return points_[k < count_ ? k : count_ - 1]; }
  int count() const { return count_; }

 private:
  std::array<Vec3, kMaxPoints> points_;
  int count_ = 0;
};

// Both agents move and then brake, synchronously: every flown piece from the move on keeps their
// bodies apart by `margin`, until both rest. At the plan's first step (`first`) only the later
// half of the first piece is ahead: the earlier one was flown before the plan begins.
inline bool braking_motions_clear(const world::RobotBody& a_body, const BrakingMotion& a,
                                  const world::RobotBody& b_body, const BrakingMotion& b,
                                  double margin, bool first = false) {
  const int last = std::max(a.count(), b.count());
  for (int k = 1; k < last; ++k) {
    const ReferencePiece mine{a.at(k - 1), a.at(k), a.at(k + 1)};
    const ReferencePiece theirs{b.at(k - 1), b.at(k), b.at(k + 1)};
    const bool clear = first && k == 1
                           ? world::bodies_pieces_apart(a_body, mine.later_half(), b_body,
                                                        theirs.later_half(), margin)
                           : world::bodies_pieces_apart(a_body, mine, b_body, theirs, margin);
    if (!clear) return false;
  }
  return true;
}

}  // namespace lf::planner
