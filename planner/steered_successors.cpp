#include "planner/steered_successors.hpp"

#include <algorithm>
#include <cmath>

#include "world/plan_reference.hpp"

namespace lf::planner {

using world::ReferencePiece;

bool steered_step_clear(const Vec3& previous, const Vec3& here, const Vec3& next,
                        const StepDynamics& dynamics, const ClearanceField& field) {
  // The curve through `here`, as chords a quarter of it long: a chord strays at most
  // |second difference| / 128 from the curve (the curve's second derivative is the second
  // difference, and a chord of a quarter strays by that times (1/4)^2 / 8), so the chords must
  // clear the radius by that much more.
  const ReferencePiece piece{previous, here, next};
  const double straying = piece.second_difference().norm() / 128;
  if (straying > 0) {
    Vec3 from = piece.position(0);
    for (int quarter = 1; quarter <= 4; ++quarter) {
      const Vec3 to = piece.position(quarter / 4.0);
      if (!field.segment_clear_by(from, to, straying)) return false;
      from = to;
    }
  }
  const Vec3 step = next - here;
  const double length = step.norm();
  const double braking = dynamics.stopping_distance(length);
  if (braking <= 0 || length <= 0) return true;
  return field.motion_valid(next, next + step * (braking / length), true);
}

std::vector<Candidate> steer_candidates(const std::vector<Candidate>& aims,
                                        const SteeringInput& input, const StepDynamics& dynamics,
                                        const ClearanceField& field) {
  const Vec3& here = input.here;
  // Slower near the goal, so that the agent can stop there rather than overshoot it.
  const double slowest = dynamics.arrival_step(input.distance_to_go);
  const double duplicate = 0.1 * std::min(dynamics.max_change, dynamics.step_length);
  std::vector<Candidate> result;
  // Braking hardest first, exempt from the endpoint margin and from being merged into a
  // neighbour: it lies on the braking line the step before checked, and it must be there exactly
  // (Pibt's idle agents brake), so that braking everywhere always remains a way on.
  const Vec3 brake = dynamics.brake(input.previous, here);
  if (brake == here || (field.motion_valid(here, brake, true) &&
                        steered_step_clear(input.previous, here, brake, dynamics, field)))
    result.push_back({brake, input.distance_to_go + (brake - here).norm()});
  const auto add = [&](const Vec3& aim, double aim_estimate) {
    Vec3 wanted = aim - here;
    const double length = wanted.norm();
    // Only steps towards the goal are slowed: one at its goal must still be able to step aside.
    const bool approaching = aim_estimate < input.distance_to_go && aim != input.goal;
    if (approaching && length > slowest && length > 0) wanted *= slowest / length;
    const Vec3 next = dynamics.steer(input.previous, here, here + wanted);
    for (const Candidate& kept : result)
      if ((kept.position - next).norm() < duplicate) return;
    if ((next - here).norm() > dynamics.step_length * (1 + 1e-9)) return;
    if (next != here && !field.motion_valid(here, next)) return;
    if (!steered_step_clear(input.previous, here, next, dynamics, field)) return;
    result.push_back({next, aim_estimate + (next - aim).norm()});
  };
  for (const Candidate& aim : aims) add(aim.position, aim.cost_to_go);
  std::stable_sort(result.begin(), result.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost_to_go < b.cost_to_go;
  });
  return result;
}

}  // namespace lf::planner
