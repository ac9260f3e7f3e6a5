#include "planner/validator/agent_pairs.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "planner/validator/tolerances.hpp"
#include "planner/validator/wording.hpp"

namespace lf::planner::validation {
namespace {

Vec3 flat(const Vec3& v) {
  return {v.x(), v.y(), 0};
}

// A pair of the instance's own kind and agent_radius, whose messages read as a uniform fleet's.
bool uniform_pair(const Instance& instance, std::size_t i, std::size_t j) {
  const auto uniform = [&](std::size_t a) {
    return instance.radius_of(a) == instance.agent_radius &&
           instance.kind_of(a) == instance.default_kind();
  };
  return uniform(i) && uniform(j);
}

// Closest approach of two agents moving synchronously from p0, q0 to p1, q1: their offset is
// linear in the shared parameter, so its squared length is a quadratic minimised in closed form.
double synchronous_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 offset = p0 - q0;
  const Vec3 drift = (p1 - q1) - offset;
  const double drift_squared = drift.squaredNorm();
  const double alpha =
      drift_squared > 0 ? std::clamp(-offset.dot(drift) / drift_squared, 0.0, 1.0) : 0.0;
  return (offset + alpha * drift).norm();
}

struct PairContact {
  std::size_t first_step = 0;
  double first_distance = 0;
  std::size_t steps = 0;
};
using PairContacts = std::map<std::pair<std::size_t, std::size_t>, PairContact>;

struct StepPair {
  const Instance& instance;
  const std::vector<RobotBody>& bodies;
  const std::vector<Path>& paths;
  std::size_t from, to;

  // Records a contact when agents i and j come too close during this step.
  void judge(std::size_t i, std::size_t j, PairContacts& contacts) const {
    const Path& p = paths[i];
    const Path& q = paths[j];
    if (world::bodies_swept_apart(bodies[i], p[from], p[to], bodies[j], q[from], q[to],
                                  -kExactTolerance))
      return;
    const bool level = measured_flat(instance, i, j);
    const auto at = [&](const Vec3& v) { return level ? flat(v) : v; };
    PairContact& contact = contacts[std::minmax(i, j)];
    if (contact.steps++ == 0) {
      contact.first_step = from;
      contact.first_distance = synchronous_distance(at(p[from]), at(p[to]), at(q[from]), at(q[to]));
    }
  }
};

// One synchronous step for all usable agents: a sweep over x-extents skips pairs farther apart
// than any two bodies reach (the two largest radii), then each pair is judged by its bodies.
void find_step_contacts(const StepPair& step, const std::vector<std::size_t>& agents,
                        double cull_gap, PairContacts& contacts) {
  struct Extent {
    double low_x;
    double high_x;
    std::size_t agent;
  };
  std::vector<Extent> extents;
  extents.reserve(agents.size());
  for (const std::size_t agent : agents) {
    const double x0 = step.paths[agent][step.from].x();
    const double x1 = step.paths[agent][step.to].x();
    extents.push_back({std::min(x0, x1), std::max(x0, x1), agent});
  }
  std::sort(extents.begin(), extents.end(),
            [](const Extent& l, const Extent& r) { return l.low_x < r.low_x; });
  for (std::size_t i = 0; i < extents.size(); ++i) {
    for (std::size_t j = i + 1;
         j < extents.size() && extents[j].low_x < extents[i].high_x + cull_gap; ++j)
      step.judge(extents[i].agent, extents[j].agent, contacts);
  }
}

std::vector<RobotBody> bodies_of(const Instance& instance) {
  std::vector<RobotBody> bodies;
  bodies.reserve(instance.agents.size());
  for (std::size_t i = 0; i < instance.agents.size(); ++i) bodies.push_back(instance.body_of(i));
  return bodies;
}

}  // namespace

bool measured_flat(const Instance& instance, std::size_t i, std::size_t j) {
  return instance.kind_of(i) != RobotKind::multirotor ||
         instance.kind_of(j) != RobotKind::multirotor;
}

std::string apart_words(const Instance& instance, std::size_t i, std::size_t j, double distance) {
  const bool horizontally = measured_flat(instance, i, j) && !uniform_pair(instance, i, j);
  return format(distance) + " m apart" + (horizontally ? " horizontally" : "");
}

std::string limit_words(const Instance& instance, std::size_t i, std::size_t j) {
  const double ri = instance.radius_of(i), rj = instance.radius_of(j);
  if (uniform_pair(instance, i, j)) return "closer than 2 * agent_radius = " + format(ri + rj);
  std::string words =
      "closer than their radii " + format(ri) + " + " + format(rj) + " = " + format(ri + rj);
  if (instance.kind_of(i) == instance.kind_of(j)) return words;
  const bool i_flies = instance.kind_of(i) == RobotKind::multirotor;
  const std::size_t flyer = i_flies ? i : j, rover = i_flies ? j : i;
  const double height = instance.body_of(rover).height;
  const double radius = instance.radius_of(flyer);
  return words + ", with " + agent_name(instance, flyer) + " below z = " + format(height + radius) +
         ", " + agent_name(instance, rover) + "'s height " + format(height) + " + " +
         agent_name(instance, flyer) + "'s radius " + format(radius);
}

void check_spacing(const Instance& instance, const char* which, Vec3 AgentTask::*position,
                   std::vector<Violation>& out) {
  const auto& agents = instance.agents;
  const std::vector<RobotBody> bodies = bodies_of(instance);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      const Vec3& p = agents[i].*position;
      const Vec3& q = agents[j].*position;
      if (!p.allFinite() || !q.allFinite()) continue;  // reported on its own
      if (world::bodies_apart(bodies[i], p, bodies[j], q, -kExactTolerance)) continue;
      const double distance = measured_flat(instance, i, j) ? flat(p - q).norm() : (p - q).norm();
      out.push_back({agents[i].id, -1,
                     agent_name(instance, i) + " and " + agent_name(instance, j) + ": " + which +
                         " are " + apart_words(instance, i, j, distance) + ", " +
                         limit_words(instance, i, j)});
    }
  }
}

void check_agent_pairs(const Instance& instance, const std::vector<Path>& paths,
                       const std::vector<std::size_t>& usable, std::vector<Violation>& out) {
  if (usable.size() < 2) return;
  // Unequal lengths are reported per path; pairs are judged over the steps all paths share.
  std::size_t length = paths[usable.front()].size();
  for (const std::size_t agent : usable) length = std::min(length, paths[agent].size());
  const std::vector<RobotBody> bodies = bodies_of(instance);
  const double cull_gap = 2 * instance.max_radius();
  PairContacts contacts;
  const std::size_t steps = std::max<std::size_t>(length - 1, 1);  // one point: a static check
  for (std::size_t k = 0; k < steps; ++k) {
    const StepPair step{instance, bodies, paths, k, std::min(k + 1, length - 1)};
    find_step_contacts(step, usable, cull_gap, contacts);
  }
  for (const auto& [pair, contact] : contacts) {
    const auto [i, j] = pair;
    std::string what = agent_name(instance, i) + " and " + agent_name(instance, j) + " come " +
                       apart_words(instance, i, j, contact.first_distance) + " during " +
                       step_name(contact.first_step) + ", " + limit_words(instance, i, j);
    if (contact.steps > 1)
      what += " (and during " + std::to_string(contact.steps - 1) + " more steps)";
    out.push_back({instance.agents[i].id, static_cast<int>(contact.first_step), std::move(what)});
  }
}

}  // namespace lf::planner::validation
