// The point of a polyhedron {x in R^3 : n_i . x <= b_i} closest to a target, i.e. the small dense
// QP  min |x - target|^2  s.t.  n_i . x <= b_i  that a control-barrier-function safety filter
// solves every step.
// Maths: the dual active-set method of Goldfarb & Idnani, "A numerically stable dual method for
// solving strictly convex quadratic programs", Math. Programming 27 (1983) 1-33, specialised to
// the Hessian H = I in R^3: at most 3 (independent) constraints are ever active, so the primal step
// direction is the projection of the new normal onto the null space of the active normals, written
// in closed form with cross products instead of the paper's factor updates.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace lf::control {

struct HalfSpace {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // any length; need not be a unit vector
  double offset = 0;                                 // normal . x <= offset
};

struct Projection {
  bool feasible = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the projection when feasible, else zero
  int iterations = 0;  // dual steps (full and partial); over projection_iteration_limit = gave up
};

// The most dual steps project_onto_halfspaces takes for m constraints (4 m + 10) before it gives
// up and reports infeasible; the method terminates well before it.
int projection_iteration_limit(std::size_t constraint_count);

// The point of the intersection of the half-spaces closest to target (exact up to rounding), or
// feasible = false when the intersection is empty. A constraint with a zero normal is always
// satisfied when its offset is >= 0 and makes the problem infeasible otherwise; any non-finite
// entry (target, normal or offset) gives feasible = false. Normals within about 1e-7 rad of the
// span of the active ones are treated as dependent on them. With every normal's z = 0 and
// target.z = 0 (ground robots) the result has z = 0 exactly. No heap allocation.
Projection project_onto_halfspaces(const Eigen::Vector3d& target,
                                   std::span<const HalfSpace> constraints);

}  // namespace lf::control
