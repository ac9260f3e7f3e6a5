// An agent's successors within its acceleration bound (step_dynamics.hpp): each kinematic
// successor (motion_primitives.hpp) is aimed at, slowed so that the agent can still stop at its
// goal, and steered to the nearest step the bound allows. A step is kept when the curve flown
// through it (world/plan_reference.hpp) and the straight braking after it clear the static
// obstacles, so braking stays open at every step. Kinodynamic successors in the sense of LaValle
// and Kuffner, "Randomized Kinodynamic Planning" (IJRR 2001), for a double integrator.
#pragma once

#include <vector>

#include "planner/clearance_field.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/step_dynamics.hpp"

namespace lf::planner {

struct SteeringInput {
  const Vec3& previous;  // the position one step before `here`
  const Vec3& here;
  const Vec3& goal;
  double distance_to_go;  // the cost-to-go estimate at here, metres
};

// `aims` are kinematic successors of `here`, best first; the result is best first by the aim's
// estimate plus how far the steering fell short of it, with near-duplicates dropped. Braking
// hardest is always among them when it is valid.
std::vector<Candidate> steer_candidates(const std::vector<Candidate>& aims,
                                        const SteeringInput& input, const StepDynamics& dynamics,
                                        const ClearanceField& field);

// The flown curve from `previous` through `here` to `next`, and the braking after `next`, clear
// the static obstacles (the step itself from here to next is checked by the caller).
bool steered_step_clear(const Vec3& previous, const Vec3& here, const Vec3& next,
                        const StepDynamics& dynamics, const ClearanceField& field);

}  // namespace lf::planner
