// The agents of a mixed fleet grouped into classes of one radius and kind (and, for ground robots
// in a 3-D workspace, one plane). What the static world looks like depends only on the class: each
// class has one clearance field and one roadmap, shared by its agents' cost-to-go tables. What a
// step is depends on the agent: each has its own motion primitives (its step d_i) and dynamics.
// A uniform fleet is one class. The pairwise clearances are the bodies' (world/robot_body.hpp).
#pragma once

#include <memory>
#include <vector>

#include "planner/clearance_field.hpp"
#include "planner/motion_primitives.hpp"
#include "planner/roadmap.hpp"
#include "planner/step_dynamics.hpp"

namespace lf::planner {

class AgentClasses {
 public:
  // `spacing`: the roadmap's lattice spacing (0 picks one per class); `sight_steps`: lines of
  // sight to roadmap vertices span this many lattice steps.
  AgentClasses(const Instance& instance, double spacing = 0,
               double sight_steps = kNeighbourhoodSteps);
  AgentClasses(const AgentClasses&) = delete;
  AgentClasses& operator=(const AgentClasses&) = delete;

  std::size_t class_count() const { return classes_.size(); }
  std::size_t agent_count() const { return class_of_.size(); }
  const ClearanceField& field(std::size_t agent) const { return classes_[class_of_[agent]]->field; }
  const Roadmap& roadmap(std::size_t agent) const { return classes_[class_of_[agent]]->roadmap; }
  // The instance as the agent's class sees it: its radius, its plane for ground robots in 3-D.
  const Instance& view(std::size_t agent) const { return classes_[class_of_[agent]]->view; }
  const MotionPrimitives& primitives(std::size_t agent) const { return primitives_[agent]; }
  const StepDynamics& dynamics(std::size_t agent) const { return dynamics_[agent]; }
  const RobotBody& body(std::size_t agent) const { return bodies_[agent]; }
  const std::vector<RobotBody>& bodies() const { return bodies_; }
  const std::vector<StepDynamics>& all_dynamics() const { return dynamics_; }
  // Some agent's acceleration is limited (then every agent's dynamics are, in form).
  bool limited() const { return limited_; }
  double max_radius() const { return max_radius_; }
  // The largest distance between centres at which two of the bodies can touch: 2 r_max, or more
  // where a multirotor meets a tall ground robot near its top.
  double contact_reach() const { return contact_reach_; }
  double max_step() const { return max_step_; }
  double min_step() const { return min_step_; }
  // The roadmap spacing of the first agent's class (the one of a uniform fleet).
  double spacing() const { return classes_.front()->roadmap.spacing(); }

 private:
  struct Class {
    Class(Instance view_of_world, double spacing, double sight_steps);
    Instance view;
    ClearanceField field;
    Roadmap roadmap;
  };

  std::vector<std::unique_ptr<Class>> classes_;
  std::vector<std::size_t> class_of_;
  std::vector<MotionPrimitives> primitives_;
  std::vector<StepDynamics> dynamics_;
  std::vector<RobotBody> bodies_;
  bool limited_ = false;
  double max_radius_ = 0;
  double contact_reach_ = 0;
  double max_step_ = 0;
  double min_step_ = 0;
};

// Metres beyond touching that the planner keeps between bodies, against rounding.
constexpr double kPairMargin = 1e-7;

// Two bodies keep apart along their synchronous straight moves.
inline bool moves_apart(const RobotBody& a, const Vec3& a0, const Vec3& a1, const RobotBody& b,
                        const Vec3& b0, const Vec3& b1) {
  return world::bodies_swept_apart(a, a0, a1, b, b0, b1, kPairMargin);
}
// Two bodies keep apart along the pieces they fly over one interval (world/plan_reference.hpp).
inline bool pieces_apart(const RobotBody& a, const world::ReferencePiece& pa, const RobotBody& b,
                         const world::ReferencePiece& pb) {
  return world::bodies_pieces_apart(a, pa, b, pb, kPairMargin);
}

}  // namespace lf::planner
