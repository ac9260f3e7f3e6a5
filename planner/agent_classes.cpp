#include "planner/agent_classes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::planner {

namespace {

// Ground robots in a 3-D workspace see the world in the plane of their goal (a measured start may
// be a little off it; start repair projects it onto the plane), as their bodies meet it from the
// floor up to their height: robots of one plane and height share a class.
bool own_plane(const Instance& instance, std::size_t agent) {
  return instance.kind_of(agent) == RobotKind::ground && !instance.workspace.planar();
}

bool same_class(const Instance& instance, std::size_t a, std::size_t b) {
  if (instance.radius_of(a) != instance.radius_of(b)) return false;
  if (instance.kind_of(a) != instance.kind_of(b)) return false;
  return !own_plane(instance, a) || (instance.agents[a].goal.z() == instance.agents[b].goal.z() &&
                                     instance.body_of(a).height == instance.body_of(b).height);
}

}  // namespace

AgentClasses::Class::Class(Instance view_of_world, double spacing, double sight_steps)
    : view(std::move(view_of_world)),
      field(view, sight_steps * (spacing > 0 ? spacing : default_roadmap_spacing(view))),
      roadmap(field, view.workspace, spacing > 0 ? spacing : default_roadmap_spacing(view)) {}

AgentClasses::AgentClasses(const Instance& instance, double spacing, double sight_steps) {
  const std::size_t n = instance.agents.size();
  std::vector<std::size_t> first_of_class;
  class_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto found =
        std::find_if(first_of_class.begin(), first_of_class.end(),
                     [&](std::size_t first) { return same_class(instance, first, i); });
    class_of_[i] = static_cast<std::size_t>(found - first_of_class.begin());
    if (found == first_of_class.end()) first_of_class.push_back(i);
  }
  // An instance without agents still has a world: one class of the defaults.
  if (first_of_class.empty()) {
    Instance view = instance;
    view.agents.clear();
    classes_.push_back(std::make_unique<Class>(std::move(view), spacing, sight_steps));
  }
  for (std::size_t c = 0; c < first_of_class.size(); ++c) {
    const std::size_t first = first_of_class[c];
    Instance view = instance;
    view.agents.clear();
    view.moving_obstacles.clear();
    view.agent_radius = instance.radius_of(first);
    // The field's exact distances reach as far as the class's longest step asks.
    view.travel_distance = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (class_of_[i] == c)
        view.travel_distance = std::max(view.travel_distance, instance.step_of(i));
    if (own_plane(instance, first)) {
      // Its body from the floor to its top keeps clear of what reaches into that height.
      const double plane = instance.agents[first].goal.z();
      view.obstacles = world::ground_footprints(instance.obstacles, instance.workspace.min.z(),
                                                std::max(plane, instance.body_of(first).height));
      view.workspace.min.z() = view.workspace.max.z() = plane;
    }
    classes_.push_back(std::make_unique<Class>(std::move(view), spacing, sight_steps));
  }
  min_step_ = n == 0 ? instance.travel_distance : std::numeric_limits<double>::infinity();
  max_radius_ = instance.max_radius();
  // Only a multirotor meets a ground robot's body away from its centre's height.
  bool flies = false;
  double tallest = 0;  // the furthest a ground robot's body reaches above or below its centre
  for (std::size_t i = 0; i < n; ++i) {
    if (instance.kind_of(i) != RobotKind::ground) {
      flies = true;
      continue;
    }
    const double z = instance.agents[i].goal.z();
    tallest = std::max({tallest, instance.body_of(i).height - z, z - instance.workspace.min.z()});
  }
  contact_reach_ =
      flies && tallest > 0 ? std::hypot(2 * max_radius_, tallest + max_radius_) : 2 * max_radius_;
  max_step_ = instance.max_step();
  primitives_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Class& own = *classes_[class_of_[i]];
    primitives_.emplace_back(own.roadmap, own.field, instance.step_of(i));
    dynamics_.push_back(StepDynamics::of(instance, i));
    bodies_.push_back(instance.body_of(i));
    limited_ = limited_ || dynamics_.back().limited();
    min_step_ = std::min(min_step_, instance.step_of(i));
  }
}

}  // namespace lf::planner
