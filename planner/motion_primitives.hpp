// Rotational motion primitives: successors p + d * R(descent) * e, e in {+-x, +-y, +-z, stay},
// plus the goal itself when within d; LF's section "Search with Rotational Motion Primitives".
#pragma once

#include <optional>
#include <vector>

#include "planner/clearance_field.hpp"
#include "planner/cost_to_go.hpp"
#include "planner/roadmap.hpp"

namespace lf::planner {

struct Candidate {
  Vec3 position;
  double cost_to_go;  // estimated remaining distance, used to rank candidates
};

class MotionPrimitives {
 public:
  MotionPrimitives(const Roadmap& roadmap, const ClearanceField& field, double travel_distance);

  // Valid successors of p (stay included), best first. Deterministic.
  std::vector<Candidate> successors(CostToGo& cost_to_go, const Vec3& p) const;
  // More ways out of p for an agent a moving obstacle is coming for, when the primitives (aligned
  // with the descent) all lead into its path: a fan of horizontal steps every 30 degrees of
  // length d and d/2 (and, in 3-D, steps 45 degrees up and down every 60 degrees), valid and
  // best first. Not primitives of the search: PIBT tries them only as a last resort.
  std::vector<Candidate> escapes(CostToGo& cost_to_go, const Vec3& p) const;
  // The estimated cost-to-go at p: min over nearby vertices of phi(v) + |p - v|.
  double estimate(CostToGo& cost_to_go, const Vec3& p) const;
  // Unit direction of steepest descent of phi at p (toward the goal when the roadmap is silent).
  Vec3 descent(CostToGo& cost_to_go, const Vec3& p) const;

 private:
  std::optional<Vec3> slide(const Vec3& p, const Vec3& q) const;
  struct Nearby {
    Vec3 position;
    float cost;
    double through;  // scratch: cost of the route through this vertex from a query point
  };
  void gather(CostToGo& cost_to_go, const Vec3& p, double radius, std::vector<Nearby>& out) const;
  // Vertices count only when in sight of the query point: phi seen through an obstacle would
  // make a false local minimum behind it.
  bool in_sight(const Vec3& q, const Vec3& v, bool open_around_q) const {
    return open_around_q || field_.link_valid(q, v);
  }
  bool open_around(const Vec3& q, double radius) const { return field_.open_within(q, radius); }
  Vec3 descent_from(const std::vector<Nearby>& nearby, const Vec3& p, double radius,
                    const Vec3& goal) const;
  double estimate_from(std::vector<Nearby>& nearby, const Vec3& q, double radius) const;

  const Roadmap& roadmap_;
  const ClearanceField& field_;
  double step_;
};

}  // namespace lf::planner
